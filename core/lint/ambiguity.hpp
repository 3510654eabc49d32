#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/lint/lint_config.hpp"
#include "core/lint/room_cover.hpp"

namespace floorcue {

// The ambiguity test behind FC601: which rooms a LiDAR + object-detection localizer cannot
// tell apart (paper Sec. I, Fig. 1: floor plans are highly symmetric; semantic cues break
// the symmetry only where the objects differ).
//
// 1. Shape. A room's shape is its free space: the free cells inside its region. Its walls
//    are those free cells with a 4-neighbour that is occupied, unknown or off the grid —
//    what the LiDAR sees from inside. Cuts of the region through free space (door gaps
//    into a corridor) are not walls, so a door gap in a different place is a difference.
// 2. Congruence. Two rooms are aligned at the centroids of their free space and compared
//    under each candidate orthogonal transform: rotations by multiples of 90 degrees, the
//    rotations that align their principal axes (rooms at any angle), each optionally after
//    a mirror. They are congruent under a transform when every wall cell of each lies
//    within geometry_tolerance_m of a wall cell of the other (symmetric Hausdorff distance
//    of the wall sets, looked up in distance transforms of the walls, to within half a cell).
// 3. Content. Static objects (not dynamic classes) count for every room whose free space
//    their rectangle, grown by room_margin_m, reaches without crossing a wall
//    (LevelContext::rooms_facing): a door for both rooms it joins, a desk against a thin
//    wall not for the room behind it. Two congruent rooms are indistinguishable when, under
//    one of the transforms that make them congruent, their objects can be paired one to one
//    with equal classes and every pair's rectangles (one transformed) lie within
//    semantic_tolerance_m Hausdorff distance: as far as the paper's hand-made rectangles
//    were off. The pairing is a bipartite matching per class (Kuhn's augmenting paths).
// 4. Groups. Rooms are clustered by congruence against one representative per cluster (so
//    the work is linear in the number of rooms for a building of identical offices); all
//    alignments between two members are derived through the representative's own
//    symmetries. Indistinguishable pairs are joined into groups (connected components).

// A rotation or a reflection about the origin (an orthogonal 2x2 matrix).
using Orthogonal2 = Eigen::Matrix2d;

struct RoomShape {
  int room_index = -1;
  double area_m2 = 0.0;                // free cells in the region
  Point2 centroid_m = Point2::Zero();  // of those cells
  std::vector<Point2> walls_m;         // wall cell centres relative to the centroid
  double principal_angle_rad = 0.0;
  bool has_principal_axis = false;  // false when the free space is (nearly) isotropic
  // Distance (metres) from a point relative to the centroid to the nearest wall cell;
  // +infinity beyond the field's margin.
  [[nodiscard]] double wall_distance_m(const Point2& p) const;

  // The distance transform of the walls, a patch around them in the grid's cell lattice.
  cv::Mat distance_px;
  Point2 patch_origin_m = Point2::Zero();  // centre of patch pixel (0, 0), relative to centroid
  double resolution_m_per_px = 0.05;
};

[[nodiscard]] RoomShape make_room_shape(int room_index, const std::vector<CellSpan>& spans,
                                        const cv::Mat& free, const OccupancyGrid& grid, double tolerance_m);

// Transforms T (about the centroids) under which `b` is congruent to T(a); empty when none.
[[nodiscard]] std::vector<Orthogonal2> congruences(const RoomShape& a, const RoomShape& b,
                                                   const AmbiguityConfig& config);

// An object as the content test sees it: class and rectangle corners relative to the
// room's centroid.
struct PlacedObject {
  int object_id = 0;
  std::string class_name;
  std::array<Point2, 4> corners;  // counter-clockwise
};

// Hausdorff distance between two convex quadrilaterals (attained at a vertex of one of them).
[[nodiscard]] double hausdorff_distance(const std::array<Point2, 4>& p, const std::array<Point2, 4>& q);

// True when `b`'s objects pair one to one with `t` applied to `a`'s, class by class, within
// `tolerance_m`.
[[nodiscard]] bool layouts_match(const std::vector<PlacedObject>& a, const std::vector<PlacedObject>& b,
                                 const Orthogonal2& t, double tolerance_m);

struct RoomContent {
  RoomShape shape;
  std::vector<PlacedObject> objects;
};

// Groups (room indices, ascending) of rooms that are congruent and whose content matches;
// rooms with less free space than min_room_area_m2 or without walls take no part.
[[nodiscard]] std::vector<std::vector<int>> ambiguous_groups(const std::vector<RoomContent>& rooms,
                                                             const AmbiguityConfig& config);

}  // namespace floorcue
