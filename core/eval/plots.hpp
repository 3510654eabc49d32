#pragma once

#include <opencv2/core.hpp>

#include "core/eval/runner.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// The pictures of an evaluation report (BGR, for write_png). Deterministic: the same result
// gives the same pixels.

// Display colour of a method in every plot.
[[nodiscard]] Rgb method_color(Method method);

// The map with the ground truth of log `log` and each method's first-run estimate, with a legend.
[[nodiscard]] cv::Mat plot_trajectories(const SemanticMap& map, const EvaluationResult& result, size_t log);

// Translation error over log time of each method's first run on log `log`, with the
// convergence radius as a horizontal line. Errors above the axis are drawn at its top.
[[nodiscard]] cv::Mat plot_errors(const EvaluationResult& result, size_t log);

// One bar per method: the success rate over all logs and runs.
[[nodiscard]] cv::Mat plot_success(const EvaluationResult& result);

}  // namespace floorcue
