#pragma once

#include <vector>

#include <QString>

#include "core/map/semantic_map.hpp"

namespace floorcue::editor {

// "door 12" for one object, "3 objects" for several: what the undo history shows.
[[nodiscard]] QString objects_phrase(const std::vector<Object>& objects);
[[nodiscard]] QString object_phrase(const Object& object);
// "room 3 “Kitchen”" or "room 3" when unnamed.
[[nodiscard]] QString room_phrase(const Room& room);
// "sign 4 “Kitchen”" (what it says on `level`, "sign 4" when it says nothing), "8 signs".
[[nodiscard]] QString sign_phrase(const Level& level, const Sign& sign);
[[nodiscard]] QString signs_phrase(const Level& level, const std::vector<Sign>& signs);

}  // namespace floorcue::editor
