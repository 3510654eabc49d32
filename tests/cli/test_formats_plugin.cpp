// The formats plugin (core/formats/formats_plugin.hpp): the commands that read only floorcue
// maps, PNG and PGM run without it; the ones that need it (a JPEG floor plan, a CAD drawing)
// load it from one file, beside the program or named by FLOORCUE_FORMATS_PLUGIN, and fail
// saying which file and why when that one cannot be loaded or others could change it.
#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/formats/formats_plugin.hpp"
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

// A JPEG floor plan: `floorcue new` of it needs the plugin.
fs::path write_jpeg(const test::TempDir& tmp) {
  const fs::path jpeg = tmp / "plan.jpg";
  EXPECT_TRUE(cv::imwrite(jpeg.string(), cv::imread(small_office_pgm().string(), cv::IMREAD_UNCHANGED)));
  return jpeg;
}

// The loader's lines about files it loaded that name `name` (LD_DEBUG=files writes one
// "file=PATH [0];  ..." line per library it opens).
std::string loaded_lines(const std::string& loader_log, const std::string& name) {
  std::istringstream in(loader_log);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.find("file=") != std::string::npos && line.find(name) != std::string::npos) out += line + "\n";
  }
  return out;
}

// A copy of floorcue in a folder of its own, <tmp>/usr/bin/floorcue, as in an unpacked package:
// it looks for its plugin in <tmp>/usr/lib/floorcue/ only, and the build tree's plugin, where the
// old search went on to, is still there to be (wrongly) found.
class Relocated {
 public:
  explicit Relocated(const test::TempDir& tmp) : program_(tmp / "usr" / "bin" / "floorcue") {
    fs::create_directories(program_.parent_path());
    std::error_code ec;
    fs::create_hard_link(test::cli_binary(), program_, ec);
    if (ec) fs::copy_file(test::cli_binary(), program_);
    fs::create_directories(plugin().parent_path());
  }
  [[nodiscard]] fs::path plugin() const { return formats_plugin_beside(program_); }
  void copy_plugin_from(const fs::path& file) const { fs::copy_file(file, plugin()); }
  // `floorcue new PLAN.jpg` with the loader's log on stderr, FLOORCUE_FORMATS_PLUGIN unset.
  [[nodiscard]] test::CommandResult new_map(const fs::path& jpeg, const fs::path& out) const {
    test::TempDir outputs;
    const std::string cmd = "env -u FLOORCUE_FORMATS_PLUGIN LD_DEBUG=files " + shell_quote(program_) +
                            " new " + shell_quote(jpeg) + " --resolution 0.05 -o " + shell_quote(out) + " >" +
                            shell_quote(outputs / "out") + " 2>" + shell_quote(outputs / "err") +
                            " </dev/null";
    const int status = std::system(cmd.c_str());
    test::CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = test::read_text(outputs / "out");
    r.err = test::read_text(outputs / "err");
    return r;
  }

 private:
  fs::path program_;
};

fs::path build_tree_plugin() { return formats_plugin_beside(test::cli_binary()); }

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

// Issue 23's reproduction: an unpacked package without its plugin used to load the one of the
// build tree it was built in (compiled into it); it now fails naming the one file it looks at.
TEST(FormatsPlugin, AProgramWithoutItsPluginLoadsNoOther) {
  test::TempDir tmp;
  const fs::path jpeg = write_jpeg(tmp);
  const Relocated floorcue(tmp);
  ASSERT_TRUE(fs::exists(build_tree_plugin()));
  const auto r = floorcue.new_map(jpeg, tmp / "plan.floorcue.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("needs the formats plugin " + floorcue.plugin().string() + " (no such file)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("it is loaded from there only"), std::string::npos) << r.err;
  EXPECT_EQ(loaded_lines(r.err, "libfloorcue_formats"), "");
  EXPECT_EQ(loaded_lines(r.err, "libopencv_imgcodecs"), "");
  EXPECT_FALSE(fs::exists(tmp / "plan.floorcue.json"));
}

TEST(FormatsPlugin, AProgramLoadsThePluginBesideIt) {
  test::TempDir tmp;
  const fs::path jpeg = write_jpeg(tmp);
  const Relocated floorcue(tmp);
  floorcue.copy_plugin_from(build_tree_plugin());
  const auto r = floorcue.new_map(jpeg, tmp / "plan.floorcue.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string loaded = loaded_lines(r.err, "libfloorcue_formats");
  EXPECT_NE(loaded.find("file=" + floorcue.plugin().string() + " "), std::string::npos) << loaded;
  EXPECT_EQ(loaded.find(build_tree_plugin().string()), std::string::npos) << loaded;
}

// A plugin that does not load, or is not floorcue's, is the end of it: the old search went on to
// the build tree's and the install prefix's.
TEST(FormatsPlugin, APluginThatFailsIsFinal) {
  test::TempDir tmp;
  const fs::path jpeg = write_jpeg(tmp);
  {
    const Relocated floorcue(tmp);
    test::write_text(floorcue.plugin(), "not a shared library\n");
    const auto r = floorcue.new_map(jpeg, tmp / "a.floorcue.json");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("the formats plugin " + floorcue.plugin().string() + " (not loadable: "),
              std::string::npos)
        << r.err;
    EXPECT_EQ(loaded_lines(r.err, build_tree_plugin().string()), "");
    EXPECT_FALSE(fs::exists(tmp / "a.floorcue.json"));
    fs::remove_all(tmp / "usr");
  }
  // A shared library that loads but is not the plugin (OpenCV's core, which this test links).
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&cv::getNumberOfCPUs), &info), 0);
  const Relocated floorcue(tmp);
  floorcue.copy_plugin_from(info.dli_fname);
  const auto r = floorcue.new_map(jpeg, tmp / "b.floorcue.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the formats plugin " + floorcue.plugin().string() +
                       " (not a floorcue formats plugin: no floorcue_formats_plugin)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(loaded_lines(r.err, build_tree_plugin().string()), "");
  EXPECT_FALSE(fs::exists(tmp / "b.floorcue.json"));
}

// In the spirit of ld.so's secure mode: a plugin that another user could have replaced is not
// run, whoever runs floorcue (CI runs as root).
TEST(FormatsPlugin, APluginOthersCanChangeIsRefused) {
  test::TempDir tmp;
  const fs::path jpeg = write_jpeg(tmp);
  const Relocated floorcue(tmp);
  floorcue.copy_plugin_from(build_tree_plugin());
  const fs::path plugin = floorcue.plugin();
  const fs::path folder = plugin.parent_path();
  fs::permissions(plugin, fs::perms(0755));
  fs::permissions(folder, fs::perms(0755));
  const auto refused = [&](const std::string& why) {
    const auto r = floorcue.new_map(jpeg, tmp / "plan.floorcue.json");
    EXPECT_EQ(r.exit_code, 2) << why;
    EXPECT_NE(r.err.find("the formats plugin " + plugin.string() + " (refused: " + why + ")"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(loaded_lines(r.err, "libfloorcue_formats"), "") << why;
    EXPECT_FALSE(fs::exists(tmp / "plan.floorcue.json")) << why;
  };

  fs::permissions(plugin, fs::perms(0757));
  refused("it is writable by others (mode 0757)");
  fs::permissions(plugin, fs::perms(0775));
  refused("it is writable by group (mode 0775)");
  fs::permissions(plugin, fs::perms(0755));
  fs::permissions(folder, fs::perms(0777));
  refused("its folder " + folder.string() + " is writable by group and others (mode 0777)");
  fs::permissions(folder, fs::perms(0755));

  // Owned by another user: only root can make such a file here.
  if (::geteuid() == 0) {
    ASSERT_EQ(::chown(plugin.c_str(), 12345, 12345), 0);
    refused("it is owned by uid 12345, neither root nor the user running floorcue (uid 0)");
    ASSERT_EQ(::chown(plugin.c_str(), 0, 0), 0);
    ASSERT_EQ(::chown(folder.c_str(), 12345, 12345), 0);
    refused("its folder " + folder.string() +
            " is owned by uid 12345, neither root nor the user running floorcue (uid 0)");
    ASSERT_EQ(::chown(folder.c_str(), 0, 0), 0);
  }
  // As it should be, it loads.
  const auto r = floorcue.new_map(jpeg, tmp / "plan.floorcue.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// FLOORCUE_FORMATS_PLUGIN names a file the user trusts; it is checked all the same.
TEST(FormatsPlugin, APluginNamedByTheEnvironmentIsCheckedToo) {
  test::TempDir tmp;
  const fs::path jpeg = write_jpeg(tmp);
  fs::create_directories(tmp / "plugin");
  fs::permissions(tmp / "plugin", fs::perms(0755));
  const fs::path copy = tmp / "plugin" / "libfloorcue_formats.so";
  fs::copy_file(build_tree_plugin(), copy);
  fs::permissions(copy, fs::perms(0757));
  const PluginAt named(copy.string());
  const auto r = test::run_floorcue("new " + shell_quote(jpeg) + " --resolution 0.05 -o " +
                                    shell_quote(tmp / "plan.floorcue.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find("the formats plugin " + copy.string() +
                 " (refused: it is writable by others (mode 0757)); it is loaded from there only, named by "
                 "$FLOORCUE_FORMATS_PLUGIN"),
      std::string::npos)
      << r.err;
  fs::permissions(copy, fs::perms(0755));
  const auto ok = test::run_floorcue("new " + shell_quote(jpeg) + " --resolution 0.05 -o " +
                                     shell_quote(tmp / "plan.floorcue.json"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

// A name without a slash in FLOORCUE_FORMATS_PLUGIN is a file in the working directory, the one
// that is checked; dlopen given that name would have searched LD_LIBRARY_PATH instead.
TEST(FormatsPlugin, ARelativeNameIsTheFileThatWasChecked) {
  test::TempDir tmp;
  const fs::path jpeg = write_jpeg(tmp);
  fs::copy_file(build_tree_plugin(), tmp / "libfloorcue_formats.so");
  fs::create_directories(tmp / "elsewhere");
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&cv::getNumberOfCPUs), &info), 0);
  fs::copy_file(info.dli_fname, tmp / "elsewhere" / "libfloorcue_formats.so");
  const std::string cmd =
      "cd " + shell_quote(tmp.path()) + " && LD_LIBRARY_PATH=" + shell_quote(tmp / "elsewhere") +
      " FLOORCUE_FORMATS_PLUGIN=libfloorcue_formats.so LD_DEBUG=files " + shell_quote(test::cli_binary()) +
      " new plan.jpg --resolution 0.05 -o plan.floorcue.json 2>" + shell_quote(tmp / "err") +
      " >/dev/null </dev/null";
  const int status = std::system(cmd.c_str());
  const std::string err = test::read_text(tmp / "err");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << loaded_lines(err, "floorcue_formats");
  EXPECT_NE(loaded_lines(err, "libfloorcue_formats")
                .find("file=" + (tmp / "libfloorcue_formats.so").string() + " "),
            std::string::npos)
      << loaded_lines(err, "libfloorcue_formats");
  EXPECT_EQ(loaded_lines(err, (tmp / "elsewhere").string()), "");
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
