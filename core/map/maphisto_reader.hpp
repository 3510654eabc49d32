#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/common/diagnostic.hpp"
#include "core/common/json_text.hpp"
#include "core/map/semantic_map.hpp"

// Internal to the MAPhisto importer (maphisto_import*.cpp); not part of the core's API.
namespace floorcue::maphisto_detail {

using Json = nlohmann::ordered_json;

// Typed, located reads from one floor.config: every failure is a floorcue::Error and every
// warning a Diagnostic naming the file, the line and the JSON pointer.
class ConfigReader {
 public:
  ConfigReader(std::filesystem::path config, std::string_view text, Diagnostics& warnings);

  [[nodiscard]] const std::filesystem::path& config() const { return config_; }
  [[nodiscard]] std::filesystem::path folder() const { return config_.parent_path(); }
  [[nodiscard]] SourceLocation at(const std::string& pointer) const;

  void warn(const std::string& pointer, std::string message, std::optional<int> room_id = {},
            std::optional<int> object_id = {});
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;

  // `obj[key]` or nullptr; fails when `obj` is not an object.
  [[nodiscard]] const Json* member(const Json& obj, const std::string& pointer, const char* key) const;
  [[nodiscard]] const Json& require(const Json& obj, const std::string& pointer, const char* key) const;
  [[nodiscard]] int integer(const Json& value, const std::string& pointer, const char* what) const;
  [[nodiscard]] double number(const Json& value, const std::string& pointer, const char* what) const;
  [[nodiscard]] std::string string(const Json& value, const std::string& pointer, const char* what) const;
  const Json& array(const Json& value, const std::string& pointer, const char* what) const;

 private:
  std::filesystem::path config_;
  std::string file_;
  JsonLineIndex lines_;
  Diagnostics* warnings_;
};

// The `map` block (with the YAML next to it): floor plan parameters and the loaded grid.
// The image path is made absolute.
[[nodiscard]] FloorPlan read_floor_plan(ConfigReader& reader, const Json& doc);

// roomseg.png as CV_32S labels of the grid's size (empty when the folder has none).
[[nodiscard]] cv::Mat read_room_labels(ConfigReader& reader, const Json& doc, const OccupancyGrid& grid);

// Room regions from the labels: label i + 1 -> rooms[i].region; defects become warnings.
void assign_room_regions(ConfigReader& reader, const cv::Mat& labels, const OccupancyGrid& grid,
                         std::vector<Room>& rooms);

}  // namespace floorcue::maphisto_detail
