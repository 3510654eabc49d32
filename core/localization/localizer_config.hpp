#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/localization/amcl.hpp"
#include "core/localization/beam_end_model.hpp"
#include "core/localization/detection_frame.hpp"
#include "core/localization/motion_model.hpp"
#include "core/localization/pose_estimate.hpp"
#include "core/localization/resampling.hpp"
#include "core/localization/semantic_model.hpp"
#include "core/localization/text_model.hpp"
#include "core/map/lidar_obstacles.hpp"

namespace floorcue {

// The ablation of the paper (Table V): which semantic levels are used.
enum class Method {
  kMcl,    // LiDAR only
  kHmcl,   // + room-category initialisation (Sec. III-F)
  kSmcl,   // + semantic visibility model (Sec. III-D) and dynamic-object beam masking
  kHsmcl,  // both
  kTmcl,   // MCL + text signs re-seed particles (TMCL, Zimmerman et al. IROS 2022, as the paper's code)
  kAmcl,   // nav2 AMCL with its defaults, LiDAR only: the baseline (Table III; AmclConfig)
};
[[nodiscard]] const char* to_string(Method method);
[[nodiscard]] Method method_from_string(const std::string& name);  // Error for unknown names
[[nodiscard]] inline bool uses_semantics(Method m) { return m == Method::kSmcl || m == Method::kHsmcl; }
[[nodiscard]] inline bool uses_rooms(Method m) { return m == Method::kHmcl || m == Method::kHsmcl; }
[[nodiscard]] inline bool uses_signs(Method m) { return m == Method::kTmcl; }

// omni: cross-coupled noise (nav2 AMCL, Beluga), the default; omni_paper: the paper's
// per-component model (an ablation); diff_drive: Probabilistic Robotics' odometry model.
enum class MotionModelKind { kOmni, kPaperOmni, kDiffDrive };
[[nodiscard]] const char* to_string(MotionModelKind kind);
[[nodiscard]] MotionModelKind motion_model_from_string(const std::string& name);  // Error if unknown

// The noise floor is one setting for every model; it replaces the chosen model's own.
struct MotionSection {
  MotionModelKind model = MotionModelKind::kOmni;  // the paper's robot is holonomic
  OmniMotionConfig omni;
  PaperOmniMotionConfig paper_omni;
  DiffDriveMotionConfig diff_drive;
  // 1 cm and 0.3 degrees per update: below what any real run of ../shared/data/carmen needed,
  // enough that a cloud that has shrunk onto one pose can still follow a slip.
  MotionNoiseFloor floor{0.01, 0.005};
};

// When the LiDAR model runs, and when motion noise is drawn (Table II).
struct UpdateSection {
  double min_distance_m = 0.1;     // d_xy
  double min_rotation_rad = 0.03;  // d_theta
  // The robot moved d_xy or turned d_theta in `motion` (an odometry increment).
  [[nodiscard]] bool moved_enough(const Pose2& motion) const {
    return std::hypot(motion.x_m, motion.y_m) >= min_distance_m || std::abs(motion.yaw_rad) >= min_rotation_rad;
  }
};

struct LidarSection {
  BeamEndConfig beam_end;
  // Objects of the map's LiDAR obstacle classes (ObjectClass::lidar_obstacle) go into the
  // beam-end model's distance transform grown by this on each side: the paper's code pads
  // its storage rectangles by 3 px = 0.15 m at 0.05 m/px.
  double obstacle_margin_m = kDefaultLidarObstacleMarginM;
  size_t max_beams = 100;       // beams per update after merging, evenly subsampled
  bool mask_dynamic = true;     // dynamic detections mask beams (methods with semantics)
  double mask_max_age_s = 0.5;  // a detection older than this at scan time masks nothing
};

struct SemanticSection {
  SemanticConfig model;
  DetectionConfig detections;
  int visibility_bins = 36;  // bearing bins of the visibility map (the paper's code: 36)
  // Rays cast per bin, spread over its sector: a bin is visible when any of them sees the
  // class. The paper's code casts 1, so that an object narrower than the gap between two
  // rays (0.52 m at 3 m for 36 bins) is invisible from cells that see it (docs/localizer.md).
  int rays_per_bin = 3;
  // Use a detection frame only when the robot moved d_xy or turned d_theta since the last
  // semantic update (the first frame is always used), as the LiDAR update: four cameras at a
  // few Hz see one view many times over, and its cues are not independent observations.
  bool gate_on_motion = true;
};

struct ResamplingSection {
  // Resample when the effective sample size falls below this fraction of the particles.
  double min_effective_fraction = 0.5;
  // KLD-sampling: the resampled set's size adapts to the belief's spread, between
  // kld.min_particles and LocalizerConfig::particles.
  KldConfig kld;
};

enum class RecoveryMode {
  kNone,
  kFixed,      // replace `fraction` of the particles at every resampling
  kAugmented,  // augmented MCL (Thrun et al. Table 8.3): max(0, 1 - w_fast / w_slow)
};

// Random particle injection, uniform over the free cells, at resampling time.
struct RecoverySection {
  RecoveryMode mode = RecoveryMode::kAugmented;
  double fraction = 0.0;       // kFixed: share of particles replaced at each resampling
  double alpha_slow = 0.001;   // kAugmented: long-term average rate of the LiDAR likelihood
  double alpha_fast = 0.1;     // kAugmented: short-term average rate
  double max_fraction = 0.25;  // kAugmented: never replace more than this share at once
};

// Room-category initialisation (Sec. III-F; methods hmcl, hsmcl, global localization only).
struct RoomsSection {
  int frames = 10;               // detection frames classified before initialising (the reference: 10)
  double max_wait_s = 10.0;      // initialise anyway after this long (uniform if no frame was seen)
  double min_probability = 0.5;  // below this mean probability the classifier is "unsure": uniform
  // Never bet everything on one category: this share of the particles is drawn uniformly over
  // the free space, the rest in the rooms of the inferred category.
  double uniform_fraction = 0.1;
};

struct InitialPose {
  Pose2 mean;
  Pose2 stddev{0.5, 0.5, 0.2};
};

struct LocalizerConfig {
  Method method = Method::kHsmcl;
  size_t particles = 10000;
  uint64_t seed = 1;
  int threads = 1;
  MotionSection motion;
  UpdateSection update;
  LidarSection lidar;
  SemanticSection semantic;
  ResamplingSection resampling;
  RecoverySection recovery;
  RoomsSection rooms;
  TextConfig text;  // text records: tmcl re-seeds, smcl / hsmcl weigh (text_model.hpp)
  EstimateConfig estimate;
  // Method amcl only, which ignores motion, update, resampling, recovery and lidar (but for
  // lidar.obstacle_margin_m: it sees the same LiDAR obstacle objects as mcl).
  AmclConfig amcl;
  // Particles outside the free space of the floor plan get weight 0 at every correction
  // (not for amcl: nav2 has no such step).
  bool free_space_only = true;
  std::optional<InitialPose> initial_pose;  // tracking; none = global localization
};

// Reads localizer.json (schemas/localizer-config.schema.json): every field optional, the
// defaults are the ones above. Errors name the file, line and JSON pointer.
[[nodiscard]] LocalizerConfig parse_localizer_config(std::string_view text, const std::string& file);
[[nodiscard]] LocalizerConfig load_localizer_config(const std::filesystem::path& path);
[[nodiscard]] nlohmann::ordered_json to_json(const LocalizerConfig& config);

}  // namespace floorcue
