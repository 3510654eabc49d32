#pragma once

#include <cstddef>
#include <vector>

#include "core/localization/lidar_scan.hpp"
#include "core/localization/particle_set.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// nav2 AMCL's laser_model_type "likelihood_field", with nav2's defaults (its parameter names in
// the comments).
struct LikelihoodFieldConfig {
  double z_hit = 0.5;        // z_hit: weight of the Gaussian around the nearest obstacle
  double z_rand = 0.5;       // z_rand: weight of the uniform random reading over [0, range_max]
  double sigma_hit_m = 0.2;  // sigma_hit
  double max_dist_m = 2.0;   // laser_likelihood_max_dist: the distance field is truncated here
};

// The likelihood field model of nav2 AMCL (Thrun et al., Probabilistic Robotics, Table 6.3, with
// nav2's combination). Each beam end point scores
//   pz = z_hit exp(-d^2 / (2 sigma_hit^2)) + z_rand / range_max,
// d the distance from its cell to the nearest occupied cell truncated at max_dist (an end point
// off the map counts as max_dist), and a scan scores p = 1 + sum_k pz_k^3: nav2's ad hoc
// combination ("works well, though"), not the product of the beams. Beams at or beyond
// range_max must already be left out (nav2 skips them; ScanAssembler can drop them).
class LikelihoodFieldModel {
 public:
  // `range_max_m` is the lidar's (nav2: the scan's range_max) and sets z_rand's density.
  LikelihoodFieldModel(const OccupancyGrid& grid, LikelihoodFieldConfig config, double range_max_m);

  // pz of one beam end point in the map frame.
  [[nodiscard]] double beam_probability(double x_m, double y_m) const;
  // p = 1 + sum pz^3 for a scan (end points in base) seen from `pose`; 1 for an empty scan.
  [[nodiscard]] double likelihood(const Pose2& pose, const BeamEnds& ends) const;
  // weight[i] *= likelihood(pose i) for particles [begin, end).
  void reweight(ParticleSet& particles, size_t begin, size_t end, const BeamEnds& ends) const;

  [[nodiscard]] const LikelihoodFieldConfig& config() const { return config_; }

 private:
  LikelihoodFieldConfig config_;
  int width_ = 0;
  int height_ = 0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double cells_per_m_ = 0.0;
  // pz per cell, rows from the BOTTOM (row = floor((y - oy) / res)), plus one last entry for
  // "off the map".
  std::vector<double> pz_;
};

}  // namespace floorcue
