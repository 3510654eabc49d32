// The source record of an imported map, "drawing changed since import", and re-importing a changed
// drawing into a map the user edited.

#include <gtest/gtest.h>

#include "core/cad/cad_import.hpp"
#include "core/cad/cad_reimport.hpp"
#include "core/cad/cad_source.hpp"
#include "core/cad/sha256.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/cad/cad_test_support.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::cad_drawings_dir;
using test::TempDir;

CadImportOptions options_for(const std::filesystem::path& map_path) {
  CadImportOptions o;
  o.resolution_m_per_px = 0.1;
  o.block_classes = {{"SINK*", "sink"}, {"WB*", "whiteboard"}};
  o.map_path = map_path;
  o.image = "office.png";
  return o;
}

// dir/plan.dxf (a copy of office_m.dxf) imported to dir/office.floorcue.json.
SemanticMap import_office(const TempDir& dir) {
  std::filesystem::copy_file(cad_drawings_dir() / "office_m.dxf", dir / "plan.dxf");
  CadImportResult r = new_map_from_cad(dir / "plan.dxf", options_for(dir / "office.floorcue.json"));
  save_map_and_floor_plans(r.map, dir / "office.floorcue.json");
  return load_semantic_map(dir / "office.floorcue.json");
}

TEST(CadSource, MapRecordsTheDrawingRelativeToItselfWithItsHash) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  const SemanticMap map = import_office(dir);
  const auto record = read_cad_source(map);
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->path, "plan.dxf");
  EXPECT_EQ(record->sha256, sha256_file(dir / "plan.dxf"));
  EXPECT_EQ(record->size_bytes, std::filesystem::file_size(dir / "plan.dxf"));
  EXPECT_EQ(record->format, "DXF");
  EXPECT_EQ(record->units, "m");
  EXPECT_EQ(record->objects.size(), 5u);
  EXPECT_FALSE(record->objects[0].source.empty());  // the INSERT's handle
  EXPECT_EQ(record->objects[0].class_name, "door");
  EXPECT_EQ(record->rooms.size(), 3u);
  EXPECT_EQ(record->options.at("block_classes").at("WB*"), "whiteboard");
  // The record survives the native format (it lives in metadata) and the floor plan was written.
  EXPECT_TRUE(std::filesystem::exists(dir / "office.png"));
  EXPECT_EQ(map.levels[0].floor_plan.grid.width_px(), 122);
}

TEST(CadSource, ChangedAndMissingDrawingsAreReported) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  const SemanticMap map = import_office(dir);
  auto change = cad_source_changed(map);
  ASSERT_TRUE(change.has_value());
  EXPECT_EQ(change->state, CadSourceChange::State::kUnchanged);
  EXPECT_TRUE(change->message.empty());
  std::filesystem::copy_file(cad_drawings_dir() / "office_m_v2.dxf", dir / "plan.dxf",
                             std::filesystem::copy_options::overwrite_existing);
  change = cad_source_changed(map);
  EXPECT_EQ(change->state, CadSourceChange::State::kChanged);
  EXPECT_NE(change->message.find("plan.dxf"), std::string::npos) << change->message;
  EXPECT_EQ(change->current_sha256, sha256_file(dir / "plan.dxf"));
  std::filesystem::remove(dir / "plan.dxf");
  EXPECT_EQ(cad_source_changed(map)->state, CadSourceChange::State::kMissing);
  EXPECT_FALSE(cad_source_changed(SemanticMap{}).has_value());
}

TEST(CadSource, RebasingKeepsNamingTheSameDrawing) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  SemanticMap map = import_office(dir);
  std::filesystem::create_directories(dir / "sub");
  rebase_cad_source(map, dir / "sub" / "copy.floorcue.json");
  save_semantic_map(map, dir / "sub" / "copy.floorcue.json");
  EXPECT_EQ(read_cad_source(map)->path, "../plan.dxf");
  EXPECT_EQ(cad_source_changed(map)->state, CadSourceChange::State::kUnchanged);
}

TEST(CadReimport, KeepsTheUsersObjectsNamesAndDeletionsAndFollowsTheDrawing) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  SemanticMap map = import_office(dir);
  Level& level = map.levels[0];
  // Imported: doors 1 (entrance), 2, 3; whiteboard 4; sink 5; rooms 1 Reception, 2 Office 1, 3 Kitchen.
  level.find_room(2)->name = "Boss office";                   // renamed by the user
  level.find_room(3)->category = "corridor";                  // re-categorized
  level.find_object(3)->rect.x_min_m -= 0.2;                  // door 3 moved by the user
  level.objects.push_back({6, "plant", {1.0, 5.0, 1.4, 5.4}});  // the user's own object
  std::erase_if(level.objects, [](const Object& o) { return o.id == 1; });  // entrance deleted
  save_semantic_map(map, map.path);

  // The drawing changes: the whiteboard moves to y 3.3, the sink is gone.
  std::filesystem::copy_file(cad_drawings_dir() / "office_m_v2.dxf", dir / "plan.dxf",
                             std::filesystem::copy_options::overwrite_existing);
  const CadReimportResult r = reimport_cad(map, "", recorded_import_options(map));
  const Level& out = r.import.map.levels.at(0);
  ASSERT_EQ(out.objects.size(), 4u);
  EXPECT_EQ(out.find_object(1), nullptr);  // stays deleted
  ASSERT_NE(out.find_object(2), nullptr);
  EXPECT_NEAR(out.find_object(2)->rect.x_min_m, 4.0, 1e-9);
  EXPECT_NEAR(out.find_object(3)->rect.x_min_m, 5.8, 1e-9);  // the user's position
  EXPECT_EQ(out.find_object(4)->class_name, "whiteboard");
  EXPECT_NEAR(out.find_object(4)->rect.y_min_m, 3.3, 1e-9);  // the drawing's new position
  EXPECT_EQ(out.find_object(5), nullptr);                    // the sink left the drawing
  EXPECT_EQ(out.find_object(6)->class_name, "plant");
  EXPECT_EQ(r.report.objects_kept, 2);
  EXPECT_EQ(r.report.objects_updated, 2);
  EXPECT_EQ(r.report.objects_added, 0);
  EXPECT_EQ(r.report.objects_removed, 1);
  ASSERT_EQ(out.rooms.size(), 3u);
  EXPECT_EQ(out.find_room(1)->name, "Reception");
  EXPECT_EQ(out.find_room(2)->name, "Boss office");
  EXPECT_EQ(out.find_room(3)->name, "Kitchen");
  EXPECT_EQ(out.find_room(3)->category, "corridor");
  EXPECT_EQ(r.report.rooms_matched, 3);
  EXPECT_EQ(read_cad_source(r.import.map)->sha256, sha256_file(dir / "plan.dxf"));
  EXPECT_EQ(read_cad_source(r.import.map)->path, "plan.dxf");

  // Re-importing the same drawing again changes nothing.
  const CadReimportResult again = reimport_cad(r.import.map, "", recorded_import_options(r.import.map));
  EXPECT_EQ(again.import.map.levels[0].objects, out.objects);
  EXPECT_EQ(again.import.map.levels[0].rooms, out.rooms);
  EXPECT_EQ(again.report.objects_added, 0);
  EXPECT_EQ(again.report.objects_removed, 0);
}

// `cad reimport` writes each level's floor plan where the map's floor_plan.image says. A map
// from someone else may name any file there: it is written only inside the map's folder, and a
// map that names one elsewhere writes nothing (issue 23).
TEST(CadSource, FloorPlansAreWrittenOnlyInsideTheMapsFolder) {
  TempDir dir;
  std::filesystem::create_directories(dir / "maps");
  const auto map_naming = [](const std::string& image) {
    SemanticMap map;
    map.classes = default_classes();
    map.categories = default_categories();
    Level level;
    level.id = "0";
    level.floor_plan.grid = OccupancyGrid(8, 6, 0.1, Point2(0, 0), 0);
    level.floor_plan.image = image;
    map.levels.push_back(level);
    return map;
  };
  const std::filesystem::path map_path = dir / "maps" / "office.floorcue.json";
  for (const std::string& image : {std::string("../outside.png"), std::string("plans/../../outside.png"),
                                   (dir / "outside.png").string()}) {
    SemanticMap map = map_naming(image);
    try {
      save_map_and_floor_plans(map, map_path);
      ADD_FAILURE() << image << " was written";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("floor plan image " + image + " is not inside the map's folder"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "outside.png")) << image;
    EXPECT_FALSE(std::filesystem::exists(map_path)) << image;
  }
  SemanticMap inside = map_naming("plans/../office.png");
  save_map_and_floor_plans(inside, map_path);
  EXPECT_TRUE(std::filesystem::exists(dir / "maps" / "office.png"));
  EXPECT_TRUE(std::filesystem::exists(map_path));
}

}  // namespace
}  // namespace floorcue
