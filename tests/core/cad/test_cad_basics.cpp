// Units, layer patterns, block classes, hashing, labels: the parts that need no drawing file.

#include <gtest/gtest.h>

#include "core/cad/cad_blocks.hpp"
#include "core/cad/cad_flags.hpp"
#include "core/cad/cad_layers.hpp"
#include "core/cad/cad_rooms.hpp"
#include "core/cad/cad_units.hpp"
#include "core/cad/dxf_header.hpp"
#include "core/cad/sha256.hpp"
#include "core/common/error.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

TEST(CadUnits, InsunitsWinsInAutoAndAnExplicitUnitOverridesWithAWarning) {
  EXPECT_EQ(resolve_units(4, CadUnits::kAuto, "p.dxf").units, CadUnits::kMillimetre);
  EXPECT_EQ(resolve_units(6, CadUnits::kAuto, "p.dxf").source, "$INSUNITS");
  const ResolvedUnits r = resolve_units(1, CadUnits::kMillimetre, "p.dxf");
  EXPECT_EQ(r.units, CadUnits::kMillimetre);
  EXPECT_NE(r.warning.find("in ($INSUNITS 1)"), std::string::npos) << r.warning;
  EXPECT_TRUE(resolve_units(std::nullopt, CadUnits::kMetre, "p.dxf").warning.empty());
  EXPECT_THROW((void)resolve_units(std::nullopt, CadUnits::kAuto, "p.dxf"), Error);
  EXPECT_THROW((void)resolve_units(3, CadUnits::kAuto, "p.dxf"), Error);  // miles
  EXPECT_DOUBLE_EQ(metres_per_unit(CadUnits::kInch), 0.0254);
  EXPECT_DOUBLE_EQ(metres_per_unit(CadUnits::kFoot), 0.3048);
  EXPECT_EQ(cad_units_from_string("Millimeters"), CadUnits::kMillimetre);
  EXPECT_EQ(cad_units_from_string("feet"), CadUnits::kFoot);
  EXPECT_EQ(cad_units_from_string("inches"), CadUnits::kInch);
  EXPECT_THROW((void)cad_units_from_string("furlong"), Error);
}

TEST(CadLayers, GlobsMatchWholeNamesIgnoringCase) {
  EXPECT_TRUE(glob_match("A-WALL*", "a-wall-patt"));
  EXPECT_TRUE(glob_match("*WALL*", "S-WALL"));
  EXPECT_FALSE(glob_match("A-WALL*", "XA-WALL"));
  EXPECT_TRUE(glob_match("A-?OOR", "A-DOOR"));
  EXPECT_FALSE(glob_match("A-?OOR", "A-DOOR-1"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("*a*b*c", "xxaxxbxxbc"));
  EXPECT_FALSE(glob_match("*a*b*c", "xxaxxbxxb"));
}

TEST(CadLayers, IgnoredLayersWinOverEveryOtherRole) {
  const CadLayerPatterns p;
  EXPECT_EQ(layer_role(p, "A-WALL"), CadLayerRole::kWall);
  EXPECT_EQ(layer_role(p, "A-GLAZ-CURT"), CadLayerRole::kWall);
  EXPECT_EQ(layer_role(p, "A-WALL-DIMS"), CadLayerRole::kIgnored);
  EXPECT_EQ(layer_role(p, "Defpoints"), CadLayerRole::kIgnored);
  EXPECT_EQ(layer_role(p, "A-DOOR-FRAM"), CadLayerRole::kDoor);
  EXPECT_EQ(layer_role(p, "A-AREA-IDEN"), CadLayerRole::kLabel);
  EXPECT_EQ(layer_role(p, "ROOM-NAMES"), CadLayerRole::kLabel);
  EXPECT_EQ(layer_role(p, "A-FURN"), CadLayerRole::kUnused);
  EXPECT_EQ(split_patterns(" A-WALL*, ,S-WALL "), (std::vector<std::string>{"A-WALL*", "S-WALL"}));
}

TEST(CadFlags, SetFlagsReplaceDefaultsAndDashEmptiesAList) {
  CadOptionFlags f;
  f.wall_layers = "WALLS,PARTITIONS";
  f.ignored_layers = "-";
  f.units = "cm";
  f.resolution_m_per_px = 0.1;
  const CadImportOptions o = import_options_from_flags(f, CadImportOptions{});
  EXPECT_EQ(o.layers.walls, (std::vector<std::string>{"WALLS", "PARTITIONS"}));
  EXPECT_TRUE(o.layers.ignored.empty());
  EXPECT_EQ(o.layers.doors, CadLayerPatterns{}.doors);
  EXPECT_EQ(o.units, CadUnits::kCentimetre);
  EXPECT_DOUBLE_EQ(o.resolution_m_per_px, 0.1);
  EXPECT_EQ(default_floor_plan_image("maps/office.floorcue.json"), "office.png");
  EXPECT_EQ(default_floor_plan_image("office.json"), "office.png");
}

TEST(CadBlocks, MappingKeepsFileOrderAndRejectsBadEntriesWithTheirLine) {
  const auto rules = parse_block_classes("{\n  \"SINK*\": \"sink\",\n  \"*\": \"storage\"\n}\n", "b.json");
  ASSERT_EQ(rules.size(), 2u);
  EXPECT_EQ(class_for_block(rules, "sink-double"), "sink");
  EXPECT_EQ(class_for_block(rules, "CABINET"), "storage");
  try {
    (void)parse_block_classes("{\n  \"SINK*\": \"sink\",\n  \"WB*\": 3\n}\n", "b.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "b.json");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().pointer, "/WB*");
  }
  EXPECT_THROW((void)parse_block_classes("[\"sink\"]", "b.json"), Error);
  EXPECT_THROW((void)parse_block_classes("{\"a\": \"x\",", "b.json"), Error);
}

TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  const std::string million(1'000'000, 'a');
  EXPECT_EQ(sha256_hex(million), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  test::TempDir dir;
  test::write_text(dir / "a.txt", million);
  EXPECT_EQ(sha256_file(dir / "a.txt"), sha256_hex(million));
}

TEST(DxfHeader, FindsInsunitsInTheHeaderOnly) {
  test::TempDir dir;
  test::write_text(dir / "a.dxf", "  0\r\nSECTION\r\n  2\r\nHEADER\r\n  9\r\n$ACADVER\r\n  1\r\nAC1024\r\n  9\r\n"
                                  "$INSUNITS\r\n 70\r\n     4\r\n  0\r\nENDSEC\r\n  0\r\nEOF\r\n");
  EXPECT_EQ(read_dxf_insunits(dir / "a.dxf"), 4);
  test::write_text(dir / "b.dxf", "0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1024\n0\nENDSEC\n"
                                  "0\nSECTION\n2\nENTITIES\n9\n$INSUNITS\n70\n6\n0\nENDSEC\n");
  EXPECT_EQ(read_dxf_insunits(dir / "b.dxf"), std::nullopt);
}

TEST(RoomLabels, NamesJoinLinesAndGuessCategoriesTheMapHas) {
  EXPECT_EQ(room_name_from_text("  Office\n 1.23 "), "Office 1.23");
  const auto categories = default_categories();
  EXPECT_EQ(category_for_name("Main Hallway", categories), "corridor");
  EXPECT_EQ(category_for_name("KITCHENETTE", categories), "kitchen");
  EXPECT_EQ(category_for_name("Lobby", categories), "reception");
  EXPECT_EQ(category_for_name("Lab 2", categories), "");
  EXPECT_EQ(category_for_name("Office", {"corridor"}), "");
}

}  // namespace
}  // namespace floorcue
