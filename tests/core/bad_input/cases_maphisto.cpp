// MAPhisto / hsmcl folders: floor.config, roomseg.png and the floor plan.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/map/maphisto.hpp"
#include "tests/core/bad_input/bad_input_cases.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {

namespace fs = std::filesystem;

namespace {

const BadInputReader kMaphisto{"MAPhisto folder", "import_maphisto(folder) (core/map/maphisto.hpp)",
                               [](const fs::path& p) { (void)import_maphisto(p); }};

// tests/data/maphisto/defects copied to dir/map (its defects are warnings, not errors).
fs::path copy_fixture(const fs::path& dir) {
  const fs::path map = dir / "map";
  fs::copy(test_data_dir() / "maphisto" / "defects", map, fs::copy_options::recursive);
  return map;
}

// The fixture with the first `from` of floor.config replaced by `to`.
std::function<fs::path(const fs::path&)> config_with(std::string from, std::string to) {
  return [from = std::move(from), to = std::move(to)](const fs::path& dir) {
    const fs::path map = copy_fixture(dir);
    write_file(map / "floor.config", replace_once(read_file(map / "floor.config"), from, to));
    return map;
  };
}

std::function<fs::path(const fs::path&)> config_text(std::string text) {
  return [text = std::move(text)](const fs::path& dir) {
    const fs::path map = copy_fixture(dir);
    write_file(map / "floor.config", text);
    return map;
  };
}

// The fixture with roomseg.png replaced by a `width` x `height` image of `type`.
std::function<fs::path(const fs::path&)> roomseg(int width, int height, int type) {
  return [=](const fs::path& dir) {
    const fs::path map = copy_fixture(dir);
    cv::imwrite((map / "roomseg.png").string(), cv::Mat(height, width, type, cv::Scalar::all(1)));
    return map;
  };
}

}  // namespace

void add_maphisto_cases(std::vector<BadInputCase>& out) {
  const auto add = [&out](std::string what, auto make, std::string expected) {
    out.push_back({&kMaphisto, std::move(what), std::move(make), std::move(expected)});
  };
  add(
      "missing folder", [](const fs::path& dir) { return dir / "nowhere"; },
      "<tmp>/nowhere: no such file or folder");
  add(
      "folder without floor.config", [](const fs::path& dir) { return dir; },
      "<tmp>: not a MAPhisto folder: no floor.config in it");
  add("empty floor.config", config_text(""),
      "<tmp>/map/floor.config:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; "
      "expected '[', '{', or a literal");
  add(
      "truncated floor.config",
      [](const fs::path& dir) {
        const fs::path map = copy_fixture(dir);
        const std::string text = read_file(map / "floor.config");
        write_file(map / "floor.config", text.substr(0, text.find("\"Kitchen A\"")));
        return map;
      },
      "<tmp>/map/floor.config:30:15: invalid JSON: syntax error while parsing value - unexpected end of "
      "input; expected '[', '{', or a literal");
  add("floor.config is a JSON array", config_text("[1, 2, 3]\n"),
      "<tmp>/map/floor.config:1: expected a JSON object (MAPhisto floor.config)");
  add("duplicate key", config_with("\"name\": \"ground\",", "\"name\": \"ground\",\n  \"name\": \"first\","),
      "<tmp>/map/floor.config:3: /name: duplicate key \"name\" (a key may appear only once in an object)");
  add("non-UTF-8 byte in a room name",
      config_with("\"Store\"",
                  "\"St\xfe"
                  "ore\""),
      "<tmp>/map/floor.config:41:18: invalid JSON: syntax error while parsing value - invalid string: "
      "ill-formed UTF-8 byte; last read: '\"St\xfe'");
  add("wrong type: rooms is a string", config_with("\"rooms\": [", "\"rooms\": \"none\", \"x\": ["),
      "<tmp>/map/floor.config:17: /rooms: expected an array (rooms), got string");
  add("wrong type: semLabel is a string", config_with("\"semLabel\": 2", "\"semLabel\": \"table\""),
      "<tmp>/map/floor.config:23: /rooms/0/objects/0/semLabel: expected an integer (class index), got "
      "\"table\"");
  add("class index out of range", config_with("\"semLabel\": 2", "\"semLabel\": 7"),
      "<tmp>/map/floor.config:23: /rooms/0/objects/0/semLabel: class index 7 out of range: semantic.classes "
      "has 4 entries");
  add("category index 2^64", config_with("\"purpose\": 2", "\"purpose\": 18446744073709551616"),
      "<tmp>/map/floor.config:31: /rooms/1/purpose: expected an integer (category index), got "
      "1.8446744073709552e+19");
  add("huge number 1e400 in a position", config_with("[15, 8, 5, 4]", "[15, 8, 1e400, 4]"),
      "<tmp>/map/floor.config:23:45: invalid JSON: number 1e400 is out of range (a double holds at most "
      "about 1.8e308)");
  add("position with 3 numbers", config_with("[15, 8, 5, 4]", "[15, 8, 5]"),
      "<tmp>/map/floor.config:23: /rooms/0/objects/0/position: position must have 4 pixel coordinates [x1, "
      "y1, x2, y2]");
  add("negative resolution", config_with("\"resolution\": 0.1", "\"resolution\": -0.1"),
      "<tmp>/map/floor.config:4: /map: resolution must be a positive number of metres per pixel");
  add("NaN resolution (not JSON)", config_with("\"resolution\": 0.1", "\"resolution\": NaN"),
      "<tmp>/map/floor.config:7:19: invalid JSON: syntax error while parsing value - invalid literal; last "
      "read: '\"resolution\": N'");
  add("origin with 2 numbers", config_with("[-1.0, -2.0, 0.0]", "[-1.0, -2.0]"),
      "<tmp>/map/floor.config:8: /map/origin: origin must have 3 numbers [x, y, yaw], got 2");
  add("negate is 2", config_with("\"negate\": 0", "\"negate\": 2"),
      "<tmp>/map/floor.config:9: /map/negate: negate must be 0 or 1, got 2");
  add("floor plan image missing", config_with("\"image\": \"plan.png\"", "\"image\": \"gone.png\""),
      "<tmp>/map/floor.config:6: /map/image: floor plan image not found (<tmp>/map/gone.png)");
  add("roomseg.png missing", config_with("\"roomSeg\": \"roomseg.png\"", "\"roomSeg\": \"gone.png\""),
      "<tmp>/map/floor.config:3: /roomSeg: room segmentation image not found: <tmp>/map/gone.png");
  add(
      "roomseg.png not an image",
      [](const fs::path& dir) {
        const fs::path map = copy_fixture(dir);
        write_file(map / "roomseg.png", "GIF89a");
        return map;
      },
      "<tmp>/map/floor.config:3: /roomSeg: cannot decode the room segmentation image <tmp>/map/roomseg.png");
  add(
      "roomseg.png claims 50000 x 40000 px, beyond OpenCV's pixel limit",
      [](const fs::path& dir) {
        const fs::path map = copy_fixture(dir);
        write_file(map / "roomseg.png", png_claiming(50000, 40000));
        return map;
      },
      "<tmp>/map/floor.config:3: /roomSeg: the room segmentation image <tmp>/map/roomseg.png: the image is "
      "50000 "
      "x 40000 px (2000000000 pixels), more than OpenCV decodes (at most 1073741824 pixels, 1048576 px wide "
      "and 1048576 px high; the environment variables OPENCV_IO_MAX_IMAGE_PIXELS, _WIDTH and _HEIGHT raise "
      "the limits), so the file is refused: scale the image down and its resolution up");
  add("roomseg.png 41 x 30, floor plan 40 x 30", roomseg(41, 30, CV_8UC1),
      "<tmp>/map/floor.config:3: /roomSeg: roomseg.png is 41 x 30 px but the floor plan is 40 x 30 px");
  add("roomseg.png 16-bit", roomseg(40, 30, CV_16UC1),
      "<tmp>/map/floor.config:3: /roomSeg: the room segmentation must be an 8-bit image: "
      "<tmp>/map/roomseg.png");
  add("deeply nested JSON (100000 levels)",
      config_text("{\"name\": " + std::string(100000, '[') + std::string(100000, ']') + "}"),
      "<tmp>/map/floor.config:1:265: JSON nested deeper than 256 levels");
}

}  // namespace floorcue::test
