#pragma once

#include <cstddef>
#include <vector>

#include "core/localization/beam_end_kernels.hpp"
#include "core/localization/distance_field.hpp"
#include "core/localization/lidar_scan.hpp"
#include "core/localization/particle_set.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

struct BeamEndConfig {
  // sigma_obs of Eq. (1), metres. Table II's 6.0 is in map cells in the paper's code: 6 cells
  // of 0.05 m = 0.3 m. floorcue's default is 0.1 m: with the geometric mean over the beams
  // (Eq. 6) a scan weighs like one beam, and 0.3 m cannot hold a cloud against real odometry
  // (five real runs of ../shared/data/carmen, docs/localizer.md); `floorcue calibrate` fits it.
  double sigma_obs_m = 0.1;
  // The distance transform is truncated at r_max, metres. Table II prints 15.0 m; the paper's
  // code uses 15 cells = 0.75 m at 0.05 m per cell. floorcue's default is 0.45 m: a beam that
  // hits something unmapped (people, exhibits) costs the same everywhere once it is r_max from
  // every wall, and at 0.75 m such beams rewarded wrong poses near other walls (carmen fhw).
  double r_max_m = 0.45;
  EdtObstacles obstacles = EdtObstacles::kBoundary;
};

// The beam end point model (paper Sec. III-C, Eq. 1) on a metric Euclidean distance
// transform truncated at r_max, combined over the beams of a scan by the product of experts
// (Eq. 6, the geometric mean):
//   p(z | x) = prod_k p_L(z_k | x)^(1/K) = N * exp(-(1/K) sum_k min(edt(z^_k), r_max)^2 / (2 sigma^2))
// with N = 1 / (sqrt(2 pi) sigma). A beam end outside the map is at distance r_max.
class BeamEndModel {
 public:
  BeamEndModel(const OccupancyGrid& grid, BeamEndConfig config);

  // Eq. (1) for one beam end point in the map frame.
  [[nodiscard]] double beam_likelihood(double x_m, double y_m) const;
  // min(edt, r_max) at a beam end point in the map frame, metres (r_max outside the map).
  [[nodiscard]] double truncated_distance_m(double x_m, double y_m) const;
  // Eq. (1) + (6) for a scan (end points in base) seen from `pose`; 1 for an empty scan.
  [[nodiscard]] double likelihood(const Pose2& pose, const BeamEnds& ends) const;
  // weight[i] *= likelihood(pose i) for particles [begin, end).
  void reweight(ParticleSet& particles, size_t begin, size_t end, const BeamEnds& ends) const;
  // The same with the given kernel (core/localization/beam_end_kernels.hpp): the same bits on
  // every path. The one above uses active_simd_path().
  void reweight(ParticleSet& particles, size_t begin, size_t end, const BeamEnds& ends, SimdPath path) const;

  [[nodiscard]] const DistanceField& distance_field() const { return edt_; }
  [[nodiscard]] const BeamEndConfig& config() const { return config_; }

 private:
  BeamEndConfig config_;
  DistanceField edt_;
  int width_ = 0;
  int height_ = 0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double cells_per_m_ = 0.0;
  double norm_ = 1.0;  // 1 / (sqrt(2 pi) sigma)
  // min(edt, r_max)^2 / (2 sigma^2) per cell, rows from the BOTTOM (row = floor((y - oy) /
  // res)), plus one last entry for "outside the map".
  std::vector<float> cost_;
  [[nodiscard]] float cost_at(double x_m, double y_m) const;
};

}  // namespace floorcue
