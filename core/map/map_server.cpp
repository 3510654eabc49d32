#include "core/map/map_server.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/formats/formats_plugin.hpp"
#include "core/map/image_codec.hpp"
#include "core/map/image_file.hpp"

namespace floorcue {

const char* to_string(MapMode mode) {
  switch (mode) {
    case MapMode::kTrinary:
      return "trinary";
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
  }
  return "trinary";
}

MapMode map_mode_from_string(const std::string& text) {
  if (text == "trinary") return MapMode::kTrinary;
  if (text == "scale") return MapMode::kScale;
  if (text == "raw") return MapMode::kRaw;
  throw Error("mode must be one of trinary, scale, raw; got \"" + text + "\"");
}

namespace {

template <typename T>
T yaml_get(const YAML::Node& root, const char* key, const std::string& file, const char* expected) {
  const YAML::Node node = root[key];
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw Error(std::string("key '") + key + "' must be " + expected, {file, line});
  }
}

}  // namespace

MapServerParams load_map_server_yaml(const std::filesystem::path& yaml_path) {
  const std::string file = yaml_path.string();
  const std::string text = read_file(yaml_path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error("invalid YAML: " + e.msg, {file, e.mark.line + 1, e.mark.column + 1});
  }
  if (!root.IsMap()) throw Error("expected a YAML mapping with image, resolution and origin", {file});
  // yaml-cpp keeps the first of two equal keys; map_server (and a reader of the file) may see
  // the second one, so a repeated key is an error rather than a guess.
  std::set<std::string> keys;
  for (const auto& entry : root) {
    if (entry.first.IsScalar() && !keys.insert(entry.first.Scalar()).second) {
      throw Error("duplicate key '" + entry.first.Scalar() + "' (a key may appear only once)",
                  {file, entry.first.Mark().line + 1});
    }
  }
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!root[key]) throw Error(std::string("missing required key '") + key + "'", {file});
  }
  MapServerParams p;
  p.image = yaml_get<std::string>(root, "image", file, "a file name");
  p.resolution_m_per_px = yaml_get<double>(root, "resolution", file, "a number (metres per pixel)");
  const auto origin = yaml_get<std::vector<double>>(root, "origin", file, "a list [x, y, yaw]");
  if (origin.size() != 3) {
    throw Error("key 'origin' must have 3 numbers [x, y, yaw], got " + std::to_string(origin.size()),
                {file, root["origin"].Mark().line + 1});
  }
  p.origin_x_m = origin[0];
  p.origin_y_m = origin[1];
  p.origin_yaw_rad = origin[2];
  if (root["negate"]) {
    // map_server accepts 0/1 as well as true/false.
    const YAML::Node n = root["negate"];
    bool b = false;
    if (YAML::convert<bool>::decode(n, b)) {
      p.negate = b;
    } else {
      p.negate = yaml_get<int>(root, "negate", file, "0, 1, true or false") != 0;
    }
  }
  if (root["occupied_thresh"])
    p.occupied_thresh = yaml_get<double>(root, "occupied_thresh", file, "a number in [0, 1]");
  if (root["free_thresh"]) p.free_thresh = yaml_get<double>(root, "free_thresh", file, "a number in [0, 1]");
  if (root["mode"]) {
    try {
      p.mode = map_mode_from_string(yaml_get<std::string>(root, "mode", file, "a string"));
    } catch (const Error& e) {
      throw Error(e.message(), {file, root["mode"].Mark().line + 1});
    }
  }
  try {
    validate_map_server_params(p, file);
  } catch (const Error& e) {
    // Name the line of the key the message is about (its first word, or a threshold).
    const std::string& m = e.message();
    const char* key = m.rfind("resolution", 0) == 0 ? "resolution"
                      : m.rfind("origin", 0) == 0   ? "origin"
                      : root["occupied_thresh"]     ? "occupied_thresh"
                                                    : "free_thresh";
    throw Error(m, {file, root[key] ? root[key].Mark().line + 1 : 0});
  }
  return p;
}

void validate_map_server_params(const MapServerParams& p, const std::string& where) {
  if (!(p.resolution_m_per_px > 0.0) || !std::isfinite(p.resolution_m_per_px)) {
    throw Error("resolution must be a positive number of metres per pixel", {where});
  }
  if (!std::isfinite(p.origin_x_m) || !std::isfinite(p.origin_y_m) || !std::isfinite(p.origin_yaw_rad)) {
    throw Error("origin must be finite numbers", {where});
  }
  if (std::abs(p.origin_yaw_rad) > 1e-9) {
    throw Error("origin yaw " + std::to_string(p.origin_yaw_rad) +
                    " is not supported: floorcue needs an unrotated map frame (yaw 0); rotate the "
                    "image instead",
                {where});
  }
  if (!(p.free_thresh >= 0.0 && p.occupied_thresh <= 1.0 && p.free_thresh < p.occupied_thresh)) {
    throw Error("thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1", {where});
  }
}

std::string to_map_server_yaml(const MapServerParams& p) {
  std::ostringstream out;
  out.precision(10);
  out << "image: " << p.image << "\n"
      << "mode: " << to_string(p.mode) << "\n"
      << "resolution: " << p.resolution_m_per_px << "\n"
      << "origin: [" << p.origin_x_m << ", " << p.origin_y_m << ", " << p.origin_yaw_rad << "]\n"
      << "negate: " << (p.negate ? 1 : 0) << "\n"
      << "occupied_thresh: " << p.occupied_thresh << "\n"
      << "free_thresh: " << p.free_thresh << "\n";
  return out.str();
}

OccupancyGrid load_occupancy_grid(const std::filesystem::path& image_path, const MapServerParams& p) {
  const std::string file = image_path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image_path, ec)) {
    throw Error("floor plan image not found", {file});
  }
  const cv::Mat img = read_image_file(image_path, cv::IMREAD_UNCHANGED);
  if (img.dims != 2 || img.rows <= 0 || img.cols <= 0) throw Error("image has no pixels", {file});
  cv::Mat scaled;
  const double max_value = img.depth() == CV_16U ? 65535.0 : img.depth() == CV_8U ? 255.0 : 1.0;
  img.convertTo(scaled, CV_64F, 1.0 / max_value);
  const int channels = scaled.channels();
  const bool has_alpha = channels == 4 || channels == 2;
  const int colour_channels = channels == 4 ? 3 : channels == 2 ? 1 : channels;

  OccupancyGrid grid(img.cols, img.rows, p.resolution_m_per_px, {p.origin_x_m, p.origin_y_m});
  for (int row = 0; row < img.rows; ++row) {
    const double* px = scaled.ptr<double>(row);
    for (int col = 0; col < img.cols; ++col, px += channels) {
      double sum = 0.0;
      for (int c = 0; c < colour_channels; ++c) sum += px[c];
      int n = colour_channels;
      const double alpha = has_alpha ? px[channels - 1] : 1.0;
      if (p.mode == MapMode::kTrinary && has_alpha) {
        // map_server averages "opacity" in (its alpha quantum is inverted: 1 - transparency).
        sum += alpha;
        ++n;
      }
      const double shade = sum / n;
      const double occ = p.negate ? shade : 1.0 - shade;
      int8_t v = -1;
      switch (p.mode) {
        case MapMode::kTrinary:
          v = p.occupied_thresh < occ ? 100 : occ < p.free_thresh ? 0 : -1;
          break;
        case MapMode::kScale:
          if (alpha < 1.0) {
            v = -1;
          } else if (p.occupied_thresh < occ) {
            v = 100;
          } else if (occ < p.free_thresh) {
            v = 0;
          } else {
            v = static_cast<int8_t>(
                std::rint((occ - p.free_thresh) / (p.occupied_thresh - p.free_thresh) * 100.0));
          }
          break;
        case MapMode::kRaw: {
          const double percent = std::round(shade * 255.0);
          v = (percent >= 0.0 && percent <= 100.0) ? static_cast<int8_t>(percent) : -1;
          break;
        }
      }
      grid.set_value(col, row, v);
    }
  }
  return grid;
}

void save_occupancy_image(const OccupancyGrid& grid, const std::filesystem::path& image_path) {
  cv::Mat img(grid.height_px(), grid.width_px(), CV_8UC1);
  for (int row = 0; row < grid.height_px(); ++row) {
    for (int col = 0; col < grid.width_px(); ++col) {
      const CellState s = grid.state(col, row);
      img.at<uint8_t>(row, col) = s == CellState::kFree ? 254 : s == CellState::kOccupied ? 0 : 205;
    }
  }
  std::string ext = image_path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  std::string bytes;
  if (ext.empty() || ext == ".png") {
    bytes = encode_png_bytes(img, PngCompression{.fast = true});
  } else if (ext == ".pgm" || ext == ".pnm") {
    bytes = encode_pgm(img);
  } else {  // BMP, TIFF, ...: OpenCV's imgcodecs in the formats plugin
    const FormatsPlugin& plugin = require_formats_plugin("writing a " + ext + " image", {image_path.string()});
    const FormatsPluginResult result = plugin.encode_image(ext, img, bytes);
    if (!result.ok) throw Error("cannot encode image as " + ext, {image_path.string()});
  }
  write_file_atomic(image_path, bytes);
}

}  // namespace floorcue
