#include "core/localization/localizer_config.hpp"

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

const Json& section(const Json& j, const char* key) {
  static const Json kEmpty = Json::object();
  const auto it = j.find(key);
  return it == j.end() ? kEmpty : *it;
}

void read_floor(const Json& m, MotionNoiseFloor& out) {
  if (const auto it = m.find("noise_floor"); it != m.end()) out = {(*it)[0].get<double>(), (*it)[1].get<double>()};
}

void read_motion(const Json& m, MotionSection& out, std::string_view text, const std::string& file) {
  if (const auto it = m.find("model"); it != m.end()) out.model = motion_model_from_string(it->get<std::string>());
  if (const auto it = m.find("sigma_odom"); it != m.end()) {
    out.paper_omni.sigma_forward = (*it)[0].get<double>();
    out.paper_omni.sigma_side = (*it)[1].get<double>();
    out.paper_omni.sigma_yaw = (*it)[2].get<double>();
  }
  if (const auto it = m.find("alphas"); it != m.end()) {
    // The model's own alphas: 5 for omni (nav2 AMCL's), 4 for diff_drive; omni_paper has none.
    const size_t expected = out.model == MotionModelKind::kOmni ? 5 : out.model == MotionModelKind::kDiffDrive ? 4 : 0;
    if (it->size() != expected) {
      const std::string pointer = "/motion/alphas";
      throw Error(std::string("motion model \"") + to_string(out.model) + "\" takes " +
                      (expected == 0 ? std::string("no alphas (it uses sigma_odom)")
                                     : std::to_string(expected) + " alphas") +
                      ", not " + std::to_string(it->size()),
                  {file, JsonLineIndex(text).line_of(pointer), 0, pointer});
    }
    const auto a = [&](size_t i) { return (*it)[i].get<double>(); };
    if (out.model == MotionModelKind::kOmni) {
      out.omni.alpha1 = a(0), out.omni.alpha2 = a(1), out.omni.alpha3 = a(2), out.omni.alpha4 = a(3);
      out.omni.alpha5 = a(4);
    } else {
      out.diff_drive.alpha1 = a(0), out.diff_drive.alpha2 = a(1), out.diff_drive.alpha3 = a(2);
      out.diff_drive.alpha4 = a(3);
    }
  }
  read_floor(m, out.floor);
}

void read_lidar(const Json& l, LidarSection& out) {
  read_if_present(l, "sigma_obs_m", out.beam_end.sigma_obs_m);
  read_if_present(l, "r_max_m", out.beam_end.r_max_m);
  if (const auto it = l.find("obstacles"); it != l.end()) {
    out.beam_end.obstacles =
        it->get<std::string>() == "occupied" ? EdtObstacles::kOccupied : EdtObstacles::kBoundary;
  }
  read_if_present(l, "obstacle_margin_m", out.obstacle_margin_m);
  read_if_present(l, "max_beams", out.max_beams);
  read_if_present(l, "mask_dynamic", out.mask_dynamic);
  read_if_present(l, "mask_max_age_s", out.mask_max_age_s);
}

void read_semantic(const Json& s, SemanticSection& out) {
  read_if_present(s, "not_visible_distance", out.model.not_visible_distance);
  read_if_present(s, "default_confidence_threshold", out.detections.default_confidence_threshold);
  if (const auto it = s.find("confidence_thresholds"); it != s.end()) {
    for (const auto& [name, tau] : it->items())
      out.detections.confidence_thresholds[name] = tau.get<double>();
  }
  read_if_present(s, "visibility_bins", out.visibility_bins);
  read_if_present(s, "rays_per_bin", out.rays_per_bin);
  read_if_present(s, "outlier_probability", out.model.outlier_probability);
  read_if_present(s, "gate_on_motion", out.gate_on_motion);
}

void read_recovery(const Json& r, RecoverySection& out) {
  if (const auto it = r.find("mode"); it != r.end()) {
    const auto mode = it->get<std::string>();
    out.mode = mode == "none"    ? RecoveryMode::kNone
               : mode == "fixed" ? RecoveryMode::kFixed
                                 : RecoveryMode::kAugmented;
  }
  read_if_present(r, "fraction", out.fraction);
  read_if_present(r, "alpha_slow", out.alpha_slow);
  read_if_present(r, "alpha_fast", out.alpha_fast);
  read_if_present(r, "max_fraction", out.max_fraction);
}

// The amcl section's keys are nav2's parameter names, so that a nav2 configuration reads across.
void read_amcl(const Json& a, AmclConfig& out) {
  read_if_present(a, "max_particles", out.max_particles);
  read_if_present(a, "min_particles", out.min_particles);
  read_if_present(a, "pf_err", out.pf_err);
  read_if_present(a, "pf_z", out.pf_z);
  read_if_present(a, "update_min_d", out.update_min_d_m);
  read_if_present(a, "update_min_a", out.update_min_a_rad);
  read_if_present(a, "resample_interval", out.resample_interval);
  read_if_present(a, "recovery_alpha_slow", out.recovery_alpha_slow);
  read_if_present(a, "recovery_alpha_fast", out.recovery_alpha_fast);
  read_if_present(a, "alpha1", out.motion.alpha1);
  read_if_present(a, "alpha2", out.motion.alpha2);
  read_if_present(a, "alpha3", out.motion.alpha3);
  read_if_present(a, "alpha4", out.motion.alpha4);
  read_if_present(a, "alpha5", out.motion.alpha5);
  read_if_present(a, "max_beams", out.max_beams);
  read_if_present(a, "z_hit", out.laser.z_hit);
  read_if_present(a, "z_rand", out.laser.z_rand);
  read_if_present(a, "sigma_hit", out.laser.sigma_hit_m);
  read_if_present(a, "laser_likelihood_max_dist", out.laser.max_dist_m);
}

Json amcl_json(const AmclConfig& a) {
  return {{"max_particles", a.max_particles},
          {"min_particles", a.min_particles},
          {"pf_err", a.pf_err},
          {"pf_z", a.pf_z},
          {"update_min_d", a.update_min_d_m},
          {"update_min_a", a.update_min_a_rad},
          {"resample_interval", a.resample_interval},
          {"recovery_alpha_slow", a.recovery_alpha_slow},
          {"recovery_alpha_fast", a.recovery_alpha_fast},
          {"alpha1", a.motion.alpha1},
          {"alpha2", a.motion.alpha2},
          {"alpha3", a.motion.alpha3},
          {"alpha4", a.motion.alpha4},
          {"alpha5", a.motion.alpha5},
          {"max_beams", a.max_beams},
          {"z_hit", a.laser.z_hit},
          {"z_rand", a.laser.z_rand},
          {"sigma_hit", a.laser.sigma_hit_m},
          {"laser_likelihood_max_dist", a.laser.max_dist_m}};
}

Json triple(double a, double b, double c) { return Json::array({a, b, c}); }

Json motion_json(const MotionSection& m) {
  Json j;
  j["model"] = to_string(m.model);
  if (m.model == MotionModelKind::kOmni) {
    const OmniMotionConfig& o = m.omni;
    j["alphas"] = Json::array({o.alpha1, o.alpha2, o.alpha3, o.alpha4, o.alpha5});
  } else if (m.model == MotionModelKind::kDiffDrive) {
    const DiffDriveMotionConfig& d = m.diff_drive;
    j["alphas"] = Json::array({d.alpha1, d.alpha2, d.alpha3, d.alpha4});
  }
  const PaperOmniMotionConfig& p = m.paper_omni;
  j["sigma_odom"] = triple(p.sigma_forward, p.sigma_side, p.sigma_yaw);
  j["noise_floor"] = Json::array({m.floor.translation_m, m.floor.rotation_rad});
  return j;
}

}  // namespace

const char* to_string(MotionModelKind kind) {
  switch (kind) {
    case MotionModelKind::kOmni:
      return "omni";
    case MotionModelKind::kPaperOmni:
      return "omni_paper";
    case MotionModelKind::kDiffDrive:
      return "diff_drive";
  }
  return "?";
}

MotionModelKind motion_model_from_string(const std::string& name) {
  for (MotionModelKind k : {MotionModelKind::kOmni, MotionModelKind::kPaperOmni, MotionModelKind::kDiffDrive}) {
    if (name == to_string(k)) return k;
  }
  throw Error("unknown motion model \"" + name + "\" (expected omni, omni_paper or diff_drive)");
}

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
    case Method::kTmcl:
      return "tmcl";
    case Method::kAmcl:
      return "amcl";
  }
  return "?";
}

Method method_from_string(const std::string& name) {
  for (Method m : {Method::kMcl, Method::kHmcl, Method::kSmcl, Method::kHsmcl, Method::kTmcl, Method::kAmcl}) {
    if (name == to_string(m)) return m;
  }
  throw Error("unknown method \"" + name + "\" (expected mcl, hmcl, smcl, hsmcl, tmcl or amcl)");
}

LocalizerConfig parse_localizer_config(std::string_view text, const std::string& file) {
  const Json j = parse_json(text, file);
  require_schema(j, "localizer-config.schema.json", file, text);
  LocalizerConfig c;
  if (const auto it = j.find("method"); it != j.end()) c.method = method_from_string(it->get<std::string>());
  read_if_present(j, "particles", c.particles);
  read_if_present(j, "seed", c.seed);
  read_if_present(j, "threads", c.threads);
  read_motion(section(j, "motion"), c.motion, text, file);
  read_if_present(section(j, "update"), "min_distance_m", c.update.min_distance_m);
  read_if_present(section(j, "update"), "min_rotation_rad", c.update.min_rotation_rad);
  read_lidar(section(j, "lidar"), c.lidar);
  read_semantic(section(j, "semantic"), c.semantic);
  if (c.semantic.visibility_bins * c.semantic.rays_per_bin > 128) {
    const std::string pointer = "/semantic/rays_per_bin";
    throw Error("visibility_bins x rays_per_bin must be at most 128 (the visibility map's limit), not " +
                    std::to_string(c.semantic.visibility_bins * c.semantic.rays_per_bin),
                {file, JsonLineIndex(text).line_of(pointer), 0, pointer});
  }
  read_if_present(section(j, "resampling"), "min_effective_fraction", c.resampling.min_effective_fraction);
  const Json& kld = section(section(j, "resampling"), "kld");
  read_if_present(kld, "enabled", c.resampling.kld.enabled);
  read_if_present(kld, "epsilon", c.resampling.kld.epsilon);
  read_if_present(kld, "z", c.resampling.kld.z);
  read_if_present(kld, "bin_xy_m", c.resampling.kld.bin_xy_m);
  read_if_present(kld, "bin_yaw_rad", c.resampling.kld.bin_yaw_rad);
  read_if_present(kld, "min_particles", c.resampling.kld.min_particles);
  read_recovery(section(j, "recovery"), c.recovery);
  const Json& rooms = section(j, "rooms");
  read_if_present(rooms, "frames", c.rooms.frames);
  read_if_present(rooms, "max_wait_s", c.rooms.max_wait_s);
  read_if_present(rooms, "min_probability", c.rooms.min_probability);
  read_if_present(rooms, "uniform_fraction", c.rooms.uniform_fraction);
  const Json& text_section = section(j, "text");
  read_if_present(text_section, "min_confidence", c.text.min_confidence);
  read_if_present(text_section, "injection_ratio", c.text.injection_ratio);
  read_if_present(text_section, "yaw_sigma_rad", c.text.yaw_sigma_rad);
  read_if_present(text_section, "reseed", c.text.reseed);
  read_if_present(text_section, "explained_weight", c.text.explained_weight);
  read_if_present(text_section, "max_range_m", c.text.reading.max_range_m);
  read_if_present(text_section, "min_range_m", c.text.reading.min_range_m);
  read_if_present(text_section, "max_angle_rad", c.text.reading.max_angle_rad);
  const Json& likelihood = section(text_section, "likelihood");
  read_if_present(likelihood, "enabled", c.text.likelihood.enabled);
  read_if_present(likelihood, "min_similarity", c.text.likelihood.min_similarity);
  read_if_present(likelihood, "epsilon", c.text.likelihood.epsilon);
  read_if_present(likelihood, "bearing_sigma_rad", c.text.likelihood.bearing_sigma_rad);
  read_if_present(section(j, "estimate"), "converged_xy_std_m", c.estimate.converged_xy_std_m);
  read_if_present(section(j, "estimate"), "converged_yaw_std_rad", c.estimate.converged_yaw_std_rad);
  read_amcl(section(j, "amcl"), c.amcl);
  read_if_present(j, "free_space_only", c.free_space_only);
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
  j["motion"] = motion_json(c.motion);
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
                   {"rays_per_bin", c.semantic.rays_per_bin},
                   {"outlier_probability", c.semantic.model.outlier_probability},
                   {"gate_on_motion", c.semantic.gate_on_motion}};
  const KldConfig& kld = c.resampling.kld;
  j["resampling"] = {{"min_effective_fraction", c.resampling.min_effective_fraction},
                     {"kld",
                      {{"enabled", kld.enabled},
                       {"epsilon", kld.epsilon},
                       {"z", kld.z},
                       {"bin_xy_m", kld.bin_xy_m},
                       {"bin_yaw_rad", kld.bin_yaw_rad},
                       {"min_particles", kld.min_particles}}}};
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
                {"min_probability", c.rooms.min_probability},
                {"uniform_fraction", c.rooms.uniform_fraction}};
  j["text"] = {{"min_confidence", c.text.min_confidence},
               {"injection_ratio", c.text.injection_ratio},
               {"yaw_sigma_rad", c.text.yaw_sigma_rad},
               {"reseed", c.text.reseed},
               {"explained_weight", c.text.explained_weight},
               {"max_range_m", c.text.reading.max_range_m},
               {"min_range_m", c.text.reading.min_range_m},
               {"max_angle_rad", c.text.reading.max_angle_rad},
               {"likelihood",
                {{"enabled", c.text.likelihood.enabled},
                 {"min_similarity", c.text.likelihood.min_similarity},
                 {"epsilon", c.text.likelihood.epsilon},
                 {"bearing_sigma_rad", c.text.likelihood.bearing_sigma_rad}}}};
  j["estimate"] = {{"converged_xy_std_m", c.estimate.converged_xy_std_m},
                   {"converged_yaw_std_rad", c.estimate.converged_yaw_std_rad}};
  j["amcl"] = amcl_json(c.amcl);
  j["free_space_only"] = c.free_space_only;
  if (c.initial_pose) {
    const auto& p = *c.initial_pose;
    j["initial_pose"] = {{"pose", triple(p.mean.x_m, p.mean.y_m, p.mean.yaw_rad)},
                         {"std", triple(p.stddev.x_m, p.stddev.y_m, p.stddev.yaw_rad)}};
  }
  return j;
}

}  // namespace floorcue
