#pragma once

#include <cstddef>
#include <vector>

#include "core/localization/random.hpp"

namespace floorcue {

// Divides the weights by their sum and returns the sum (0 leaves them untouched).
double normalize_weights(std::vector<double>& weights);

// Effective sample size 1 / sum w_i^2 of normalised weights (N for uniform weights, 1 when
// one particle has all the weight).
[[nodiscard]] double effective_sample_size(const std::vector<double>& weights);

// Low-variance (systematic) resampling (Thrun et al., Probabilistic Robotics, Table 4.4):
// `count` indices into `weights` (normalised), drawn with one random offset r in [0, 1/count):
// index i is chosen floor(count * w_i) or ceil(count * w_i) times. The walk never reads past
// the last weight, whatever the rounding of the cumulative sum.
[[nodiscard]] std::vector<size_t> low_variance_resample(const std::vector<double>& weights, size_t count, Rng& rng);

}  // namespace floorcue

namespace floorcue {

struct ParticleSet;

// KLD-sampling (Fox, "Adapting the sample size in particle filters through KLD-sampling",
// IJRR 2003; nav2 AMCL's pf_resample_limit): the number of particles that bounds, with
// probability 1 - delta, the K-L divergence between the sample-based and the true posterior
// by epsilon, where k histogram bins of (x, y, yaw) are occupied. Many particles while the
// belief is spread (global localization), few while tracking.
struct KldConfig {
  // Off by default. Issue 27 asked for it on wherever it keeps the results; it does not yet:
  // on, the demo office's kidnapped robot (KidnappedRobot.IsFoundAgainWithin30Seconds) is
  // found again and then settles in a congruent room 4 m away, and the JMap experiment is the
  // same only within its noise (docs/localizer.md, "Resampling and recovery").
  bool enabled = false;
  double epsilon = 0.05;            // the K-L error bound (AMCL's pf_err)
  double z = 2.326;                 // upper 1 - delta quantile of N(0, 1), delta = 0.01 (AMCL's pf_z = 0.99)
  double bin_xy_m = 0.5;            // histogram bin size in x and y (AMCL: 0.5 m)
  double bin_yaw_rad = 0.17453293;  // ... and yaw (AMCL: 10 degrees)
  // Never fewer; the most is the config's count. AMCL's 500 made tracking on the CARMEN runs
  // 2-7 mm less accurate than 2,000 (and lost fhw with seed 2); 2,000 keeps their tables.
  size_t min_particles = 2000;
};

// Fox 2003, Eq. (11): n = (k - 1) / (2 epsilon) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3;
// 0 for k <= 1.
[[nodiscard]] size_t kld_sample_bound(size_t k, double epsilon, double z);

// Indices into `particles`, drawn by their (normalised) weights: a low-variance sample of max_count in random
// order, cut where its count reaches the KLD bound of the bins its first draws occupy (and at
// least min_particles). Every draw comes from `rng`.
[[nodiscard]] std::vector<size_t> kld_resample(const ParticleSet& particles, const KldConfig& config,
                                               size_t max_count, Rng& rng);

}  // namespace floorcue
