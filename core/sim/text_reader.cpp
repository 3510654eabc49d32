#include "core/sim/text_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace floorcue::sim {

namespace {

// Characters a recogniser mixes up, by group.
constexpr std::array<std::string_view, 4> kConfusable = {"0Oo", "1lI", "5S", "8B"};

// Text that hangs in offices but is on no sign of the map.
constexpr std::array<const char*, 12> kStrayText = {"EXIT",    "PUSH",         "PULL", "NO SMOKING",
                                                    "WC",      "Printer",      "Fire", "Meeting 10:00",
                                                    "Recycle", "Authorised only", "Please knock", "Wi-Fi"};

double snap(double v, double step) { return std::round(v / step) * step; }

}  // namespace

std::pair<double, double> noisy_columns(const CameraInfo& ci, double lo, double hi, double sigma_px, Rng& rng) {
  double u_min = ci.cx_px - ci.fx_px * std::tan(hi) + rng.normal(0.0, sigma_px);
  double u_max = ci.cx_px - ci.fx_px * std::tan(lo) + rng.normal(0.0, sigma_px);
  u_min = std::clamp(u_min, 0.0, static_cast<double>(ci.width_px) - 1.0);
  u_max = std::clamp(std::max(u_max, u_min + 1.0), 1.0, static_cast<double>(ci.width_px));
  return {u_min, u_max};
}

TextReaderSim::TextReaderSim(const Level& level, const OccupancyGrid& sight, const TextReaderModel& model)
    : sight_(sight), model_(model) {
  if (!model_.enabled) return;
  for (const Sign& s : level.signs) {
    std::string text = level.sign_text(s);
    if (!text.empty()) plaques_.push_back({s, std::move(text)});
  }
}

double TextReaderSim::confidence(Rng& rng, double mean) const {
  return snap(std::clamp(rng.normal(mean, model_.confidence_sigma), 0.05, 1.0), 0.001);
}

std::string TextReaderSim::garble(const std::string& text, Rng& rng) const {
  std::string out = text;
  if (out.size() > 2 && rng.uniform() < model_.partial_probability) {
    const size_t lose = 1 + rng.below(out.size() / 2);
    if (rng.uniform() < 0.5) {
      out.erase(0, lose);
    } else {
      out.erase(out.size() - lose);
    }
  }
  for (char& c : out) {
    if (rng.uniform() >= model_.confusion_probability) continue;
    for (const std::string_view group : kConfusable) {
      const size_t at = group.find(c);
      if (at == std::string_view::npos) continue;
      c = group[(at + 1 + rng.below(group.size() - 1)) % group.size()];
      break;
    }
  }
  return out;
}

std::vector<TextRead> TextReaderSim::read(const CameraView& camera, const Pose2& cp, Rng& rng) const {
  std::vector<TextRead> out;
  if (!model_.enabled) return out;
  const CameraInfo& ci = *camera.info;
  const Point2 eye(cp.x_m, cp.y_m);
  for (const Plaque& p : plaques_) {
    const Point2 d = p.sign.position - eye;
    const double dist = d.norm();
    const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - cp.yaw_rad);
    if (bearing > camera.left_rad || bearing < camera.right_rad) continue;
    if (!can_read(sight_, p.sign, eye, model_.reading)) continue;
    const double chance = model_.read_probability * (1.0 - 0.5 * dist / model_.reading.max_range_m);
    if (rng.uniform() >= chance) continue;
    // The plaque's two ends, seen from the camera.
    const Point2 along(-std::sin(p.sign.facing_rad), std::cos(p.sign.facing_rad));
    double lo = bearing;
    double hi = bearing;
    for (const double side : {-0.5, 0.5}) {
      const Point2 e = p.sign.position + side * model_.sign_width_m * along - eye;
      const double b = wrap_angle(std::atan2(e.y(), e.x()) - cp.yaw_rad);
      lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
    const auto [u_min, u_max] = noisy_columns(ci, lo, hi, model_.bbox_sigma_px, rng);
    // Door signs hang at about 1.5 m, some 1.2 m above the cameras; the text is 5 cm high.
    const double v_mid = ci.cy_px - ci.fy_px * 1.2 / dist;
    const double half_h = ci.fy_px * 0.025 / dist;
    const double v_min = std::clamp(v_mid - half_h, 0.0, static_cast<double>(ci.height_px) - 1.0);
    const double v_max = std::clamp(v_mid + half_h, v_min + 1.0, static_cast<double>(ci.height_px));
    std::string text = garble(p.text, rng);
    if (text.empty()) continue;
    out.push_back({std::move(text), confidence(rng, model_.confidence_mean),
                   std::array<double, 4>{snap(u_min, 0.1), snap(v_min, 0.1), snap(u_max, 0.1),
                                         snap(v_max, 0.1)},
                   std::nullopt});
  }
  // Text on no sign: Poisson count (Knuth's method), random string and column.
  if (model_.spurious_per_image > 0.0) {
    const double limit = std::exp(-model_.spurious_per_image);
    double prod = rng.uniform();
    while (prod > limit) {
      const double centre = rng.uniform(0.0, ci.width_px);
      const double half = rng.uniform(8.0, 40.0);
      out.push_back({garble(kStrayText[rng.below(kStrayText.size())], rng),
                     confidence(rng, model_.spurious_confidence_mean),
                     std::array<double, 4>{snap(std::max(0.0, centre - half), 0.1), snap(ci.cy_px - 80.0, 0.1),
                                           snap(std::min<double>(ci.width_px, centre + half), 0.1),
                                           snap(ci.cy_px - 60.0, 0.1)},
                     std::nullopt});
      prod *= rng.uniform();
    }
  }
  return out;
}

}  // namespace floorcue::sim
