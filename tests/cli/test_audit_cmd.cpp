// floorcue audit, end to end: a simulated run, --write-map, and the bad inputs of issue 22.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/common/schema.hpp"
#include "core/lint/lint.hpp"
#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::run_floorcue;
using test::shell_quote;
using test::TempDir;

fs::path audit_demo_map() { return test::source_dir() / "maps/demo-office/demo-office.floorcue.json"; }

constexpr const char* kAuditHeader =
    R"({"type":"header","format":"floorcue-log","version":1,"lidars":[{"id":"front","pose":[0,0,0],"angle_min":-1,"angle_max":1,"count":3,"range_min":0.05,"range_max":30}],"cameras":[{"id":"cam0","width":640,"height":480,"fx":600,"fy":600,"cx":320,"cy":240,"pose":[0,0,0]}]})";
constexpr const char* kAuditScan = R"({"type":"scan","t":0.1,"lidar":"front","ranges":[1.2,1.3,1.4]})";
constexpr const char* kAuditDetections =
    R"({"type":"detections","t":0.2,"camera":"cam0","objects":[{"class":"door","confidence":0.9,"bbox":[300,100,340,400]}]})";
constexpr const char* kAuditTruth = R"({"type":"ground_truth","t":0.2,"pose":[2.0,6.3,0.0]})";

std::string audit_lines(std::initializer_list<const char*> lines) {
  std::string out;
  for (const char* l : lines) out += std::string(l) + "\n";
  return out;
}

TEST(AuditCmd, ReportsAndWritesAnAuditedMapThatLintsNoWorse) {
  TempDir tmp;
  const auto sim = run_floorcue("simulate " + shell_quote(audit_demo_map()) +
                                " --seed 3 --duration 90 -q -o " + shell_quote(tmp / "run.jsonl.gz"));
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto r = run_floorcue("audit " + shell_quote(audit_demo_map()) + " " +
                              shell_quote(tmp / "run.jsonl.gz") + " -o " + shell_quote(tmp / "audit") +
                              " --write-map " + shell_quote(tmp / "audited.floorcue.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("findings:"), std::string::npos) << r.out;
  const nlohmann::ordered_json report =
      nlohmann::ordered_json::parse(test::read_text(tmp / "audit/report.json"));
  EXPECT_TRUE(schema_violations(report, "audit-report.schema.json").empty());
  // --check: exit 1 when a finding reaches the confidence (0 reaches every one).
  ASSERT_FALSE(report["findings"].empty());
  const std::string again = "audit " + shell_quote(audit_demo_map()) + " " +
                            shell_quote(tmp / "run.jsonl.gz") + " -q --check -o " +
                            shell_quote(tmp / "again");
  EXPECT_EQ(run_floorcue(again + " --min-confidence 0").exit_code, 1);
  EXPECT_TRUE(fs::file_size(tmp / "audit/audit.png") > 1000);
  EXPECT_NE(test::read_text(tmp / "audit/report.md").find("audit.png"), std::string::npos);
  // Canonical, in another folder than the map and still finding its floor plan, no worse lint.
  const std::string text = test::read_text(tmp / "audited.floorcue.json");
  const SemanticMap audited = load_semantic_map(tmp / "audited.floorcue.json");
  EXPECT_EQ(to_canonical_text(audited), text);
  const LintReport before = lint_native_file(audit_demo_map(), {});
  const LintReport after = lint_native_file(tmp / "audited.floorcue.json", {});
  EXPECT_LE(after.count(Severity::kError), before.count(Severity::kError));
  EXPECT_LE(after.count(Severity::kWarning), before.count(Severity::kWarning));
}

struct BadAuditInput {
  const char* name;
  std::string log;
  std::string tum;  // "" = no --poses
  const char* message;
};

TEST(AuditCmd, BadInputIsAClearErrorNamingTheFile) {
  const std::vector<BadAuditInput> cases = {
      {"no-detections", audit_lines({kAuditHeader, kAuditScan, kAuditTruth}), "", "has no object detections"},
      {"no-scans", audit_lines({kAuditHeader, kAuditDetections, kAuditTruth}), "", "has no LiDAR scans"},
      {"no-poses", audit_lines({kAuditHeader, kAuditScan, kAuditDetections}), "",
       "localizing a log first is not implemented yet"},
      {"off-map", audit_lines({kAuditHeader, kAuditScan, kAuditDetections}), "0.2 100 100 0 0 0 0 1\n",
       "lie outside the free space"},
  };
  for (const BadAuditInput& c : cases) {
    TempDir tmp;
    const fs::path log = tmp / (std::string(c.name) + ".jsonl");
    test::write_text(log, c.log);
    std::string args =
        "audit " + shell_quote(audit_demo_map()) + " " + shell_quote(log) + " -o " + shell_quote(tmp / "out");
    if (!c.tum.empty()) {
      test::write_text(tmp / "est.tum", c.tum);
      args += " --poses " + shell_quote(log.string() + "=" + (tmp / "est.tum").string());
    }
    const auto r = run_floorcue(args);
    EXPECT_EQ(r.exit_code, 2) << c.name;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(log.filename().string()), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(tmp / "out" / "report.json")) << c.name;
  }
}

TEST(AuditCmd, PosesForALogNotGivenAreRefused) {
  TempDir tmp;
  test::write_text(tmp / "a.jsonl", audit_lines({kAuditHeader, kAuditScan, kAuditDetections, kAuditTruth}));
  const auto r = run_floorcue("audit " + shell_quote(audit_demo_map()) + " " + shell_quote(tmp / "a.jsonl") +
                              " -o " + shell_quote(tmp / "out") + " --poses other.jsonl=est.tum");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--poses"), std::string::npos) << r.err;
}

// --poses takes one value each time: a log after it stays a log, and each log gets its own.
TEST(AuditCmd, PosesTakeOneValueEachAndNameTheTrajectoryInTheReport) {
  TempDir tmp;
  test::write_text(tmp / "a.jsonl", audit_lines({kAuditHeader, kAuditScan, kAuditDetections, kAuditTruth}));
  test::write_text(tmp / "est.tum", "0.2 2.0 6.3 0 0 0 0 1\n");
  const std::string log = (tmp / "a.jsonl").string();
  const auto r = run_floorcue("audit " + shell_quote(audit_demo_map()) + " --poses " +
                              shell_quote(log + "=" + (tmp / "est.tum").string()) + " " + shell_quote(log) +
                              " -q -o " + shell_quote(tmp / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::ordered_json::parse(test::read_text(tmp / "out/report.json"));
  EXPECT_EQ(report["logs"][0]["poses"], (tmp / "est.tum").string());
  EXPECT_EQ(report["logs"][0]["frames"], 1);
}

}  // namespace
}  // namespace floorcue
