// `floorcue cad layers|import|reimport` end to end, through the real binary.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/map/native_format.hpp"
#include "tests/core/cad/cad_test_support.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::cad_drawings_dir;
using test::run_floorcue;
using test::TempDir;

using test::shell_quote;

TEST(CadCli, LayersListsRolesAndCountsAsTextAndJson) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const auto text = run_floorcue("cad layers " + shell_quote(cad_drawings_dir() / "office_mm.dxf"));
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("$INSUNITS 4"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("A-WALL-PATT"), std::string::npos) << text.out;
  const auto json = run_floorcue("cad layers --json --wall-layers S-WALL " +
                                 shell_quote(cad_drawings_dir() / "office_mm.dxf"));
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j.at("format"), "DXF");
  bool found = false;
  for (const auto& l : j.at("layers")) {
    if (l.at("name") != "A-WALL") continue;
    found = true;
    EXPECT_EQ(l.at("role"), "-");  // --wall-layers replaced the defaults
    EXPECT_EQ(l.at("entities").at("ARC"), 1);
  }
  EXPECT_TRUE(found);
}

TEST(CadCli, ImportWritesTheMapAndItsFloorPlanAndRefusesToOverwrite) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  const std::string args = "cad import " + shell_quote(cad_drawings_dir() / "office_mm.dxf") + " -o " +
                           shell_quote(dir / "office.floorcue.json") + " --resolution 0.1 --preview " +
                           shell_quote(dir / "preview.png");
  const auto r = run_floorcue(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("3 rooms (3 named"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3 doors"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "office.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "preview.png"));
  const SemanticMap map = load_semantic_map(dir / "office.floorcue.json");
  EXPECT_EQ(map.levels.at(0).floor_plan.image, "office.png");
  EXPECT_EQ(map.levels.at(0).rooms.size(), 3u);

  const auto again = run_floorcue(args);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(run_floorcue(args + " --force").exit_code, 0);

  const auto re = run_floorcue("cad reimport " + shell_quote(dir / "office.floorcue.json"));
  ASSERT_EQ(re.exit_code, 0) << re.err;
  EXPECT_NE(re.err.find("3 matched"), std::string::npos) << re.err;
}

TEST(CadCli, BadInputIsOneErrorLineWithExitCodeTwo) {
  FLOORCUE_REQUIRE_CAD();
  TempDir dir;
  test::write_text(dir / "plan.pdf", "%PDF");
  const auto pdf = run_floorcue("cad import " + shell_quote(dir / "plan.pdf") + " -o " +
                                shell_quote(dir / "m.floorcue.json"));
  EXPECT_EQ(pdf.exit_code, 2);
  EXPECT_EQ(pdf.err, "floorcue: error: " + (dir / "plan.pdf").string() +
                         ": not a drawing floorcue reads (expected a .dxf, .dwg or .svg file)\n");
  const auto units = run_floorcue("cad import " + shell_quote(test::cad_test_data("plan.svg")) + " -o " +
                                  shell_quote(dir / "m.floorcue.json") + " --units furlong");
  EXPECT_EQ(units.exit_code, 2);
  EXPECT_NE(units.err.find("unknown drawing unit 'furlong'"), std::string::npos) << units.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.floorcue.json"));
}

// The README: `floorcue new PLAN.dxf` does the same as `floorcue cad import` (issue 18).
TEST(CadCli, NewOnADrawingMakesTheMapCadImportMakes) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  const std::string drawing = shell_quote(cad_drawings_dir() / "office_mm.dxf");
  const auto by_new = run_floorcue("new " + drawing + " --resolution 0.1 -o " + shell_quote(dir / "a.floorcue.json"));
  ASSERT_EQ(by_new.exit_code, 0) << by_new.err;
  EXPECT_NE(by_new.err.find("3 rooms (3 named"), std::string::npos) << by_new.err;
  const auto by_cad = run_floorcue("cad import " + drawing + " --resolution 0.1 -o " +
                                   shell_quote(dir / "b.floorcue.json"));
  ASSERT_EQ(by_cad.exit_code, 0) << by_cad.err;
  const SemanticMap a = load_semantic_map(dir / "a.floorcue.json");
  const SemanticMap b = load_semantic_map(dir / "b.floorcue.json");
  EXPECT_EQ(a.levels.at(0).floor_plan.image, "a.png");
  EXPECT_EQ(a.levels.at(0).floor_plan.params.resolution_m_per_px, 0.1);
  EXPECT_EQ(a.levels.at(0).floor_plan.grid.values(), b.levels.at(0).floor_plan.grid.values());
  EXPECT_EQ(a.levels.at(0).rooms, b.levels.at(0).rooms);
  EXPECT_EQ(a.levels.at(0).objects, b.levels.at(0).objects);
  EXPECT_EQ(a.classes, b.classes);

  const auto origin = run_floorcue("new " + drawing + " --origin 1,2 -o " + shell_quote(dir / "d.floorcue.json"));
  EXPECT_EQ(origin.exit_code, 2);
  EXPECT_NE(origin.err.find("--origin is for a bare image"), std::string::npos) << origin.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d.floorcue.json"));
}

TEST(CadCli, NewOnADrawingWithoutCadSupportSaysSo) {
  if (cad_support_available()) GTEST_SKIP() << "this build has CAD support";
  TempDir dir;
  test::write_text(dir / "plan.dxf", "0\nEOF\n");
  const auto r = run_floorcue("new " + shell_quote(dir / "plan.dxf") + " -o " + shell_quote(dir / "m.floorcue.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no CAD support"), std::string::npos) << r.err;
}

TEST(CadCli, PreviewOverTheFloorPlanImageIsRefused) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  TempDir dir;
  const auto r = run_floorcue("cad import " + shell_quote(cad_drawings_dir() / "office_mm.dxf") + " -o " +
                              shell_quote(dir / "office.floorcue.json") + " --preview " +
                              shell_quote(dir / "office.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--preview would replace its walls"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "office.floorcue.json"));
}

}  // namespace
}  // namespace floorcue
