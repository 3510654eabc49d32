#include "core/localization/room_classifier.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/localization/room_inference.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

RoomClassifier small() {
  RoomClassifier c;
  c.k = 3;
  c.classes = {"sink", "desk", "door"};
  c.categories = {"kitchen", "office", "corridor"};
  c.samples = {{0, {2, 0, 0}}, {0, {1, 0, 1}}, {1, {0, 2, 0}}, {1, {0, 1, 1}}, {2, {0, 0, 2}}};
  return c;
}

TEST(RoomClassifier, VotesOfTheKNearestSamples) {
  const RoomClassifier c = small();
  // (1, 1, 0): distances^2 2, 2, 2, 2, 6; ties by sample order: samples 0, 1, 2 vote.
  EXPECT_EQ(c.probabilities({1, 1, 0}), (std::vector<double>{2.0 / 3, 1.0 / 3, 0.0}));
  // (0, 0, 3): nearest 4 (d^2 1), 3 (5), 1 (5) -> corridor, office, kitchen.
  EXPECT_EQ(c.probabilities({0, 0, 3}), (std::vector<double>{1.0 / 3, 1.0 / 3, 1.0 / 3}));
  // Features from another class order; unknown classes dropped.
  EXPECT_EQ(c.features({"door", "plant", "sink"}, {5, 7, 1}), (std::vector<float>{1, 0, 5}));
}

TEST(RoomClassifier, JsonRoundTrip) {
  test::TempDir tmp;
  save_room_classifier(small(), tmp / "rooms.knn.json");
  EXPECT_EQ(load_room_classifier(tmp / "rooms.knn.json"), small());
}

TEST(RoomClassifier, ErrorsNameTheField) {
  std::string text = R"({"format": "floorcue-rooms-knn", "version": 1, "k": 3, "classes": ["a", "b"],
  "categories": ["office"],
  "samples": [
    {"category": "office", "counts": [1, 2]},
    {"category": "office", "counts": [1]}
  ]})";
  try {
    (void)parse_room_classifier(text, "r.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("r.json:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/samples/1/counts"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_room_classifier(R"({"format": "floorcue-rooms-knn", "version": 1})", "r.json"), Error);
}

TEST(RoomInference, AveragesFramesAndIsUnsureBelowTheThreshold) {
  const RoomClassifier c = small();
  RoomInference kitchen(c, {"sink", "desk", "door"}, 0.5);
  EXPECT_FALSE(kitchen.add_frame({0, 0, 0}));  // an empty frame says nothing
  EXPECT_TRUE(kitchen.add_frame({2, 0, 0}));   // nearest: kitchen, kitchen, office
  EXPECT_TRUE(kitchen.add_frame({1, 1, 0}));   // 2/3 kitchen
  const auto d = kitchen.decide();
  EXPECT_EQ(d.category, "kitchen");
  EXPECT_EQ(d.frames, 2);
  EXPECT_NEAR(d.probability, 2.0 / 3, 1e-12);
  EXPECT_TRUE(d.confident);
  RoomInference unsure(c, {"sink", "desk", "door"}, 0.5);
  unsure.add_frame({0, 0, 3});  // 1/3 each
  EXPECT_FALSE(unsure.decide().confident);
  EXPECT_EQ(RoomInference(c, {}, 0.5).decide().category, "");
}

}  // namespace
}  // namespace floorcue
