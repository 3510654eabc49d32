#pragma once

#include <filesystem>
#include <string>

#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// How pixel shades become occupancy values (nav2 map_server's `mode`).
enum class MapMode { kTrinary, kScale, kRaw };

[[nodiscard]] const char* to_string(MapMode mode);
// Throws floorcue::Error for anything but "trinary", "scale", "raw".
[[nodiscard]] MapMode map_mode_from_string(const std::string& text);

// The parameters of a map_server YAML file.
struct MapServerParams {
  std::string image;  // as written in the YAML (relative to the YAML's folder unless absolute)
  double resolution_m_per_px = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double origin_yaw_rad = 0.0;  // must be 0: floorcue rejects rotated map frames
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;

  friend bool operator==(const MapServerParams&, const MapServerParams&) = default;
};

// Reads a map_server YAML (block or flow style). Errors name the file and the key.
[[nodiscard]] MapServerParams load_map_server_yaml(const std::filesystem::path& yaml_path);
// Checks ranges (resolution > 0, 0 <= free < occupied <= 1, yaw 0); `where` names the source.
void validate_map_server_params(const MapServerParams& params, const std::string& where);
// YAML text of `params`, in map_server's usual layout.
[[nodiscard]] std::string to_map_server_yaml(const MapServerParams& params);

// Loads `image_path` (PNG, PGM, anything OpenCV imgcodecs reads) exactly as nav2 map_server's
// loadMapFromFile does: shade = mean of the colour channels (in trinary mode alpha is averaged
// in, in scale mode a non-opaque pixel is unknown); occ = negate ? shade : 1 - shade; trinary:
// occ > occupied_thresh -> 100, occ < free_thresh -> 0, else -1; scale: between the thresholds
// linear 0..100; raw: value = round(shade * 255) when in 0..100, else -1.
[[nodiscard]] OccupancyGrid load_occupancy_grid(const std::filesystem::path& image_path,
                                                const MapServerParams& params);

// Writes a trinary grid as an 8-bit grey image (free 254, occupied 0, unknown 205: map_saver's
// values), which load_occupancy_grid reads back to the same cells with default thresholds.
void save_occupancy_image(const OccupancyGrid& grid, const std::filesystem::path& image_path);

}  // namespace floorcue
