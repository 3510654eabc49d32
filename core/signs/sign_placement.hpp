#pragma once

#include <string>
#include <vector>

#include "core/map/semantic_map.hpp"
#include "core/signs/sign_reading.hpp"

namespace floorcue {

struct SignPlacement {
  std::vector<Sign> placed;         // new signs, ids from map.next_sign_id()
  std::vector<std::string> skipped; // "Room name: why", for named rooms that got none
};

// A door sign for every named room of `level` that has no sign yet (corridors excepted: the
// doors they touch are other rooms' doors), where such signs hang:
// on the wall beside the room's door, on the side the room is entered from, facing away from
// the room. The door is a `door_class` object whose rectangle touches the room's region; the
// sign goes `offset_m` past the door's edge along the wall, on the side it can be read from
// more floor (as `reading` says). A room without a door, or whose door has no wall beside it, is skipped, saying why.
// The level's floor plan grid must be loaded.
[[nodiscard]] SignPlacement place_door_signs(const SemanticMap& map, size_t level_index,
                                             const std::string& door_class = "door", double offset_m = 0.3,
                                             const SignReadingConfig& reading = {});

}  // namespace floorcue
