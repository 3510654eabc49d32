// The high-level writers of users' files, each failing half-way through: the old file stays,
// the error names the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include <opencv2/core.hpp>

#include "core/common/error.hpp"
#include "core/common/write_faults.hpp"
#include "core/log/log_writer.hpp"
#include "core/map/native_format.hpp"
#include "core/render/png.hpp"
#include "tests/core/safety/safety_test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using testing::ScopedWriteFault;
using testing::WriteFault;

const std::string kOldText = "the old file, which must survive\n";

// Writes once to learn the size, then again over an old file with a fault half-way through.
void expect_mid_write_failure_keeps_old_file(const fs::path& target,
                                             const std::function<void(const fs::path&)>& write) {
  test::TempDir scratch;
  const fs::path reference = scratch / target.filename().string();
  write(reference);
  const size_t size = fs::file_size(reference);
  ASSERT_GT(size, 2U);
  test::write_text(target, kOldText);
  bool threw = false;
  {
    ScopedWriteFault fault({WriteFault::kFailAtByte, size / 2});
    try {
      write(target);
    } catch (const Error& e) {
      threw = true;
      EXPECT_EQ(e.where().file, target.string());
      EXPECT_NE(std::string(e.what()).find(target.filename().string()), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(threw);
  EXPECT_EQ(test::read_text(target), kOldText);
  EXPECT_EQ(test::other_files(target.parent_path(), target.filename().string()), std::vector<std::string>{});
}

TEST(SaveSemanticMap, FailureMidWriteKeepsOldMap) {
  test::TempDir dir;
  SemanticMap map =
      load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json", {false});
  expect_mid_write_failure_keeps_old_file(dir / "office.floorcue.json",
                                          [&](const fs::path& p) { save_semantic_map(map, p); });
  EXPECT_NE(map.path, dir / "office.floorcue.json");  // a failed save does not adopt the path
}

TEST(LogWriter, FailureMidWriteKeepsOldLog) {
  for (const char* name : {"run.jsonl", "run.jsonl.gz"}) {
    test::TempDir dir;
    expect_mid_write_failure_keeps_old_file(dir / name, [](const fs::path& p) {
      LogWriter w(p, LogHeader{});
      for (int i = 0; i < 5000; ++i) w.write(OdomRecord{0.01 * i, {0.001 * i, 0.002 * i, 0.0}});
      w.close();
    });
  }
}

TEST(WritePng, FailureMidWriteKeepsOldPicture) {
  test::TempDir dir;
  cv::Mat image(64, 64, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
  expect_mid_write_failure_keeps_old_file(dir / "render.png",
                                          [&](const fs::path& p) { write_png(p, image); });
}

}  // namespace
}  // namespace floorcue
