#include "core/localization/text_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/signs/text_match.hpp"

namespace floorcue {

TextModel::TextModel(const Level& level, const LogHeader& header, const SignReadingConfig& reading,
                     const TextLikelihoodConfig& config)
    : grid_(level.floor_plan.grid), config_(config), cameras_(header.cameras) {
  const auto width = static_cast<size_t>(grid_.width_px());
  for (const Sign& s : level.signs) {
    std::string text = level.sign_text(s);
    const std::vector<size_t> cells = readable_cells(grid_, s, reading);
    if (text.empty() || cells.empty()) continue;
    ReadableSign r{std::move(text), s.position};
    int c0 = grid_.width_px(), r0 = grid_.height_px(), c1 = -1, r1 = -1;
    for (const size_t i : cells) {
      const int c = static_cast<int>(i % width);
      const int row = static_cast<int>(i / width);
      c0 = std::min(c0, c);
      c1 = std::max(c1, c);
      r0 = std::min(r0, row);
      r1 = std::max(r1, row);
    }
    r.col0 = c0;
    r.row0 = r0;
    r.cols = c1 - c0 + 1;
    r.rows = r1 - r0 + 1;
    r.readable.assign(static_cast<size_t>(r.cols * r.rows), 0);
    for (const size_t i : cells) {
      const int c = static_cast<int>(i % width) - c0;
      const int row = static_cast<int>(i / width) - r0;
      r.readable[static_cast<size_t>(row * r.cols + c)] = 1;
    }
    signs_.push_back(std::move(r));
  }
}

std::vector<TextModel::Cue> TextModel::cues(const TextRecord& record, double min_confidence) const {
  std::vector<Cue> out;
  if (record.camera < 0 || static_cast<size_t>(record.camera) >= cameras_.size()) return out;
  const CameraInfo& camera = cameras_[static_cast<size_t>(record.camera)];
  for (const TextRead& read : record.reads) {
    if (read.confidence < min_confidence) continue;
    Cue cue{camera.pose, read.bearing(camera), {}};
    for (size_t s = 0; s < signs_.size(); ++s) {
      const double sim = text_similarity(read.text, signs_[s].text);
      if (sim >= config_.min_similarity) cue.signs.emplace_back(s, sim);
    }
    if (!cue.signs.empty()) out.push_back(std::move(cue));
  }
  return out;
}

void TextModel::reweight(ParticleSet& particles, size_t begin, size_t end, const std::vector<Cue>& cues) const {
  const double two_sigma2 = 2.0 * config_.bearing_sigma_rad * config_.bearing_sigma_rad;
  for (size_t i = begin; i < end; ++i) {
    const Eigen::Vector2i cell = grid_.world_to_cell({particles.x_m[i], particles.y_m[i]});
    double l = 1.0;
    for (const Cue& cue : cues) {
      double best = 0.0;
      for (const auto& [s, sim] : cue.signs) {
        const ReadableSign& sign = signs_[s];
        if (!sign.at(cell.x(), cell.y())) continue;
        double b = 1.0;
        if (cue.bearing_rad) {
          const double yaw = particles.yaw_rad[i] + cue.camera.yaw_rad;
          const double seen = std::atan2(sign.position.y() - particles.y_m[i], sign.position.x() - particles.x_m[i]);
          const double d = wrap_angle(seen - yaw - *cue.bearing_rad);
          b = std::exp(-d * d / two_sigma2);
        }
        best = std::max(best, sim * b);
      }
      l *= config_.epsilon + best;
    }
    particles.weight[i] *= l;
  }
}

}  // namespace floorcue
