#pragma once

#include <optional>
#include <vector>

#include "core/localization/camera_model.hpp"
#include "core/log/log_records.hpp"

namespace floorcue {

// Beam end points in the robot's base frame (metres), the input of the beam-end model.
struct BeamEnds {
  std::vector<float> x_m;
  std::vector<float> y_m;
  [[nodiscard]] size_t size() const { return x_m.size(); }
  void push_back(double x, double y) {
    x_m.push_back(static_cast<float>(x));
    y_m.push_back(static_cast<float>(y));
  }
};

// One LiDAR observation: the most recent scan of every lidar of the rig merged into the base
// frame through each lidar's mounting pose (Sec. III-C; the reference's scan merger). Beams
// without a valid return (null, NaN, outside [range_min, range_max]) are skipped.
struct MergedScan {
  double t_s = 0.0;  // time of the newest scan in it
  BeamEnds ends;
};

// Collects scans into merged observations. A merged scan is complete when every lidar of the
// header has contributed one scan; when a lidar delivers a second scan before the others have
// delivered theirs, the scans collected so far are emitted first (a lidar that stopped does
// not stall the filter). With one lidar, every scan is a merged scan.
class ScanAssembler {
 public:
  // `drop_max_range`: a return at exactly range_max counts as no return too (nav2 AMCL's
  // likelihood field skips every beam at or beyond range_max: many drivers report "nothing
  // seen" as range_max).
  explicit ScanAssembler(const LogHeader& header, bool drop_max_range = false);
  // Returns up to two merged scans completed by this record, oldest first.
  [[nodiscard]] std::vector<MergedScan> add(const ScanRecord& scan);

 private:
  [[nodiscard]] MergedScan take_pending();

  std::vector<LidarInfo> lidars_;
  bool drop_max_range_ = false;
  std::vector<std::optional<ScanRecord>> pending_;  // per lidar
  size_t pending_count_ = 0;
};

// The end point of every valid beam of `scan`, in base; without those at range_max when
// `drop_max_range`.
void append_beam_ends(const LidarInfo& lidar, const ScanRecord& scan, BeamEnds& out,
                      bool drop_max_range = false);

// Drops the beams whose end point lies inside any of `cones` (dynamic objects, end of
// Sec. III-E: a person in front of the robot is not a wall).
[[nodiscard]] BeamEnds mask_beams(const BeamEnds& ends, const std::vector<DetectionCone>& cones);

// At most `max_beams` beams, evenly spread over the input order (beam i of the result is
// input beam floor(i * n / max_beams)); all of them when there are fewer.
[[nodiscard]] BeamEnds subsample_beams(const BeamEnds& ends, size_t max_beams);

}  // namespace floorcue
