// Binary and foreign formats: the visibility cache, ROS bags, the DXF header.
#include <zlib.h>

#include <cstdint>
#include <cstring>

#include "core/cad/cad_reader.hpp"
#include "core/rosbag/bag_reader.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "tests/core/bad_input/bad_input_cases.hpp"

namespace floorcue::test {

namespace fs = std::filesystem;

namespace {

const BadInputReader kVisibility{"Visibility cache",
                                 "load_visibility_cache(path) (core/visibility/visibility_cache.hpp)",
                                 [](const fs::path& p) { (void)load_visibility_cache(p); }};
const BadInputReader kBag{
    "ROS bag", "rosbag::open_bag(path), then read() of every topic (core/rosbag/bag_reader.hpp)",
    [](const fs::path& p) {
      const auto bag = rosbag::open_bag(p);
      std::set<std::string> topics;
      for (const rosbag::BagTopic& t : bag->topics()) topics.insert(t.name);
      bag->read(topics, [](const rosbag::BagMessage&) {});
    },
    [] { return rosbag::ros1_bag_support_available() && rosbag::ros2_bag_support_available(); }};
const BadInputReader kCad{
    "CAD drawing (DXF, DWG, SVG)", "read_cad_drawing(path) (core/cad/cad_reader.hpp, through GDAL)",
    [](const fs::path& p) { (void)read_cad_drawing(p); }, [] { return cad_support_available(); }};

constexpr const char* kDxfStart = "0\nSECTION\n2\nHEADER\n9\n$INSUNITS\n70\n4\n0\nENDSEC\n";

// Little-endian field writers for hand-made cache files.
template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// A cache file around `body` (level count and levels): magic, version, size, body, CRC-32.
// `size_delta` and `version` make it lie about itself.
std::string cache_file(const std::string& body, uint32_t version = kVisibilityCacheVersion,
                       int64_t size_delta = 0) {
  std::string out = "FCVISMAP";
  put<uint32_t>(out, version);
  put<uint64_t>(out, static_cast<uint64_t>(static_cast<int64_t>(8 + 4 + 8 + body.size() + 4) + size_delta));
  out += body;
  put<uint32_t>(out, static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(out.data()),
                                                 static_cast<uInt>(out.size()))));
  return out;
}

struct LevelFields {
  uint32_t id_length = 1;
  uint32_t bins = 36;
  double max_range_m = 0.0;
  int32_t width = 2;
  int32_t height = 2;
  double resolution = 0.05;
  uint32_t class_count = 1;
  uint32_t footprint_count = 0;
  uint32_t band_count = 0;
};

// One level: id "0", the given fields, no footprints or bands, a zero offset per cell.
std::string level(const LevelFields& f) {
  std::string out;
  put<uint32_t>(out, f.id_length);
  out += "0";
  put<uint32_t>(out, f.bins);
  put<double>(out, f.max_range_m);
  put<int32_t>(out, f.width);
  put<int32_t>(out, f.height);
  put<double>(out, f.resolution);
  put<double>(out, 0.0);
  put<double>(out, 0.0);
  put<uint32_t>(out, f.class_count);
  for (uint32_t i = 0; i < std::min<uint32_t>(f.class_count, 4); ++i) put<int32_t>(out, -1);
  for (int i = 0; i < 3; ++i) put<uint64_t>(out, 0);
  put<uint32_t>(out, f.footprint_count);
  put<uint32_t>(out, f.band_count);
  for (int i = 0; i < static_cast<int>(std::min<int64_t>(int64_t{f.width} * f.height, 16)); ++i)
    put<uint32_t>(out, 0);
  return out;
}

std::string one_level(const LevelFields& f) {
  std::string body;
  put<uint32_t>(body, 1);
  return body + level(f);
}

std::function<fs::path(const fs::path&)> bytes_file(std::string name, std::string bytes) {
  return [=](const fs::path& dir) {
    write_file(dir / name, bytes);
    return dir / name;
  };
}

std::function<fs::path(const fs::path&)> cache(std::string bytes) {
  return bytes_file("map.visibility", std::move(bytes));
}

// A ROS 2 bag folder whose metadata.yaml is `yaml` (and a .db3 holding `db3`).
std::function<fs::path(const fs::path&)> ros2_bag(std::string yaml, std::string db3 = "") {
  return [=](const fs::path& dir) {
    const fs::path bag = dir / "bag";
    fs::create_directories(bag);
    if (!yaml.empty()) write_file(bag / "metadata.yaml", yaml);
    if (!db3.empty()) write_file(bag / "bag_0.db3", db3);
    return bag;
  };
}

std::string ros2_metadata(const std::string& storage, const std::string& compression) {
  return "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: " + storage +
         "\n  relative_file_paths:\n    - bag_0.db3\n  compression_format: \"" + compression +
         "\"\n  topics_with_message_count: []\n";
}

}  // namespace

void add_binary_cases(std::vector<BadInputCase>& out) {
  const auto add = [&out](const BadInputReader& r, std::string what, auto make, std::string expected) {
    out.push_back({&r, std::move(what), std::move(make), std::move(expected)});
  };
  std::string no_levels;
  put<uint32_t>(no_levels, 0);
  const std::string good = cache_file(one_level({}));
  add(
      kVisibility, "missing file", [](const fs::path& dir) { return dir / "none.visibility"; },
      "<tmp>/none.visibility: cannot open file: No such file or directory");
  add(kVisibility, "empty file", cache(""),
      "<tmp>/map.visibility: visibility cache truncated: 0 bytes, not even a header");
  add(kVisibility, "a text file", cache("{\"levels\": []}\n"),
      "<tmp>/map.visibility: visibility cache is not a floorcue visibility cache (no FCVISMAP magic)");
  add(kVisibility, "truncated (half the file)", cache(good.substr(0, good.size() / 2)),
      "<tmp>/map.visibility: visibility cache truncated: the file has 66 bytes, its header says 133");
  add(
      kVisibility, "size field 2^64 - 1",
      [](const fs::path& dir) {
        std::string bytes = cache_file(std::string(4, '\0'));
        std::memset(bytes.data() + 12, 0xff, 8);
        write_file(dir / "map.visibility", bytes);
        return dir / "map.visibility";
      },
      "<tmp>/map.visibility: visibility cache truncated: the file has 28 bytes, its header says "
      "18446744073709551615");
  add(
      kVisibility, "one flipped bit",
      [good](const fs::path& dir) {
        std::string bytes = good;
        bytes[30] = static_cast<char>(bytes[30] ^ 0x10);
        write_file(dir / "map.visibility", bytes);
        return dir / "map.visibility";
      },
      "<tmp>/map.visibility: visibility cache corrupt: checksum mismatch (the file was damaged)");
  add(kVisibility, "newer version", cache(cache_file(no_levels, 99)),
      "<tmp>/map.visibility: visibility cache unsupported cache version 99 (this floorcue reads version 1; "
      "rebuild it with `floorcue visibility build`)");
  add(
      kVisibility, "level count 2^32 - 1 (and no levels)",
      [](const fs::path& dir) {
        std::string body;
        put<uint32_t>(body, 0xffffffffU);
        write_file(dir / "map.visibility", cache_file(body));
        return dir / "map.visibility";
      },
      "<tmp>/map.visibility: visibility cache corrupt: level count is too large");
  add(kVisibility, "level id length 2^32 - 1", cache(cache_file(one_level({.id_length = 0xffffffffU}))),
      "<tmp>/map.visibility: visibility cache corrupt: level id count is too large");
  add(kVisibility, "negative width", cache(cache_file(one_level({.width = -2}))),
      "<tmp>/map.visibility: visibility cache corrupt: grid size -2 x 2");
  add(kVisibility, "width x height overflows",
      cache(cache_file(one_level({.width = 1 << 30, .height = 1 << 30}))),
      "<tmp>/map.visibility: visibility cache corrupt: the cell offsets run past the end of the file");
  add(kVisibility, "zero bins", cache(cache_file(one_level({.bins = 0}))),
      "<tmp>/map.visibility: visibility cache corrupt: bin count 0 is out of range");
  add(kVisibility, "NaN resolution", cache(cache_file(one_level({.resolution = std::nan("")}))),
      "<tmp>/map.visibility: visibility cache corrupt: grid geometry is invalid");
  add(kVisibility, "negative resolution", cache(cache_file(one_level({.resolution = -0.05}))),
      "<tmp>/map.visibility: visibility cache corrupt: grid geometry is invalid");
  add(kVisibility, "band count 2^32 - 1", cache(cache_file(one_level({.band_count = 0xffffffffU}))),
      "<tmp>/map.visibility: visibility cache corrupt: band count is too large");

  add(
      kBag, "missing bag", [](const fs::path& dir) { return dir / "none.bag"; },
      "<tmp>/none.bag: no such bag file or folder");
  add(kBag, "empty .bag file", bytes_file("run.bag", ""),
      "<tmp>/run.bag: cannot read the ROS 1 bag: Error reading version line");
  add(kBag, "a text file named .bag", bytes_file("run.bag", "hello\n"),
      "<tmp>/run.bag: cannot read the ROS 1 bag: Error reading version line");
  add(kBag, "ROS 1 bag: only the version line", bytes_file("run.bag", "#ROSBAG V2.0\n"),
      "<tmp>/run.bag: cannot read the ROS 1 bag: Error reading from file: wanted 4 bytes, read 0 bytes");
  add(kBag, "ROS 1 bag: version 1.2", bytes_file("run.bag", "#ROSBAG V1.2\n" + std::string(4096, '\0')),
      "<tmp>/run.bag: cannot read the ROS 1 bag: Bag unindexed");
  add(kBag, "ROS 1 bag: header length 2^32 - 1",
      bytes_file("run.bag", "#ROSBAG V2.0\n" + std::string("\xff\xff\xff\xff", 4) + std::string(64, 'x')),
      "<tmp>/run.bag: cannot read the ROS 1 bag: Error reading from file: wanted 4294967295 bytes, read 64 "
      "bytes");
  add(kBag, "ROS 2 bag folder without metadata.yaml or .db3", ros2_bag(""),
      "<tmp>/bag: no metadata.yaml and no .db3 file: not a ROS 2 bag");
  add(kBag, "ROS 2 metadata.yaml not YAML", ros2_bag("rosbag2_bagfile_information: [\n"),
      "<tmp>/bag/metadata.yaml: cannot read metadata.yaml: yaml-cpp: error at line 2, column 1: end of "
      "sequence flow not found");
  add(kBag, "ROS 2 mcap storage", ros2_bag(ros2_metadata("mcap", "")),
      "<tmp>/bag/metadata.yaml: storage \"mcap\" is not supported (only sqlite3)");
  add(kBag, "ROS 2 zstd compression", ros2_bag(ros2_metadata("sqlite3", "zstd")),
      "<tmp>/bag/metadata.yaml: compressed bags (zstd) are not supported");
  add(kBag, "ROS 2 .db3 that is not sqlite", ros2_bag(ros2_metadata("sqlite3", ""), "not a database\n"),
      "<tmp>/bag/bag_0.db3: not a ROS 2 bag database: file is not a database");
  add(kBag, "ROS 2 .db3 missing", ros2_bag(ros2_metadata("sqlite3", "")),
      "<tmp>/bag/bag_0.db3: cannot open the sqlite3 file: unable to open database file");

  add(
      kCad, "missing file", [](const fs::path& dir) { return dir / "none.dxf"; },
      "<tmp>/none.dxf: no such drawing file");
  add(
      kCad, "a folder named .dxf",
      [](const fs::path& dir) {
        fs::create_directories(dir / "plan.dxf");
        return dir / "plan.dxf";
      },
      "<tmp>/plan.dxf: is a folder, expected a drawing file");
  add(kCad, "not a drawing (.txt)", bytes_file("plan.txt", "walls\n"),
      "<tmp>/plan.txt: not a drawing floorcue reads (expected a .dxf, .dwg or .svg file)");
  add(kCad, "empty .dxf", bytes_file("plan.dxf", ""),
      "<tmp>/plan.dxf: cannot read the DXF drawing: GDAL does not recognise the file as one (empty or not a "
      "drawing?)");
  add(kCad, "text that is not DXF", bytes_file("plan.dxf", "hello, world\n"),
      "<tmp>/plan.dxf: cannot read the DXF drawing: GDAL does not recognise the file as one (empty or not a "
      "drawing?)");
  add(kCad, "DXF truncated after the header", bytes_file("plan.dxf", kDxfStart),
      "<tmp>/plan.dxf: cannot read the DXF drawing: GDAL says: ./ogr/ogrsf_frmts/dxf/ogrdxfdatasource.cpp, "
      "834: error at line 11 of <tmp>/plan.dxf");
  add(kCad, "empty .dwg", bytes_file("plan.dwg", ""),
      "<tmp>/plan.dwg: not a DWG file (no AutoCAD version at its start)");
  add(kCad, "DWG of AutoCAD 2018", bytes_file("plan.dwg", "AC1032" + std::string(128, '\0')),
      "<tmp>/plan.dwg: this DWG file is AutoCAD 2018 or later (AC1032); GDAL reads only AutoCAD R2000 "
      "(AC1015) DWG files: save it as DXF (or as R2000 DWG)");
  add(kCad, "DWG with no version", bytes_file("plan.dwg", "garbage" + std::string(128, '\0')),
      "<tmp>/plan.dwg: not a DWG file (no AutoCAD version at its start)");
  add(kCad, "SVG that is not Cloudmade",
      bytes_file("plan.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M0 0L1 1\"/></svg>\n"),
      "<tmp>/plan.svg: GDAL's SVG driver reads only SVG in the Cloudmade vector form "
      "(xmlns:cm=\"http://cloudmade.com/\", <path class=\"line|polygon\">, <circle class=\"point\">; see "
      "docs/cad-import.md); export the plan as DXF instead");
  add(kCad, "SVG truncated",
      bytes_file(
          "plan.svg",
          "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:cm=\"http://cloudmade.com/\"><path d=\"M0 0L"),
      "<tmp>/plan.svg: cannot read the SVG drawing: GDAL does not recognise the file as one (empty or not a "
      "drawing?)");
}

}  // namespace floorcue::test
