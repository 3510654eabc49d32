// Agreement of the automatic room segmentation with a hand-made one (docs/room-segmentation.md).
//
//   room_segmentation_iou DIR|MAP.floorcue.json [--door-width M] [--widening M] [--min-area M2] [--simplify
//   M]
//                         [--sweep] [--labels-png OUT.png] [--resolution M] [--min-gt-area M2]
//                         [--rooms] [--require-mean IOU] [--skip-absent]
//
// DIR holds JMap.yaml (map_server) and roomseg.png (value = room index + 1, 0 = no room), e.g.
// ../shared/data/hsmcl-jmap; a native map is compared with the rooms of its first level.
// For every hand-made room it prints the automatic room with the
// highest IoU over the free cells, for the label image and for the rasterized room polygons
// (what a map stores). --sweep prints mean/min IoU over a grid of door widths and areas.
//
// A DIR of plans from the benchmark of Bormann et al., "Room segmentation: survey,
// implementation, and analysis" (ICRA 2016), e.g. ../shared/data/ipa-rooms, holds NAME.png and
// its ground truth NAME_gt_segmentation.png (every room a connected white region, doors drawn
// closed). Each plan is read as `floorcue new NAME.png --resolution M` reads it (map_server's
// default thresholds, M = 0.05 by default) and scored by the benchmark's rule: the mean, over
// ground-truth rooms of at least --min-gt-area (1 m2), of each room's best IoU. One line per
// plan, per-room tables with --rooms. --require-mean makes the exit code 1 when a plan's or
// JMap's mean IoU (cells or polygons) is below IOU, so that a test can run this command;
// --skip-absent makes it exit 77 (ctest's "skipped") when DIR does not exist.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "core/map/region_raster.hpp"
#include "core/map/room_segmentation.hpp"

namespace fs = std::filesystem;
using namespace floorcue;

namespace {

struct Args {
  fs::path dir;
  RoomSegmentationConfig config;
  bool sweep = false;
  std::string labels_png;
  double resolution_m_per_px = 0.05;  // of the ipa plans
  double min_gt_area_m2 = 1.0;        // ground-truth rooms scored (ipa plans)
  bool rooms = false;                 // per-room tables for the ipa plans
  double require_mean = 0.0;          // exit 1 when a mean IoU is below this
  bool skip_absent = false;           // exit 77 when `dir` does not exist
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--door-width" && has_value) {
      a.config.door_width_m = std::atof(argv[++i]);
    } else if (arg == "--widening" && has_value) {
      a.config.widening_m = std::atof(argv[++i]);
    } else if (arg == "--min-area" && has_value) {
      a.config.min_room_area_m2 = std::atof(argv[++i]);
    } else if (arg == "--simplify" && has_value) {
      a.config.simplify_tolerance_m = std::atof(argv[++i]);
    } else if (arg == "--labels-png" && has_value) {
      a.labels_png = argv[++i];
    } else if (arg == "--resolution" && has_value) {
      a.resolution_m_per_px = std::atof(argv[++i]);
    } else if (arg == "--min-gt-area" && has_value) {
      a.min_gt_area_m2 = std::atof(argv[++i]);
    } else if (arg == "--require-mean" && has_value) {
      a.require_mean = std::atof(argv[++i]);
    } else if (arg == "--skip-absent") {
      a.skip_absent = true;
    } else if (arg == "--rooms") {
      a.rooms = true;
    } else if (arg == "--sweep") {
      a.sweep = true;
    } else {
      a.dir = arg;
    }
  }
  if (a.dir.empty()) throw Error("usage: room_segmentation_iou DIR [--door-width M] [--min-area M2] ...");
  return a;
}

struct Summary {
  double mean = 0.0;
  double min = 1.0;
  size_t rooms = 0;
};

Summary summarize(const std::vector<RegionMatch>& matches) {
  Summary s;
  for (const RegionMatch& m : matches) {
    s.mean += m.iou / static_cast<double>(matches.size());
    s.min = std::min(s.min, m.iou);
  }
  return s;
}

cv::Mat polygon_labels(const RoomSegmentation& seg, const OccupancyGrid& grid) {
  std::vector<std::pair<int, Polygon>> polygons;
  for (const Room& r : seg.rooms) polygons.emplace_back(r.id, r.region);
  return rasterize_polygons(polygons, grid);
}

// `first_label` is the label the table calls room 0 (roomseg.png: 1; ground-truth regions: 0).
void print_table(const std::vector<RegionMatch>& cells, const std::vector<RegionMatch>& polys,
                 int first_label = 1) {
  std::printf("| hand room (index) | free cells | best automatic room | IoU (cells) | IoU (polygons) |\n");
  std::printf("| ---: | ---: | ---: | ---: | ---: |\n");
  for (size_t i = 0; i < cells.size(); ++i) {
    std::printf("| %d | %d | %d | %.3f | %.3f |\n", cells[i].reference_label - first_label,
                cells[i].reference_cells, cells[i].best_label, cells[i].iou, polys[i].iou);
  }
}

void sweep(const OccupancyGrid& grid, const cv::Mat& reference, const cv::Mat& free,
           const RoomSegmentationConfig& config) {
  std::printf("door_width_m min_area_m2 rooms mean_iou min_iou (widening_m %.2f)\n", config.widening_m);
  for (const double door : {0.8, 1.0, 1.2, 1.4, 1.5, 1.55, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0}) {
    for (const double area : {0.25, 1.0, 4.0}) {
      const RoomSegmentation seg = segment_rooms(grid, {door, area, 0.0, config.widening_m});
      const Summary s = summarize(best_match_iou(reference, seg.labels, free));
      std::printf("%.2f %.1f %zu %.3f %.3f\n", door, area, seg.rooms.size(), s.mean, s.min);
    }
  }
}

// Widths of the widening rule swept at the configured door width and area.
constexpr double kWidenings[] = {0.0, 0.6, 1.0, 1.4, 1.7, 2.0, 2.5, 3.0, 3.5, 4.0};

// The floor plan (walls black, unknown grey) with every automatic room in its own colour.
void write_labels_png(const cv::Mat& labels, const OccupancyGrid& grid, const std::string& path) {
  cv::Mat img(labels.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (int row = 0; row < labels.rows; ++row) {
    for (int col = 0; col < labels.cols; ++col) {
      const auto l = static_cast<unsigned>(labels.at<int>(row, col));
      const CellState s = grid.state(col, row);
      cv::Vec3b& px = img.at<cv::Vec3b>(row, col);
      if (s == CellState::kOccupied) px = cv::Vec3b(0, 0, 0);
      if (s == CellState::kUnknown) px = cv::Vec3b(205, 205, 205);
      if (l > 0) {
        px = cv::Vec3b(static_cast<uchar>(90 + (l * 97) % 160), static_cast<uchar>(90 + (l * 57) % 160),
                       static_cast<uchar>(90 + (l * 151) % 160));
      }
    }
  }
  cv::imwrite(path, img);
}

struct Reference {
  OccupancyGrid grid;
  cv::Mat labels;  // CV_32S, hand-made room index + 1
};

Reference load_reference(const fs::path& path) {
  Reference r;
  if (fs::is_regular_file(path)) {
    SemanticMap map = load_semantic_map(path);
    if (map.levels.empty()) throw Error(path.string() + ": no levels");
    r.grid = map.levels[0].floor_plan.grid;
    r.labels = rasterize_rooms(map.levels[0]);
    return r;
  }
  const MapServerParams params = load_map_server_yaml(path / "JMap.yaml");
  r.grid = load_occupancy_grid(path / params.image, params);
  cv::imread((path / "roomseg.png").string(), cv::IMREAD_GRAYSCALE).convertTo(r.labels, CV_32S);
  if (r.labels.size() != cv::Size(r.grid.width_px(), r.grid.height_px()))
    throw Error("roomseg.png: wrong size");
  return r;
}

// segment_rooms and how long it took: wall clock and the process's CPU time (the benchmark
// machine may be shared, which stretches the first but not the second).
struct TimedSegmentation {
  RoomSegmentation seg;
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

TimedSegmentation timed_segment_rooms(const OccupancyGrid& grid, const RoomSegmentationConfig& config) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  TimedSegmentation t{segment_rooms(grid, config)};
  t.cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return t;
}

void print_warnings(const RoomSegmentation& seg) {
  for (const Diagnostic& d : seg.warnings) std::printf("warning: %s\n", d.message.c_str());
}

// Ground truth of a benchmark plan: every connected (4-neighbour) pure white region is a room.
cv::Mat ground_truth_rooms(const fs::path& file) {
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (image.empty()) throw Error("cannot read the ground truth image", {file.string()});
  cv::Mat white;
  cv::inRange(image, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
  cv::Mat labels;
  cv::connectedComponents(white, labels, 4, CV_32S);
  return labels;
}

// The benchmark's rule: only ground-truth rooms of at least `min_m2` are scored.
std::vector<RegionMatch> scored_rooms(std::vector<RegionMatch> matches, double min_m2, double res) {
  std::erase_if(matches, [&](const RegionMatch& m) { return m.reference_cells * res * res < min_m2; });
  return matches;
}

constexpr const char* kGroundTruthSuffix = "_gt_segmentation.png";

bool is_plan_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) return false;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().ends_with(kGroundTruthSuffix)) return true;
  }
  return false;
}

// Scores every NAME.png beside a NAME_gt_segmentation.png in `dir`; returns the exit code.
int run_plans(const Args& a) {
  std::vector<fs::path> truths;
  for (const auto& entry : fs::directory_iterator(a.dir)) {
    if (entry.path().filename().string().ends_with(kGroundTruthSuffix)) truths.push_back(entry.path());
  }
  std::sort(truths.begin(), truths.end());
  std::printf(
      "door_width_m %.2f, widening_m %.2f, min_room_area_m2 %.2f, simplify_tolerance_m %.3f; %.3f "
      "m/px, ground-truth rooms of at least %.1f m2\n\n",
      a.config.door_width_m, a.config.widening_m, a.config.min_room_area_m2, a.config.simplify_tolerance_m,
      a.resolution_m_per_px, a.min_gt_area_m2);
  std::vector<std::string> lines;
  bool below = false;
  for (const fs::path& truth : truths) {
    const std::string gt_name = truth.filename().string();
    const std::string name = gt_name.substr(0, gt_name.size() - std::string(kGroundTruthSuffix).size());
    MapServerParams params;  // map_server's defaults, as `floorcue new PLAN.png --resolution R`
    params.resolution_m_per_px = a.resolution_m_per_px;
    const OccupancyGrid grid = load_occupancy_grid(a.dir / (name + ".png"), params);
    const cv::Mat reference = ground_truth_rooms(truth);
    if (reference.size() != cv::Size(grid.width_px(), grid.height_px()))
      throw Error("the ground truth is not the size of the plan", {truth.string()});
    const TimedSegmentation t = timed_segment_rooms(grid, a.config);
    const cv::Mat free = free_cells(grid);
    const double res = a.resolution_m_per_px;
    for (const double widening : a.sweep ? std::vector<double>(std::begin(kWidenings), std::end(kWidenings))
                                         : std::vector<double>{}) {
      RoomSegmentationConfig c = a.config;
      c.widening_m = widening;
      const RoomSegmentation seg = segment_rooms(grid, c);
      const Summary s =
          summarize(scored_rooms(best_match_iou(reference, seg.labels, free), a.min_gt_area_m2, res));
      std::printf("%s widening_m %.2f: %zu rooms, mean IoU %.3f, min %.3f\n", name.c_str(), widening,
                  seg.rooms.size(), s.mean, s.min);
    }
    const auto cells = scored_rooms(best_match_iou(reference, t.seg.labels, free), a.min_gt_area_m2, res);
    const auto polys =
        scored_rooms(best_match_iou(reference, polygon_labels(t.seg, grid), free), a.min_gt_area_m2, res);
    int unknown = 0;
    for (int row = 0; row < grid.height_px(); ++row) {
      for (int col = 0; col < grid.width_px(); ++col) unknown += grid.state(col, row) == CellState::kUnknown;
    }
    const Summary sc = summarize(cells);
    const Summary sp = summarize(polys);
    below = below || sc.mean < a.require_mean || sp.mean < a.require_mean;
    char line[512];
    std::snprintf(line, sizeof line,
                  "| %s | %d x %d | %.0f %% | %zu | %zu | %.3f | %.3f | %.3f | %.3f | %.2f | %.2f |",
                  name.c_str(), grid.width_px(), grid.height_px(),
                  100.0 * unknown / (static_cast<double>(grid.width_px()) * grid.height_px()),
                  t.seg.rooms.size(), cells.size(), sc.mean, sc.min, sp.mean, sp.min, t.wall_s, t.cpu_s);
    lines.emplace_back(line);
    if (a.rooms) {
      std::printf("%s:\n", name.c_str());
      print_warnings(t.seg);
      print_table(cells, polys, 0);
      std::printf("\n");
    }
    if (!a.labels_png.empty()) write_labels_png(t.seg.labels, grid, a.labels_png + "-" + name + ".png");
  }
  std::printf(
      "| plan | size (px) | unknown | automatic rooms | ground-truth rooms | mean IoU (cells) | min | "
      "mean IoU (polygons) | min | time (s) | CPU (s) |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const std::string& line : lines) std::printf("%s\n", line.c_str());
  if (below) std::printf("\nmean IoU below %.3f on at least one plan\n", a.require_mean);
  return below ? 1 : 0;
}

int run(const Args& a) {
  if (a.skip_absent && !fs::exists(a.dir)) {
    std::printf("%s not present; skipping\n", a.dir.string().c_str());
    return 77;
  }
  if (is_plan_folder(a.dir)) return run_plans(a);
  const auto [grid, reference] = load_reference(a.dir);
  const cv::Mat free = free_cells(grid);
  if (a.sweep) {
    sweep(grid, reference, free, a.config);
    std::printf("\nwidening_m rooms mean_iou min_iou (door_width_m %.2f)\n", a.config.door_width_m);
    for (const double widening : kWidenings) {
      RoomSegmentationConfig c = a.config;
      c.widening_m = widening;
      const RoomSegmentation seg = segment_rooms(grid, c);
      const Summary s = summarize(best_match_iou(reference, seg.labels, free));
      std::printf("%.2f %zu %.3f %.3f\n", widening, seg.rooms.size(), s.mean, s.min);
    }
    return 0;
  }
  const TimedSegmentation t = timed_segment_rooms(grid, a.config);
  const RoomSegmentation& seg = t.seg;
  const auto cells = best_match_iou(reference, seg.labels, free);
  const auto polys = best_match_iou(reference, polygon_labels(seg, grid), free);
  size_t vertices = 0;
  for (const Room& r : seg.rooms) vertices += r.region.size();
  std::printf(
      "door_width_m %.2f, widening_m %.2f, min_room_area_m2 %.2f, simplify_tolerance_m %.3f: %zu automatic "
      "rooms (%zu polygon vertices), %zu hand-made\n\n",
      a.config.door_width_m, a.config.widening_m, a.config.min_room_area_m2, a.config.simplify_tolerance_m,
      seg.rooms.size(), vertices, cells.size());
  print_warnings(seg);
  print_table(cells, polys);
  const Summary sc = summarize(cells);
  const Summary sp = summarize(polys);
  std::printf("\nIoU cells: mean %.3f, min %.3f; polygons: mean %.3f, min %.3f\n", sc.mean, sc.min, sp.mean,
              sp.min);
  std::printf("segmentation of %d x %d px: %.2f s (CPU %.2f s)\n", grid.width_px(), grid.height_px(),
              t.wall_s, t.cpu_s);
  if (!a.labels_png.empty()) write_labels_png(seg.labels, grid, a.labels_png);
  const bool below = sc.mean < a.require_mean || sp.mean < a.require_mean;
  if (below) std::printf("mean IoU below %.3f\n", a.require_mean);
  return below ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_args(argc, argv));
  } catch (const Error& e) {
    std::fprintf(stderr, "room_segmentation_iou: %s\n", e.what());
    return 2;
  }
}
