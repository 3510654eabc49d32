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
