#include <filesystem>

#include <gtest/gtest.h>

#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;

using test::shell_quote;

// A map of tests/data/rooms/small-office made with doors left open (--door-width 0.5, and no
// widening rule), so it starts with one room; with the defaults it has six.
fs::path make_one_room_map(const test::TempDir& tmp) {
  const fs::path map = tmp / "office.floorcue.json";
  const fs::path yaml = test::test_data_dir() / "rooms" / "small-office" / "small-office.yaml";
  const auto r = test::run_floorcue("new " + shell_quote(yaml) + " --door-width 0.5 --widening 0 -o " +
                                    shell_quote(map));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return map;
}

TEST(RoomsSegmentCommand, WithoutOutputPrintsTheRoomsAndWritesNothing) {
  test::TempDir tmp;
  const fs::path map = make_one_room_map(tmp);
  const std::string before = test::read_text(map);
  const auto r = test::run_floorcue("rooms segment " + shell_quote(map));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("level 0: 6 rooms (replacing 1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nothing written"), std::string::npos) << r.out;
  EXPECT_EQ(test::read_text(map), before);
}

TEST(RoomsSegmentCommand, InPlaceReplacesTheRooms) {
  test::TempDir tmp;
  const fs::path map = make_one_room_map(tmp);
  const auto r = test::run_floorcue("rooms segment " + shell_quote(map) + " --in-place");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SemanticMap m = load_semantic_map(map);
  ASSERT_EQ(m.levels[0].rooms.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(m.levels[0].rooms[i].id, static_cast<int>(i) + 1);
}

TEST(RoomsSegmentCommand, OutputInAnotherFolderStillFindsTheFloorPlan) {
  test::TempDir tmp;
  const fs::path map = make_one_room_map(tmp);
  fs::create_directories(tmp / "elsewhere" / "deeper");
  const fs::path out = tmp / "elsewhere" / "deeper" / "seg.floorcue.json";
  const auto r =
      test::run_floorcue("rooms segment " + shell_quote(map) + " --min-area 0.5 -o " + shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SemanticMap m = load_semantic_map(out);  // loads the image through the rebased path
  EXPECT_EQ(m.levels[0].rooms.size(), 6u);
  EXPECT_EQ(m.levels[0].floor_plan.grid.width_px(), 240);
  EXPECT_EQ(load_semantic_map(map).levels[0].rooms.size(), 1u);  // the input is untouched
}

TEST(RoomsSegmentCommand, UsageErrors) {
  test::TempDir tmp;
  const fs::path map = make_one_room_map(tmp);
  EXPECT_EQ(test::run_floorcue("rooms segment " + shell_quote(map) + " --in-place -o " +
                               shell_quote(tmp / "x.json"))
                .exit_code,
            2);
  EXPECT_EQ(test::run_floorcue("rooms segment " + shell_quote(map) + " --door-width -1").exit_code, 2);
  EXPECT_EQ(test::run_floorcue("rooms segment " + shell_quote(map) + " --door-width 0").exit_code, 2);
  EXPECT_EQ(test::run_floorcue("rooms segment").exit_code, 2);
  const auto missing = test::run_floorcue("rooms segment " + shell_quote(tmp / "absent.floorcue.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.floorcue.json"), std::string::npos) << missing.err;
}

TEST(RoomsSegmentCommand, InPlaceIsRefusedForAMaphistoFolder) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const auto r = test::run_floorcue("rooms segment " + shell_quote(test::shared_data_dir() / "hsmcl-jmap") +
                                    " --in-place");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--in-place"), std::string::npos) << r.err;
}

TEST(RoomsSegmentCommand, HelpSaysWhatIsWritten) {
  const auto r = test::run_floorcue("rooms segment --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--in-place"), std::string::npos);
  EXPECT_NE(r.out.find("writes nothing"), std::string::npos);
}

}  // namespace
}  // namespace floorcue
