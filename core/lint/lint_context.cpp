#include "core/lint/lint_context.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

namespace floorcue {

FindingSink::FindingSink(const LintConfig& config, const LintInputs& inputs)
    : config_(config), inputs_(inputs), lines_(inputs.text) {}

bool FindingSink::enabled(std::string_view rule_id) const { return config_.severity_of(rule_id).has_value(); }

void FindingSink::add(std::string_view rule_id, std::string message, const FindingPlace& place) {
  Diagnostic d;
  d.message = std::move(message);
  d.level = place.level;
  d.room_id = place.room_id;
  d.object_id = place.object_id;
  if (place.at_m) {
    d.x_m = place.at_m->x();
    d.y_m = place.at_m->y();
  }
  if (inputs_.native) d.where.pointer = place.pointer;
  add_diagnostic(rule_id, std::move(d));
}

void FindingSink::add_diagnostic(std::string_view rule_id, Diagnostic d) {
  const auto severity = config_.severity_of(rule_id);
  if (!severity) return;
  d.rule = std::string(rule_id);
  d.severity = *severity;
  if (d.where.file.empty()) d.where.file = inputs_.file;
  if (d.where.line == 0 && !d.where.pointer.empty() && inputs_.native)
    d.where.line = lines_.line_of(d.where.pointer);
  findings_.push_back(std::move(d));
}

std::string level_pointer(size_t level) { return "/levels/" + std::to_string(level); }
std::string room_pointer(size_t level, size_t room) {
  return level_pointer(level) + "/rooms/" + std::to_string(room);
}
std::string object_pointer(size_t level, size_t object) {
  return level_pointer(level) + "/objects/" + std::to_string(object);
}

LevelContext::LevelContext(const Level& level, int level_index, const LintConfig& config)
    : level_(level), index_(level_index), config_(config) {}

cv::Mat free_mask_of(const OccupancyGrid& g) {
  cv::Mat m(g.height_px(), g.width_px(), CV_8U);
  const std::vector<int8_t>& v = g.values();
  for (int r = 0; r < g.height_px(); ++r) {
    auto* row = m.ptr<uint8_t>(r);
    const int8_t* src = v.data() + g.index(0, r);
    for (int c = 0; c < g.width_px(); ++c)
      row[c] = OccupancyGrid::classify(src[c]) == CellState::kFree ? 1 : 0;
  }
  return m;
}

cv::Mat robot_fits_mask(const cv::Mat& free, double robot_width_m, double resolution_m_per_px) {
  // Pad by one non-free cell so that the grid's edge counts as an obstacle.
  cv::Mat padded;
  cv::copyMakeBorder(free, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double radius_px = robot_width_m / 2.0 / resolution_m_per_px;
  cv::Mat fits;
  // distanceTransform gives the distance from a cell centre to the nearest non-free cell
  // centre; that cell's edge is half a cell closer. The robot's disc fits when the edge is
  // at least its radius away (a gap of n free cells passes a robot n - 1 cells wide).
  cv::compare(dist(cv::Rect(1, 1, free.cols, free.rows)), radius_px + 0.5, fits, cv::CMP_GE);
  return fits / 255;
}

const cv::Mat& LevelContext::free_mask() {
  if (!free_) free_ = free_mask_of(grid());
  return *free_;
}

const cv::Mat& LevelContext::fits_mask() {
  if (!fits_) fits_ = robot_fits_mask(free_mask(), config_.robot_width_m, grid().resolution_m_per_px());
  return *fits_;
}

const RoomCover& LevelContext::rooms() {
  if (!rooms_) rooms_ = cover_rooms(level_);
  return *rooms_;
}

CellBox LevelContext::cells_touching(const Rect& rect, double margin_m) const {
  const OccupancyGrid& g = grid();
  const Rect r = rect.normalized();
  const double res = g.resolution_m_per_px();
  const double px0 = (r.x_min_m - margin_m - g.origin_m().x()) / res;
  const double px1 = (r.x_max_m + margin_m - g.origin_m().x()) / res;
  const double py0 = (r.y_min_m - margin_m - g.origin_m().y()) / res;
  const double py1 = (r.y_max_m + margin_m - g.origin_m().y()) / res;
  if (!std::isfinite(px0 + px1 + py0 + py1)) return {};
  const double limit = 1e9;  // keeps the casts below defined for absurd coordinates
  auto to_int = [&](double v) { return static_cast<int>(std::clamp(v, -limit, limit)); };
  CellBox b;
  b.c0 = to_int(std::floor(px0));
  b.c1 = std::max(b.c0, to_int(std::ceil(px1)) - 1);
  b.r0 = g.height_px() - to_int(std::ceil(py1));
  b.r1 = std::max(b.r0, g.height_px() - 1 - to_int(std::floor(py0)));
  b.c0 = std::max(b.c0, 0);
  b.r0 = std::max(b.r0, 0);
  b.c1 = std::min(b.c1, g.width_px() - 1);
  b.r1 = std::min(b.r1, g.height_px() - 1);
  return b;
}

std::vector<std::pair<int, int>> LevelContext::rooms_in(const CellBox& box) {
  std::map<int, int> counts;
  const RoomCover& cover = rooms();
  for (int r = box.r0; r <= box.r1; ++r) {
    for (int c = box.c0; c <= box.c1; ++c) {
      const int room = cover.room_at(c, r);
      if (room >= 0) ++counts[room];
    }
  }
  return {counts.begin(), counts.end()};
}

std::vector<int> LevelContext::rooms_facing(const Rect& rect, double margin_m) {
  const CellBox own = cells_touching(rect);
  const CellBox grown = cells_touching(rect, margin_m);
  std::set<int> out;
  if (grown.empty()) return {};
  const cv::Mat& free = free_mask();
  const RoomCover& cover = rooms();
  const auto add_room = [&](int c, int r) {
    if (const int room = cover.room_at(c, r); room >= 0) out.insert(room);
  };
  // Breadth-first through free cells of the grown box, from the free cells of the rectangle.
  const int w = grown.c1 - grown.c0 + 1;
  std::vector<char> seen(static_cast<size_t>(grown.count()), 0);
  std::vector<std::pair<int, int>> queue;
  const auto visit = [&](int c, int r) {
    if (c < grown.c0 || c > grown.c1 || r < grown.r0 || r > grown.r1) return;
    char& s = seen[static_cast<size_t>((r - grown.r0) * w + (c - grown.c0))];
    if (s != 0 || free.at<uint8_t>(r, c) == 0) return;
    s = 1;
    queue.emplace_back(c, r);
  };
  for (int r = own.r0; r <= own.r1; ++r) {
    for (int c = own.c0; c <= own.c1; ++c) visit(c, r);
  }
  if (queue.empty()) {
    for (int r = grown.r0; r <= grown.r1; ++r) {
      for (int c = grown.c0; c <= grown.c1; ++c) {
        if (free.at<uint8_t>(r, c) != 0) add_room(c, r);
      }
    }
    return {out.begin(), out.end()};
  }
  for (size_t i = 0; i < queue.size(); ++i) {
    const auto [c, r] = queue[i];
    add_room(c, r);
    visit(c + 1, r);
    visit(c - 1, r);
    visit(c, r + 1);
    visit(c, r - 1);
  }
  return {out.begin(), out.end()};
}

}  // namespace floorcue
