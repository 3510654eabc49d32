#include "core/map/room_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <string>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/map/region_raster.hpp"

namespace floorcue {

namespace {

void validate(const RoomSegmentationConfig& c) {
  if (!(c.door_width_m > 0.0)) {
    throw Error("room segmentation: door width must be > 0 m, got " + std::to_string(c.door_width_m));
  }
  if (!(c.min_room_area_m2 >= 0.0)) {
    throw Error("room segmentation: minimum room area must be >= 0 m2, got " +
                std::to_string(c.min_room_area_m2));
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
// more than `max_island_cells` cells (pillars, columns, furniture drawn into the plan). They
// must not split the room around them into two seeds, so clearance is measured as if they
// were not there. Growth still only labels truly free cells.
cv::Mat free_without_islands(const cv::Mat& free, double max_island_cells) {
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
    island[static_cast<size_t>(l)] =
        !touches_border && stats.at<int>(l, cv::CC_STAT_AREA) <= max_island_cells;
  }
  cv::Mat out = free.clone();
  for (int i = 0; i < free.rows * free.cols; ++i) {
    if (island[static_cast<size_t>(pieces.at<int>(i))]) out.at<uchar>(i) = 1;
  }
  return out;
}

// Seeds: 4-connected areas with clearance above `threshold_px`, connected across islands
// (`passable` = free plus islands) and then cut back to the free cells, so the inside of a
// small free-standing wall (a cup-shaped niche) stays part of the room around it; then one
// seed for every free area that holds none. Labels 1..N in row-major order of the first cell.
cv::Mat seed_labels(const cv::Mat& free, const cv::Mat& passable, const cv::Mat& clearance,
                    double threshold_px) {
  const cv::Mat open = (clearance > threshold_px) & passable;
  cv::Mat seeds;
  int next = cv::connectedComponents(open, seeds, 4, CV_32S);
  seeds.setTo(0, free == 0);
  cv::Mat areas;
  const int n_areas = cv::connectedComponents(free, areas, 4, CV_32S);
  std::vector<bool> seeded(static_cast<size_t>(n_areas), false);
  for (int i = 0; i < free.rows * free.cols; ++i) {
    if (seeds.at<int>(i) > 0) seeded[static_cast<size_t>(areas.at<int>(i))] = true;
  }
  std::vector<int> extra(static_cast<size_t>(n_areas), 0);
  for (int i = 0; i < free.rows * free.cols; ++i) {
    const auto a = static_cast<size_t>(areas.at<int>(i));
    if (a == 0 || seeded[a]) continue;
    if (extra[a] == 0) extra[a] = next++;
    seeds.at<int>(i) = extra[a];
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
  // Islands up to a door-wide square (a pillar, a cabinet) do not split rooms.
  const double door_px = config.door_width_m / res;
  const cv::Mat passable = free_without_islands(free, door_px * door_px);
  const cv::Mat clearance = clearance_px(passable);
  // An opening of n free cells has clearance at most floor((n + 1) / 2) px in its middle, so
  // a threshold of (n_door + 1) / 2 closes every opening of up to n_door = width / res cells.
  cv::Mat seeds = seed_labels(free, passable, clearance, (config.door_width_m / res + 1.0) / 2.0);
  double max_label = 0.0;
  cv::minMaxLoc(seeds, nullptr, &max_label);
  cv::Mat grown = seeds.clone();
  grow(grown, free, clearance);
  keep_large_seeds(seeds, grown, static_cast<int>(max_label), config.min_room_area_m2 / (res * res));
  grow(seeds, free, clearance);
  number_by_first_cell(seeds);
  out.labels = seeds;
  for (LabelPolygon& lp : polygons_from_labels(out.labels, grid, config.simplify_tolerance_m)) {
    out.rooms.push_back(Room{lp.label, "", "", std::move(lp.polygon)});
  }
  return out;
}

std::vector<size_t> resegment_rooms(SemanticMap& map, const RoomSegmentationConfig& config) {
  validate(config);
  for (const Level& level : map.levels) {
    if (level.floor_plan.grid.empty()) {
      throw Error("level '" + level.id + "': its floor plan is not loaded, so rooms cannot be segmented",
                  {map.path.string()});
    }
  }
  std::vector<std::vector<Room>> per_level;
  for (const Level& level : map.levels)
    per_level.push_back(segment_rooms(level.floor_plan.grid, config).rooms);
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
