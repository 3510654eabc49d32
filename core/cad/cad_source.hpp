#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/map/semantic_map.hpp"

namespace floorcue {

// The record a map keeps of the drawing it was imported from, in map.metadata["cad_source"]
// (docs/cad-import.md, "What the map remembers"):
//   {"path": "plan.dxf", "sha256": "...", "size_bytes": 1234, "format": "DXF", "level": "0",
//    "units": "mm", "metres_per_unit": 0.001, "options": {...},
//    "rooms": [{"id": 1, "name": "Office 1", "area_m2": 12.5, "area_label": "12,5 m²"}, ...],
//    "objects": [{"id": 1, "source": "3E", "class": "door", "rect": [x0, y0, x1, y1]}, ...]}
// `path` is relative to the map file's folder (absolute when the map's place was not known);
// rooms and objects are what the import made, so that a re-import can tell them from the user's.

inline constexpr const char* kCadSourceKey = "cad_source";

struct CadImportedRoom {
  int id = 0;
  std::string name;  // as the import named it
  std::optional<double> area_m2;  // the area its label states ("12,5 m²"), when one does
  std::string area_text;          // that label as written
  friend bool operator==(const CadImportedRoom&, const CadImportedRoom&) = default;
};

struct CadImportedObject {
  int id = 0;
  std::string source;  // handle of the block reference it came from
  std::string class_name;
  Rect rect;           // as the import placed it
  friend bool operator==(const CadImportedObject&, const CadImportedObject&) = default;
};

struct CadSourceRecord {
  std::string path;
  std::string sha256;
  uint64_t size_bytes = 0;
  std::string format;
  std::string level;
  std::string units;
  double metres_per_unit = 1.0;
  nlohmann::ordered_json options = nlohmann::ordered_json::object();  // cad_options.hpp
  std::vector<CadImportedRoom> rooms;
  std::vector<CadImportedObject> objects;
};

[[nodiscard]] nlohmann::ordered_json to_json(const CadSourceRecord& record);
// floorcue::Error naming the JSON pointer (/metadata/cad_source/...) when malformed.
[[nodiscard]] CadSourceRecord cad_source_from_json(const nlohmann::ordered_json& j, const std::string& file);

// The map's record, or nullopt when it was not imported from a drawing.
[[nodiscard]] std::optional<CadSourceRecord> read_cad_source(const SemanticMap& map);
void write_cad_source(SemanticMap& map, const CadSourceRecord& record);

// Fills path (relative to `map_path`'s folder, or absolute when map_path is ""), sha256,
// size_bytes and format of `record` from the drawing file.
void describe_drawing_file(CadSourceRecord& record, const std::filesystem::path& drawing,
                           const std::filesystem::path& map_path);

// The drawing file a record names, resolved against the map's folder.
[[nodiscard]] std::filesystem::path cad_source_file(const SemanticMap& map, const CadSourceRecord& record);

// After saving `map` somewhere else ("Save As"): the recorded path made relative to the new
// map file's folder, so that it still names the same drawing. No-op without a record.
void rebase_cad_source(SemanticMap& map, const std::filesystem::path& new_map_path);

// Whether the drawing a map was imported from has changed since (for `floorcue lint`).
struct CadSourceChange {
  enum class State { kUnchanged, kChanged, kMissing };
  State state = State::kUnchanged;
  std::filesystem::path drawing;  // resolved file
  std::string recorded_sha256;
  std::string current_sha256;     // "" when missing
  std::string message;            // one line for a finding, "" when unchanged
};

// nullopt when the map has no source record. Reads and hashes the drawing (no GDAL needed).
// floorcue::Error only for a malformed record.
[[nodiscard]] std::optional<CadSourceChange> cad_source_changed(const SemanticMap& map);

}  // namespace floorcue
