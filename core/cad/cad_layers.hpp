#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cad/cad_drawing.hpp"

namespace floorcue {

// Which layers of a drawing hold what (docs/cad-import.md, "Layers"). Patterns are globs ('*'
// any run of characters, '?' one character), matched against the whole layer name, ignoring case.
// The defaults follow the US National CAD Standard / AIA layer names.
struct CadLayerPatterns {
  // Walls (also windows: a robot cannot pass them, and a window gap would let "outside" in).
  std::vector<std::string> walls{"A-WALL*", "*WALL*", "A-GLAZ*", "*WINDOW*"};
  std::vector<std::string> doors{"A-DOOR*", "*DOOR*"};
  std::vector<std::string> labels{"A-AREA-IDEN", "A-FLOR-IDEN", "*ROOM*"};
  // Never walls, doors or labels, even when another pattern matches: dimensions, notes, title
  // blocks, the layer AutoCAD keeps dimension points on.
  std::vector<std::string> ignored{"*DIM*", "*ANNO*", "*NOTE*", "*TTLB*", "*TITLE*", "DEFPOINTS"};
};

enum class CadLayerRole { kWall, kDoor, kLabel, kIgnored, kUnused };

[[nodiscard]] const char* to_string(CadLayerRole role);

// Glob match of `name` against `pattern`, ignoring ASCII case.
[[nodiscard]] bool glob_match(std::string_view pattern, std::string_view name);
[[nodiscard]] bool matches_any(const std::vector<std::string>& patterns, std::string_view name);

// The role of a layer: ignored first, then walls, doors, labels; unused when nothing matches.
[[nodiscard]] CadLayerRole layer_role(const CadLayerPatterns& patterns, const std::string& layer);

// The drawing's layers for `floorcue cad layers` and the editor's layer lists:
//   {"file", "format", "insunits" (or null), "layers": [{"name", "role", "count", "entities": {type: n}}],
//    "notes": [...]}
[[nodiscard]] nlohmann::ordered_json layers_json(const CadDrawing& drawing, const CadLayerPatterns& patterns);

// "A,B, C" -> {"A", "B", "C"} (empty items dropped), for --wall-layers and friends.
[[nodiscard]] std::vector<std::string> split_patterns(const std::string& text);

}  // namespace floorcue
