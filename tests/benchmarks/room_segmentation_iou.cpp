// Agreement of the automatic room segmentation with a hand-made one (docs/room-segmentation.md).
//
//   room_segmentation_iou DIR|MAP.floorcue.json [--door-width M] [--min-area M2] [--simplify M]
//                         [--sweep] [--labels-png OUT.png]
//
// DIR holds JMap.yaml (map_server) and roomseg.png (value = room index + 1, 0 = no room), e.g.
// ../shared/data/hsmcl-jmap; a native map is compared with the rooms of its first level.
// For every hand-made room it prints the automatic room with the
// highest IoU over the free cells, for the label image and for the rasterized room polygons
// (what a map stores). --sweep prints mean/min IoU over a grid of door widths and areas.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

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
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--door-width" && has_value) {
      a.config.door_width_m = std::atof(argv[++i]);
    } else if (arg == "--min-area" && has_value) {
      a.config.min_room_area_m2 = std::atof(argv[++i]);
    } else if (arg == "--simplify" && has_value) {
      a.config.simplify_tolerance_m = std::atof(argv[++i]);
    } else if (arg == "--labels-png" && has_value) {
      a.labels_png = argv[++i];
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

void print_table(const std::vector<RegionMatch>& cells, const std::vector<RegionMatch>& polys) {
  std::printf("| hand room (index) | free cells | best automatic room | IoU (cells) | IoU (polygons) |\n");
  std::printf("| ---: | ---: | ---: | ---: | ---: |\n");
  for (size_t i = 0; i < cells.size(); ++i) {
    std::printf("| %d | %d | %d | %.3f | %.3f |\n", cells[i].reference_label - 1, cells[i].reference_cells,
                cells[i].best_label, cells[i].iou, polys[i].iou);
  }
}

void sweep(const OccupancyGrid& grid, const cv::Mat& reference, const cv::Mat& free) {
  std::printf("door_width_m min_area_m2 rooms mean_iou min_iou\n");
  for (const double door : {0.8, 1.0, 1.2, 1.4, 1.5, 1.55, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0}) {
    for (const double area : {0.25, 1.0, 4.0}) {
      const RoomSegmentation seg = segment_rooms(grid, {door, area, 0.0});
      const Summary s = summarize(best_match_iou(reference, seg.labels, free));
      std::printf("%.2f %.1f %zu %.3f %.3f\n", door, area, seg.rooms.size(), s.mean, s.min);
    }
  }
}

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

int run(const Args& a) {
  const auto [grid, reference] = load_reference(a.dir);
  const cv::Mat free = free_cells(grid);
  if (a.sweep) {
    sweep(grid, reference, free);
    return 0;
  }
  const RoomSegmentation seg = segment_rooms(grid, a.config);
  const auto cells = best_match_iou(reference, seg.labels, free);
  const auto polys = best_match_iou(reference, polygon_labels(seg, grid), free);
  size_t vertices = 0;
  for (const Room& r : seg.rooms) vertices += r.region.size();
  std::printf(
      "door_width_m %.2f, min_room_area_m2 %.2f, simplify_tolerance_m %.3f: %zu automatic rooms "
      "(%zu polygon vertices), %zu hand-made\n\n",
      a.config.door_width_m, a.config.min_room_area_m2, a.config.simplify_tolerance_m, seg.rooms.size(),
      vertices, cells.size());
  print_table(cells, polys);
  const Summary sc = summarize(cells);
  const Summary sp = summarize(polys);
  std::printf("\nIoU cells: mean %.3f, min %.3f; polygons: mean %.3f, min %.3f\n", sc.mean, sc.min, sp.mean,
              sp.min);
  if (!a.labels_png.empty()) write_labels_png(seg.labels, grid, a.labels_png);
  return 0;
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
