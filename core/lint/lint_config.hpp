#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/diagnostic.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/map/lidar_obstacles.hpp"

namespace floorcue {

// What a rule is set to: off, or the severity its findings get.
enum class RuleLevel { kOff, kInfo, kWarning, kError };

[[nodiscard]] const char* to_string(RuleLevel level);
// "off", "info", "warning", "error"; nullopt for anything else.
[[nodiscard]] std::optional<RuleLevel> rule_level_from_string(std::string_view text);

// Parameters of the ambiguity rule (FC601); see docs/lint-rules.md for the test.
struct AmbiguityConfig {
  // Two rooms' wall cells must lie within this distance of each other after the transform
  // (symmetric Hausdorff distance of the walls). A few cells: what a beam-end model with
  // sigma 0.3 m (paper's code: 6 px at 0.05 m) cannot resolve.
  double geometry_tolerance_m = 0.2;
  // Two object rectangles of the same class match when their Hausdorff distance after the
  // transform is at most this: the paper's rectangles were off by up to 1.25 m (Sec. III-B).
  double semantic_tolerance_m = 1.25;
  // Mirror images count as congruent (the definition). A perfect range sensor could
  // tell an asymmetric room from its mirror image; set false to require rigid motions only.
  bool allow_mirror = true;
  // Rooms with less free space than this are not compared (slivers, shafts).
  double min_room_area_m2 = 1.0;
};

// The linter's configuration (lint.json, schemas/lint-config.schema.json). Every field has
// the default used when the file does not set it.
struct LintConfig {
  // Severity overrides by rule id; rules not listed keep their default severity.
  std::map<std::string, RuleLevel, std::less<>> rule_levels;
  // Width of the robot (its footprint's diameter): the robot fits in a cell whose distance
  // to the nearest occupied or unknown cell is at least half of it (FC205, FC307). The
  // paper's Kuka YouBot base is 0.38 m wide; 0.5 m leaves a margin.
  double robot_width_m = 0.5;
  // Object rectangles are grown by this when deciding which rooms they touch (FC308, FC601):
  // doors and wall-mounted objects lie in the wall, outside free-space room regions.
  double room_margin_m = 0.25;
  // FC309: a room holds part of an object when at least this share of the rectangle's
  // cells lies in it.
  double multi_room_min_share = 0.1;
  // FC309: classes that may straddle rooms (a door joins two rooms).
  std::vector<std::string> straddling_classes{"door"};
  // FC401: class names treated as dynamic in addition to classes marked dynamic in the map
  // (the paper's stability analysis, Table I: people, chairs, cardboard).
  std::vector<std::string> dynamic_classes{"person", "people", "chair", "chairs", "cardboard"};
  // FC206, FC310: LiDAR obstacle objects are painted into the floor plan grown by this, as
  // the localizer does (its lidar.obstacle_margin_m; the paper's code pads by 0.15 m).
  double lidar_obstacle_margin_m = kDefaultLidarObstacleMarginM;
  // FC206: the classes whose objects are doors (the gap in the wall the robot drives through).
  std::vector<std::string> door_classes{"door"};
  // FC305: overlaps of room regions smaller than this are ignored.
  double room_overlap_tolerance_m2 = 0.05;
  // FC306: connected free areas outside every room smaller than this are ignored.
  double uncovered_free_min_area_m2 = 1.0;
  // FC205: maximum ray length; 0 = unlimited, as in the paper's visibility maps.
  double visibility_max_range_m = 0.0;
  AmbiguityConfig ambiguity;

  // The severity a rule's findings get, or nullopt when the rule is off.
  [[nodiscard]] std::optional<Severity> severity_of(const LintRule& rule) const;
  [[nodiscard]] std::optional<Severity> severity_of(std::string_view rule_id) const;
};

// Parses lint.json; floorcue::Error names the file, line and JSON pointer of a problem
// (unknown keys and unknown rule ids are errors, so that typos do not pass silently).
[[nodiscard]] LintConfig parse_lint_config(std::string_view text, const std::string& file);
[[nodiscard]] LintConfig load_lint_config(const std::string& path);

// Applies "ID=off|info|warning|error" (ID may also be the rule's name); throws
// floorcue::Error naming the assignment when it is malformed.
void set_rule_level(LintConfig& config, std::string_view assignment);

}  // namespace floorcue
