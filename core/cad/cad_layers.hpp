#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cad/cad_doors.hpp"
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
//   {"file", "format", "insunits" (or null), "roles_from": "patterns" | "guess",
//    "layers": [{"name", "role", "doors_too", "why", "count", "entities": {type: n},
//                "guess": {"role", "doors_too", "reason"}}], "notes": [...]}
// "role" is what the import gives the layer: from `patterns`, or, when `guess` is on and the
// patterns find no walls, the guessed role (cad_layers.hpp; "roles_from" says which).
// "doors_too": the layer's blocks are doors although it is a wall layer. "guess" is there when
// `guess` is on. Door swings are sized with `metres_per_unit`, else with the drawing's $INSUNITS.
[[nodiscard]] nlohmann::ordered_json layers_json(const CadDrawing& drawing, const CadLayerPatterns& patterns,
                                                 bool guess = true,
                                                 std::optional<double> metres_per_unit = std::nullopt);

// "A,B, C" -> {"A", "B", "C"} (empty items dropped), for --wall-layers and friends.
[[nodiscard]] std::vector<std::string> split_patterns(const std::string& text);

// Layer roles for drawings that follow no CAD standard (docs/cad-import.md, "Guessed roles"):
// from the layer's name in several languages, else from what the layer holds. The import uses
// them when the layer patterns find nothing (no walls, or walls that enclose no free space) and
// no layer flag was given; `floorcue cad layers` shows them with the reason.

struct CadLayerGuess {
  std::string layer;
  CadLayerRole role = CadLayerRole::kUnused;
  bool doors_too = false;  // a door/window layer: its linework is walls (windows), swings and blocks doors
  std::string reason;      // e.g. "name: 'wand' (wall)", "contents: 40 straight lines (52.3 m), 98% along the plan's axes"
};

// One guess per layer of drawing.layers, in that order. `metres_per_unit` > 0 sizes door swings
// (DoorSwingOptions radii) and prints lengths in metres; 0 when the unit is not known. Layers that
// `base.ignored` matches stay ignored.
[[nodiscard]] std::vector<CadLayerGuess> guess_layer_roles(const CadDrawing& drawing, double metres_per_unit,
                                                           const CadLayerPatterns& base,
                                                           const DoorSwingOptions& swings = {});

// Patterns that give every layer its guessed role (exact layer names); ignored as in `base`.
[[nodiscard]] CadLayerPatterns patterns_from_guesses(const std::vector<CadLayerGuess>& guesses,
                                                     const CadLayerPatterns& base);

// Whether `patterns` give any linework outside annotations the wall role.
[[nodiscard]] bool patterns_find_walls(const CadDrawing& drawing, const CadLayerPatterns& patterns);

// The word of a wall, window, door or label in a layer name ("Innenwand" -> "wand"), for tests
// and reasons; "" when none. `kind` is "wall", "window", "door", "label", "other" or "ignored".
struct CadLayerWord {
  std::string word;
  std::string kind;
};
[[nodiscard]] std::vector<CadLayerWord> layer_name_words(const std::string& layer);

}  // namespace floorcue
