#include "core/audit/observations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "core/common/error.hpp"
#include "core/eval/metrics.hpp"
#include "core/localization/camera_model.hpp"
#include "core/localization/detection_frame.hpp"
#include "core/sim/ray_cast.hpp"

namespace floorcue {

namespace {

// The pose at `t_s`, interpolated, when a pose lies within `max_gap_s` of it.
std::optional<Pose2> audit_pose_at(const std::vector<GroundTruthRecord>& poses, double t_s,
                                   double max_gap_s) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), t_s,
                                      [](const GroundTruthRecord& r, double t) { return r.t_s < t; });
  double gap = std::numeric_limits<double>::infinity();
  if (after != poses.end()) gap = after->t_s - t_s;
  if (after != poses.begin()) gap = std::min(gap, t_s - (after - 1)->t_s);
  if (!(gap <= max_gap_s)) return std::nullopt;
  if (after == poses.end()) return poses.back().pose;
  return interpolate_ground_truth(poses, t_s).value_or(after->pose);
}

CameraView camera_view_of(const CameraInfo& camera, const Pose2& robot) {
  return {compose(robot, camera.pose), camera.column_bearing_rad(0.0),
          camera.column_bearing_rad(static_cast<double>(camera.width_px))};
}

}  // namespace

bool in_line_of_sight(const OccupancyGrid& grid, const Point2& from, const Point2& to, double tolerance_m) {
  const Point2 d = to - from;
  const double dist = d.norm();
  if (dist <= tolerance_m) return true;
  const double hit = sim::cast_ray(grid, from, std::atan2(d.y(), d.x()), dist);
  return std::isnan(hit) || hit >= dist - tolerance_m;
}

Observations collect_observations(const SemanticMap& map, const Level& level,
                                  const std::vector<AuditLog>& logs, const AuditConfig& config,
                                  std::vector<AuditedLog>& summaries) {
  const OccupancyGrid& grid = level.floor_plan.grid;
  Observations obs;
  for (size_t li = 0; li < logs.size(); ++li) {
    const AuditLog& log = logs[li];
    const DetectionInterpreter interpret(map.classes, log.header, DetectionConfig{});
    AuditedLog summary{log.file, log.pose_source, 0, log.detection_count, 0, log.scans};
    int with_pose = 0;
    int off_map = 0;
    for (const DetectionsRecord& rec : log.detections) {
      const std::optional<Pose2> robot = audit_pose_at(log.poses, rec.t_s, config.max_pose_gap_s);
      if (!robot) continue;
      const auto li_int = static_cast<int>(li);
      const bool new_frame =
          obs.frames.empty() || obs.frames.back().log != li_int || obs.frames.back().t_s != rec.t_s;
      if (new_frame) {
        obs.frames.push_back({li_int, rec.t_s, {}});
        ++summary.frames;
        ++with_pose;
        const Eigen::Vector2i cell = grid.world_to_cell({robot->x_m, robot->y_m});
        if (!grid.is_free(cell.x(), cell.y())) ++off_map;
      }
      const CameraInfo& camera = log.header.cameras.at(static_cast<size_t>(rec.camera));
      obs.frames.back().cameras.push_back(camera_view_of(camera, *robot));
      for (const Detection& det : rec.objects) {
        const int cls = map.class_index(det.class_name);
        if (cls < 0 || interpret.dynamic(cls) || det.confidence < interpret.threshold(cls)) continue;
        const double u_lo = std::min(det.bbox_px[0], det.bbox_px[2]);
        const double u_hi = std::max(det.bbox_px[0], det.bbox_px[2]);
        if (u_lo < config.image_edge_px || u_hi > camera.width_px - config.image_edge_px) continue;
        const DetectionCone cone = detection_cone(camera, det);
        const Pose2 apex = compose(*robot, {cone.apex_m.x(), cone.apex_m.y(), 0.0});
        BearingRay ray;
        ray.origin_m = {apex.x_m, apex.y_m};
        ray.angle_rad = wrap_angle(robot->yaw_rad + cone.center_rad());
        ray.width_rad = cone.width_rad;
        ray.class_index = cls;
        ray.frame = static_cast<int>(obs.frames.size()) - 1;
        obs.rays.push_back(ray);
        ++summary.rays;
      }
    }
    if (with_pose == 0) {
      throw Error("none of the log's detections has a pose within " + std::to_string(config.max_pose_gap_s) +
                      " s (" + log.pose_source + ")",
                  {log.file});
    }
    const double off = static_cast<double>(off_map) / with_pose;
    if (off > config.max_off_map_fraction) {
      throw Error(std::to_string(static_cast<int>(std::lround(100 * off))) + " % of the poses (" +
                      log.pose_source + ") lie outside the free space of level " + level.id +
                      ": wrong map, level or trajectory?",
                  {log.file});
    }
    summaries.push_back(summary);
  }
  return obs;
}

Evidence evidence_of(const Observations& obs, const std::vector<int>& rays) {
  Evidence e;
  e.rays = static_cast<int>(rays.size());
  std::set<int> frames;
  std::set<int> logs;
  std::set<std::pair<long, long>> views;
  Point2 mean = Point2::Zero();
  for (int i : rays) {
    const BearingRay& r = obs.rays[static_cast<size_t>(i)];
    frames.insert(r.frame);
    logs.insert(obs.frames[static_cast<size_t>(r.frame)].log);
    views.emplace(std::lround(std::floor(r.origin_m.x() / 0.5)),
                  std::lround(std::floor(r.origin_m.y() / 0.5)));
    mean += r.direction();
  }
  e.frames = static_cast<int>(frames.size());
  e.logs = static_cast<int>(logs.size());
  e.views = static_cast<int>(views.size());
  if (!rays.empty() && mean.norm() > 1e-9) {
    const double centre = std::atan2(mean.y(), mean.x());
    double lo = 0.0;
    double hi = 0.0;
    for (int i : rays) {
      const double a = wrap_angle(obs.rays[static_cast<size_t>(i)].angle_rad - centre);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    e.bearing_spread_rad = hi - lo;
  }
  return e;
}

}  // namespace floorcue
