// LiDAR obstacle flags in MAPhisto folders: hsmcl paints class index 9 (its hard-coded
// augmentedClasses = {9}); floorcue writes its flags as semantic.augmentedClasses.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/atomic_write.hpp"
#include "core/map/maphisto.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The defects fixture with the paper's 14 classes (storage is index 9).
SemanticMap fixture_with_paper_classes() {
  SemanticMap map = import_maphisto(test::test_data_dir() / "maphisto" / "defects").map;
  map.classes = default_classes();
  map.classes.push_back(default_class_for("people"));  // the fixture's name for person
  return map;
}

Json floor_config(const fs::path& dir) { return Json::parse(read_file(dir / "floor.config")); }

bool mentions_hsmcl(const Diagnostics& notes) {
  return std::any_of(notes.begin(), notes.end(), [](const Diagnostic& d) {
    return d.message.find("hsmcl paints the objects of class index 9") != std::string::npos;
  });
}

TEST(MaphistoObstacles, ThePapersClassesExportStorageAsHsmclsIndexNine) {
  const SemanticMap map = fixture_with_paper_classes();
  ASSERT_EQ(map.classes[9].name, "storage");
  test::TempDir out;
  const Diagnostics notes = export_maphisto(map, 0, out.path());
  EXPECT_EQ(floor_config(out.path())["semantic"]["augmentedClasses"], Json::array({9}));
  EXPECT_FALSE(mentions_hsmcl(notes));
  const SemanticMap back = import_maphisto(out.path()).map;
  for (const ObjectClass& c : back.classes) EXPECT_EQ(c.lidar_obstacle, c.name == "storage") << c.name;
}

TEST(MaphistoObstacles, OtherFlagsRoundTripAndTheExportSaysHsmclIgnoresThem) {
  SemanticMap map = fixture_with_paper_classes();
  map.find_class("table")->lidar_obstacle = true;  // index 4
  map.find_class("sofa")->lidar_obstacle = true;   // index 8
  test::TempDir out;
  const Diagnostics notes = export_maphisto(map, 0, out.path());
  EXPECT_EQ(floor_config(out.path())["semantic"]["augmentedClasses"], Json::array({4, 8, 9}));
  EXPECT_TRUE(mentions_hsmcl(notes));
  const SemanticMap back = import_maphisto(out.path()).map;
  EXPECT_EQ(back.classes, map.classes);
}

TEST(MaphistoObstacles, WithoutTheKeyTheImportDoesWhatHsmclDoes) {
  SemanticMap map = fixture_with_paper_classes();
  map.find_class("table")->lidar_obstacle = true;
  map.find_class("storage")->lidar_obstacle = false;
  test::TempDir out;
  (void)export_maphisto(map, 0, out.path());
  Json doc = floor_config(out.path());
  doc["semantic"].erase("augmentedClasses");
  write_file_atomic(out / "floor.config", doc.dump(2));
  const SemanticMap back = import_maphisto(out.path()).map;
  for (const ObjectClass& c : back.classes) EXPECT_EQ(c.lidar_obstacle, c.name == "storage") << c.name;
  // The fixture's own four classes have no index 9: nothing is an obstacle.
  const SemanticMap fixture = import_maphisto(test::test_data_dir() / "maphisto" / "defects").map;
  for (const ObjectClass& c : fixture.classes) EXPECT_FALSE(c.lidar_obstacle) << c.name;
}

TEST(MaphistoObstacles, AnIndexOutOfRangeIsAWarning) {
  const SemanticMap map = fixture_with_paper_classes();
  test::TempDir out;
  (void)export_maphisto(map, 0, out.path());
  Json doc = floor_config(out.path());
  doc["semantic"]["augmentedClasses"] = Json::array({9, 40});
  write_file_atomic(out / "floor.config", doc.dump(2));
  const MaphistoImport back = import_maphisto(out.path());
  EXPECT_TRUE(back.map.find_class("storage")->lidar_obstacle);
  EXPECT_TRUE(std::any_of(back.warnings.begin(), back.warnings.end(), [](const Diagnostic& d) {
    return d.message.find("class index 40 out of range") != std::string::npos &&
           d.where.pointer == "/semantic/augmentedClasses/1";
  }));
}

}  // namespace
}  // namespace floorcue
