// floorcue import maphisto / export maphisto, and info on an imported map.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/map/native_format.hpp"
#include "tests/core/maphisto/maphisto_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::run_floorcue;
using test::TempDir;

using test::shell_quote;
fs::path jmap() { return test::shared_data_dir() / "hsmcl-jmap"; }
fs::path fixture() { return test::test_data_dir() / "maphisto" / "defects"; }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(ImportMaphistoCmd, WritesANativeMapWithTheImageRelativeToIt) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  TempDir tmp;
  const fs::path out = tmp / "sub" / "jmap.floorcue.json";
  fs::create_directories(out.parent_path());
  const auto r = run_floorcue("import maphisto " + shell_quote(jmap()) + " -o " + shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("19 rooms, 133 objects, 14 classes, 4 categories (21 import warnings)"),
            std::string::npos)
      << r.out;
  // One warning per line: "warning: <floor.config>:<line>: <pointer>: <message>".
  const auto warnings = lines(r.err);
  ASSERT_EQ(warnings.size(), 21U) << r.err;
  const std::string prefix = "warning: " + (jmap() / "floor.config").string() + ":";
  for (const std::string& w : warnings) {
    EXPECT_EQ(w.rfind(prefix, 0), 0U) << w;
    EXPECT_NE(w.find(": /rooms/"), std::string::npos) << w;
  }
  EXPECT_NE(r.err.find("floor.config:1346: /rooms/13/objects/13/id: object id 4085"), std::string::npos)
      << r.err;
  const auto doc = nlohmann::json::parse(test::read_text(out));
  const std::string image = doc["levels"][0]["floor_plan"]["image"];
  EXPECT_EQ(image, fs::relative(jmap() / "JMap.png", out.parent_path()).generic_string());
  EXPECT_EQ(image.front(), '.');  // relative, not absolute
}

TEST(ImportMaphistoCmd, InfoOnTheImportedJMapPrintsItsCounts) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  TempDir tmp;
  const fs::path out = tmp / "jmap.floorcue.json";
  ASSERT_EQ(
      run_floorcue("import maphisto " + shell_quote(jmap() / "floor.config") + " -o " + shell_quote(out))
          .exit_code,
      0);
  const auto r = run_floorcue("info " + shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // a native map: no import warnings
  for (const char* want :
       {"rooms:      19", "objects:    133", "classes:    14", "categories: 4",
        "521 x 551 px = 26.05 x 27.55 m at 0.05 m/px", "  door          30", "  office        14"}) {
    EXPECT_NE(r.out.find(want), std::string::npos) << want << "\n" << r.out;
  }
  // The MAPhisto folder itself is accepted too, with its warnings on stderr.
  const auto direct = run_floorcue("info " + shell_quote(jmap()));
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_NE(direct.out.find("objects:    133"), std::string::npos);
  EXPECT_EQ(lines(direct.err).size(), 21U);
}

TEST(ExportMaphistoCmd, WritesAFolderThatImportsBack) {
  TempDir tmp;
  const fs::path map = tmp / "defects.floorcue.json";
  ASSERT_EQ(run_floorcue("import maphisto " + shell_quote(fixture()) + " -o " + shell_quote(map)).exit_code,
            0);
  const auto r = run_floorcue("export maphisto " + shell_quote(map) + " -o " + shell_quote(tmp / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("level ground, 3 rooms, 6 objects, 4 class masks"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning: room 5 covers no pixel centre"), std::string::npos) << r.err;
  for (const char* f : {"floor.config", "roomseg.png", "plan.png", "plan.yaml", "SemMaps/door.png"}) {
    EXPECT_TRUE(fs::is_regular_file(tmp / "out" / f)) << f;
  }
  const auto again = run_floorcue("export maphisto " + shell_quote(map) + " -o " + shell_quote(tmp / "out2") +
                                  " --level ground");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(test::read_text(tmp / "out" / "floor.config"), test::read_text(tmp / "out2" / "floor.config"));
  // Imported back, the folder gives the map it was written from: everything a MAPhisto folder
  // holds, exactly. Of the fixture's defects only the two real ones are left (the people
  // reaching past the image, room 5 without pixels), as one warning line each.
  const fs::path back = tmp / "back.floorcue.json";
  const auto reimport =
      run_floorcue("import maphisto " + shell_quote(tmp / "out") + " -o " + shell_quote(back));
  ASSERT_EQ(reimport.exit_code, 0) << reimport.err;
  EXPECT_NE(reimport.out.find("3 rooms, 6 objects, 4 classes, 4 categories (2 import warnings)"),
            std::string::npos)
      << reimport.out;
  const auto warnings = lines(reimport.err);
  ASSERT_EQ(warnings.size(), 2U) << reimport.err;
  EXPECT_NE(warnings[0].find(": /rooms/2/objects/3/position: "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find(": /rooms/1: "), std::string::npos) << warnings[1];
  test::expect_same_in_maphisto(load_semantic_map(map), load_semantic_map(back));
}

TEST(ImportExportCmd, MalformedInputsAreOneLineErrorsWithExitCode2) {
  TempDir tmp;
  fs::copy(fixture(), tmp / "bad", fs::copy_options::recursive);
  const std::string text = test::read_text(tmp / "bad" / "floor.config");
  test::write_text(tmp / "bad" / "floor.config", text.substr(0, text.size() / 2));
  const auto truncated = run_floorcue("import maphisto " + shell_quote(tmp / "bad") + " -o " +
                                      shell_quote(tmp / "x.floorcue.json"));
  EXPECT_EQ(truncated.exit_code, 2);
  EXPECT_EQ(lines(truncated.err).size(), 1U) << truncated.err;
  EXPECT_NE(truncated.err.find((tmp / "bad" / "floor.config").string() + ":"), std::string::npos)
      << truncated.err;
  EXPECT_FALSE(fs::exists(tmp / "x.floorcue.json"));

  const auto missing = run_floorcue("import maphisto " + shell_quote(tmp / "nowhere") + " -o " +
                                    shell_quote(tmp / "y.floorcue.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no such file or folder"), std::string::npos) << missing.err;

  const auto empty_dir = run_floorcue("import maphisto " + shell_quote(tmp.path()) + " -o " +
                                      shell_quote(tmp / "z.floorcue.json"));
  EXPECT_EQ(empty_dir.exit_code, 2);
  EXPECT_NE(empty_dir.err.find("no floor.config"), std::string::npos) << empty_dir.err;

  const auto no_output = run_floorcue("import maphisto " + shell_quote(fixture()));
  EXPECT_EQ(no_output.exit_code, 2);

  const auto bad_level = run_floorcue("export maphisto " + shell_quote(fixture()) + " -o " +
                                      shell_quote(tmp / "o") + " --level 7");
  EXPECT_EQ(bad_level.exit_code, 2);
  EXPECT_NE(bad_level.err.find("no level \"7\" (levels: ground)"), std::string::npos) << bad_level.err;

  const auto not_a_map = run_floorcue("export maphisto " + shell_quote(tmp / "nowhere.floorcue.json") +
                                      " -o " + shell_quote(tmp / "o"));
  EXPECT_EQ(not_a_map.exit_code, 2);
  EXPECT_EQ(lines(not_a_map.err).size(), 1U) << not_a_map.err;
}

TEST(ImportExportCmd, HelpOnEverySubcommand) {
  for (const char* args :
       {"import --help", "import maphisto --help", "export --help", "export maphisto --help"}) {
    const auto r = run_floorcue(args);
    EXPECT_EQ(r.exit_code, 0) << args << r.err;
    EXPECT_NE(r.out.find("maphisto"), std::string::npos) << args;
  }
}

}  // namespace
}  // namespace floorcue
