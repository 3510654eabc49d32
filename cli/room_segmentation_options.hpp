#pragma once

#include <CLI/CLI.hpp>

#include "core/map/room_segmentation.hpp"

namespace floorcue::cli {

// --door-width, --min-area and --simplify, shared by `rooms segment` and `new`.
inline void add_room_segmentation_options(CLI::App* sub, RoomSegmentationConfig& c) {
  sub->add_option("--door-width", c.door_width_m,
                  "Openings up to this wide (metres) separate rooms; an area narrower than this "
                  "everywhere (a narrow corridor) joins the rooms it touches")
      ->default_val(c.door_width_m)
      ->check(CLI::PositiveNumber);
  sub->add_option("--min-area", c.min_room_area_m2, "Regions smaller than this (m2) join a neighbour")
      ->default_val(c.min_room_area_m2)
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--simplify", c.simplify_tolerance_m,
                  "Outline simplification tolerance (metres, 0 = exact pixel outlines)")
      ->default_val(c.simplify_tolerance_m)
      ->check(CLI::NonNegativeNumber);
}

}  // namespace floorcue::cli
