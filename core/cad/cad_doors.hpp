#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/cad/cad_drawing.hpp"
#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// Where a door block sits in its wall (docs/cad-import.md, "Doors"). A door block draws the leaf
// and its swing, so its outline covers the opening and the swing area beside it; the door object
// of the semantic map is the opening itself: the gap between the two wall ends, as deep as the wall.
struct DoorGapOptions {
  double search_m = 0.5;             // how far beyond the block's outline wall ends are looked for
  double max_wall_thickness_m = 0.6; // a band of gap rows thicker than this is not a wall
  double min_width_ratio = 0.5;      // gap width / door width accepted, door width = the longer
  double max_width_ratio = 1.6;      //   side of the block's outline
};

// The opening in `walls` (CV_8U, frame-sized, 255 = wall) that the door whose block outline is
// `door_box_m` stands in: for a wall along x, the run of rows just as thick as the wall in which,
// seen from the middle of the outline, wall cells lie left and right at a gap width that suits the
// door; along y the same with columns. The gap's cells, as a rectangle in metres on cell edges;
// nullopt when no wall gap fits.
[[nodiscard]] std::optional<Rect> find_door_gap(const cv::Mat& walls, const OccupancyGrid& frame,
                                                const Rect& door_box_m, const DoorGapOptions& options = {});

// Doors drawn without blocks (docs/cad-import.md, "Doors"): a swing ARC centred on the hinge,
// which is the end of a wall line, and usually the leaf, a line from the hinge to one end of the
// arc. The door may be drawn open by any angle (90 degrees, or 15 to 30 when drawn partly open):
// the arc's other end is where the leaf closes, at the opposite wall end (the jamb), so the
// opening runs from the hinge to the jamb and is about as wide as the radius. Two swings whose
// closing ends meet are a double door; its opening runs from one hinge to the other.

struct DoorSwingOptions {
  double min_radius_m = 0.3;     // leaves narrower than this are cupboard doors or drawing noise
  double max_radius_m = 1.6;     // wider than a wide single leaf (1.3 m) with a margin
  double min_sweep_deg = 5.0;    // a swing drawn almost closed still shows a few degrees
  double max_sweep_deg = 100.0;  // a quarter circle and a little: wider arcs are curved walls
  double snap_m = 0.06;          // hinge and leaf ends may miss by this much (plus 5% of the radius)
  double jamb_reach_m = 0.15;    // the jamb may lie this far (plus 10% of the radius) from the arc's end
};

struct CadDoorSwing {
  Point2 hinge_m = Point2::Zero();  // the wall end the door turns on (for a double door: one of them)
  Point2 jamb_m = Point2::Zero();   // the opposite wall end (for a double door: the other hinge)
  double radius_m = 0.0;
  double sweep_deg = 0.0;           // how far open it is drawn
  bool double_door = false;
  bool jamb_found = false;          // false: the jamb is the arc's closing end (no wall end there)
  std::string handle;               // the (first) arc's handle
  std::vector<const CadEntity*> pieces;  // the arcs and leaves: door, not wall
};

// The door swings among `linework` (entities in drawing units, `metres_per_unit` s): arcs that
// fit the options, centred on the end of another line or polyline (not the leaf), with a leaf or
// a wall end at one of their ends. Blocks are not looked at (they are doors already).
[[nodiscard]] std::vector<CadDoorSwing> find_door_swings(const std::vector<const CadEntity*>& linework,
                                                         double metres_per_unit,
                                                         const DoorSwingOptions& options = {});

}  // namespace floorcue
