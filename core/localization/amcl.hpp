#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/common/pose2.hpp"
#include "core/localization/likelihood_field_model.hpp"
#include "core/localization/motion_model.hpp"
#include "core/localization/particle_init.hpp"
#include "core/localization/particle_set.hpp"
#include "core/localization/random.hpp"

namespace floorcue {

// Method `amcl`: nav2 AMCL's algorithm (nav2_amcl, amcl_node.cpp and pf/pf.c) with nav2's
// defaults, the LiDAR-only baseline of the paper (Table III, 0 %). Each field is the nav2
// parameter in its comment.
struct AmclConfig {
  size_t max_particles = 0;          // max_particles, and the initial set's; 0 = LocalizerConfig::particles
  size_t min_particles = 500;        // min_particles (the paper's Table VI tracking: 1,500)
  double pf_err = 0.05;              // pf_err: KLD-sampling's error bound
  double pf_z = 0.99;                // pf_z: used by nav2 as the normal quantile itself (amcl_kld_limit)
  double update_min_d_m = 0.25;      // update_min_d: |dx| or |dy| of odometry (odom frame) ...
  double update_min_a_rad = 0.2;     // update_min_a: ... or |dyaw| before a filter update
  int resample_interval = 1;         // resample_interval: resample every n-th filter update
  double recovery_alpha_slow = 0.0;  // recovery_alpha_slow: 0 = no random injection
  double recovery_alpha_fast = 0.0;  // recovery_alpha_fast
  // alpha1..alpha5, nav2's 0.2 each, no noise floor. nav2's default robot_model_type is
  // "differential"; floorcue uses nav2's "omnidirectional" model because the paper's robot is an
  // omnidirectional KUKA YouBot (Fig. 2), whose motion Sec. III-A models as holonomic: a
  // differential model has no sideways motion to follow.
  OmniMotionConfig motion{0.2, 0.2, 0.2, 0.2, 0.2, {}};
  size_t max_beams = 60;        // max_beams
  LikelihoodFieldConfig laser;  // z_hit, z_rand, sigma_hit, laser_likelihood_max_dist

  // nav2's shouldUpdateFilter: the odometry moved more than update_min_d along the odom
  // frame's x or y, or turned more than update_min_a, since the last filter update.
  [[nodiscard]] bool moved_enough(const Pose2& odom_at_last_update, const Pose2& odom_now) const {
    return std::abs(odom_now.x_m - odom_at_last_update.x_m) > update_min_d_m ||
           std::abs(odom_now.y_m - odom_at_last_update.y_m) > update_min_d_m ||
           std::abs(wrap_angle(odom_now.yaw_rad - odom_at_last_update.yaw_rad)) > update_min_a_rad;
  }
};

// nav2's pf_resample_limit: the particles KLD-sampling wants for k occupied histogram bins,
// ceil((k - 1) / (2 pf_err) * (1 - b + sqrt(b) z)^3) with b = 2 / (9 (k - 1)) (Fox 2003, Eq. 11,
// kld_sample_bound), clamped to [min_count, max_count]; max_count for k <= 1. nav2 plugs pf_z
// (0.99) in as z, where Fox's formula wants the upper 1 - delta quantile of N(0, 1) (2.326 for
// delta = 0.01): a known quirk that asks for far fewer particles. amcl keeps nav2's arithmetic,
// so that it is the baseline users know; floorcue's own KLD-sampling (KldConfig) uses 2.326.
[[nodiscard]] size_t amcl_kld_limit(size_t k, double pf_err, double pf_z, size_t min_count, size_t max_count);

// nav2's w_slow / w_fast (pf_update_sensor, Thrun et al. Table 8.3): running averages of
// w_avg, the mean over the particles of their weights after an observation multiplied them in
// (before normalisation). Each average starts at its first w_avg.
class AmclRecovery {
 public:
  AmclRecovery(double alpha_slow, double alpha_fast) : alpha_slow_(alpha_slow), alpha_fast_(alpha_fast) {}
  void update(double w_avg);
  // The probability of each resampled particle being drawn uniformly: max(0, 1 - w_fast / w_slow)
  // (0 before the first update).
  [[nodiscard]] double injection_probability() const;
  // After a resampling that had injection_probability() > 0 both averages restart (nav2:
  // "to avoid spiraling off into complete randomness").
  void after_resampling();
  [[nodiscard]] double w_slow() const { return w_slow_; }
  [[nodiscard]] double w_fast() const { return w_fast_; }

 private:
  double alpha_slow_;
  double alpha_fast_;
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
};

struct AmclResampleLimits {
  size_t min_count = 500;
  size_t max_count = 5000;
  double pf_err = 0.05;
  double pf_z = 0.99;
};

// nav2's pf_update_resample: draws into `out` one particle at a time, each uniformly from
// `random_poses` with probability `inject_probability`, else from `in` by its (normalised)
// weight (multinomial, as nav2: its comment says the low-variance sampler does not combine
// easily with KLD-sampling), and puts it into the histogram (pose_bin); it stops once the count
// exceeds amcl_kld_limit of the occupied bins, or at max_count. Weights of `out` are uniform.
// Returns how many were drawn uniformly.
size_t amcl_resample(const ParticleSet& in, const AmclResampleLimits& limits, double inject_probability,
                     const CellSampler& random_poses, Rng& rng, ParticleSet& out);

}  // namespace floorcue
