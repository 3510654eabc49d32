#include "core/localization/resampling.hpp"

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
