#include <cmath>
#include <cstdio>

#include "core/lint/lint_rule.hpp"
#include "core/lint/object_visibility.hpp"
#include "core/lint/rules.hpp"

namespace floorcue::lint_rules_detail {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", v);
  return buf;
}

namespace {

std::string rect_text(const Rect& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.3f, %.3f, %.3f, %.3f]", r.x_min_m, r.y_min_m, r.x_max_m, r.y_max_m);
  return buf;
}

bool finite(const Rect& r) {
  return std::isfinite(r.x_min_m) && std::isfinite(r.y_min_m) && std::isfinite(r.x_max_m) &&
         std::isfinite(r.y_max_m);
}

// FC201/FC202. Returns true when the rectangle is usable by the floor plan rules.
bool check_shape(const Object& obj, const FindingPlace& place, FindingSink& sink) {
  const std::string who = "object " + std::to_string(obj.id) + " (" + obj.class_name + ")";
  if (!finite(obj.rect)) {
    sink.add(rule::kDegenerateRect, who + " has a non-finite coordinate", place);
    return false;
  }
  if (obj.rect.x_min_m > obj.rect.x_max_m || obj.rect.y_min_m > obj.rect.y_max_m) {
    sink.add(rule::kInvertedRect,
             who + " has an inverted rectangle " + rect_text(obj.rect) + "; expected " +
                 rect_text(obj.rect.normalized()),
             place);
  }
  const Rect n = obj.rect.normalized();
  constexpr double kMinExtentM = 1e-6;
  if (n.width_m() < kMinExtentM || n.height_m() < kMinExtentM) {
    sink.add(rule::kDegenerateRect,
             who + " has a rectangle of " + metres(n.width_m()) + " x " + metres(n.height_m()) + ": no area",
             place);
    return false;
  }
  return true;
}

// FC203. Returns true when some of the rectangle is on the floor plan.
bool check_on_floor_plan(const Object& obj, const Rect& n, const OccupancyGrid& grid,
                         const FindingPlace& place, FindingSink& sink) {
  const Rect b = grid.bounds();
  constexpr double kEpsM = 1e-6;
  const double past =
      std::max({b.x_min_m - n.x_min_m, n.x_max_m - b.x_max_m, b.y_min_m - n.y_min_m, n.y_max_m - b.y_max_m});
  if (past <= kEpsM) return true;
  const bool outside = !n.intersects(b);
  sink.add(rule::kObjectOutsideFloorPlan,
           "object " + std::to_string(obj.id) + " (" + obj.class_name + ") " +
               (outside ? "lies entirely outside" : "extends " + metres(past) + " past") +
               " the floor plan " + rect_text(b),
           place);
  return !outside;
}

bool any_free(const cv::Mat& free, const CellBox& box) {
  for (int r = box.r0; r <= box.r1; ++r) {
    const auto* row = free.ptr<uint8_t>(r);
    for (int c = box.c0; c <= box.c1; ++c) {
      if (row[c] != 0) return true;
    }
  }
  return false;
}

}  // namespace

void check_objects(const SemanticMap& /*map*/, LevelContext& level, const LintConfig& config,
                   FindingSink& sink) {
  const Level& lv = level.level();
  const bool solid_on = sink.enabled(rule::kObjectInSolid);
  const bool visible_on = sink.enabled(rule::kObjectNeverVisible);
  RayCheckConfig rays;
  if (level.has_grid())
    rays.max_range_px = config.visibility_max_range_m / level.grid().resolution_m_per_px();
  for (size_t o = 0; o < lv.objects.size(); ++o) {
    const Object& obj = lv.objects[o];
    const FindingPlace place{level.index(), std::nullopt, obj.id,
                             object_pointer(static_cast<size_t>(level.index()), o),
                             finite(obj.rect) ? std::optional(obj.rect.normalized().center()) : std::nullopt};
    if (!check_shape(obj, place, sink) || !level.has_grid()) continue;
    const Rect n = obj.rect.normalized();
    if (!check_on_floor_plan(obj, n, level.grid(), place, sink)) continue;
    if (!solid_on && !visible_on) continue;
    const CellBox box = level.cells_touching(n);
    const CellBox around{box.c0 - 1, box.r0 - 1, box.c1 + 1, box.r1 + 1};
    const CellBox clipped{std::max(around.c0, 0), std::max(around.r0, 0),
                          std::min(around.c1, level.grid().width_px() - 1),
                          std::min(around.r1, level.grid().height_px() - 1)};
    if (!any_free(level.free_mask(), clipped)) {
      sink.add(rule::kObjectInSolid,
               "object " + std::to_string(obj.id) + " (" + obj.class_name +
                   ") lies in occupied or unknown space with no free cell next to it",
               place);
      continue;
    }
    if (visible_on && !visible_from_robot_cells(level.free_mask(), level.fits_mask(), box, rays)) {
      sink.add(rule::kObjectNeverVisible,
               "object " + std::to_string(obj.id) + " (" + obj.class_name +
                   ") cannot be seen from any place the robot fits (robot_width_m " +
                   metres(config.robot_width_m) + ")",
               place);
    }
  }
}

}  // namespace floorcue::lint_rules_detail
