#include "core/localization/amcl.hpp"

#include <algorithm>
#include <set>

#include "core/localization/cluster_estimate.hpp"
#include "core/localization/resampling.hpp"

namespace floorcue {

size_t amcl_kld_limit(size_t k, double pf_err, double pf_z, size_t min_count, size_t max_count) {
  if (k <= 1) return max_count;
  return std::clamp(kld_sample_bound(k, pf_err, pf_z), min_count, max_count);
}

void AmclRecovery::update(double w_avg) {
  w_slow_ = w_slow_ == 0.0 ? w_avg : w_slow_ + alpha_slow_ * (w_avg - w_slow_);
  w_fast_ = w_fast_ == 0.0 ? w_avg : w_fast_ + alpha_fast_ * (w_avg - w_fast_);
}

double AmclRecovery::injection_probability() const {
  if (!(w_slow_ > 0.0)) return 0.0;
  return std::max(0.0, 1.0 - w_fast_ / w_slow_);
}

void AmclRecovery::after_resampling() {
  if (injection_probability() > 0.0) w_slow_ = w_fast_ = 0.0;
}

size_t amcl_resample(const ParticleSet& in, const AmclResampleLimits& limits, double inject_probability,
                     const CellSampler& random_poses, Rng& rng, ParticleSet& out) {
  const size_t n = in.size();
  out.resize(limits.max_count);
  if (n == 0 || limits.max_count == 0) {
    out.resize(0);
    return 0;
  }
  std::vector<double> cumulative(n);
  double c = 0.0;
  for (size_t i = 0; i < n; ++i) cumulative[i] = c += in.weight[i];
  std::set<PoseBin> bins;
  size_t injected = 0;
  size_t count = 0;
  while (count < limits.max_count) {
    Pose2 pose;
    if (rng.uniform() < inject_probability) {
      pose = random_poses.sample(rng);
      ++injected;
    } else {
      // The first particle whose cumulative weight exceeds r (the last one should rounding leave
      // the sum below r).
      const double r = rng.uniform() * c;
      const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), r);
      pose = in.pose(std::min(n - 1, static_cast<size_t>(it - cumulative.begin())));
    }
    out.set_pose(count++, pose);
    bins.insert(pose_bin(pose));
    if (count > amcl_kld_limit(bins.size(), limits.pf_err, limits.pf_z, limits.min_count, limits.max_count))
      break;
  }
  out.resize(count);
  out.set_uniform_weights();
  return injected;
}

}  // namespace floorcue
