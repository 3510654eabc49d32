#include "core/localization/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "core/localization/particle_set.hpp"

namespace floorcue {

double normalize_weights(std::vector<double>& weights) {
  double sum = 0.0;
  for (double w : weights) sum += w;
  if (sum > 0.0) {
    const double inv = 1.0 / sum;
    for (double& w : weights) w *= inv;
  }
  return sum;
}

double effective_sample_size(const std::vector<double>& weights) {
  double sum_sq = 0.0;
  for (double w : weights) sum_sq += w * w;
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

std::vector<size_t> low_variance_resample(const std::vector<double>& weights, size_t count, Rng& rng) {
  std::vector<size_t> out;
  if (weights.empty() || count == 0) return out;
  out.reserve(count);
  const double step = 1.0 / static_cast<double>(count);
  const double r = rng.uniform() * step;
  const size_t last = weights.size() - 1;
  size_t i = 0;
  double c = weights[0];
  for (size_t m = 0; m < count; ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > c && i < last) {
      ++i;
      c += weights[i];
    }
    out.push_back(i);
  }
  return out;
}

}  // namespace floorcue

namespace floorcue {

size_t kld_sample_bound(size_t k, double epsilon, double z) {
  if (k <= 1) return 0;
  const double km1 = static_cast<double>(k - 1);
  const double a = 2.0 / (9.0 * km1);
  const double c = 1.0 - a + std::sqrt(a) * z;
  return static_cast<size_t>(std::ceil(km1 / (2.0 * epsilon) * c * c * c));
}

std::vector<size_t> kld_resample(const ParticleSet& particles, const KldConfig& config, size_t max_count,
                                 Rng& rng) {
  const size_t n = particles.size();
  if (n == 0 || max_count == 0) return {};
  // A low-variance sample of the most particles, in random order: every prefix of it is a
  // sample of the belief too (drawn without replacement from a stratified one, so with less
  // variance than i.i.d. draws).
  std::vector<size_t> out = low_variance_resample(particles.weight, max_count, rng);
  for (size_t i = out.size(); i > 1; --i) std::swap(out[i - 1], out[rng.below(i)]);
  const auto bin = [&](size_t i) {
    // 21 bits each: bins of 0.5 m cover +-500 km, and yaw has at most 36 + 1 bins.
    const auto q = [](double v, double size) {
      return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v / size)) & 0x1FFFFF);
    };
    return q(particles.x_m[i], config.bin_xy_m) << 42 | q(particles.y_m[i], config.bin_xy_m) << 21 |
           q(particles.yaw_rad[i], config.bin_yaw_rad);
  };
  // Fox's loop over that sample: stop once the count reaches the bound of the bins seen so far.
  std::unordered_set<uint64_t> bins;
  size_t limit = std::min(max_count, std::max<size_t>(config.min_particles, 1));
  size_t count = 0;
  for (; count < limit; ++count) {
    if (bins.insert(bin(out[count])).second) {
      limit = std::min(max_count, std::max(config.min_particles, kld_sample_bound(bins.size(), config.epsilon, config.z)));
    }
  }
  out.resize(count);
  return out;
}

}  // namespace floorcue
