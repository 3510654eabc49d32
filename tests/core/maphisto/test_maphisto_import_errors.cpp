// What the MAPhisto importer cannot understand is a floorcue::Error that names the file, the
// place and the problem; some near-misses are warnings instead.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/common/error.hpp"
#include "core/map/maphisto.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// A copy of the defects fixture whose floor.config has `from` replaced by `to`.
class Folder {
 public:
  explicit Folder(const std::string& from = "", const std::string& to = "") {
    fs::copy(test::test_data_dir() / "maphisto" / "defects", dir(), fs::copy_options::recursive);
    if (from.empty()) return;
    std::string text = test::read_text(config());
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    test::write_text(config(), text);
  }
  [[nodiscard]] fs::path dir() const { return tmp_ / "map"; }
  [[nodiscard]] fs::path config() const { return dir() / "floor.config"; }

 private:
  TempDir tmp_;
};

// Runs the import and returns its error (fails the test if there is none).
Error import_error(const fs::path& path) {
  try {
    (void)import_maphisto(path);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << path;
  return Error("none");
}

void expect_error(const Folder& f, const std::string& pointer, const std::string& says) {
  const Error e = import_error(f.dir());
  EXPECT_EQ(e.where().file, f.config().string()) << e.what();
  EXPECT_EQ(e.where().pointer, pointer) << e.what();
  EXPECT_GT(e.where().line, 0) << e.what();
  EXPECT_NE(e.message().find(says), std::string::npos) << e.what();
}

TEST(MaphistoImportErrors, FolderWithoutFloorConfig) {
  TempDir tmp;
  const Error e = import_error(tmp.path());
  EXPECT_NE(std::string(e.what()).find("no floor.config"), std::string::npos) << e.what();
  EXPECT_EQ(e.where().file, tmp.path().string());
}

TEST(MaphistoImportErrors, MissingPath) {
  TempDir tmp;
  const Error e = import_error(tmp / "nowhere");
  EXPECT_NE(std::string(e.what()).find("no such file or folder"), std::string::npos) << e.what();
}

TEST(MaphistoImportErrors, TruncatedJsonNamesTheLine) {
  Folder f;
  const std::string text = test::read_text(f.config());
  test::write_text(f.config(), text.substr(0, text.find("\"Kitchen A\"")));
  const Error e = import_error(f.config());
  EXPECT_EQ(e.where().file, f.config().string());
  EXPECT_GE(e.where().line, 29) << e.what();  // the text ends on line 30
}

TEST(MaphistoImportErrors, ClassIndexOutOfRange) {
  expect_error(Folder("\"semLabel\": 0, \"position\": [25", "\"semLabel\": 4, \"position\": [25"),
               "/rooms/0/objects/3/semLabel", "class index 4 out of range: semantic.classes has 4 entries");
}

TEST(MaphistoImportErrors, CategoryIndexOutOfRange) {
  expect_error(Folder("\"purpose\": 2", "\"purpose\": 9"), "/rooms/1/purpose",
               "category index 9 out of range");
}

TEST(MaphistoImportErrors, PositionOfTheWrongShape) {
  expect_error(Folder("[30, 4, 36, 9]", "[30, 4, 36]"), "/rooms/1/objects/2/position",
               "position must have 4 pixel coordinates");
  expect_error(Folder("[30, 4, 36, 9]", "\"30 4 36 9\""), "/rooms/1/objects/2/position", "expected an array");
  expect_error(Folder("[30, 4, 36, 9]", "[30, 4, 36.5, 9]"), "/rooms/1/objects/2/position/2",
               "expected an integer (pixel coordinate), got 36.5");
}

TEST(MaphistoImportErrors, RoomsMustBeAList) {
  Folder f;
  std::string text = test::read_text(f.config());
  text = text.substr(0, text.find("\"rooms\"")) + "\"rooms\": {}\n}\n";
  test::write_text(f.config(), text);
  expect_error(f, "/rooms", "expected an array (rooms)");
}

TEST(MaphistoImportErrors, MissingClasses) {
  expect_error(Folder("\"classes\"", "\"klasses\""), "/semantic", "missing required key 'classes'");
}

TEST(MaphistoImportErrors, NegateMustBeZeroOrOne) {
  expect_error(Folder("\"negate\": 0", "\"negate\": 2"), "/map/negate", "negate must be 0 or 1");
}

TEST(MaphistoImportErrors, RotatedMapFrame) {
  Folder f("[-1.0, -2.0, 0.0]", "[-1.0, -2.0, 0.5]");
  const Error e = import_error(f.dir());
  EXPECT_NE(e.message().find("origin yaw"), std::string::npos) << e.what();
  EXPECT_EQ(e.where().pointer, "/map");
  EXPECT_EQ(e.where().line, 4);
}

TEST(MaphistoImportErrors, MissingFloorPlanImage) {
  Folder f;
  fs::remove(f.dir() / "plan.png");
  expect_error(f, "/map/image", "floor plan image not found");
}

TEST(MaphistoImportErrors, RoomsegOfTheWrongSize) {
  Folder f;
  ASSERT_TRUE(cv::imwrite((f.dir() / "roomseg.png").string(), cv::Mat(10, 12, CV_8UC1, cv::Scalar(1))));
  expect_error(f, "/roomSeg", "roomseg.png is 12 x 10 px but the floor plan is 40 x 30 px");
}

TEST(MaphistoImportErrors, MissingRoomseg) {
  Folder f;
  fs::remove(f.dir() / "roomseg.png");
  expect_error(f, "/roomSeg", "room segmentation image not found");
}

TEST(MaphistoImportErrors, SixteenBitRoomseg) {
  Folder f;
  ASSERT_TRUE(cv::imwrite((f.dir() / "roomseg.png").string(), cv::Mat(30, 40, CV_16UC1, cv::Scalar(1))));
  expect_error(f, "/roomSeg", "must be an 8-bit image");
}

TEST(MaphistoImportErrors, NoResolutionAnywhere) {
  Folder f("\"resolution\": 0.1,", "");
  fs::remove(f.dir() / "plan.yaml");
  expect_error(f, "/map", "the map block needs image, resolution and origin");
}

TEST(MaphistoImportWarnings, KeyMissingFromTheMapBlockIsTakenFromTheYaml) {
  Folder f("\"resolution\": 0.1,", "");
  const MaphistoImport im = import_maphisto(f.dir());
  EXPECT_EQ(im.map.levels[0].floor_plan.params.resolution_m_per_px, 0.1);
  // The fixture's free_thresh disagrees with plan.yaml too; that warning is not this test's.
  const auto w = std::find_if(im.warnings.begin(), im.warnings.end(),
                              [](const Diagnostic& d) { return d.where.pointer == "/map"; });
  ASSERT_NE(w, im.warnings.end());
  EXPECT_EQ(w->message, "map block has no resolution; taken from plan.yaml");
  EXPECT_GT(w->where.line, 0);
}

TEST(MaphistoImportWarnings, OriginThatDisagreesWithTheYaml) {
  Folder f("[-1.0, -2.0, 0.0]", "[-1.5, -2.0, 0.0]");
  const MaphistoImport im = import_maphisto(f.dir());
  EXPECT_EQ(im.map.levels[0].floor_plan.params.origin_x_m, -1.5);  // the block wins
  ASSERT_GE(im.warnings.size(), 2U);
  EXPECT_EQ(im.warnings[0].where.pointer, "/map/origin");
  EXPECT_EQ(im.warnings[0].message,
            "map block says origin [-1.5, -2, 0] but plan.yaml says [-1, -2, 0]; using the map block (what "
            "hsmcl reads)");
}

TEST(MaphistoImportWarnings, PurposeGivenAsACategoryName) {
  Folder f("\"purpose\": 2", "\"purpose\": \"kitchen\"");
  const MaphistoImport im = import_maphisto(f.dir());
  EXPECT_EQ(im.map.levels[0].find_room(6)->category, "kitchen");
  const auto it = std::find_if(im.warnings.begin(), im.warnings.end(),
                               [](const Diagnostic& d) { return d.where.pointer == "/rooms/1/purpose"; });
  ASSERT_NE(it, im.warnings.end());
  EXPECT_NE(it->message.find("expect a category index"), std::string::npos);
}

TEST(MaphistoImportWarnings, ColourRoomsegIsReadFromItsRedChannelLikeHsmcl) {
  Folder f;
  const cv::Mat grey = cv::imread((f.dir() / "roomseg.png").string(), cv::IMREAD_UNCHANGED);
  cv::Mat colour;
  cv::merge(
      std::vector<cv::Mat>{cv::Mat::zeros(grey.size(), CV_8UC1), cv::Mat::zeros(grey.size(), CV_8UC1), grey},
      colour);  // BGR: the labels in red only
  ASSERT_TRUE(cv::imwrite((f.dir() / "roomseg.png").string(), colour));
  const MaphistoImport im = import_maphisto(f.dir());
  const MaphistoImport grey_import = import_maphisto(test::test_data_dir() / "maphisto" / "defects");
  EXPECT_EQ(im.map.levels[0].rooms, grey_import.map.levels[0].rooms);
  EXPECT_EQ(im.warnings.size(), grey_import.warnings.size() + 1);
}

}  // namespace
}  // namespace floorcue
