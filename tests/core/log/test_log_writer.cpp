#include "core/log/log_writer.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/log/log_parse.hpp"
#include "core/log/log_reader.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::TempDir;

LogHeader rig() {
  LogHeader h;
  h.robot = "r";
  h.notes = "n";
  h.lidars = {{"front", {0.25, 0.155, 0.785}, -2.2689, 2.2689, 7, 0.05, 30.0},
              {"rear", {-0.25, -0.155, -2.356}, -2.2689, 2.2689, 4, 0.05, 30.0}};
  h.cameras = {{"cam0", 640, 480, 614.66, 614.31, 326.68, 242.26, {0, 0, 0}},
               {"cam1", 640, 480, 380.07, 379.66, 324.47, 237.79, {0.1, 0, -1.5708}}};
  return h;
}

// Random records of every type, in time order, with awkward doubles and no-return ranges.
std::vector<LogRecord> random_records(const LogHeader& h, std::mt19937_64& gen, int n) {
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  std::vector<LogRecord> out;
  double t = 1.7e9 + 0.123456789;
  for (int i = 0; i < n; ++i) {
    t += std::uniform_real_distribution<double>(0.0, 0.1)(gen) * (i % 3 == 0 ? 0.0 : 1.0);  // equal times too
    switch (gen() % 5) {
      case 0: out.emplace_back(OdomRecord{t, {u(gen), u(gen), u(gen) / 300}}); break;
      case 1: out.emplace_back(GroundTruthRecord{t, {u(gen), u(gen), 1.0 / 3.0}}); break;
      case 2: {
        const int lidar = static_cast<int>(gen() % 2);
        ScanRecord s{t, lidar, {}};
        for (int k = 0; k < h.lidars[static_cast<size_t>(lidar)].count; ++k) {
          s.ranges_m.push_back(gen() % 5 == 0 ? std::numeric_limits<double>::quiet_NaN() : u(gen) / 7);
        }
        out.emplace_back(std::move(s));
        break;
      }
      case 3: {  // text (docs/log-text-records.md): box, bearing, both or neither
        TextRecord x{t, static_cast<int>(gen() % 2), {}};
        for (int k = static_cast<int>(gen() % 3); k > 0; --k) {
          TextRead read{"Room \"" + std::to_string(k) + "\"\n", 0.1 * k, std::nullopt, std::nullopt};
          if (gen() % 2 == 0) read.bbox_px = std::array<double, 4>{u(gen), u(gen), u(gen), u(gen)};
          if (gen() % 2 == 0) read.bearing_rad = u(gen) / 1000;
          x.reads.push_back(std::move(read));
        }
        out.emplace_back(std::move(x));
        break;
      }
      default: {
        DetectionsRecord d{t, static_cast<int>(gen() % 2), {}};
        for (int k = static_cast<int>(gen() % 3); k > 0; --k) {
          d.objects.push_back({"class \"" + std::to_string(k) + "\"\n", 0.1 * k, {u(gen), u(gen), u(gen), u(gen)}});
        }
        out.emplace_back(std::move(d));
      }
    }
  }
  return out;
}

class LogRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(LogRoundTrip, ReadsBackWhatWasWritten) {
  TempDir tmp;
  const auto path = tmp / GetParam();
  std::mt19937_64 gen(42);
  const LogHeader h = rig();
  const auto records = random_records(h, gen, 500);
  {
    LogWriter w(path, h);
    for (const auto& r : records) w.write(r);
    w.close();
  }
  LogReader reader(path);
  EXPECT_EQ(reader.header(), h);
  for (const auto& expected : records) {
    const auto got = reader.next();
    ASSERT_TRUE(got);
    ASSERT_EQ(*got, expected) << "line " << reader.line_number();
  }
  EXPECT_FALSE(reader.next());
}

INSTANTIATE_TEST_SUITE_P(PlainAndGzip, LogRoundTrip, ::testing::Values("log.jsonl", "log.jsonl.gz"));

TEST(LogWriter, WrittenLinesValidateAgainstTheRecordSchema) {
  std::mt19937_64 gen(7);
  const LogHeader h = rig();
  EXPECT_TRUE(schema_violations(parse_json(to_log_line(h), "h"), "log-record.schema.json").empty());
  for (const auto& r : random_records(h, gen, 200)) {
    const std::string line = to_log_line(r, h);
    const auto v = schema_violations(parse_json(line, "r"), "log-record.schema.json");
    EXPECT_TRUE(v.empty()) << line << "\n" << (v.empty() ? "" : v[0].pointer + ": " + v[0].message);
  }
}

TEST(LogRecordSchema, AgreesWithTheReaderOnInvalidRecords) {
  const LogHeader h = rig();
  for (const std::string line : {R"({"type":"odom","t":1})", R"({"type":"odom","t":"1","pose":[0,0,0]})",
                                 R"({"type":"scan","t":1,"lidar":"front"})",
                                 R"({"type":"detections","t":1,"camera":"cam0","objects":[{"class":"door"}]})",
                                 R"({"type":"ground_truth","t":1,"pose":[0,0]})",
                                 R"({"type":"text","t":1,"camera":"cam0"})",
                                 R"({"type":"text","t":1,"camera":"cam0","reads":[{"text":"Lab"}]})",
                                 R"({"type":"text","t":1,"camera":"cam0","reads":[{"text":"Lab","confidence":1,"bbox":[1,2]}]})"}) {
    EXPECT_FALSE(schema_violations(parse_json(line, "r"), "log-record.schema.json").empty()) << line;
    EXPECT_THROW((void)parse_log_record(line, h, "r", 2), Error) << line;
  }
}

TEST(LogTextRecord, BearingComesFromTheBoxElseFromTheField) {
  const LogHeader h = rig();
  const ParsedLine boxed = parse_log_record(
      R"({"type":"text","t":2,"camera":"cam0","reads":[{"text":"Lab","confidence":0.9,"bbox":[326.68,10,326.68,20],"bearing":1}]})",
      h, "r", 2);
  const auto& reads = std::get<TextRecord>(*boxed.record).reads;
  ASSERT_EQ(reads.size(), 1U);
  EXPECT_NEAR(*reads[0].bearing(h.cameras[0]), 0.0, 1e-12);  // the box's centre column is cx
  const ParsedLine bare = parse_log_record(
      R"({"type":"text","t":2,"camera":"cam1","reads":[{"text":"Lab","confidence":0.9,"bearing":0.25},{"text":"x","confidence":0.1}]})",
      h, "r", 2);
  const auto& b = std::get<TextRecord>(*bare.record);
  EXPECT_EQ(b.camera, 1);
  EXPECT_DOUBLE_EQ(*b.reads[0].bearing(h.cameras[1]), 0.25);
  EXPECT_FALSE(b.reads[1].bearing(h.cameras[1]).has_value());
  // An unknown camera names the field, as for detections.
  try {
    (void)parse_log_record(R"({"type":"text","t":2,"camera":"cam9","reads":[]})", h, "run.jsonl", 5);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.jsonl:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown camera \"cam9\""), std::string::npos) << e.what();
  }
}

TEST(LogWriter, RejectsWhatTheReaderWouldReject) {
  TempDir tmp;
  LogHeader dup = rig();
  dup.cameras[1].id = "cam0";
  EXPECT_THROW(LogWriter(tmp / "a.jsonl", dup), Error);
  LogWriter w(tmp / "b.jsonl", rig());
  w.write(OdomRecord{2.0, {}});
  EXPECT_THROW(w.write(OdomRecord{1.0, {}}), Error);                     // back in time
  EXPECT_THROW(w.write(ScanRecord{3.0, 0, {1.0}}), Error);               // wrong count
  EXPECT_THROW(w.write(DetectionsRecord{3.0, 5, {}}), Error);            // no such camera
  EXPECT_THROW(w.write(OdomRecord{3.0, {std::nan(""), 0, 0}}), Error);  // not finite
}

TEST(LogWriter, LeavesTheOldFileWhenNotClosed) {
  TempDir tmp;
  test::write_text(tmp / "log.jsonl", "old");
  {
    LogWriter w(tmp / "log.jsonl", rig());
    w.write(OdomRecord{0.0, {}});
  }  // destroyed without close(): as after an exception
  EXPECT_EQ(test::read_text(tmp / "log.jsonl"), "old");
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(tmp.path())) ++files;
  EXPECT_EQ(files, 1U);  // no temporary left behind
}

}  // namespace
}  // namespace floorcue
