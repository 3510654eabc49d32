#pragma once

#include "core/lint/lint_context.hpp"

// The rule families, each in its own file. Each function adds its findings to the sink and
// skips the rules that are off.
namespace floorcue::lint_rules_detail {

// Where a finding about room `room_index` of the level points, and how messages name it.
[[nodiscard]] FindingPlace room_place(const LevelContext& level, size_t room_index);
[[nodiscard]] std::string room_label(const Room& room);
// A length as messages write it: "1.25 m".
[[nodiscard]] std::string metres(double v);

// Whether the robot can drive from each room to another one (FC307, FC310), on a mask of
// the cells where it fits (split into 8-connected areas): kNotChecked for rooms without a
// region or cells, and for every room when fewer than two rooms have space (nothing to
// connect). A room is linked when any of its areas reaches another room, or, with
// `largest_part_only`, when its largest area (most cells in the room) does.
enum class RoomReach { kNotChecked, kNoSpace, kIsolated, kLinked };
[[nodiscard]] std::vector<RoomReach> room_reach(LevelContext& level, const cv::Mat& fits,
                                                bool largest_part_only);

// FC102-FC105, FC401, FC402: references, ids and names, classes (rules_model.cpp).
void check_model(const SemanticMap& map, const LintConfig& config, FindingSink& sink);
// FC201-FC205: object rectangles against the floor plan (rules_objects.cpp).
void check_objects(const SemanticMap& map, LevelContext& level, const LintConfig& config, FindingSink& sink);
// FC301-FC309: rooms and room membership (rules_rooms.cpp, rules_room_space.cpp).
void check_room_fields(const SemanticMap& map, LevelContext& level, FindingSink& sink);
void check_room_space(LevelContext& level, const LintConfig& config, FindingSink& sink);
void check_object_rooms(const SemanticMap& map, LevelContext& level, const LintConfig& config,
                        FindingSink& sink);
// FC501-FC503: the import's warnings (rules_model.cpp).
void report_import_warnings(const LintInputs& inputs, FindingSink& sink);
// FC206, FC310: LiDAR obstacle objects that close a door gap or cut a room off
// (rules_obstacles.cpp).
void check_obstacles(const SemanticMap& map, LevelContext& level, const LintConfig& config,
                     FindingSink& sink);
// FC701-FC705: text signs (rules_signs.cpp).
void check_signs(LevelContext& level, FindingSink& sink);
// FC601 (ambiguity_rule.cpp).
void check_ambiguity(const SemanticMap& map, LevelContext& level, const LintConfig& config,
                     FindingSink& sink);

}  // namespace floorcue::lint_rules_detail
