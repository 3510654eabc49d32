// The native map (NAME.floorcue.json and its floor plan image) and map_server YAML + image.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/bad_input/bad_input_cases.hpp"

namespace floorcue::test {

namespace fs = std::filesystem;

namespace {

// CRC-32 of PNG chunks (ISO 3309, as zlib's crc32).
uint32_t png_crc(const std::string& bytes) {
  uint32_t crc = 0xffffffffu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

std::string big_endian_32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// A free 8 x 6 px floor plan with a wall row at the top.
void write_plan(const fs::path& path, int width = 8, int height = 6) {
  cv::Mat img(height, width, CV_8UC1, cv::Scalar(254));
  img.row(0).setTo(cv::Scalar(0));
  fs::create_directories(path.parent_path());
  cv::imwrite(path.string(), img);
}

constexpr const char* kMap = R"({
  "format": "floorcue-semantic-map",
  "version": 1,
  "name": "bad",
  "classes": [
    {"name": "door", "color": "#d62728", "confidence_threshold": 0.5, "dynamic": false, "lidar_obstacle": false}
  ],
  "categories": ["office"],
  "levels": [
    {
      "id": "0",
      "floor_plan": {
        "image": "plan.png",
        "resolution": 0.05,
        "origin": [0.0, 0.0, 0.0],
        "negate": false,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
        "mode": "trinary"
      },
      "rooms": [
        {"id": 1, "name": "Office", "category": "office", "region": [[0.0, 0.0], [0.4, 0.0], [0.4, 0.25]]}
      ],
      "objects": [
        {"id": 2, "class": "door", "rect": [0.1, 0.1, 0.2, 0.2]}
      ]
    }
  ]
}
)";

// The base map with `from` replaced by `to`, plus its floor plan.
std::function<fs::path(const fs::path&)> map_with(std::string from, std::string to) {
  return [from = std::move(from), to = std::move(to)](const fs::path& dir) {
    write_plan(dir / "plan.png");
    const fs::path path = dir / "bad.floorcue.json";
    write_file(path, from.empty() ? std::string(kMap) : replace_once(kMap, from, to));
    return path;
  };
}

std::function<fs::path(const fs::path&)> map_text(std::string text) {
  return [text = std::move(text)](const fs::path& dir) {
    write_plan(dir / "plan.png");
    const fs::path path = dir / "bad.floorcue.json";
    write_file(path, text);
    return path;
  };
}

const BadInputReader kNative{"Native map",
                             "load_semantic_map(path) (floorcue_core, core/map/native_format.hpp)",
                             [](const fs::path& p) { (void)load_semantic_map(p); }};

const BadInputReader kMapServer{
    "map_server YAML and image",
    "load_map_server_yaml(yaml) then load_occupancy_grid(image, params) (core/map/map_server.hpp)",
    [](const fs::path& yaml) {
      const MapServerParams params = load_map_server_yaml(yaml);
      validate_map_server_params(params, yaml.string());
      (void)load_occupancy_grid(yaml.parent_path() / params.image, params);
    }};

constexpr const char* kYaml =
    "image: plan.png\nmode: trinary\nresolution: 0.05\norigin: [-0.5, -0.5, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

std::function<fs::path(const fs::path&)> yaml_with(std::string from, std::string to) {
  return [from = std::move(from), to = std::move(to)](const fs::path& dir) {
    write_plan(dir / "plan.png");
    const fs::path path = dir / "plan.yaml";
    write_file(path, from.empty() ? std::string(kYaml) : replace_once(kYaml, from, to));
    return path;
  };
}

std::function<fs::path(const fs::path&)> yaml_text(std::string text) {
  return [text = std::move(text)](const fs::path& dir) {
    write_plan(dir / "plan.png");
    const fs::path path = dir / "plan.yaml";
    write_file(path, text);
    return path;
  };
}

std::string deep_nesting(int depth) {
  return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']');
}

}  // namespace

std::string png_claiming(uint32_t width, uint32_t height) {
  const auto chunk = [](const std::string& type, const std::string& data) {
    return big_endian_32(static_cast<uint32_t>(data.size())) + type + data +
           big_endian_32(png_crc(type + data));
  };
  const std::string ihdr =
      big_endian_32(width) + big_endian_32(height) + std::string("\x08\x00\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "") + chunk("IEND", "");
}

void add_map_cases(std::vector<BadInputCase>& out) {
  const auto add = [&out](const BadInputReader& r, std::string what, auto make, std::string expected) {
    out.push_back({&r, std::move(what), std::move(make), std::move(expected)});
  };
  add(
      kNative, "missing file", [](const fs::path& dir) { return dir / "none.floorcue.json"; },
      "<tmp>/none.floorcue.json: cannot open file: No such file or directory");
  add(
      kNative, "a folder instead of a file", [](const fs::path& dir) { return dir; },
      "<tmp>: is a folder, expected a file");
  add(kNative, "empty file", map_text(""),
      "<tmp>/bad.floorcue.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of "
      "input; expected '[', '{', or a literal");
  add(kNative, "truncated in the middle of the rooms", map_text(std::string(kMap).substr(0, 700)),
      "<tmp>/bad.floorcue.json:25:42: invalid JSON: syntax error while parsing object separator - unexpected "
      "end of input; expected ':'");
  add(
      kNative, "not JSON at all (a PNG)",
      [](const fs::path& dir) {
        write_plan(dir / "plan.png");
        fs::copy_file(dir / "plan.png", dir / "bad.floorcue.json");
        return dir / "bad.floorcue.json";
      },
      "<tmp>/bad.floorcue.json:1:1: invalid JSON: syntax error while parsing value - invalid literal; last "
      "read: '\x89'");
  add(kNative, "non-UTF-8 byte in a room name",
      map_with("\"Office\"",
               "\"Off\xff"
               "ice\""),
      "<tmp>/bad.floorcue.json:22:31: invalid JSON: syntax error while parsing value - invalid string: "
      "ill-formed UTF-8 byte; last read: '\"Off\xff'");
  add(kNative, "duplicate key", map_with("\"name\": \"bad\",", "\"name\": \"bad\",\n  \"name\": \"worse\","),
      "<tmp>/bad.floorcue.json:5: /name: duplicate key \"name\" (a key may appear only once in an object)");
  add(kNative, "wrong type: version is a string", map_with("\"version\": 1", "\"version\": \"1\""),
      "<tmp>/bad.floorcue.json:3: /version: expected an integer (got string \"1\")");
  add(kNative, "newer format version", map_with("\"version\": 1", "\"version\": 99"),
      "<tmp>/bad.floorcue.json:3: /version: map format version 99 is newer than this floorcue reads (2); "
      "update floorcue");
  add(kNative, "wrong type: categories is an object",
      map_with("\"categories\": [\"office\"]", "\"categories\": {\"office\": 1}"),
      "<tmp>/bad.floorcue.json:8: /categories: expected an array (got object {\"office\":1})");
  add(kNative, "missing required key (categories)", map_with("\"categories\": [\"office\"],", ""),
      "<tmp>/bad.floorcue.json:1: /: Missing required property 'categories'. (got object "
      "{\"classes\":[{\"color\":\"#d62728\",\"confi...)");
  add(kNative, "levels misspelt floors (unknown key)", map_with("\"levels\"", "\"floors\""),
      "<tmp>/bad.floorcue.json:9: /floors: unknown key \"floors\" (got array "
      "[{\"floor_plan\":{\"free_thresh\":0.196,\"...)");
  add(kNative, "huge number 1e400 in a rectangle", map_with("[0.1, 0.1, 0.2, 0.2]", "[0.1, 0.1, 1e400, 0.2]"),
      "<tmp>/bad.floorcue.json:25:55: invalid JSON: number 1e400 is out of range (a double holds at most "
      "about 1.8e308)");
  add(kNative, "room id 2^64", map_with("\"id\": 1,", "\"id\": 18446744073709551616,"),
      "<tmp>/bad.floorcue.json:22: /levels/0/rooms/0/id: expected an integer (got number "
      "1.8446744073709552e+19)");
  add(kNative, "room id 2^64 - 1", map_with("\"id\": 1,", "\"id\": 18446744073709551615,"),
      "<tmp>/bad.floorcue.json:22: /levels/0/rooms/0/id: integer 18446744073709551615 is too large (at most "
      "9223372036854775807)");
  add(kNative, "NaN in a region", map_with("[0.4, 0.25]", "[NaN, 0.25]"),
      "<tmp>/bad.floorcue.json:22:95: invalid JSON: syntax error while parsing value - invalid literal; last "
      "read: '0.0], [N'");
  add(kNative, "negative resolution", map_with("\"resolution\": 0.05", "\"resolution\": -0.05"),
      "<tmp>/bad.floorcue.json:14: /levels/0/floor_plan/resolution: expected a number greater than 0 (got "
      "number -0.05)");
  add(kNative, "zero resolution", map_with("\"resolution\": 0.05", "\"resolution\": 0"),
      "<tmp>/bad.floorcue.json:14: /levels/0/floor_plan/resolution: expected a number greater than 0 (got "
      "number 0)");
  add(kNative, "bad colour syntax", map_with("#d62728", "red"),
      "<tmp>/bad.floorcue.json:6: /classes/0/color: expected a string matching ^#[0-9a-f]{6}$ (got string "
      "\"red\")");
  add(kNative, "unknown mode", map_with("\"mode\": \"trinary\"", "\"mode\": \"binary\""),
      "<tmp>/bad.floorcue.json:19: /levels/0/floor_plan/mode: expected one of \"trinary\", \"scale\", "
      "\"raw\" (got string \"binary\")");
  add(kNative, "free_thresh above occupied_thresh",
      map_with("\"free_thresh\": 0.196", "\"free_thresh\": 0.9"),
      "<tmp>/bad.floorcue.json:12: /levels/0/floor_plan: thresholds must satisfy 0 <= free_thresh < "
      "occupied_thresh <= 1");
  add(kNative, "floor plan image missing", map_with("plan.png", "gone.png"),
      "<tmp>/bad.floorcue.json:13: /levels/0/floor_plan/image: floor plan image not found (<tmp>/gone.png)");
  add(
      kNative, "floor plan image is not an image",
      [](const fs::path& dir) {
        write_file(dir / "plan.png", "not a png\n");
        const fs::path path = dir / "bad.floorcue.json";
        write_file(path, kMap);
        return path;
      },
      "<tmp>/bad.floorcue.json:13: /levels/0/floor_plan/image: cannot decode image (not a PNG, PGM or other "
      "supported format) (<tmp>/plan.png)");
  add(
      kNative, "floor plan image truncated",
      [](const fs::path& dir) {
        write_plan(dir / "full.png", 64, 64);
        write_file(dir / "plan.png", read_file(dir / "full.png").substr(0, 60));
        const fs::path path = dir / "bad.floorcue.json";
        write_file(path, kMap);
        return path;
      },
      "<tmp>/bad.floorcue.json:13: /levels/0/floor_plan/image: cannot decode image (not a PNG, PGM or other "
      "supported format) (<tmp>/plan.png)");
  add(kNative, "deeply nested metadata (100000 levels)",
      map_with("\"name\": \"bad\",",
               "\"name\": \"bad\", \"metadata\": {\"x\": " + deep_nesting(100000) + "},"),
      "<tmp>/bad.floorcue.json:4:290: JSON nested deeper than 256 levels");

  add(
      kMapServer, "missing YAML file", [](const fs::path& dir) { return dir / "none.yaml"; },
      "<tmp>/none.yaml: cannot open file: No such file or directory");
  add(kMapServer, "empty file", yaml_text(""),
      "<tmp>/plan.yaml: expected a YAML mapping with image, resolution and origin");
  add(kMapServer, "not a mapping (a list)", yaml_text("- image\n- resolution\n"),
      "<tmp>/plan.yaml: expected a YAML mapping with image, resolution and origin");
  add(kMapServer, "truncated flow sequence",
      yaml_text("image: plan.png\nresolution: 0.05\norigin: [-0.5, -0.5"),
      "<tmp>/plan.yaml:3:1: invalid YAML: end of sequence flow not found");
  add(kMapServer, "missing key resolution", yaml_with("resolution: 0.05\n", ""),
      "<tmp>/plan.yaml: missing required key 'resolution'");
  add(kMapServer, "wrong type: resolution is text", yaml_with("resolution: 0.05", "resolution: fine"),
      "<tmp>/plan.yaml:3: key 'resolution' must be a number (metres per pixel)");
  add(kMapServer, "negative resolution", yaml_with("resolution: 0.05", "resolution: -0.05"),
      "<tmp>/plan.yaml:3: resolution must be a positive number of metres per pixel");
  add(kMapServer, "huge resolution 1e400", yaml_with("resolution: 0.05", "resolution: 1e400"),
      "<tmp>/plan.yaml:3: key 'resolution' must be a number (metres per pixel)");
  add(kMapServer, "NaN resolution", yaml_with("resolution: 0.05", "resolution: .nan"),
      "<tmp>/plan.yaml:3: resolution must be a positive number of metres per pixel");
  add(kMapServer, "origin with 2 numbers", yaml_with("[-0.5, -0.5, 0.0]", "[-0.5, -0.5]"),
      "<tmp>/plan.yaml:4: key 'origin' must have 3 numbers [x, y, yaw], got 2");
  add(kMapServer, "rotated origin", yaml_with("[-0.5, -0.5, 0.0]", "[-0.5, -0.5, 0.3]"),
      "<tmp>/plan.yaml:4: origin yaw 0.300000 is not supported: floorcue needs an unrotated map frame (yaw "
      "0); rotate the image instead");
  add(kMapServer, "negate is 2^64", yaml_with("negate: 0", "negate: 18446744073709551616"),
      "<tmp>/plan.yaml:5: key 'negate' must be 0, 1, true or false");
  add(kMapServer, "duplicate key", yaml_with("mode: trinary\n", "mode: trinary\nmode: raw\n"),
      "<tmp>/plan.yaml:3: duplicate key 'mode' (a key may appear only once)");
  add(kMapServer, "non-UTF-8 image name",
      yaml_with("image: plan.png",
                "image: pl\xff"
                "an.png"),
      "<tmp>/pl\xff"
      "an.png: floor plan image not found");
  add(kMapServer, "image missing", yaml_with("image: plan.png", "image: gone.png"),
      "<tmp>/gone.png: floor plan image not found");
  add(
      kMapServer, "image is empty",
      [](const fs::path& dir) {
        write_file(dir / "plan.png", "");
        const fs::path path = dir / "plan.yaml";
        write_file(path, kYaml);
        return path;
      },
      "<tmp>/plan.png: cannot decode image (not a PNG, PGM or other supported format)");
  add(
      kMapServer, "image of 50000 x 40000 px, beyond OpenCV's pixel limit",
      [](const fs::path& dir) {
        write_file(dir / "plan.png", png_claiming(50000, 40000));
        const fs::path path = dir / "plan.yaml";
        write_file(path, kYaml);
        return path;
      },
      "<tmp>/plan.png: the image is 50000 x 40000 px (2000000000 pixels), more than OpenCV decodes (at most "
      "1073741824 pixels, 1048576 px wide and 1048576 px high; the environment variables "
      "OPENCV_IO_MAX_IMAGE_PIXELS, _WIDTH and _HEIGHT raise the limits), so the file is refused: scale the "
      "image down and its resolution up");
  add(kMapServer, "thresholds out of 0..1", yaml_with("occupied_thresh: 0.65", "occupied_thresh: 1.5"),
      "<tmp>/plan.yaml:6: thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1");
}

}  // namespace floorcue::test
