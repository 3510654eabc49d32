// floorcue audit: the map checked against what the robot saw in logs (issue 22, docs/audit.md).

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/audit/audit.hpp"
#include "core/audit/audit_apply.hpp"
#include "core/audit/audit_report.hpp"
#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/map/native_format.hpp"
#include "core/render/png.hpp"

namespace floorcue::cli {

namespace {

struct AuditOptions {
  std::string map;
  std::vector<std::string> logs;
  std::string output;
  std::string write_map;
  std::vector<std::string> poses;
  std::string level;
  double min_confidence = AuditConfig{}.apply_confidence;
  uint64_t seed = AuditConfig{}.seed;
  bool check = false;
  bool quiet = false;
};

void print_audit_summary(const AuditResult& r, const std::string& dir) {
  int counts[3] = {0, 0, 0};
  for (const Finding& f : r.findings) ++counts[static_cast<int>(f.kind)];
  int frames = 0;
  for (const AuditedLog& l : r.logs) frames += l.frames;
  std::printf("audited:   level %s, %zu objects, %zu log(s), %d frames\n", r.level_id.c_str(),
              r.objects.size(), r.logs.size(), frames);
  std::printf("findings:  %d moved, %d missing, %d unmapped\n", counts[0], counts[1], counts[2]);
  for (size_t i = 0; i < r.findings.size(); ++i) {
    const Finding& f = r.findings[i];
    const std::string what =
        f.object_id == 0 ? "new " + f.class_name : f.class_name + " #" + std::to_string(f.object_id);
    std::printf("  F%zu %-8s %-18s at (%.2f, %.2f), %d frames, confidence %.2f\n", i + 1, to_string(f.kind),
                what.c_str(), f.location_m.x(), f.location_m.y(), f.evidence.frames, f.confidence);
  }
  std::printf("report:    %s/report.md, %s/report.json\n", dir.c_str(), dir.c_str());
}

void write_audited_map(const SemanticMap& map, const AuditResult& result, const AuditOptions& o) {
  refuse_to_overwrite_floor_plans(o.write_map, map, "--write-map");
  AppliedFindings applied = apply_findings_lint_safe(map, result, o.min_confidence);
  for (size_t i : applied.skipped) {
    std::cerr << "note: F" << (i + 1) << " not applied: the map would lint worse with it\n";
  }
  rebase_floor_plan_images(applied.map, o.write_map);
  save_semantic_map(applied.map, o.write_map);
  std::printf("map:       %s (%zu findings applied)\n", o.write_map.c_str(), applied.applied.size());
}

int run_audit(const AuditOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  if (!o.quiet) print_import_warnings(loaded, std::cerr);
  const SemanticMap& map = loaded.map;
  const size_t level = level_index(map, o.level);
  if (!(o.min_confidence >= 0.0 && o.min_confidence <= 1.0))
    throw Error("--min-confidence must be in [0, 1]");
  const std::map<std::string, std::string> tum = parse_pose_assignments(o.poses, o.logs);
  std::vector<AuditLog> logs;
  for (const std::string& log : o.logs) {
    if (!o.quiet) std::cerr << "reading " << log << "\n";
    const auto it = tum.find(log);
    logs.push_back(read_audit_log(
        log, it == tum.end() ? std::nullopt : std::optional<std::filesystem::path>(it->second)));
  }
  AuditConfig config;
  config.apply_confidence = o.min_confidence;
  config.seed = o.seed;
  const AuditResult result = audit_map(map, level, logs, config);
  const std::filesystem::path dir(o.output);
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "report.json", audit_report_json(result, o.map, config).dump(2) + "\n");
  write_png(dir / "audit.png", audit_picture(map, result));
  write_file_atomic(dir / "report.md", audit_report_markdown(result, o.map, "audit.png", o.min_confidence));
  print_audit_summary(result, o.output);
  if (!o.write_map.empty()) write_audited_map(map, result, o);
  if (!o.check) return kExitOk;
  const bool confident = std::any_of(result.findings.begin(), result.findings.end(),
                                     [&](const Finding& f) { return f.confidence >= o.min_confidence; });
  return confident ? kExitFindings : kExitOk;
}

void register_audit(CLI::App& app, Runner& run) {
  auto o = std::make_shared<AuditOptions>();
  CLI::App* sub = app.add_subcommand(
      "audit",
      "Check a map against logs: objects moved, missing or not mapped, from the detections seen along the "
      "logs' poses; report and a proposed fix (docs/audit.md)");
  sub->add_option("map", o->map, "A map (NAME.floorcue.json) or a MAPhisto folder")->required();
  sub->add_option("logs", o->logs, "Logs (.jsonl or .jsonl.gz) with detections and scans")->required();
  sub->add_option("-o,--output", o->output, "Report folder (report.md, report.json, audit.png)")->required();
  sub->add_option("--write-map", o->write_map,
                  "Write the map with the confident findings applied here (canonical, atomic)");
  // One value per --poses, so that a log after it is not taken for a second one.
  sub->add_option("--poses", o->poses,
                  "LOG=EST.tum: the poses of LOG from a trajectory instead of its ground truth (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--level", o->level, "Level id the logs were recorded on (default: the first)");
  sub->add_option("--min-confidence", o->min_confidence,
                  "Findings of at least this confidence are applied by --write-map (default 0.9)");
  sub->add_option("--seed", o->seed, "Seed of the search for unmapped objects (default 1)");
  sub->add_flag("--check", o->check, "Exit 1 when a finding reaches --min-confidence (for CI)");
  sub->add_flag("-q,--quiet", o->quiet, "No notes on stderr");
  sub->callback([o, &run] { run = [o] { return run_audit(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(78, register_audit);

}  // namespace floorcue::cli
