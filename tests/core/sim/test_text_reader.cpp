#include "core/sim/text_reader.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/signs/text_match.hpp"

namespace floorcue::sim {
namespace {

// A 10 x 6 m hall at 0.1 m per cell with a wall segment at x = 6 m (y 0-4 m). The sign
// "Office 101" hangs on the hall's west wall at (0.1, 3), facing east.
struct Hall {
  Level level;
  CameraInfo info{"cam0", 640, 480, 615.0, 615.0, 320.0, 240.0, {0, 0, 0}};
  CameraView view{&info, std::atan2(320.0, 615.0), std::atan2(320.0 - 640.0, 615.0)};
  Hall() {
    OccupancyGrid g(100, 60, 0.1, {0, 0}, 0);
    for (int c = 0; c < 100; ++c) {
      g.set_value(c, 0, 100);
      g.set_value(c, 59, 100);
    }
    for (int r = 0; r < 60; ++r) {
      g.set_value(0, r, 100);
      g.set_value(99, r, 100);
    }
    for (int r = 20; r < 60; ++r) g.set_value(60, r, 100);  // rows from the top: y 0-4 m
    level.floor_plan.grid = g;
    level.signs.push_back({1, -1, "Office 101", {0.1, 3.0}, 0.0});
  }
};

TextReaderModel certain() {
  TextReaderModel m;
  m.read_probability = 1.0;
  m.partial_probability = 0.0;
  m.confusion_probability = 0.0;
  m.spurious_per_image = 0.0;
  return m;
}

TEST(TextReaderSim, ConfusionsOnlySwapLookAlikeCharacters) {
  TextReaderModel m = certain();
  m.confusion_probability = 1.0;
  const Hall hall;
  const TextReaderSim sim(hall.level, hall.level.floor_plan.grid, m);
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    Rng rng(seed);
    const std::string out = sim.garble("Office 105 B8", rng);
    ASSERT_EQ(out.size(), 13U);
    EXPECT_EQ(fold_text(out), fold_text("Office 105 B8")) << out;
    // Every confusable character changed; the others did not.
    const std::string in = "Office 105 B8";
    for (size_t i = 0; i < in.size(); ++i) {
      const bool confusable = std::string_view("0Oo1lI5S8B").find(in[i]) != std::string_view::npos;
      EXPECT_EQ(out[i] != in[i], confusable) << out << " at " << i;
    }
  }
}

TEST(TextReaderSim, PartialReadsArePrefixesOrSuffixes) {
  TextReaderModel m = certain();
  m.partial_probability = 1.0;
  const Hall hall;
  const TextReaderSim sim(hall.level, hall.level.floor_plan.grid, m);
  int prefixes = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const std::string in = "Meeting room";
    const std::string out = sim.garble(in, rng);
    ASSERT_GE(out.size(), in.size() - in.size() / 2);
    ASSERT_LT(out.size(), in.size());
    const bool prefix = in.starts_with(out);
    EXPECT_TRUE(prefix || in.ends_with(out)) << out;
    prefixes += prefix ? 1 : 0;
  }
  EXPECT_GT(prefixes, 60);  // both ends lose characters
  EXPECT_LT(prefixes, 140);
}

TEST(TextReaderSim, ReadsOnlyWhatIsInViewInRangeAndInSight) {
  const Hall hall;
  const TextReaderSim sim(hall.level, hall.level.floor_plan.grid, certain());
  Rng rng(3);
  // 2 m in front of the sign, looking at it: one read, its box around the image centre.
  const auto ahead = sim.read(hall.view, {2.1, 3.0, std::numbers::pi}, rng);
  ASSERT_EQ(ahead.size(), 1U);
  EXPECT_EQ(ahead[0].text, "Office 101");
  ASSERT_TRUE(ahead[0].bbox_px.has_value());
  EXPECT_NEAR(*ahead[0].bearing(hall.info), 0.0, 0.05);
  // Looking away; too far (5 m).
  EXPECT_TRUE(sim.read(hall.view, {2.1, 3.0, 0.0}, rng).empty());
  EXPECT_TRUE(sim.read(hall.view, {5.1, 3.0, std::numbers::pi}, rng).empty());
  // 75 degrees off the sign's normal: too oblique.
  EXPECT_TRUE(sim.read(hall.view, {0.6, 4.9, -1.8}, rng).empty());
  // A pillar (x 2.0-2.2 m, y 1.0-1.4 m) between the reader and a second sign at (0.1, 1.2).
  Level pillared = hall.level;
  OccupancyGrid& g = pillared.floor_plan.grid;
  for (int c = 20; c < 22; ++c)
    for (int r = 46; r < 50; ++r) g.set_value(c, r, 100);
  pillared.signs[0] = {1, -1, "Office 101", {0.1, 1.2}, 0.0};
  const TextReaderSim hidden(pillared, g, certain());
  EXPECT_TRUE(hidden.read(hall.view, {3.5, 1.2, std::numbers::pi}, rng).empty());
  EXPECT_EQ(hidden.read(hall.view, {3.5, 2.0, std::numbers::pi}, rng).size(), 1U);  // past its edge
}

TEST(TextReaderSim, TextOnNoSignComesAtItsRateAndMatchesNoSign) {
  TextReaderModel m = certain();
  m.spurious_per_image = 0.5;
  const Hall hall;
  const TextReaderSim sim(hall.level, hall.level.floor_plan.grid, m);
  Rng rng(11);
  size_t stray = 0;
  const int images = 4000;
  for (int i = 0; i < images; ++i) {
    for (const TextRead& r : sim.read(hall.view, {5.0, 3.0, 0.0}, rng)) {  // the sign is behind the camera
      ++stray;
      EXPECT_TRUE(paper_text_matches(r.text, {"Office 101"}).empty()) << r.text;
      EXPECT_LT(r.confidence, 1.0);
    }
  }
  EXPECT_NEAR(static_cast<double>(stray) / images, 0.5, 0.05);
}

TEST(TextReaderSim, SameSeedSameReads) {
  TextReaderModel m;  // the defaults: misses, partial reads, confusions, stray text
  const Hall hall;
  const TextReaderSim sim(hall.level, hall.level.floor_plan.grid, m);
  std::vector<TextRead> a;
  std::vector<TextRead> b;
  Rng ra(5);
  Rng rb(5);
  for (int i = 0; i < 300; ++i) {
    for (TextRead& r : sim.read(hall.view, {2.1, 3.0, std::numbers::pi}, ra)) a.push_back(std::move(r));
    for (TextRead& r : sim.read(hall.view, {2.1, 3.0, std::numbers::pi}, rb)) b.push_back(std::move(r));
  }
  EXPECT_EQ(a, b);
  // About read_probability (halved towards 4 m: 0.6 x 0.75 at 2 m) of the images read the sign.
  const auto signs = std::count_if(a.begin(), a.end(), [](const TextRead& r) { return fold_text(r.text).size() > 4; });
  EXPECT_GT(signs, 100);
  EXPECT_LT(signs, 170);
}

}  // namespace
}  // namespace floorcue::sim
