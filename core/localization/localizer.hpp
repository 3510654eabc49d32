#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/localization/beam_end_model.hpp"
#include "core/localization/bearing_masks.hpp"
#include "core/localization/detection_frame.hpp"
#include "core/localization/lidar_scan.hpp"
#include "core/localization/likelihood_field_model.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/localization/motion_model.hpp"
#include "core/localization/parallel_blocks.hpp"
#include "core/localization/particle_init.hpp"
#include "core/localization/pose_estimate.hpp"
#include "core/localization/room_classifier.hpp"
#include "core/localization/room_inference.hpp"
#include "core/localization/semantic_model.hpp"
#include "core/localization/sign_reseeding.hpp"
#include "core/localization/text_model.hpp"
#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

enum class UpdateKind { kLidar, kSemantic, kText };

// One correction of the filter, reported to Localizer::on_update.
struct FilterUpdate {
  double t_s = 0.0;
  UpdateKind kind = UpdateKind::kLidar;
  bool resampled = false;
};

struct LocalizerStats {
  size_t odometry_records = 0;
  size_t merged_scans = 0;
  size_t lidar_updates = 0;     // scans that passed the d_xy / d_theta gate
  size_t semantic_updates = 0;  // detection frames with at least one cue
  size_t text_updates = 0;      // smcl / hsmcl: text records with a read that resembles a sign
  size_t detection_frames = 0;
  size_t resamplings = 0;
  size_t injected_particles = 0;
  size_t reinitializations = 0;  // every particle had weight 0: restarted globally
  size_t unknown_class_detections = 0;
  size_t text_reseeded_particles = 0;  // tmcl: particles moved to where a read sign is readable
  // Particles after each correction (they vary with KLD-sampling): least, most, and the sum
  // over the lidar_updates + semantic_updates + text_updates corrections.
  size_t particles_min = 0;
  size_t particles_max = 0;
  size_t particles_sum = 0;
  [[nodiscard]] double particles_mean() const {
    const size_t n = lidar_updates + semantic_updates + text_updates;
    return n == 0 ? 0.0 : static_cast<double>(particles_sum) / static_cast<double>(n);
  }
  std::string initialization;    // how the particles were first drawn
  std::optional<double> initialized_t_s;
};

// HSMCL and its ablations (paper Sec. III, Table V) replayed over log records.
//
// Records go in through process() in log order. Odometry moves the particles (exactly: the
// increments compose, and are applied when a correction needs them); motion noise is drawn
// for each d_xy / d_theta of odometry travelled (Table II), so the noise does not depend on
// the odometry rate. LiDAR scans are merged over the rig's lidars and weigh the particles
// when the robot moved d_xy or turned d_theta since the last LiDAR update (the first scan is
// always used). Detection records sharing a timestamp form one semantic observation, used
// on every frame. Ground-truth records are never read.
//
// Method amcl runs nav2 AMCL's steps instead (AmclConfig, docs/localizer.md "AMCL").
//
// Same inputs and seed, same output, whatever config.threads.
class Localizer {
 public:
  // `map`, `visibility` and `rooms` must outlive the localizer. Methods with semantics need
  // `visibility` (cell for cell the level's grid, one mask per map class); hmcl / hsmcl in
  // global localization need `rooms`. Errors are floorcue::Error.
  Localizer(const SemanticMap& map, size_t level_index, const LogHeader& header, LocalizerConfig config,
            const BearingMasks* visibility = nullptr, const RoomClassifier* rooms = nullptr);
  ~Localizer();
  Localizer(const Localizer&) = delete;
  Localizer& operator=(const Localizer&) = delete;

  void process(const LogRecord& record);
  // Ends the log: a pending detection frame is used.
  void finish();

  // Called after every correction; estimate() and particles() are current then.
  std::function<void(const FilterUpdate&)> on_update;

  [[nodiscard]] bool initialized() const { return initialized_; }
  [[nodiscard]] const PoseEstimate& estimate() const { return estimate_; }
  [[nodiscard]] const ParticleSet& particles() const { return particles_; }
  [[nodiscard]] const LocalizerStats& stats() const { return stats_; }
  [[nodiscard]] const LocalizerConfig& config() const { return config_; }

 private:
  using Reweight = std::function<void(size_t begin, size_t end)>;

  void correct(double t_s, UpdateKind kind, const Reweight& reweight);
  void handle_odometry(const OdomRecord& odom);
  void handle_scan(const MergedScan& scan);
  void handle_amcl_scan(const MergedScan& scan);
  void flush_frame();
  void handle_text(const TextRecord& text);
  void apply_pending_motion();
  void draw_motion_noise();
  bool resample_if_needed();
  bool resample_amcl();
  [[nodiscard]] PoseEstimate current_estimate() const;
  [[nodiscard]] double injection_fraction() const;
  void update_recovery(double mean_likelihood);
  void maybe_initialize(double t_s);
  void initialize(double t_s);
  void for_each_block(const Reweight& fn);

  const Level& level_;
  const OccupancyGrid& grid_;
  LocalizerConfig config_;
  MotionModel motion_;
  BeamEndModel beam_end_;
  std::optional<LikelihoodFieldModel> likelihood_field_;  // amcl
  std::optional<SemanticModel> semantic_;
  DetectionInterpreter interpreter_;
  ScanAssembler assembler_;
  CellSampler free_cells_;
  const RoomClassifier* rooms_ = nullptr;
  std::optional<RoomInference> room_inference_;
  std::optional<SignReseeder> signs_;     // tmcl
  std::optional<TextModel> text_model_;  // smcl, hsmcl on maps with signs
  std::unique_ptr<ParallelBlocks> pool_;
  Rng rng_;

  ParticleSet particles_;
  ParticleSet scratch_;
  PoseEstimate estimate_;
  LocalizerStats stats_;
  bool initialized_ = false;
  std::optional<double> first_t_s_;

  // Odometry: the motion since the last noise draw (`chunk_`) and the part of it already
  // applied to the particles (`applied_`), both in the frame of the chunk's start.
  std::optional<Pose2> last_odom_;
  Pose2 chunk_;
  Pose2 applied_;
  uint64_t noise_draws_ = 0;
  uint64_t text_records_ = 0;
  Pose2 odom_at_last_lidar_;
  bool had_lidar_update_ = false;
  Pose2 odom_at_last_semantic_;
  bool had_semantic_update_ = false;
  Pose2 odom_at_last_text_;
  bool had_text_update_ = false;

  std::optional<DetectionFrame> pending_frame_;
  struct TimedCone {
    double t_s;
    DetectionCone cone;
  };
  std::vector<TimedCone> dynamic_cones_;

  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
  AmclRecovery amcl_recovery_;
  uint64_t amcl_filter_updates_ = 0;
};

}  // namespace floorcue
