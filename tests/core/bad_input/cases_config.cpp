// JSON configuration files: localizer, lint, room classifier, sensor rig, CAD block classes.
#include "core/cad/cad_blocks.hpp"
#include "core/lint/lint_config.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/localization/room_classifier.hpp"
#include "core/sim/sensor_rig.hpp"
#include "tests/core/bad_input/bad_input_cases.hpp"

namespace floorcue::test {

namespace fs = std::filesystem;

namespace {

const BadInputReader kLocalizer{"Localizer config",
                                "load_localizer_config(path) (core/localization/localizer_config.hpp)",
                                [](const fs::path& p) { (void)load_localizer_config(p); }};
const BadInputReader kLint{"Lint config", "load_lint_config(path) (core/lint/lint_config.hpp)",
                           [](const fs::path& p) { (void)load_lint_config(p.string()); }};
const BadInputReader kClassifier{"Room classifier",
                                 "load_room_classifier(path) (core/localization/room_classifier.hpp)",
                                 [](const fs::path& p) { (void)load_room_classifier(p); }};
const BadInputReader kRig{"Sensor rig", "sim::load_sensor_rig(path) (core/sim/sensor_rig.hpp)",
                          [](const fs::path& p) { (void)sim::load_sensor_rig(p); }};
const BadInputReader kBlocks{"CAD block classes", "load_block_classes(path) (core/cad/cad_blocks.hpp)",
                             [](const fs::path& p) { (void)load_block_classes(p); }};

constexpr const char* kLocalizerJson = R"({
  "method": "hsmcl",
  "particles": 1000,
  "seed": 7,
  "threads": 2,
  "motion": {"model": "omni", "sigma_odom": [0.1, 0.1, 0.05]},
  "lidar": {"sigma_obs_m": 0.5, "max_beams": 60},
  "semantic": {"visibility_bins": 36}
}
)";

constexpr const char* kLintJson = R"({
  "format": "floorcue-lint-config",
  "version": 1,
  "rules": {"FC102": "error"},
  "robot_width_m": 0.5,
  "straddling_classes": ["door"]
}
)";

constexpr const char* kClassifierJson = R"({
  "format": "floorcue-rooms-knn",
  "version": 1,
  "k": 3,
  "classes": ["door", "sink"],
  "categories": ["office", "kitchen"],
  "samples": [
    {"category": "office", "counts": [1, 0]},
    {"category": "kitchen", "counts": [0, 2]}
  ]
}
)";

constexpr const char* kRigJson = R"({
  "format": "floorcue-sensor-rig",
  "version": 1,
  "radius_m": 0.3,
  "rates_hz": {"odometry": 20, "lidar": 10, "camera": 3.5},
  "lidars": [
    {"id": "front", "pose": [0.25, 0.0, 0.0], "angle_min": -2.2, "angle_max": 2.2, "count": 100, "range_min": 0.1, "range_max": 30.0}
  ],
  "cameras": [
    {"id": "cam0", "width": 640, "height": 480, "fx": 600, "fy": 600, "cx": 320, "cy": 240, "pose": [0.0, 0.0, 0.0]}
  ]
}
)";

constexpr const char* kBlocksJson = R"({"SINK*": "sink", "WB*": "whiteboard"}
)";

// `base` with the first `from` replaced by `to`, written to dir/name.
std::function<fs::path(const fs::path&)> json_with(const char* base, std::string name, std::string from,
                                                   std::string to) {
  return [=](const fs::path& dir) {
    write_file(dir / name, from.empty() ? std::string(base) : replace_once(base, from, to));
    return dir / name;
  };
}

std::function<fs::path(const fs::path&)> text_file(std::string name, std::string text) {
  return [=](const fs::path& dir) {
    write_file(dir / name, text);
    return dir / name;
  };
}

std::function<fs::path(const fs::path&)> missing(std::string name) {
  return [=](const fs::path& dir) { return dir / name; };
}

std::function<fs::path(const fs::path&)> truncated(const char* base, std::string name) {
  return [=](const fs::path& dir) {
    const std::string text = base;
    write_file(dir / name, text.substr(0, text.size() / 2));
    return dir / name;
  };
}

std::string nested(int depth) {
  return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']');
}

}  // namespace

void add_config_cases(std::vector<BadInputCase>& out) {
  const auto add = [&out](const BadInputReader& r, std::string what, auto make, std::string expected) {
    out.push_back({&r, std::move(what), std::move(make), std::move(expected)});
  };
  const std::string loc = "localizer.json";
  const auto lw = [&](std::string from, std::string to) { return json_with(kLocalizerJson, loc, from, to); };
  add(kLocalizer, "missing file", missing(loc),
      "<tmp>/localizer.json: cannot open file: No such file or directory");
  add(kLocalizer, "empty file", text_file(loc, ""),
      "<tmp>/localizer.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; "
      "expected '[', '{', or a literal");
  add(kLocalizer, "truncated", truncated(kLocalizerJson, loc),
      "<tmp>/localizer.json:6:41: invalid JSON: syntax error while parsing object key - invalid string: "
      "missing closing quote; last read: '\"sigma_odo'; expected string literal");
  add(kLocalizer, "duplicate key", lw("\"seed\": 7,", "\"seed\": 7,\n  \"seed\": 8,"),
      "<tmp>/localizer.json:5: /seed: duplicate key \"seed\" (a key may appear only once in an object)");
  add(kLocalizer, "unknown method", lw("\"hsmcl\"", "\"ekf\""),
      "<tmp>/localizer.json:2: /method: expected one of \"mcl\", \"hmcl\", \"smcl\", \"hsmcl\", \"tmcl\", \"amcl\" (got "
      "string \"ekf\")");
  add(kLocalizer, "wrong type: particles is a string", lw("1000", "\"1000\""),
      "<tmp>/localizer.json:3: /particles: expected an integer (got string \"1000\")");
  add(kLocalizer, "negative particles", lw("1000", "-1000"),
      "<tmp>/localizer.json:3: /particles: expected a number greater than or equal to 1 (got number -1000)");
  add(kLocalizer, "seed 2^64", lw("\"seed\": 7", "\"seed\": 18446744073709551616"),
      "<tmp>/localizer.json:4: /seed: expected an integer (got number 1.8446744073709552e+19)");
  add(kLocalizer, "huge number 1e400", lw("\"sigma_obs_m\": 0.5", "\"sigma_obs_m\": 1e400"),
      "<tmp>/localizer.json:7:28: invalid JSON: number 1e400 is out of range (a double holds at most about "
      "1.8e308)");
  add(kLocalizer, "NaN (not JSON)", lw("\"sigma_obs_m\": 0.5", "\"sigma_obs_m\": NaN"),
      "<tmp>/localizer.json:7:28: invalid JSON: syntax error while parsing value - invalid literal; last "
      "read: '\"sigma_obs_m\": N'");
  add(kLocalizer, "sigma_odom with 2 numbers", lw("[0.1, 0.1, 0.05]", "[0.1, 0.1]"),
      "<tmp>/localizer.json:6: /motion/sigma_odom: Array should contain no fewer than 3 elements. (got array "
      "[0.1,0.1])");
  add(kLocalizer, "unknown key (typo)", lw("\"threads\"", "\"thread\""),
      "<tmp>/localizer.json:5: /thread: unknown key \"thread\" (got number 2)");
  add(kLocalizer, "non-UTF-8 byte in a string", lw("\"omni\"", "\"omn\xe9\""),
      "<tmp>/localizer.json:6:28: invalid JSON: syntax error while parsing value - invalid string: "
      "ill-formed UTF-8 byte; last read: '\"omn\xe9\"'");
  add(kLocalizer, "deeply nested (100000 levels)", text_file(loc, "{\"x\": " + nested(100000) + "}"),
      "<tmp>/localizer.json:1:262: JSON nested deeper than 256 levels");

  const std::string lint = "lint.json";
  const auto nw = [&](std::string from, std::string to) { return json_with(kLintJson, lint, from, to); };
  add(kLint, "missing file", missing(lint), "<tmp>/lint.json: cannot open file: No such file or directory");
  add(kLint, "empty file", text_file(lint, ""),
      "<tmp>/lint.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; "
      "expected '[', '{', or a literal");
  add(kLint, "truncated", truncated(kLintJson, lint),
      "<tmp>/lint.json:4:19: invalid JSON: syntax error while parsing object key - invalid string: missing "
      "closing quote; last read: '\"FC102'; expected string literal");
  add(kLint, "duplicate rule", nw("{\"FC102\": \"error\"}", "{\"FC102\": \"error\", \"FC102\": \"off\"}"),
      "<tmp>/lint.json:4: /rules/FC102: duplicate key \"FC102\" (a key may appear only once in an object)");
  add(kLint, "unknown rule id", nw("FC102", "FC999"),
      "<tmp>/lint.json:4: /rules/FC999: unknown lint rule \"FC999\" (floorcue lint --list-rules shows them)");
  add(kLint, "unknown level", nw("\"error\"}", "\"fatal\"}"),
      "<tmp>/lint.json:4: /rules/FC102: expected one of \"off\", \"info\", \"warning\", \"error\" (got "
      "string \"fatal\")");
  add(kLint, "wrong format", nw("floorcue-lint-config", "eslint"),
      "<tmp>/lint.json:2: /format: expected \"floorcue-lint-config\" (got string \"eslint\")");
  add(kLint, "wrong type: robot_width_m is a string", nw("0.5", "\"50 cm\""),
      "<tmp>/lint.json:5: /robot_width_m: expected a number (got string \"50 cm\")");
  add(kLint, "negative robot width", nw("0.5", "-0.5"),
      "<tmp>/lint.json:5: /robot_width_m: expected a number greater than 0 (got number -0.5)");
  add(kLint, "huge number 1e400", nw("0.5", "1e400"),
      "<tmp>/lint.json:5:20: invalid JSON: number 1e400 is out of range (a double holds at most about "
      "1.8e308)");
  add(kLint, "version 2^64", nw("\"version\": 1", "\"version\": 18446744073709551616"),
      "<tmp>/lint.json:3: /version: expected 1 (got number 1.8446744073709552e+19)");
  add(kLint, "non-UTF-8 class name",
      nw("[\"door\"]",
         "[\"d\xf0\x28"
         "oor\"]"),
      "<tmp>/lint.json:6:29: invalid JSON: syntax error while parsing value - invalid string: ill-formed "
      "UTF-8 byte; last read: '\"d\xf0('");
  add(kLint, "a JSON array", text_file(lint, "[]\n"),
      "<tmp>/lint.json:1: /: expected an object (got array [])");

  const std::string knn = "office.rooms.knn.json";
  const auto cw = [&](std::string from, std::string to) { return json_with(kClassifierJson, knn, from, to); };
  add(kClassifier, "missing file", missing(knn),
      "<tmp>/office.rooms.knn.json: cannot open file: No such file or directory");
  add(kClassifier, "empty file", text_file(knn, ""),
      "<tmp>/office.rooms.knn.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of "
      "input; expected '[', '{', or a literal");
  add(kClassifier, "truncated", truncated(kClassifierJson, knn),
      "<tmp>/office.rooms.knn.json:6:30: invalid JSON: syntax error while parsing value - invalid string: "
      "missing closing quote; last read: '\"k'");
  add(kClassifier, "duplicate key", cw("\"k\": 3,", "\"k\": 3,\n  \"k\": 4,"),
      "<tmp>/office.rooms.knn.json:5: /k: duplicate key \"k\" (a key may appear only once in an object)");
  add(kClassifier, "k is zero", cw("\"k\": 3", "\"k\": 0"),
      "<tmp>/office.rooms.knn.json:4: /k: expected a number greater than or equal to 1 (got number 0)");
  add(kClassifier, "k is 2^64", cw("\"k\": 3", "\"k\": 18446744073709551616"),
      "<tmp>/office.rooms.knn.json:4: /k: expected an integer (got number 1.8446744073709552e+19)");
  add(kClassifier, "counts of the wrong length", cw("[0, 2]", "[0, 2, 5]"),
      "<tmp>/office.rooms.knn.json:9: /samples/1/counts: \"counts\" must have one entry per class (2)");
  add(kClassifier, "unknown category", cw("\"category\": \"kitchen\"", "\"category\": \"lab\""),
      "<tmp>/office.rooms.knn.json:9: /samples/1/category: category \"lab\" is not in \"categories\"");
  add(kClassifier, "negative count", cw("[0, 2]", "[0, -2]"),
      "<tmp>/office.rooms.knn.json:9: /samples/1/counts/1: expected a number greater than or equal to 0 (got "
      "number -2)");
  add(kClassifier, "huge count 1e400", cw("[0, 2]", "[0, 1e400]"),
      "<tmp>/office.rooms.knn.json:9:43: invalid JSON: number 1e400 is out of range (a double holds at most "
      "about 1.8e308)");
  add(kClassifier, "count 1e39 (beyond float)", cw("[0, 2]", "[0, 1e39]"),
      "<tmp>/office.rooms.knn.json:9: /samples/1/counts/1: count 1e+39 is beyond the range of a float "
      "(3.4e38)");
  add(kClassifier, "wrong type: samples is an object", cw("\"samples\": [", "\"samples\": {\"a\": ["),
      "<tmp>/office.rooms.knn.json:12:1: invalid JSON: syntax error while parsing object - unexpected end of "
      "input; expected '}'");
  add(kClassifier, "newer version", cw("\"version\": 1", "\"version\": 2"),
      "<tmp>/office.rooms.knn.json:3: /version: expected 1 (got number 2)");
  add(kClassifier, "non-UTF-8 class name", cw("\"sink\"", "\"s\xffnk\""),
      "<tmp>/office.rooms.knn.json:5:25: invalid JSON: syntax error while parsing value - invalid string: "
      "ill-formed UTF-8 byte; last read: '\"s\xff'");

  const std::string rig = "rig.json";
  const auto rw = [&](std::string from, std::string to) { return json_with(kRigJson, rig, from, to); };
  add(kRig, "missing file", missing(rig), "<tmp>/rig.json: cannot read the sensor rig");
  add(kRig, "empty file", text_file(rig, ""),
      "<tmp>/rig.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; "
      "expected '[', '{', or a literal");
  add(kRig, "truncated", truncated(kRigJson, rig),
      "<tmp>/rig.json:7:66: invalid JSON: syntax error while parsing object key - unexpected end of input; "
      "expected string literal");
  add(kRig, "duplicate key", rw("\"radius_m\": 0.3,", "\"radius_m\": 0.3,\n  \"radius_m\": 0.4,"),
      "<tmp>/rig.json:5: /radius_m: duplicate key \"radius_m\" (a key may appear only once in an object)");
  add(kRig, "duplicate sensor id", rw("\"id\": \"cam0\"", "\"id\": \"front\""),
      "<tmp>/rig.json:10: /cameras/0/id: sensor id \"front\" is used twice");
  add(kRig, "negative lidar count", rw("\"count\": 100", "\"count\": -100"),
      "<tmp>/rig.json:7: /lidars/0/count: expected a number greater than or equal to 1 (got number -100)");
  add(kRig, "lidar count 2^64", rw("\"count\": 100", "\"count\": 18446744073709551616"),
      "<tmp>/rig.json:7: /lidars/0/count: expected a number less than or equal to 100000000 (got number "
      "1.8446744073709552e+19)");
  add(kRig, "camera width 2^31", rw("\"width\": 640", "\"width\": 2147483648"),
      "<tmp>/rig.json:10: /cameras/0/width: expected a number less than or equal to 100000000 (got number "
      "2147483648)");
  add(kRig, "zero rate", rw("\"lidar\": 10", "\"lidar\": 0"),
      "<tmp>/rig.json:5: /rates_hz/lidar: expected a number greater than 0 (got number 0)");
  add(kRig, "huge number 1e400", rw("\"radius_m\": 0.3", "\"radius_m\": 1e400"),
      "<tmp>/rig.json:4:15: invalid JSON: number 1e400 is out of range (a double holds at most about "
      "1.8e308)");
  add(kRig, "range_max below range_min", rw("\"range_max\": 30.0", "\"range_max\": 0.05"),
      "<tmp>/rig.json:7: /lidars/0/range_max: expected range_max > range_min");
  add(kRig, "wrong type: pose is a string", rw("[0.25, 0.0, 0.0]", "\"front\""),
      "<tmp>/rig.json:7: /lidars/0/pose: expected an array (got string \"front\")");
  add(kRig, "missing lidars", rw("\"lidars\"", "\"lidar\""),
      "<tmp>/rig.json:6: /lidar: unknown key \"lidar\" (got array "
      "[{\"angle_max\":2.2,\"angle_min\":-2.2,\"c...)");
  add(kRig, "non-UTF-8 id",
      rw("\"front\"",
         "\"fr\x80"
         "nt\""),
      "<tmp>/rig.json:7:15: invalid JSON: syntax error while parsing value - invalid string: ill-formed "
      "UTF-8 byte; last read: '\"fr\x80'");

  const std::string blocks = "fixtures.json";
  const auto bw = [&](std::string from, std::string to) { return json_with(kBlocksJson, blocks, from, to); };
  add(kBlocks, "missing file", missing(blocks),
      "<tmp>/fixtures.json: cannot open file: No such file or directory");
  add(kBlocks, "empty file", text_file(blocks, ""),
      "<tmp>/fixtures.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; "
      "expected '[', '{', or a literal");
  add(kBlocks, "truncated", truncated(kBlocksJson, blocks),
      "<tmp>/fixtures.json:1:20: invalid JSON: syntax error while parsing object key - invalid string: "
      "missing closing quote; last read: '\"'; expected string literal");
  add(kBlocks, "duplicate pattern", bw("\"WB*\"", "\"SINK*\""),
      "<tmp>/fixtures.json:1: /SINK*: duplicate key \"SINK*\" (a key may appear only once in an object)");
  add(kBlocks, "a JSON array", text_file(blocks, "[\"SINK*\", \"sink\"]\n"),
      "<tmp>/fixtures.json:1: expected a JSON object of block-name patterns to class names, e.g. {\"SINK*\": "
      "\"sink\"}");
  add(kBlocks, "class is a number", bw("\"sink\"", "7"),
      "<tmp>/fixtures.json:1: /SINK*: expected a class name (a non-empty string) for block pattern 'SINK*', "
      "got 7");
  add(kBlocks, "empty class", bw("\"sink\"", "\"\""),
      "<tmp>/fixtures.json:1: /SINK*: expected a class name (a non-empty string) for block pattern 'SINK*', "
      "got \"\"");
  add(kBlocks, "empty pattern", bw("\"WB*\"", "\"\""), "<tmp>/fixtures.json:1: /: empty block-name pattern");
  add(kBlocks, "class is null", bw("\"sink\"", "null"),
      "<tmp>/fixtures.json:1: /SINK*: expected a class name (a non-empty string) for block pattern 'SINK*', "
      "got null");
  add(kBlocks, "non-UTF-8 pattern",
      bw("\"WB*\"",
         "\"W\xc0\xaf"
         "B*\""),
      "<tmp>/fixtures.json:1:21: invalid JSON: syntax error while parsing object key - invalid string: "
      "ill-formed UTF-8 byte; last read: '\"W\xc0'; expected string literal");
  add(kBlocks, "huge number 1e400 as class", bw("\"sink\"", "1e400"),
      "<tmp>/fixtures.json:1:11: invalid JSON: number 1e400 is out of range (a double holds at most about "
      "1.8e308)");
}

}  // namespace floorcue::test
