#include "core/map/room_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <sstream>
#include <string>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "core/common/diagnostic.hpp"
#include "core/common/error.hpp"
#include "core/map/region_raster.hpp"

namespace floorcue {

namespace {

// A plan with at least this share of unknown cells gets a warning that says so.
constexpr double kMostlyUnknownFraction = 0.5;

void validate(const RoomSegmentationConfig& c) {
  if (!(c.door_width_m > 0.0)) {
    throw Error("room segmentation: door width must be > 0 m, got " + std::to_string(c.door_width_m));
  }
  if (!(c.min_room_area_m2 >= 0.0)) {
    throw Error("room segmentation: minimum room area must be >= 0 m2, got " +
                std::to_string(c.min_room_area_m2));
  }
  if (!(c.widening_m >= 0.0)) {
    throw Error("room segmentation: widening must be >= 0 m, got " + std::to_string(c.widening_m));
  }
  if (!(c.simplify_tolerance_m >= 0.0)) {
    throw Error("room segmentation: simplify tolerance must be >= 0 m, got " +
                std::to_string(c.simplify_tolerance_m));
  }
}

// Distance of every free cell to the nearest non-free cell, in pixels (centre to centre);
// the outside of the grid counts as wall.
cv::Mat clearance_px(const cv::Mat& free) {
  cv::Mat padded;
  cv::copyMakeBorder(free, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return dist(cv::Rect(1, 1, free.cols, free.rows)).clone();
}

// `free` plus the islands: 8-connected pieces of wall that touch neither the grid's border nor
// extend further than `max_extent_px` (the diagonal of their bounding box: pillars, columns,
// furniture drawn into the plan). They must not split the room around them into two seeds, so
// clearance is measured as if they were not there. Growth still only labels truly free cells.
// The limit is on extent, not area: a thin wall segment of a dashed wall (office plans draw
// walls with door gaps as separate strokes) covers few cells but is a wall, not a pillar.
cv::Mat free_without_islands(const cv::Mat& free, double max_extent_px) {
  cv::Mat walls = (free == 0);
  cv::Mat pieces;
  cv::Mat stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(walls, pieces, stats, centroids, 8, CV_32S);
  std::vector<bool> island(static_cast<size_t>(n), false);
  for (int l = 1; l < n; ++l) {
    const int x = stats.at<int>(l, cv::CC_STAT_LEFT);
    const int y = stats.at<int>(l, cv::CC_STAT_TOP);
    const int w = stats.at<int>(l, cv::CC_STAT_WIDTH);
    const int h = stats.at<int>(l, cv::CC_STAT_HEIGHT);
    const bool touches_border = x == 0 || y == 0 || x + w == free.cols || y + h == free.rows;
    island[static_cast<size_t>(l)] = !touches_border && std::hypot(w, h) <= max_extent_px;
  }
  cv::Mat out = free.clone();
  for (int i = 0; i < free.rows * free.cols; ++i) {
    if (island[static_cast<size_t>(pieces.at<int>(i))]) out.at<uchar>(i) = 1;
  }
  return out;
}

// When two parts of the free space meet at a neck: the neck's clearance and the peak clearance
// of the part with the lower peak, in pixels.
struct Neck {
  double neck_px;
  double lower_peak_px;
};

// Which necks separate rooms (docs/room-segmentation.md, "Seeds"): an opening of up to a door
// width whose both sides are wider than it (the door rule), or any opening that both sides
// exceed in width by at least the widening (for wide passages between large rooms).
struct SeparationRule {
  double door_threshold_px;  // clearance of the middle of a door-wide opening
  double widening_px;        // clearance that both sides must rise above a neck; 0 = no rule

  [[nodiscard]] bool separates(const Neck& n) const {
    return (n.neck_px <= door_threshold_px && n.lower_peak_px > door_threshold_px) ||
           (widening_px > 0.0 && n.lower_peak_px - n.neck_px >= widening_px);
  }
};

int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x) {
    const auto i = static_cast<size_t>(x);
    parent[i] = parent[static_cast<size_t>(parent[i])];
    x = parent[i];
  }
  return x;
}

// Seeds: one cell per room, found on the component tree of the clearance (the passable cells
// added in order of decreasing clearance, 4-connected; Najman and Couprie's union-find
// construction). Where two parts meet, the part with the lower peak survives as a seed of its
// own if the rule says the neck separates them, and is absorbed otherwise (the elder rule of
// persistence; the widening rule is Grimaud's selection of markers by their dynamics). The
// highest peak of every connected area is always a seed. Labels 1..N in row-major order.
cv::Mat seed_labels(const cv::Mat& passable, const cv::Mat& clearance, const SeparationRule& rule) {
  const int w = clearance.cols;
  const int n = clearance.rows * clearance.cols;
  std::vector<int> order;
  for (int i = 0; i < n; ++i) {
    if (passable.at<uchar>(i) != 0) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const float ca = clearance.at<float>(a);
    const float cb = clearance.at<float>(b);
    return ca != cb ? ca > cb : a < b;
  });
  std::vector<int> parent(static_cast<size_t>(n), -1);
  std::vector<int> peak_cell(static_cast<size_t>(n), -1);  // per root: its highest cell
  std::vector<bool> seed(static_cast<size_t>(n), false);
  for (const int i : order) {
    parent[static_cast<size_t>(i)] = i;
    peak_cell[static_cast<size_t>(i)] = i;
    const int col = i % w;
    const int neighbours[] = {col > 0 ? i - 1 : -1, col + 1 < w ? i + 1 : -1, i - w, i + w};
    for (const int j : neighbours) {
      if (j < 0 || j >= n || parent[static_cast<size_t>(j)] < 0) continue;
      int a = find_root(parent, i);
      int b = find_root(parent, j);
      if (a == b) continue;
      const int pa = peak_cell[static_cast<size_t>(a)];
      const int pb = peak_cell[static_cast<size_t>(b)];
      // b is the part with the lower peak (ties: the later cell).
      if (clearance.at<float>(pa) < clearance.at<float>(pb) ||
          (clearance.at<float>(pa) == clearance.at<float>(pb) && pa > pb)) {
        std::swap(a, b);
      }
      const int lower = peak_cell[static_cast<size_t>(b)];
      if (rule.separates({static_cast<double>(clearance.at<float>(i)),
                          static_cast<double>(clearance.at<float>(lower))})) {
        seed[static_cast<size_t>(lower)] = true;
      }
      parent[static_cast<size_t>(b)] = a;
    }
  }
  cv::Mat seeds(clearance.size(), CV_32S, cv::Scalar(0));
  int next = 0;
  for (int i = 0; i < n; ++i) {
    if (parent[static_cast<size_t>(i)] == i)
      seed[static_cast<size_t>(peak_cell[static_cast<size_t>(i)])] = true;
  }
  for (int i = 0; i < n; ++i) {
    if (seed[static_cast<size_t>(i)]) seeds.at<int>(i) = ++next;
  }
  return seeds;
}

// Grows `labels` (seeds, 0 = unlabelled) over the free cells, highest clearance first
// (priority flood). Ties go to the cell queued first, so the result is deterministic.
void grow(cv::Mat& labels, const cv::Mat& free, const cv::Mat& clearance) {
  using Entry = std::tuple<float, int64_t, int>;  // clearance, -queue order, cell index
  std::priority_queue<Entry> queue;
  int64_t order = 0;
  const int w = labels.cols;
  const int n = labels.rows * labels.cols;
  for (int i = 0; i < n; ++i) {
    if (labels.at<int>(i) > 0) queue.emplace(clearance.at<float>(i), -order++, i);
  }
  while (!queue.empty()) {
    const int i = std::get<2>(queue.top());
    queue.pop();
    const int col = i % w;
    const int neighbours[] = {col > 0 ? i - 1 : -1, col + 1 < w ? i + 1 : -1, i - w, i + w};
    for (const int j : neighbours) {
      if (j < 0 || j >= n || labels.at<int>(j) != 0 || free.at<uchar>(j) == 0) continue;
      labels.at<int>(j) = labels.at<int>(i);
      queue.emplace(clearance.at<float>(j), -order++, j);
    }
  }
}

// Cells per label (index = label).
std::vector<int> label_areas(const cv::Mat& labels, int max_label) {
  std::vector<int> areas(static_cast<size_t>(max_label) + 1, 0);
  for (int i = 0; i < labels.rows * labels.cols; ++i) ++areas[static_cast<size_t>(labels.at<int>(i))];
  return areas;
}

// Keeps the seeds whose grown region has at least `min_cells` cells, renumbered 1..M in
// order; returns the number kept.
int keep_large_seeds(cv::Mat& seeds, const cv::Mat& grown, int max_label, double min_cells) {
  const std::vector<int> areas = label_areas(grown, max_label);
  std::vector<int> renumber(areas.size(), 0);
  int kept = 0;
  for (size_t l = 1; l < areas.size(); ++l) {
    if (areas[l] > 0 && areas[l] >= min_cells) renumber[l] = ++kept;
  }
  for (int i = 0; i < seeds.rows * seeds.cols; ++i) {
    seeds.at<int>(i) = renumber[static_cast<size_t>(seeds.at<int>(i))];
  }
  return kept;
}

// Renumbers labels 1..N in row-major order of their first cell.
void number_by_first_cell(cv::Mat& labels) {
  std::map<int, int> renumber;
  for (int i = 0; i < labels.rows * labels.cols; ++i) {
    int& l = labels.at<int>(i);
    if (l == 0) continue;
    l = renumber.try_emplace(l, static_cast<int>(renumber.size()) + 1).first->second;
  }
}

// "61 %" of `part` in `whole`.
std::string percent(double part, double whole) {
  return std::to_string(static_cast<int>(std::lround(whole > 0.0 ? 100.0 * part / whole : 0.0))) + " %";
}

std::string square_metres(double m2) { return std::to_string(std::lround(m2)) + " m2"; }

// 1.7 -> "1.7", 0.25 -> "0.25".
std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// What a user must know about the result: a plan that is mostly unknown (grey), one without
// free space, and a single room, which is what a plan whose doors are not closed looks like.
Diagnostics segmentation_warnings(const OccupancyGrid& grid, const cv::Mat& free, const RoomSegmentation& seg,
                                  const RoomSegmentationConfig& config) {
  const double cells = static_cast<double>(grid.width_px()) * grid.height_px();
  const double cell_m2 = grid.resolution_m_per_px() * grid.resolution_m_per_px();
  const double free_count = cv::countNonZero(free);
  double unknown = 0.0;
  for (int row = 0; row < grid.height_px(); ++row) {
    for (int col = 0; col < grid.width_px(); ++col)
      unknown += grid.state(col, row) == CellState::kUnknown ? 1 : 0;
  }
  Diagnostics out;
  const auto warn = [&](std::string message) {
    out.push_back(Diagnostic{"SEGMENT", Severity::kWarning, std::move(message), {}, {}, {}, {}, {}, {}});
  };
  if (unknown >= kMostlyUnknownFraction * cells) {
    warn(percent(unknown, cells) +
         " of the floor plan is unknown (grey: neither free nor occupied under "
         "the map_server thresholds); unknown cells count as walls and outside, so only the free space (" +
         percent(free_count, cells) + ", " + square_metres(free_count * cell_m2) + ") was segmented, into " +
         std::to_string(seg.rooms.size()) + " rooms");
  }
  if (free_count == 0.0) {
    warn("the floor plan has no free cells (" + percent(unknown, cells) + " unknown, " +
         percent(cells - unknown, cells) + " occupied), so there is nothing to segment: no rooms");
  } else if (seg.rooms.empty()) {
    warn("no free area of the floor plan covers the minimum room area (" + number(config.min_room_area_m2) +
         " m2): no rooms");
  } else if (seg.rooms.size() == 1) {
    warn("the whole free space (" + square_metres(free_count * cell_m2) +
         ") became one room: no opening separates parts of it. If the plan has several rooms, check that "
         "its walls are dark enough to be occupied and its doors narrower than the door width (" +
         number(config.door_width_m) + " m, --door-width)");
  }
  return out;
}

}  // namespace

cv::Mat free_cells(const OccupancyGrid& grid) {
  cv::Mat free(grid.height_px(), grid.width_px(), CV_8U, cv::Scalar(0));
  for (int row = 0; row < grid.height_px(); ++row) {
    for (int col = 0; col < grid.width_px(); ++col) {
      if (grid.state(col, row) == CellState::kFree) free.at<uchar>(row, col) = 1;
    }
  }
  return free;
}

RoomSegmentation segment_rooms(const OccupancyGrid& grid, const RoomSegmentationConfig& config) {
  validate(config);
  RoomSegmentation out;
  if (grid.empty()) return out;
  const double res = grid.resolution_m_per_px();
  const cv::Mat free = free_cells(grid);
  // Islands that fit in a door-wide circle (a pillar, a cabinet) do not split rooms.
  const double door_px = config.door_width_m / res;
  const cv::Mat passable = free_without_islands(free, door_px);
  const cv::Mat clearance = clearance_px(passable);
  // An opening of n free cells has clearance at most floor((n + 1) / 2) px in its middle, so
  // a threshold of (n_door + 1) / 2 closes every opening of up to n_door = width / res cells.
  // Widths are twice the clearance: the widening in clearance is half the widening in width.
  const SeparationRule rule{(door_px + 1.0) / 2.0, config.widening_m / res / 2.0};
  cv::Mat seeds = seed_labels(passable, clearance, rule);
  double max_label = 0.0;
  cv::minMaxLoc(seeds, nullptr, &max_label);
  cv::Mat grown = seeds.clone();
  grow(grown, passable, clearance);
  grown.setTo(0, free == 0);
  keep_large_seeds(seeds, grown, static_cast<int>(max_label), config.min_room_area_m2 / (res * res));
  grow(seeds, passable, clearance);
  seeds.setTo(0, free == 0);
  number_by_first_cell(seeds);
  out.labels = seeds;
  for (LabelPolygon& lp : polygons_from_labels(out.labels, grid, config.simplify_tolerance_m)) {
    out.rooms.push_back(Room{lp.label, "", "", std::move(lp.polygon)});
  }
  out.warnings = segmentation_warnings(grid, free, out, config);
  return out;
}

std::vector<size_t> resegment_rooms(SemanticMap& map, const RoomSegmentationConfig& config,
                                    Diagnostics* warnings) {
  validate(config);
  for (const Level& level : map.levels) {
    if (level.floor_plan.grid.empty()) {
      throw Error("level '" + level.id + "': its floor plan is not loaded, so rooms cannot be segmented",
                  {map.path.string()});
    }
  }
  std::vector<std::vector<Room>> per_level;
  for (const Level& level : map.levels) {
    RoomSegmentation seg = segment_rooms(level.floor_plan.grid, config);
    for (Diagnostic& d : seg.warnings) {
      d.level = static_cast<int>(per_level.size());
      if (warnings != nullptr) warnings->push_back(std::move(d));
    }
    per_level.push_back(std::move(seg.rooms));
  }
  std::vector<size_t> counts;
  int next_id = 1;
  for (size_t i = 0; i < map.levels.size(); ++i) {
    for (Room& room : per_level[i]) room.id = next_id++;
    counts.push_back(per_level[i].size());
    map.levels[i].rooms = std::move(per_level[i]);
  }
  return counts;
}

std::vector<RegionMatch> best_match_iou(const cv::Mat& reference, const cv::Mat& candidate,
                                        const cv::Mat& mask) {
  if (reference.size() != candidate.size() || reference.size() != mask.size() || reference.type() != CV_32S ||
      candidate.type() != CV_32S || mask.type() != CV_8U) {
    throw Error("best_match_iou: images must have the same size (CV_32S labels, CV_8U mask)");
  }
  std::map<int, int> ref_cells;
  std::map<int, int> cand_cells;
  std::map<std::pair<int, int>, int> both;
  for (int i = 0; i < reference.rows * reference.cols; ++i) {
    if (mask.at<uchar>(i) == 0) continue;
    const int r = reference.at<int>(i);
    const int c = candidate.at<int>(i);
    if (r > 0) ++ref_cells[r];
    if (c > 0) ++cand_cells[c];
    if (r > 0 && c > 0) ++both[{r, c}];
  }
  std::vector<RegionMatch> out;
  for (const auto& [r, cells] : ref_cells) out.push_back(RegionMatch{r, 0, 0.0, cells});
  for (const auto& [rc, inter] : both) {
    const int ref_label = rc.first;  // clang 14 cannot capture a structured binding
    RegionMatch& m = *std::find_if(out.begin(), out.end(),
                                   [&](const RegionMatch& x) { return x.reference_label == ref_label; });
    const double iou = static_cast<double>(inter) / (m.reference_cells + cand_cells[rc.second] - inter);
    if (iou > m.iou) {
      m.iou = iou;
      m.best_label = rc.second;
    }
  }
  return out;
}

}  // namespace floorcue
