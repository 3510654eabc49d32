#pragma once

#include <vector>

#include "core/audit/audit.hpp"
#include "core/audit/triangulation.hpp"
#include "core/common/pose2.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// A camera of one frame: its pose in the map and its field of view (bearings of the first
// and the last image column, in the camera frame).
struct CameraView {
  Pose2 pose_m;
  double left_rad = 0.0;
  double right_rad = 0.0;
};

// One instant of one log at which cameras delivered images.
struct AuditFrame {
  int log = 0;
  double t_s = 0.0;
  std::vector<CameraView> cameras;
};

// The audit's input, in the map: frames, and a ray per confident detection of a static class
// (Sec. III-D, III-E: below its class's tau or of a dynamic class a detection is no cue; people
// therefore never make findings).
struct Observations {
  std::vector<AuditFrame> frames;
  std::vector<BearingRay> rays;
};

// Fills `summaries` (one per log). floorcue::Error naming the log for poses off the level.
[[nodiscard]] Observations collect_observations(const SemanticMap& map, const Level& level,
                                                const std::vector<AuditLog>& logs, const AuditConfig& config,
                                                std::vector<AuditedLog>& summaries);

// Whether nothing occupied lies between `from` and `to` (the last `tolerance_m` before `to`
// excepted: a wall-mounted object sits in its wall).
[[nodiscard]] bool in_line_of_sight(const OccupancyGrid& grid, const Point2& from, const Point2& to,
                                    double tolerance_m);

// The evidence of the rays `rays` (indices into obs.rays).
[[nodiscard]] Evidence evidence_of(const Observations& obs, const std::vector<int>& rays);

}  // namespace floorcue
