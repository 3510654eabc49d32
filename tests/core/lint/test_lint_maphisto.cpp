// Linting a MAPhisto folder: the import's own findings (FC500-FC503), each triggered by the
// defects fixture (tests/data/maphisto/defects, README there) and gone from a copy with just
// that defect repaired.
#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/lint/lint_rule.hpp"
#include "tests/core/lint/lint_test_maps.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

namespace fs = std::filesystem;

// A copy of the defects fixture in a temporary folder.
class DefectsFolder {
 public:
  DefectsFolder() { fs::copy(test_data_dir() / "maphisto" / "defects", dir(), fs::copy_options::recursive); }
  [[nodiscard]] fs::path dir() const { return tmp_ / "defects"; }
  [[nodiscard]] LintReport lint() const { return lint_path(dir(), {}); }
  void replace_in_config(const std::string& from, const std::string& to) const {
    std::string text = read_text(dir() / "floor.config");
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    write_text(dir() / "floor.config", text);
  }

 private:
  TempDir tmp_;
};

TEST(LintMaphisto, MapBlockThatDisagreesWithItsYamlIsFC501) {
  DefectsFolder f;
  const auto found = findings_of(f.lint(), rule::kImportMapBlockMismatch);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].severity, Severity::kWarning);
  EXPECT_EQ(found[0].where.pointer, "/map/free_thresh");
  EXPECT_GT(found[0].where.line, 0);
  EXPECT_NE(found[0].message.find("0.25"), std::string::npos) << found[0].message;

  f.replace_in_config("\"free_thresh\": 0.196", "\"free_thresh\": 0.25");
  EXPECT_TRUE(findings_of(f.lint(), rule::kImportMapBlockMismatch).empty());
}

TEST(LintMaphisto, RoomLabelWithNoRoomIsFC502) {
  DefectsFolder f;
  const auto found = findings_of(f.lint(), rule::kImportUnusedRoomLabel);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("16 pixels of roomseg have value 7"), std::string::npos)
      << found[0].message;
  EXPECT_EQ(found[0].where.pointer, "/roomSeg");

  const std::string roomseg = (f.dir() / "roomseg.png").string();
  cv::Mat labels = cv::imread(roomseg, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(labels.type(), CV_8UC1);
  labels.setTo(0, labels == 7);
  ASSERT_TRUE(cv::imwrite(roomseg, labels));
  EXPECT_TRUE(findings_of(f.lint(), rule::kImportUnusedRoomLabel).empty());
}

TEST(LintMaphisto, OtherImportWarningsAreFC503WithTheirPlaceInFloorConfig) {
  DefectsFolder f;
  const LintReport report = f.lint();
  const auto found = findings_of(report, rule::kImportWarning);
  // The fixture's README lists its defects; those the import repairs with a warning and that
  // have no rule of their own: inverted table, misplaced sink, repeated room id, door with
  // two ids, repeated table id, people past the image edge, stray roomseg piece, empty room.
  EXPECT_GE(found.size(), 7U);
  for (const Diagnostic& d : found) {
    EXPECT_EQ(d.severity, Severity::kWarning) << d.message;
    EXPECT_FALSE(d.where.pointer.empty()) << d.message;
  }
  const auto inverted = std::find_if(found.begin(), found.end(), [](const Diagnostic& d) {
    return d.where.pointer == "/rooms/0/objects/0/position";
  });
  ASSERT_NE(inverted, found.end());
  EXPECT_GT(inverted->where.line, 0);

  f.replace_in_config("[15, 8, 5, 4]", "[5, 4, 15, 8]");
  for (const Diagnostic& d : findings_of(f.lint(), rule::kImportWarning)) {
    EXPECT_NE(d.where.pointer, "/rooms/0/objects/0/position") << d.message;
  }
}

// rooms[1] repeats rooms[0]'s id and gets id 6, so the map (sorted by id) holds rooms 0, 5, 6
// in another order than floor.config: findings about a room must still point at its entry.
TEST(LintMaphisto, RoomFindingsPointAtTheRoomsEntryInFloorConfig) {
  DefectsFolder f;
  const auto found = findings_of(f.lint(), rule::kRoomInvalidRegion);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].room_id, 5);
  EXPECT_EQ(found[0].where.pointer, "/rooms/2");  // "Store", the third entry
  EXPECT_EQ(found[0].where.line, 40);             // its opening brace; "name": "Store" is line 41
}

TEST(LintMaphisto, FolderThatCannotBeImportedIsOneFC500Error) {
  DefectsFolder f;
  EXPECT_TRUE(findings_of(f.lint(), rule::kImportFailed).empty());
  fs::remove(f.dir() / "roomseg.png");
  const LintReport report = f.lint();
  ASSERT_EQ(report.findings.size(), 1U);
  EXPECT_EQ(report.findings[0].rule, rule::kImportFailed);
  EXPECT_EQ(report.findings[0].severity, Severity::kError);
  EXPECT_NE(report.findings[0].message.find("room segmentation image not found"), std::string::npos)
      << report.findings[0].message;
  EXPECT_FALSE(report.complete);
}

}  // namespace
}  // namespace floorcue::test
