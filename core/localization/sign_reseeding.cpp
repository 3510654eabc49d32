#include "core/localization/sign_reseeding.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/signs/text_match.hpp"

namespace floorcue {

SignReseeder::SignReseeder(const Level& level, const LogHeader& header, const TextConfig& config)
    : grid_(level.floor_plan.grid), config_(config), cameras_(header.cameras) {
  for (const CameraInfo& c : header.cameras) camera_poses_.push_back(c.pose);
  for (const Sign& s : level.signs) {
    const std::string text = level.sign_text(s);
    if (text.empty()) continue;
    ReadableSign r{s.position, {}, readable_cells(grid_, s, config_.reading)};
    for (const size_t cell : r.indices) {
      const auto w = static_cast<size_t>(grid_.width_px());
      r.cells.push_back(grid_.cell_center(static_cast<int>(cell % w), static_cast<int>(cell / w)));
    }
    if (r.cells.empty()) continue;  // lint FC704: never read
    texts_.push_back(text);
    signs_.push_back(std::move(r));
  }
}

size_t SignReseeder::apply(const TextRecord& record, ParticleSet& particles, Rng& rng, double explained_weight) {
  if (signs_.empty() || record.camera < 0 || static_cast<size_t>(record.camera) >= cameras_.size()) return 0;
  const Pose2& cam = camera_poses_[static_cast<size_t>(record.camera)];
  size_t replaced = 0;
  for (const TextRead& read : record.reads) {
    if (read.confidence < config_.min_confidence) continue;
    std::vector<size_t> matched = paper_text_matches(read.text, texts_);
    if (matched.empty()) continue;
    // The paper's code acts on a match only when the (camera, match) pair is new: one sign in
    // view of a camera for many frames re-seeds once.
    std::pair<int, std::vector<size_t>> key{record.camera, matched};
    if (last_match_ && *last_match_ == key) continue;
    last_match_ = std::move(key);
    const size_t n = particles.size();
    if (explained_weight >= 0.0) {
      double explained = 0.0;
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector2i c = grid_.world_to_cell({particles.x_m[i], particles.y_m[i]});
        if (!grid_.contains(c.x(), c.y())) continue;
        const size_t index = grid_.index(c.x(), c.y());
        const bool readable = std::any_of(matched.begin(), matched.end(), [&](size_t m) {
          return std::binary_search(signs_[m].indices.begin(), signs_[m].indices.end(), index);
        });
        if (readable) explained += particles.weight[i];
      }
      if (explained >= explained_weight) continue;
    }
    const auto count = std::min(n, static_cast<size_t>(std::llround(config_.injection_ratio * static_cast<double>(n))));
    if (count == 0) continue;
    // The weakest `count` particles, lowest index first among equals (deterministic).
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count - 1), order.end(),
                     [&](size_t a, size_t b) {
                       return particles.weight[a] != particles.weight[b] ? particles.weight[a] < particles.weight[b]
                                                                          : a < b;
                     });
    const std::optional<double> bearing = read.bearing(cameras_[static_cast<size_t>(record.camera)]);
    const double res = grid_.resolution_m_per_px();
    for (size_t k = 0; k < count; ++k) {
      const ReadableSign& sign = signs_[matched[rng.below(matched.size())]];
      const Point2 c = sign.cells[rng.below(sign.cells.size())];
      const Point2 p = c + Point2(rng.uniform(-0.5, 0.5) * res, rng.uniform(-0.5, 0.5) * res);
      // The camera looks at the sign at the read's bearing: world bearing of the sign =
      // robot yaw + camera yaw + read bearing. Without a bearing, the sign is straight ahead.
      const Point2 to_sign = sign.position - p;
      const double yaw = std::atan2(to_sign.y(), to_sign.x()) - cam.yaw_rad - bearing.value_or(0.0) +
                         rng.normal(0.0, config_.yaw_sigma_rad);
      particles.set_pose(order[k], {p.x(), p.y(), wrap_angle(yaw)});
      particles.weight[order[k]] = 1.0 / static_cast<double>(n);
    }
    const double sum = std::accumulate(particles.weight.begin(), particles.weight.end(), 0.0);
    for (double& w : particles.weight) w /= sum;
    replaced += count;
  }
  return replaced;
}

}  // namespace floorcue
