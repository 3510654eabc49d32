#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/diagnostic.hpp"
#include "core/common/json_text.hpp"
#include "core/lint/lint.hpp"
#include "core/lint/room_cover.hpp"

namespace floorcue {

// Where a finding points: every part is optional.
struct FindingPlace {
  std::optional<int> level;
  std::optional<int> room_id;
  std::optional<int> object_id;
  std::string pointer;  // JSON pointer into the native file
  std::optional<Point2> at_m;
};

// Collects findings: applies the configured severity (drops rules that are off), and fills
// in the file and, from the JSON pointer, the line.
class FindingSink {
 public:
  FindingSink(const LintConfig& config, const LintInputs& inputs);
  [[nodiscard]] bool enabled(std::string_view rule_id) const;
  void add(std::string_view rule_id, std::string message, const FindingPlace& place = {});
  // Adds a finding that already carries its location (import warnings, schema violations).
  void add_diagnostic(std::string_view rule_id, Diagnostic d);
  [[nodiscard]] Diagnostics take() { return std::move(findings_); }

 private:
  const LintConfig& config_;
  const LintInputs& inputs_;
  JsonLineIndex lines_;
  Diagnostics findings_;
};

// JSON pointers of model elements in the native file (the loader keeps the file's order).
[[nodiscard]] std::string level_pointer(size_t level);
[[nodiscard]] std::string room_pointer(size_t level, size_t room);
[[nodiscard]] std::string object_pointer(size_t level, size_t object);

// Inclusive cell box [c0, c1] x [r0, r1], clipped to the grid; empty when c0 > c1.
struct CellBox {
  int c0 = 0;
  int r0 = 0;
  int c1 = -1;
  int r1 = -1;
  [[nodiscard]] bool empty() const { return c0 > c1 || r0 > r1; }
  [[nodiscard]] int count() const { return empty() ? 0 : (c1 - c0 + 1) * (r1 - r0 + 1); }
};

// CV_8U, 1 where the cell of `grid` is free.
[[nodiscard]] cv::Mat free_mask_of(const OccupancyGrid& grid);
// CV_8U, 1 where the robot fits: free in `free` and at least robot_width_m / 2 from any cell
// that is not (Euclidean distance between cell centres; outside the grid counts as not free).
[[nodiscard]] cv::Mat robot_fits_mask(const cv::Mat& free, double robot_width_m, double resolution_m_per_px);

// What the rules of one level share, computed once and on demand.
class LevelContext {
 public:
  LevelContext(const Level& level, int level_index, const LintConfig& config);

  [[nodiscard]] const Level& level() const { return level_; }
  [[nodiscard]] int index() const { return index_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return level_.floor_plan.grid; }
  [[nodiscard]] bool has_grid() const { return !grid().empty(); }

  // CV_8U, 1 where the cell is free.
  [[nodiscard]] const cv::Mat& free_mask();
  // CV_8U, 1 where the robot fits: free and at least robot_width_m / 2 from any cell that is
  // not free (Euclidean distance between cell centres; outside the grid counts as not free).
  [[nodiscard]] const cv::Mat& fits_mask();
  [[nodiscard]] const RoomCover& rooms();
  // Cells touched by `rect` (normalized), grown by `margin_m`; clipped to the grid.
  [[nodiscard]] CellBox cells_touching(const Rect& rect, double margin_m = 0.0) const;
  // Room indices (into Level::rooms) with at least one cell in `box`, with their cell counts.
  [[nodiscard]] std::vector<std::pair<int, int>> rooms_in(const CellBox& box);
  // Room indices (ascending) whose free space `rect` faces within `margin_m`: the free cells
  // of its grown cell box that a 4-connected path of free cells inside that box joins to a
  // free cell of the rectangle itself, so a wall between them is not crossed (the neighbour
  // behind a thin wall does not see a desk standing against it). A rectangle without a free
  // cell (drawn inside a wall) faces the rooms of every free cell of its grown box.
  [[nodiscard]] std::vector<int> rooms_facing(const Rect& rect, double margin_m);

 private:
  const Level& level_;
  int index_;
  const LintConfig& config_;
  std::optional<cv::Mat> free_;
  std::optional<cv::Mat> fits_;
  std::optional<RoomCover> rooms_;
};

}  // namespace floorcue
