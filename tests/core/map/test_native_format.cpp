#include "core/map/native_format.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/common/error.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::TempDir;
using test::write_text;

// A hand-written map in canonical form: saving it after loading must give these bytes.
constexpr const char* kCanonical = R"({
  "format": "floorcue-semantic-map",
  "version": 2,
  "name": "tiny",
  "metadata": {
    "author": "test",
    "tags": ["a", "b"]
  },
  "classes": [
    {
      "name": "door",
      "color": "#d62728",
      "confidence_threshold": 0.6,
      "dynamic": false,
      "lidar_obstacle": false
    },
    {
      "name": "person",
      "color": "#98df8a",
      "dynamic": true,
      "lidar_obstacle": true
    }
  ],
  "categories": ["office", "corridor"],
  "levels": [
    {
      "id": "0",
      "name": "ground",
      "floor_plan": {
        "image": "plan.png",
        "resolution": 0.5,
        "origin": [-1.25, 2.0, 0.0],
        "negate": false,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
        "mode": "trinary"
      },
      "rooms": [
        {
          "id": 1,
          "name": "Office 1",
          "category": "office",
          "region": [
            [-1.25, 2.0],
            [0.75, 2.0],
            [0.75, 3.5],
            [-1.25, 3.5]
          ]
        }
      ],
      "objects": [
        {
          "id": 3,
          "class": "door",
          "rect": [0.5, 2.0, 0.75, 2.5]
        },
        {
          "id": 7,
          "class": "person",
          "rect": [-0.5, 2.5, -0.25, 2.75]
        }
      ],
      "signs": [
        {
          "id": 2,
          "room": 1,
          "position": [0.75, 2.75],
          "facing": 0.0
        },
        {
          "id": 5,
          "text": "Exit",
          "position": [-1.25, 3.0],
          "facing": -1.570796
        }
      ]
    }
  ]
}
)";

// kCanonical as version 1 wrote it: no signs.
std::string version_one() {
  std::string s = kCanonical;
  s.replace(s.find("\"version\": 2"), 12, "\"version\": 1");
  const size_t from = s.find(",\n      \"signs\"");
  const size_t to = s.find("\n    }\n  ]\n}");
  s.erase(from, to - from);
  return s;
}

void write_plan(const std::filesystem::path& p) {
  cv::Mat img(3, 4, CV_8UC1, cv::Scalar(254));
  img.at<uint8_t>(0, 0) = 0;
  cv::imwrite(p.string(), img);
}

TEST(NativeFormat, LoadsEveryField) {
  TempDir dir;
  write_plan(dir / "plan.png");
  write_text(dir / "m.floorcue.json", kCanonical);
  const SemanticMap m = load_semantic_map(dir / "m.floorcue.json");
  EXPECT_EQ(m.name, "tiny");
  ASSERT_EQ(m.classes.size(), 2u);
  EXPECT_EQ(m.classes[0].color, (Rgb{0xd6, 0x27, 0x28}));
  EXPECT_DOUBLE_EQ(*m.classes[0].confidence_threshold, 0.6);
  EXPECT_FALSE(m.classes[1].confidence_threshold.has_value());
  EXPECT_TRUE(m.classes[1].dynamic);
  EXPECT_FALSE(m.classes[0].lidar_obstacle);
  EXPECT_TRUE(m.classes[1].lidar_obstacle);
  ASSERT_EQ(m.levels.size(), 1u);
  const Level& l = m.levels[0];
  EXPECT_EQ(l.floor_plan.grid.width_px(), 4);
  EXPECT_EQ(l.floor_plan.grid.value(0, 0), 100);
  EXPECT_DOUBLE_EQ(l.floor_plan.grid.origin_m().x(), -1.25);
  ASSERT_EQ(l.rooms.size(), 1u);
  EXPECT_EQ(l.rooms[0].region.size(), 4u);
  EXPECT_EQ(l.rooms[0].category, "office");
  ASSERT_EQ(l.objects.size(), 2u);
  EXPECT_EQ(l.objects[1].rect, (Rect{-0.5, 2.5, -0.25, 2.75}));
  EXPECT_EQ(m.metadata["author"], "test");
  ASSERT_EQ(l.signs.size(), 2u);
  EXPECT_EQ(l.signs[0].room_id, 1);
  EXPECT_EQ(l.signs[0].text, "");
  EXPECT_EQ(l.sign_text(l.signs[0]), "Office 1");  // a sign without text shows its room's name
  EXPECT_EQ(l.signs[1].room_id, -1);
  EXPECT_EQ(l.sign_text(l.signs[1]), "Exit");
  EXPECT_EQ(l.signs[1].position, Point2(-1.25, 3.0));
  EXPECT_DOUBLE_EQ(l.signs[1].facing_rad, -1.570796);
}

TEST(NativeFormat, VersionOneMapsLoadWithoutSignsAndSaveAsVersionTwo) {
  const std::string old = version_one();
  ASSERT_EQ(old.find("signs"), std::string::npos) << old;
  SemanticMap m = parse_semantic_map(old, "old.floorcue.json", {.load_images = false});
  EXPECT_TRUE(m.levels[0].signs.empty());
  EXPECT_EQ(m.levels[0].objects.size(), 2u);  // nothing else is lost
  const std::string saved = to_canonical_text(m);
  EXPECT_NE(saved.find("\"version\": 2"), std::string::npos);
  EXPECT_NE(saved.find("\"signs\": []"), std::string::npos) << saved;
  // Adding kCanonical's signs to the migrated map gives kCanonical.
  m.levels[0].signs = parse_semantic_map(kCanonical, "new.floorcue.json", {.load_images = false}).levels[0].signs;
  m.metadata = parse_semantic_map(kCanonical, "new.floorcue.json", {.load_images = false}).metadata;
  EXPECT_EQ(to_canonical_text(m), kCanonical);
}

TEST(NativeFormat, LidarObstacleDefaultsToThePapersChoiceWhenAbsent) {
  // A file written before the flag existed: storage is an obstacle (the paper's code paints
  // it), every other class not; saving writes the flag for every class.
  std::string text = kCanonical;
  for (const char* flag : {",\n      \"lidar_obstacle\": false", ",\n      \"lidar_obstacle\": true"}) {
    const size_t at = text.find(flag);
    ASSERT_NE(at, std::string::npos);
    text.erase(at, std::string(flag).size());
  }
  const size_t door = text.find("\"name\": \"door\"");
  text.replace(door, 14, "\"name\": \"storage\"");
  SemanticMap m = parse_semantic_map(text, "old.floorcue.json", {.load_images = false});
  EXPECT_TRUE(m.find_class("storage")->lidar_obstacle);
  EXPECT_FALSE(m.find_class("person")->lidar_obstacle);
  m.find_class("storage")->lidar_obstacle = false;
  m.find_class("person")->lidar_obstacle = true;
  const SemanticMap back =
      parse_semantic_map(to_canonical_text(m), "new.floorcue.json", {.load_images = false});
  EXPECT_FALSE(back.find_class("storage")->lidar_obstacle);
  EXPECT_TRUE(back.find_class("person")->lidar_obstacle);
}

TEST(NativeFormat, CanonicalFileRoundTripsByteForByte) {
  TempDir dir;
  write_plan(dir / "plan.png");
  write_text(dir / "m.floorcue.json", kCanonical);
  SemanticMap m = load_semantic_map(dir / "m.floorcue.json");
  EXPECT_EQ(to_canonical_text(m), kCanonical);
  save_semantic_map(m, dir / "copy.floorcue.json");
  EXPECT_EQ(test::read_text(dir / "copy.floorcue.json"), kCanonical);
}

TEST(NativeFormat, SavingSortsByIdAndRoundsToMicrometres) {
  // Objects out of id order and coordinates with more decimals than the canonical form keeps.
  SemanticMap m = parse_semantic_map(kCanonical, "m.floorcue.json", {.load_images = false});
  std::swap(m.levels[0].objects[0], m.levels[0].objects[1]);
  m.levels[0].objects[0].rect.x_min_m = -0.500000449;  // rounds to -0.5
  m.levels[0].objects[1].rect.x_max_m = 0.7500006;     // rounds to 0.750001
  const std::string out = to_canonical_text(m);
  EXPECT_LT(out.find("\"id\": 3"), out.find("\"id\": 7"));
  EXPECT_NE(out.find("\"rect\": [-0.5, 2.5, -0.25, 2.75]"), std::string::npos) << out;
  EXPECT_NE(out.find("\"rect\": [0.5, 2.0, 0.750001, 2.5]"), std::string::npos) << out;
}

// Random maps: to_canonical_text(parse(to_canonical_text(m))) == to_canonical_text(m).
TEST(NativeFormat, RandomMapsRoundTrip) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::uniform_int_distribution<int> count(0, 6);
  for (int trial = 0; trial < 50; ++trial) {
    SemanticMap m;
    m.classes = default_classes();
    m.categories = default_categories();
    m.metadata["trial"] = trial;
    Level level;
    level.id = "L" + std::to_string(trial);
    level.floor_plan.image = "plan.png";
    level.floor_plan.params.origin_x_m = coord(rng);
    for (int r = count(rng); r > 0; --r) {
      Room room{r * 3, "room " + std::to_string(r), m.categories[static_cast<size_t>(r) % 4], {}};
      for (int v = 0; v < 5; ++v) room.region.emplace_back(coord(rng), coord(rng));
      level.rooms.push_back(room);
    }
    for (int o = count(rng); o > 0; --o) {
      level.objects.push_back({100 - o,
                               m.classes[static_cast<size_t>(o)].name,
                               {coord(rng), coord(rng), coord(rng), coord(rng)}});
    }
    for (int k = count(rng); k > 0; --k) {
      level.signs.push_back({50 - k, k % 2 == 0 ? k * 3 : -1, k % 3 == 0 ? "" : "sign " + std::to_string(k),
                             {coord(rng), coord(rng)}, coord(rng) / 10.0});
    }
    m.levels.push_back(level);
    const std::string once = to_canonical_text(m);
    const SemanticMap back = parse_semantic_map(once, "random.floorcue.json", {.load_images = false});
    ASSERT_EQ(to_canonical_text(back), once) << "trial " << trial;
    // Values survive to 6 decimals.
    for (size_t i = 0; i < back.levels[0].objects.size(); ++i) {
      EXPECT_NEAR(back.levels[0].objects[i].rect.x_min_m,
                  std::find_if(level.objects.begin(), level.objects.end(),
                               [&](const Object& o) { return o.id == back.levels[0].objects[i].id; })
                      ->rect.x_min_m,
                  5e-7);
    }
  }
}

struct BadMap {
  const char* name;
  std::string text;
  std::string expected;  // substring of what()
};

std::string with(const std::string& from, const std::string& to) {
  std::string s = kCanonical;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

class NativeFormatBadInput : public ::testing::TestWithParam<BadMap> {};

TEST_P(NativeFormatBadInput, GivesAClearErrorNamingThePlace) {
  TempDir dir;
  write_plan(dir / "plan.png");
  write_text(dir / "bad.floorcue.json", GetParam().text);
  try {
    (void)load_semantic_map(dir / "bad.floorcue.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.floorcue.json"), std::string::npos) << what;
    EXPECT_NE(what.find(GetParam().expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NativeFormatBadInput,
    ::testing::Values(
        BadMap{"Truncated", std::string(kCanonical).substr(0, 300), "invalid JSON"},
        BadMap{"TruncatedNamesLine", std::string(kCanonical).substr(0, 300), ":16:"},
        BadMap{"Empty", "", "invalid JSON"}, BadMap{"NotAnObject", "[1, 2]", "/"},
        BadMap{"WrongTypeNamesPointer", with("\"id\": 3,", "\"id\": \"three\","), "/levels/0/objects/0/id"},
        BadMap{"WrongTypeNamesLine", with("\"id\": 3,", "\"id\": \"three\","), ":53"},
        BadMap{"MissingRect", with("\"rect\": [0.5, 2.0, 0.75, 2.5]", "\"rectangle\": [0.5, 2.0, 0.75, 2.5]"),
               "/levels/0/objects/0"},
        BadMap{"ShortRect", with("[0.5, 2.0, 0.75, 2.5]", "[0.5, 2.0, 0.75]"), "/levels/0/objects/0/rect"},
        BadMap{"BadColour", with("#d62728", "red"), "/classes/0/color"},
        BadMap{"NegativeResolution", with("\"resolution\": 0.5", "\"resolution\": -0.5"),
               "/levels/0/floor_plan/resolution"},
        BadMap{"RotatedOrigin", with("[-1.25, 2.0, 0.0]", "[-1.25, 2.0, 0.3]"), "yaw"},
        BadMap{"MissingImage", with("\"plan.png\"", "\"missing.png\""), "floor plan image not found"},
        BadMap{"MissingImagePointer", with("\"plan.png\"", "\"missing.png\""), "/levels/0/floor_plan/image"},
        BadMap{"WrongFormat", with("floorcue-semantic-map", "something-else"), "/format"},
        BadMap{"NewerVersion", with("\"version\": 2", "\"version\": 7"), "newer than this floorcue reads"},
        BadMap{"SignWithoutFacing", with("\"facing\": 0.0", "\"facin\": 0.0"), "/levels/0/signs/0"},
        BadMap{"SignEmptyText", with("\"text\": \"Exit\"", "\"text\": \"\""), "/levels/0/signs/1/text"},
        BadMap{"DuplicateKey", with("\"name\": \"tiny\",", "\"name\": \"tiny\",\n  \"name\": \"again\","),
               "duplicate key \"name\""},
        BadMap{"NoLevels", with("\"levels\": [", "\"levels\": [], \"x\": ["), "/"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace floorcue
