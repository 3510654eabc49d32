#include "core/log/log_reader.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include "core/common/error.hpp"
#include "core/log/log_writer.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::TempDir;
using test::write_text;

const std::string kHeader =
    R"({"type":"header","format":"floorcue-log","version":1,"lidars":[{"id":"front","pose":[0,0,0],)"
    R"("angle_min":-1,"angle_max":1,"count":3,"range_min":0.1,"range_max":10}],"cameras":[{"id":"cam0",)"
    R"("width":640,"height":480,"fx":600,"fy":600,"cx":320,"cy":240,"pose":[0,0,0]}]})";

std::vector<LogRecord> read_all(const std::filesystem::path& p) {
  LogReader reader(p);
  std::vector<LogRecord> out;
  while (auto r = reader.next()) out.push_back(std::move(*r));
  return out;
}

// The error floorcue::Error gives for a log made of kHeader and `body`.
std::string error_of(const std::string& body) {
  TempDir tmp;
  write_text(tmp / "log.jsonl", kHeader + "\n" + body);
  try {
    (void)read_all(tmp / "log.jsonl");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LogReader, ReadsTheSpecExample) {
  LogReader reader(test::test_data_dir() / "log/spec-example/log.jsonl");
  const LogHeader& h = reader.header();
  ASSERT_EQ(h.lidars.size(), 1U);
  EXPECT_EQ(h.lidars[0].id, "front");
  EXPECT_EQ(h.lidars[0].count, 5);
  EXPECT_DOUBLE_EQ(h.lidars[0].beam_angle_rad(4), 2.35);
  EXPECT_DOUBLE_EQ(h.lidars[0].beam_angle_rad(2), 0.0);
  ASSERT_EQ(h.cameras.size(), 1U);
  EXPECT_DOUBLE_EQ(h.cameras[0].fx_px, 600.0);

  const auto odom = reader.next();
  ASSERT_TRUE(odom && std::holds_alternative<OdomRecord>(*odom));
  const auto scan = reader.next();
  ASSERT_TRUE(scan && std::holds_alternative<ScanRecord>(*scan));
  const auto& s = std::get<ScanRecord>(*scan);
  EXPECT_DOUBLE_EQ(s.t_s, 0.02);
  ASSERT_EQ(s.ranges_m.size(), 5U);
  EXPECT_DOUBLE_EQ(s.ranges_m[1], 1.3);
  EXPECT_TRUE(std::isnan(s.ranges_m[2]));  // null: no return
  EXPECT_FALSE(h.lidars[0].valid_range(s.ranges_m[2]));
  const auto det = reader.next();
  ASSERT_TRUE(det && std::holds_alternative<DetectionsRecord>(*det));
  const auto& d = std::get<DetectionsRecord>(*det);
  ASSERT_EQ(d.objects.size(), 1U);
  EXPECT_EQ(d.objects[0].class_name, "door");
  EXPECT_DOUBLE_EQ(d.objects[0].confidence, 0.91);
  EXPECT_DOUBLE_EQ(d.objects[0].bbox_px[2], 380.0);
  const auto gt = reader.next();
  ASSERT_TRUE(gt && std::holds_alternative<GroundTruthRecord>(*gt));
  EXPECT_EQ(std::get<GroundTruthRecord>(*gt).pose, (Pose2{3.1, -2.0, 1.57}));
  EXPECT_FALSE(reader.next());
  EXPECT_EQ(reader.progress(), 1.0);
}

TEST(LogReader, IgnoresUnknownFieldsRecordTypesAndBlankLines) {
  TempDir tmp;
  write_text(tmp / "log.jsonl", "\n" + kHeader.substr(0, kHeader.size() - 1) + R"(,"extra":{"a":1}})" +
                                    "\n\n" + R"({"type":"imu","t":0.5,"gyro":[1,2,3]})" + "\n" +
                                    R"({"type":"thing_without_time"})" + "\n" +
                                    R"({"type":"odom","t":1,"pose":[1,2,3],"covariance":[0]})" + "\n   \n");
  const auto records = read_all(tmp / "log.jsonl");
  ASSERT_EQ(records.size(), 1U);
  EXPECT_EQ(std::get<OdomRecord>(records[0]).pose, (Pose2{1, 2, 3}));
}

TEST(LogReader, MissingFieldNamesTheLineAndTheField) {
  const std::string e = error_of(R"({"type":"odom","t":0,"pose":[0,0,0]})"
                                 "\n"
                                 R"({"type":"odom","t":1})");
  EXPECT_NE(e.find("log.jsonl:3"), std::string::npos) << e;
  EXPECT_NE(e.find("/pose"), std::string::npos) << e;
  EXPECT_NE(e.find("missing required field \"pose\""), std::string::npos) << e;
}

TEST(LogReader, NestedErrorsNameTheJsonPointer) {
  const std::string e = error_of(
      R"({"type":"detections","t":0,"camera":"cam0","objects":[{"class":"door","confidence":0.9,"bbox":[1,2,3,4]},{"class":"door","confidence":0.9,"bbox":[1,2,3]}]})");
  EXPECT_NE(e.find("log.jsonl:2"), std::string::npos) << e;
  EXPECT_NE(e.find("/objects/1/bbox"), std::string::npos) << e;
}

TEST(LogReader, RejectsTimestampsGoingBackwards) {
  const std::string e = error_of(R"({"type":"odom","t":2,"pose":[0,0,0]})"
                                 "\n"
                                 R"({"type":"odom","t":2,"pose":[0,0,0]})"
                                 "\n"
                                 R"({"type":"future","t":1.5})");
  EXPECT_NE(e.find("log.jsonl:4"), std::string::npos) << e;
  EXPECT_NE(e.find("backwards"), std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;  // names the earlier record too
}

TEST(LogReader, RejectsScansOfTheWrongLengthAndUnknownSensors) {
  EXPECT_NE(error_of(R"({"type":"scan","t":0,"lidar":"front","ranges":[1,2]})").find("array of 3 entries"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"scan","t":0,"lidar":"front","ranges":[1,"x",2]})").find("/ranges/1"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"type":"scan","t":0,"lidar":"back","ranges":[1,2,3]})").find("unknown lidar \"back\""),
      std::string::npos);
  EXPECT_NE(error_of(R"({"type":"detections","t":0,"camera":"cam9","objects":[]})").find("unknown camera"),
            std::string::npos);
}

TEST(LogReader, RejectsBadHeadersAndBadJson) {
  TempDir tmp;
  auto header_error = [&](const std::string& text) -> std::string {
    write_text(tmp / "h.jsonl", text);
    try {
      LogReader r(tmp / "h.jsonl");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(header_error("").find("header (line 1) is missing"), std::string::npos);
  EXPECT_NE(header_error(R"({"type":"odom","t":0,"pose":[0,0,0]})").find("must be the header"),
            std::string::npos);
  EXPECT_NE(header_error(R"({"type":"header","format":"other","version":1})").find("/format"),
            std::string::npos);
  EXPECT_NE(header_error(R"({"type":"header","format":"floorcue-log","version":2})").find("version 2"),
            std::string::npos);
  EXPECT_NE(header_error(R"({"type":"header","format":"floorcue-log","version":1,"lidars":[{"id":"a"}]})")
                .find("/lidars/0/pose"),
            std::string::npos);
  const std::string e = error_of(R"({"type":"odom","t":0,"pose":[0,0,0])");
  EXPECT_NE(e.find("log.jsonl:2:"), std::string::npos) << e;  // line and column
  EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
  // A number too large for a double is nlohmann's out_of_range, not a parse error: once it
  // escaped the reader as an unexpected exception (the same bug fuzz_configs found in parse_json).
  EXPECT_NE(error_of(R"({"type":"odom","t":0,"pose":[1e999,0,0]})")
                .find("log.jsonl:2:30: invalid JSON: number 1e999 is out of range"),
            std::string::npos)
      << error_of(R"({"type":"odom","t":0,"pose":[1e999,0,0]})");
}

TEST(LogReader, ReadsGzipAndRejectsATruncatedOne) {
  TempDir tmp;
  LogHeader h;
  h.lidars = {{"l", {0, 0, 0}, -1, 1, 3, 0.1, 10}};
  {
    LogWriter w(tmp / "log.jsonl.gz", h);
    for (int i = 0; i < 2000; ++i) w.write(ScanRecord{i * 0.1, 0, {1.0 + i, 2.0, 3.0}});
    w.close();
  }
  const auto records = read_all(tmp / "log.jsonl.gz");
  ASSERT_EQ(records.size(), 2000U);
  EXPECT_EQ(std::get<ScanRecord>(records[1999]).ranges_m[0], 2000.0);
  // Cut the compressed file in half: an error naming the file, not a crash or a short read.
  std::string bytes = test::read_text(tmp / "log.jsonl.gz");
  write_text(tmp / "cut.jsonl.gz", bytes.substr(0, bytes.size() / 2));
  try {
    (void)read_all(tmp / "cut.jsonl.gz");
    FAIL() << "a truncated gzip file was read without error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.jsonl.gz"), std::string::npos) << e.what();
  }
}

TEST(LogReader, StreamsLinesLongerThanItsBuffer) {
  TempDir tmp;
  LogHeader h;
  h.lidars = {{"l", {0, 0, 0}, -3, 3, 20000, 0.1, 10}};  // one scan line is ~200 kB
  {
    LogWriter w(tmp / "log.jsonl", h);
    w.write(ScanRecord{0.0, 0, std::vector<double>(20000, 1.2345678)});
    w.close();
  }
  const auto records = read_all(tmp / "log.jsonl");
  ASSERT_EQ(records.size(), 1U);
  EXPECT_EQ(std::get<ScanRecord>(records[0]).ranges_m.size(), 20000U);
}

}  // namespace
}  // namespace floorcue
