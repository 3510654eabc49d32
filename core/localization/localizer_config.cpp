#include "core/localization/localizer_config.hpp"

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

// Assigns j[key] to `out` when present (the schema has checked the type).
template <typename T>
void read(const Json& j, const char* key, T& out) {
  if (const auto it = j.find(key); it != j.end()) out = it->template get<T>();
}

const Json& section(const Json& j, const char* key) {
  static const Json kEmpty = Json::object();
  const auto it = j.find(key);
  return it == j.end() ? kEmpty : *it;
}

void read_motion(const Json& m, MotionSection& out) {
  if (const auto it = m.find("model"); it != m.end()) {
    out.model = it->get<std::string>() == "diff_drive" ? MotionModelKind::kDiffDrive : MotionModelKind::kOmni;
  }
  if (const auto it = m.find("sigma_odom"); it != m.end()) {
    out.omni = {(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>()};
  }
  if (const auto it = m.find("alphas"); it != m.end()) {
    out.diff_drive = {(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>(),
                      (*it)[3].get<double>()};
  }
}

void read_lidar(const Json& l, LidarSection& out) {
  read(l, "sigma_obs_m", out.beam_end.sigma_obs_m);
  read(l, "r_max_m", out.beam_end.r_max_m);
  if (const auto it = l.find("obstacles"); it != l.end()) {
    out.beam_end.obstacles =
        it->get<std::string>() == "occupied" ? EdtObstacles::kOccupied : EdtObstacles::kBoundary;
  }
  read(l, "obstacle_margin_m", out.obstacle_margin_m);
  read(l, "max_beams", out.max_beams);
  read(l, "mask_dynamic", out.mask_dynamic);
  read(l, "mask_max_age_s", out.mask_max_age_s);
}

void read_semantic(const Json& s, SemanticSection& out) {
  read(s, "not_visible_distance", out.model.not_visible_distance);
  read(s, "default_confidence_threshold", out.detections.default_confidence_threshold);
  if (const auto it = s.find("confidence_thresholds"); it != s.end()) {
    for (const auto& [name, tau] : it->items())
      out.detections.confidence_thresholds[name] = tau.get<double>();
  }
  read(s, "visibility_bins", out.visibility_bins);
  read(s, "rays_per_bin", out.rays_per_bin);
}

void read_recovery(const Json& r, RecoverySection& out) {
  if (const auto it = r.find("mode"); it != r.end()) {
    const auto mode = it->get<std::string>();
    out.mode = mode == "none"    ? RecoveryMode::kNone
               : mode == "fixed" ? RecoveryMode::kFixed
                                 : RecoveryMode::kAugmented;
  }
  read(r, "fraction", out.fraction);
  read(r, "alpha_slow", out.alpha_slow);
  read(r, "alpha_fast", out.alpha_fast);
  read(r, "max_fraction", out.max_fraction);
}

Json triple(double a, double b, double c) { return Json::array({a, b, c}); }

}  // namespace

const char* to_string(Method method) {
  switch (method) {
    case Method::kMcl:
      return "mcl";
    case Method::kHmcl:
      return "hmcl";
    case Method::kSmcl:
      return "smcl";
    case Method::kHsmcl:
      return "hsmcl";
  }
  return "?";
}

Method method_from_string(const std::string& name) {
  for (Method m : {Method::kMcl, Method::kHmcl, Method::kSmcl, Method::kHsmcl}) {
    if (name == to_string(m)) return m;
  }
  throw Error("unknown method \"" + name + "\" (expected mcl, hmcl, smcl or hsmcl)");
}

LocalizerConfig parse_localizer_config(std::string_view text, const std::string& file) {
  const Json j = parse_json(text, file);
  require_schema(j, "localizer-config.schema.json", file, text);
  LocalizerConfig c;
  if (const auto it = j.find("method"); it != j.end()) c.method = method_from_string(it->get<std::string>());
  read(j, "particles", c.particles);
  read(j, "seed", c.seed);
  read(j, "threads", c.threads);
  read_motion(section(j, "motion"), c.motion);
  read(section(j, "update"), "min_distance_m", c.update.min_distance_m);
  read(section(j, "update"), "min_rotation_rad", c.update.min_rotation_rad);
  read_lidar(section(j, "lidar"), c.lidar);
  read_semantic(section(j, "semantic"), c.semantic);
  if (c.semantic.visibility_bins * c.semantic.rays_per_bin > 128) {
    const std::string pointer = "/semantic/rays_per_bin";
    throw Error("visibility_bins x rays_per_bin must be at most 128 (the visibility map's limit), not " +
                    std::to_string(c.semantic.visibility_bins * c.semantic.rays_per_bin),
                {file, JsonLineIndex(text).line_of(pointer), 0, pointer});
  }
  read(section(j, "resampling"), "min_effective_fraction", c.resampling.min_effective_fraction);
  read_recovery(section(j, "recovery"), c.recovery);
  const Json& rooms = section(j, "rooms");
  read(rooms, "frames", c.rooms.frames);
  read(rooms, "max_wait_s", c.rooms.max_wait_s);
  read(rooms, "min_probability", c.rooms.min_probability);
  read(section(j, "estimate"), "converged_xy_std_m", c.estimate.converged_xy_std_m);
  read(section(j, "estimate"), "converged_yaw_std_rad", c.estimate.converged_yaw_std_rad);
  read(j, "free_space_only", c.free_space_only);
  if (const auto it = j.find("initial_pose"); it != j.end()) {
    const Json& p = (*it)["pose"];
    InitialPose init;
    init.mean = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    if (const auto s = it->find("std"); s != it->end()) {
      init.stddev = {(*s)[0].get<double>(), (*s)[1].get<double>(), (*s)[2].get<double>()};
    }
    c.initial_pose = init;
  }
  return c;
}

LocalizerConfig load_localizer_config(const std::filesystem::path& path) {
  return parse_localizer_config(read_file(path), path.string());
}

Json to_json(const LocalizerConfig& c) {
  Json j;
  j["method"] = to_string(c.method);
  j["particles"] = c.particles;
  j["seed"] = c.seed;
  j["threads"] = c.threads;
  const auto& o = c.motion.omni;
  const auto& a = c.motion.diff_drive;
  j["motion"] = {{"model", c.motion.model == MotionModelKind::kOmni ? "omni" : "diff_drive"},
                 {"sigma_odom", triple(o.sigma_forward, o.sigma_side, o.sigma_yaw)},
                 {"alphas", Json::array({a.alpha1, a.alpha2, a.alpha3, a.alpha4})}};
  j["update"] = {{"min_distance_m", c.update.min_distance_m},
                 {"min_rotation_rad", c.update.min_rotation_rad}};
  j["lidar"] = {
      {"sigma_obs_m", c.lidar.beam_end.sigma_obs_m},
      {"r_max_m", c.lidar.beam_end.r_max_m},
      {"obstacles", c.lidar.beam_end.obstacles == EdtObstacles::kBoundary ? "boundary" : "occupied"},
      {"obstacle_margin_m", c.lidar.obstacle_margin_m},
      {"max_beams", c.lidar.max_beams},
      {"mask_dynamic", c.lidar.mask_dynamic},
      {"mask_max_age_s", c.lidar.mask_max_age_s}};
  Json thresholds = Json::object();
  for (const auto& [name, tau] : c.semantic.detections.confidence_thresholds) thresholds[name] = tau;
  j["semantic"] = {{"not_visible_distance", c.semantic.model.not_visible_distance},
                   {"default_confidence_threshold", c.semantic.detections.default_confidence_threshold},
                   {"confidence_thresholds", thresholds},
                   {"visibility_bins", c.semantic.visibility_bins},
                   {"rays_per_bin", c.semantic.rays_per_bin}};
  j["resampling"] = {{"min_effective_fraction", c.resampling.min_effective_fraction}};
  const char* mode = c.recovery.mode == RecoveryMode::kNone    ? "none"
                     : c.recovery.mode == RecoveryMode::kFixed ? "fixed"
                                                               : "augmented";
  j["recovery"] = {{"mode", mode},
                   {"fraction", c.recovery.fraction},
                   {"alpha_slow", c.recovery.alpha_slow},
                   {"alpha_fast", c.recovery.alpha_fast},
                   {"max_fraction", c.recovery.max_fraction}};
  j["rooms"] = {{"frames", c.rooms.frames},
                {"max_wait_s", c.rooms.max_wait_s},
                {"min_probability", c.rooms.min_probability}};
  j["estimate"] = {{"converged_xy_std_m", c.estimate.converged_xy_std_m},
                   {"converged_yaw_std_rad", c.estimate.converged_yaw_std_rad}};
  j["free_space_only"] = c.free_space_only;
  if (c.initial_pose) {
    const auto& p = *c.initial_pose;
    j["initial_pose"] = {{"pose", triple(p.mean.x_m, p.mean.y_m, p.mean.yaw_rad)},
                         {"std", triple(p.stddev.x_m, p.stddev.y_m, p.stddev.yaw_rad)}};
  }
  return j;
}

}  // namespace floorcue
