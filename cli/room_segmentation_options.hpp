#pragma once

#include <CLI/CLI.hpp>

#include <ostream>
#include <string>

#include "core/common/diagnostic.hpp"
#include "core/map/room_segmentation.hpp"

namespace floorcue::cli {

// --door-width, --widening, --min-area and --simplify, shared by `rooms segment` and `new`.
inline void add_room_segmentation_options(CLI::App* sub, RoomSegmentationConfig& c) {
  sub->add_option("--door-width", c.door_width_m,
                  "Openings up to this wide (metres) separate rooms; an area narrower than this "
                  "everywhere (a narrow corridor) joins the rooms it touches")
      ->default_val(c.door_width_m)
      ->check(CLI::PositiveNumber);
  sub->add_option("--widening", c.widening_m,
                  "An opening of any width separates two areas that are both at least this much "
                  "wider than it (metres, 0 = only --door-width separates)")
      ->default_val(c.widening_m)
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--min-area", c.min_room_area_m2, "Regions smaller than this (m2) join a neighbour")
      ->default_val(c.min_room_area_m2)
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--simplify", c.simplify_tolerance_m,
                  "Outline simplification tolerance (metres, 0 = exact pixel outlines)")
      ->default_val(c.simplify_tolerance_m)
      ->check(CLI::NonNegativeNumber);
}

// The segmentation's warnings (a mostly unknown plan, a single room, ...) as
// "warning: SOURCE: level ID: message" lines; the level is named when the map has several.
inline void print_segmentation_warnings(const Diagnostics& warnings, const SemanticMap& map,
                                        const std::string& source, std::ostream& out) {
  for (const Diagnostic& d : warnings) {
    out << to_string(d.severity) << ": " << source << ": ";
    if (d.level && map.levels.size() > 1)
      out << "level " << map.levels[static_cast<size_t>(*d.level)].id << ": ";
    out << d.message << "\n";
  }
}

}  // namespace floorcue::cli
