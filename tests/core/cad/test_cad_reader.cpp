// Reading drawings through GDAL: an SVG plan, and clear errors for files that cannot be read.

#include <gtest/gtest.h>

#include "core/cad/cad_import.hpp"
#include "core/cad/cad_reader.hpp"
#include "core/common/error.hpp"
#include "tests/core/cad/cad_test_support.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::cad_test_data;
using test::TempDir;
using test::write_text;

std::string read_error(const std::filesystem::path& path) {
  try {
    (void)read_cad_drawing(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, path.string());
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(CadReader, SvgPlanIsReadWithLayersWidthsAndLabels) {
  FLOORCUE_REQUIRE_CAD();
  CadImportOptions o;
  o.units = CadUnits::kCentimetre;  // SVG has no unit of its own
  o.resolution_m_per_px = 0.1;
  const CadImportResult r = new_map_from_cad(cad_test_data("plan.svg"), o);
  const Level& level = r.map.levels.at(0);
  const OccupancyGrid& g = level.floor_plan.grid;
  // The 0.2 m outline around y 0 (SVG y is negated) and x 6.
  EXPECT_EQ(test::state_at(g, 2.0, 0.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 2.0, -0.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 2.0, -0.15), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 2.0, 0.15), CellState::kUnknown);
  EXPECT_EQ(test::state_at(g, 5.95, -2.0), CellState::kOccupied);
  // The hairline wall on the cell line x 3.0 marks the column to its right; open at y -1.5..-2.5.
  EXPECT_EQ(test::state_at(g, 3.05, -1.0), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 2.95, -1.0), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 3.05, -2.0), CellState::kFree);
  // The filled column x 4.5..4.8, y -1.8..-1.5; the furniture line on A-FURN is no wall.
  EXPECT_EQ(test::state_at(g, 4.65, -1.65), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 4.85, -1.65), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 1.5, -3.0), CellState::kFree);
  // The outline's path ends in Z, which GDAL drops from a line: closed, it keeps the outside out.
  EXPECT_EQ(test::state_at(g, 0.0, -2.0), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 0.15, -2.0), CellState::kFree);
  // Two rooms: the 1.0 m opening in the wall at x 3 has no door, but is narrower than the door
  // width (1.7 m), so it separates rooms as in an image map (docs/cad-import.md, "Rooms"). The
  // left one is named from the point's text.
  ASSERT_EQ(level.rooms.size(), 2u);
  EXPECT_EQ(level.rooms[0].name, "Lab");
  EXPECT_EQ(level.rooms[1].name, "");
  EXPECT_TRUE(level.objects.empty());
}

TEST(CadReader, MissingWrongAndUnreadableFilesGiveClearErrors) {
  FLOORCUE_REQUIRE_CAD();
  TempDir dir;
  EXPECT_NE(read_error(dir / "nothing.dxf").find("no such drawing file"), std::string::npos);
  write_text(dir / "plan.pdf", "%PDF-1.4");
  EXPECT_NE(read_error(dir / "plan.pdf").find("expected a .dxf, .dwg or .svg file"), std::string::npos);
  write_text(dir / "garbage.dxf", "this is not a drawing\n");
  EXPECT_NE(read_error(dir / "garbage.dxf").find("cannot read the DXF drawing"), std::string::npos);
  // A DXF cut off in its header: GDAL says where it stopped.
  write_text(dir / "cut.dxf", "0\nSECTION\n2\nHEADER\n9\n$ACADVER\n1\nAC1015\n9\n$INSUNITS\n70\n");
  const std::string cut = read_error(dir / "cut.dxf");
  EXPECT_NE(cut.find("cannot read the DXF drawing"), std::string::npos) << cut;
}

TEST(CadReader, DwgOfAnotherVersionNamesItAndWhatGdalReads) {
  FLOORCUE_REQUIRE_CAD();
  TempDir dir;
  write_text(dir / "new.dwg", std::string("AC1032") + std::string(64, '\0'));
  const std::string what = read_error(dir / "new.dwg");
  EXPECT_NE(what.find("AutoCAD 2018 or later (AC1032)"), std::string::npos) << what;
  EXPECT_NE(what.find("R2000 (AC1015)"), std::string::npos) << what;
  write_text(dir / "fake.dwg", "hello");
  EXPECT_NE(read_error(dir / "fake.dwg").find("not a DWG file"), std::string::npos);
  // The right version but broken: GDAL's own message is passed on.
  write_text(dir / "broken.dwg", std::string("AC1015") + std::string(64, '\0'));
  EXPECT_NE(read_error(dir / "broken.dwg").find("cannot read the DWG drawing"), std::string::npos);
}

TEST(CadReader, OrdinarySvgSaysWhichSvgGdalReads) {
  FLOORCUE_REQUIRE_CAD();
  const std::string what = read_error(cad_test_data("generic.svg"));
  EXPECT_NE(what.find("Cloudmade"), std::string::npos) << what;
  EXPECT_NE(what.find("DXF"), std::string::npos) << what;
}

TEST(CadReader, FormatComesFromTheExtension) {
  EXPECT_EQ(cad_format_for("a/b/Plan.DXF"), "DXF");
  EXPECT_EQ(cad_format_for("x.dwg"), "DWG");
  EXPECT_EQ(cad_format_for("x.svg"), "SVG");
  EXPECT_EQ(cad_format_for("x.png"), "");
  EXPECT_EQ(cad_format_for("dxf"), "");
}

}  // namespace
}  // namespace floorcue
