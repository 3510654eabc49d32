// The formats plugin (core/formats/formats_plugin.hpp): the commands that read only floorcue
// maps, PNG and PGM run without it; the ones that need it (a JPEG floor plan, a CAD drawing)
// load it, and say where they looked when it is missing.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

// FLOORCUE_FORMATS_PLUGIN for the commands this test runs (they inherit the environment).
class PluginAt {
 public:
  explicit PluginAt(const std::string& path) { ::setenv("FLOORCUE_FORMATS_PLUGIN", path.c_str(), 1); }
  ~PluginAt() { ::unsetenv("FLOORCUE_FORMATS_PLUGIN"); }
  PluginAt(const PluginAt&) = delete;
  PluginAt& operator=(const PluginAt&) = delete;
};

constexpr const char* kMissing = "/nonexistent/libfloorcue_formats.so";

fs::path demo_map() { return test::source_dir() / "maps" / "demo-office" / "demo-office.floorcue.json"; }
fs::path small_office_pgm() { return test::test_data_dir() / "rooms" / "small-office" / "small-office.pgm"; }

TEST(FormatsPlugin, PngAndPgmMapsNeedNoPlugin) {
  test::TempDir tmp;
  const PluginAt missing(kMissing);
  const auto vis = test::run_floorcue("visibility build " + shell_quote(demo_map()) + " -o " +
                                      shell_quote(tmp / "demo.visibility"));
  EXPECT_EQ(vis.exit_code, 0) << vis.err;
  const auto made = test::run_floorcue("new " + shell_quote(small_office_pgm()) + " --resolution 0.05 -o " +
                                       shell_quote(tmp / "pgm.floorcue.json"));
  EXPECT_EQ(made.exit_code, 0) << made.err;
  const auto render =
      test::run_floorcue("render " + shell_quote(demo_map()) + " -o " + shell_quote(tmp / "r.png"));
  EXPECT_EQ(render.exit_code, 0) << render.err;
}

// What issue 18 measured: GDAL and imgcodecs, with the ~110 libraries they pull in, cost every
// process 40 MiB and 0.06 s before main. The dynamic loader's own log says what was loaded.
TEST(FormatsPlugin, MapCommandsLoadNeitherGdalNorImgcodecs) {
  test::TempDir tmp;
  ::setenv("LD_DEBUG", "files", 1);
  const auto vis = test::run_floorcue("visibility build " + shell_quote(demo_map()) + " -o " +
                                      shell_quote(tmp / "demo.visibility"));
  const auto lint = test::run_floorcue("lint " + shell_quote(demo_map()));
  const auto help = test::run_floorcue("--help");
  ::unsetenv("LD_DEBUG");
  EXPECT_EQ(vis.exit_code, 0);
  ASSERT_NE(vis.err.find("file=libopencv_core"), std::string::npos) << "no loader log";
  for (const auto* r : {&vis, &lint, &help}) {
    EXPECT_EQ(r->err.find("libgdal"), std::string::npos);
    EXPECT_EQ(r->err.find("libopencv_imgcodecs"), std::string::npos);
    EXPECT_EQ(r->err.find("libfloorcue_formats"), std::string::npos);
  }
}

TEST(FormatsPlugin, AJpegFloorPlanIsReadThroughThePlugin) {
  test::TempDir tmp;
  const fs::path jpeg = tmp / "plan.jpg";
  ASSERT_TRUE(cv::imwrite(jpeg.string(), cv::imread(small_office_pgm().string(), cv::IMREAD_UNCHANGED)));
  const auto r = test::run_floorcue("new " + shell_quote(jpeg) + " --resolution 0.05 -o " +
                                    shell_quote(tmp / "jpeg.floorcue.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SemanticMap map = load_semantic_map(tmp / "jpeg.floorcue.json");
  EXPECT_EQ(map.levels.at(0).floor_plan.grid.width_px(), 240);
  EXPECT_EQ(map.levels.at(0).rooms.size(), 6u);  // as from the PGM (tests/cli/test_new_cmd.cpp)

  const PluginAt missing(kMissing);
  const auto without = test::run_floorcue("new " + shell_quote(jpeg) + " --resolution 0.05 -o " +
                                          shell_quote(tmp / "again.floorcue.json"));
  EXPECT_EQ(without.exit_code, 2);
  EXPECT_NE(
      without.err.find(jpeg.string() + ": decoding an image other than PNG or PNM needs the formats plugin"),
      std::string::npos)
      << without.err;
  EXPECT_NE(without.err.find(std::string(kMissing) + " (no such file)"), std::string::npos) << without.err;
  EXPECT_FALSE(fs::exists(tmp / "again.floorcue.json"));
}

TEST(FormatsPlugin, ADrawingWithoutThePluginSaysWhereItLooked) {
  test::TempDir tmp;
  test::write_text(tmp / "plan.dxf", "0\nEOF\n");
  const PluginAt missing(kMissing);
  const auto r = test::run_floorcue("cad layers " + shell_quote(tmp / "plan.dxf"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("reading a CAD drawing needs the formats plugin"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("FLOORCUE_FORMATS_PLUGIN"), std::string::npos) << r.err;
  const auto version = test::run_floorcue("--version");
  EXPECT_NE(version.out.find("GDAL (CAD drawings): no"), std::string::npos) << version.out;
}

}  // namespace
}  // namespace floorcue
