#include "core/localization/localizer.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/overloaded.hpp"
#include "core/localization/cluster_estimate.hpp"
#include "core/localization/resampling.hpp"

namespace floorcue {

namespace {

constexpr uint64_t kMainStream = 1;
constexpr uint64_t kMotionStream = 2;
constexpr uint64_t kKldStream = 3;
constexpr uint64_t kTextStream = 4;

MotionModel make_motion_model(const LocalizerConfig& c) {
  if (c.method == Method::kAmcl) return MotionModel(OmniMotionModel(c.amcl.motion));  // nav2's, no floor
  const MotionSection& m = c.motion;
  // The section's floor replaces the model's own.
  const auto with_floor = [&](auto config) {
    config.floor = m.floor;
    return config;
  };
  switch (m.model) {
    case MotionModelKind::kDiffDrive:
      return MotionModel(DiffDriveMotionModel(with_floor(m.diff_drive)));
    case MotionModelKind::kPaperOmni:
      return MotionModel(PaperOmniMotionModel(with_floor(m.paper_omni)));
    case MotionModelKind::kOmni:
      break;
  }
  return MotionModel(OmniMotionModel(with_floor(m.omni)));
}

// nav2 takes range_max from each scan; floorcue merges the rig's lidars into one scan, so the
// largest of theirs.
double rig_range_max_m(const LogHeader& header) {
  double r = 0.0;
  for (const LidarInfo& l : header.lidars) r = std::max(r, l.range_max_m);
  return r > 0.0 ? r : 1.0;  // no lidar: no scan will ever weigh the particles
}

const Level& level_at(const SemanticMap& map, size_t index) {
  if (index >= map.levels.size()) {
    throw Error("the map has " + std::to_string(map.levels.size()) + " level(s); level " +
                std::to_string(index) + " does not exist");
  }
  const Level& level = map.levels[index];
  if (level.floor_plan.grid.empty()) throw Error("level \"" + level.id + "\" has no floor plan image loaded");
  return level;
}

}  // namespace

Localizer::Localizer(const SemanticMap& map, size_t level_index, const LogHeader& header,
                     LocalizerConfig config, const BearingMasks* visibility, const RoomClassifier* rooms)
    : level_(level_at(map, level_index)),
      grid_(level_.floor_plan.grid),
      config_(std::move(config)),
      motion_(make_motion_model(config_)),
      // The beam-end model measures distances to the walls and to the outlines of the level's
      // LiDAR obstacle objects (Sec. III-C; the paper's code paints its storage objects).
      beam_end_(lidar_obstacle_grid(map, level_, config_.lidar.obstacle_margin_m), config_.lidar.beam_end),
      interpreter_(map.classes, header, config_.semantic.detections),
      assembler_(header, config_.method == Method::kAmcl),
      free_cells_(CellSampler::free_cells(grid_)),
      rooms_(rooms),
      pool_(std::make_unique<ParallelBlocks>(std::max(1, config_.threads))),
      rng_(Rng::for_stream(config_.seed, kMainStream)),
      amcl_recovery_(config_.amcl.recovery_alpha_slow, config_.amcl.recovery_alpha_fast) {
  // amcl's own max_particles, when set, is its count (Table VI: adaptive 1,500-5,000 for amcl
  // beside a fixed 1,500 for the others, in one evaluation).
  if (config_.method == Method::kAmcl && config_.amcl.max_particles > 0)
    config_.particles = config_.amcl.max_particles;
  if (config_.particles == 0) throw Error("the filter needs at least one particle");
  if (free_cells_.empty()) throw Error("the floor plan of level \"" + level_.id + "\" has no free cell");
  if (config_.method == Method::kAmcl) {
    likelihood_field_.emplace(lidar_obstacle_grid(map, level_, config_.lidar.obstacle_margin_m),
                              config_.amcl.laser, rig_range_max_m(header));
  }
  if (uses_semantics(config_.method)) {
    if (visibility == nullptr)
      throw Error(std::string("method ") + to_string(config_.method) + " needs a visibility map");
    if (visibility->classes() != static_cast<int>(map.classes.size())) {
      throw Error("the visibility map has " + std::to_string(visibility->classes()) + " classes, the map " +
                  std::to_string(map.classes.size()));
    }
    semantic_.emplace(*visibility, grid_, config_.semantic.model);
    if (config_.text.likelihood.enabled && !level_.signs.empty()) {
      text_model_.emplace(level_, header, config_.text.reading, config_.text.likelihood);
      if (text_model_->empty()) text_model_.reset();
    }
  }
  // tmcl re-seeds from signs; smcl and hsmcl too where the map has signs, unless text.reseed
  // is off (docs/localizer.md, "Text signs").
  const bool reseeds = uses_signs(config_.method) ||
                       (uses_semantics(config_.method) && config_.text.reseed && !level_.signs.empty());
  if (reseeds) {
    signs_.emplace(level_, header, config_.text);
    if (uses_signs(config_.method) && signs_->empty()) {
      throw Error(std::string("method ") + to_string(config_.method) + " needs text signs in the map (level \"" +
                  level_.id + "\" has none that can be read; `floorcue signs place MAP` adds door signs)");
    }
  }
  if (config_.initial_pose) {
    init_gaussian(particles_, config_.particles, config_.initial_pose->mean, config_.initial_pose->stddev,
                  rng_);
    initialized_ = true;
    stats_.initialization = "tracking";
  } else if (uses_rooms(config_.method)) {
    if (rooms_ == nullptr) {
      // Sec. III-C: the particles start in rooms of the category the detections suggest, which
      // the classifier gives. Say what to do instead of only what is missing.
      throw Error(std::string("method ") + to_string(config_.method) +
                  " needs a room classifier to start in rooms of the detected category (`floorcue "
                  "train-rooms MAP LOG... -o rooms.knn.json`, then --rooms rooms.knn.json); without "
                  "one, use " +
                  (config_.method == Method::kHsmcl ? "smcl" : "mcl") +
                  " or track from a known pose (an initial pose)");
    }
    std::vector<std::string> names;
    for (const ObjectClass& c : map.classes) names.push_back(c.name);
    room_inference_.emplace(*rooms_, std::move(names), config_.rooms.min_probability);
  } else {
    init_from_sampler(particles_, config_.particles, free_cells_, rng_);
    initialized_ = true;
    stats_.initialization = "global";
  }
  if (initialized_) estimate_ = current_estimate();
}

Localizer::~Localizer() = default;

void Localizer::for_each_block(const Reweight& fn) {
  const size_t n = particles_.size();
  pool_->run(block_count(n), [&](size_t b) { fn(block_begin(b), block_end(b, n)); });
}

// The filter step, one pipeline (STYLE.md rule 8): propagate -> reweight -> normalize ->
// resample -> estimate. Weights accumulate between resamplings: they are multiplied by the
// observation likelihood and normalised, never overwritten (the reference overwrote them).
void Localizer::correct(double t_s, UpdateKind kind, const Reweight& reweight) {
  const bool amcl = config_.method == Method::kAmcl;
  apply_pending_motion();  // propagate: the particles reach the latest odometry
  for_each_block([&](size_t begin, size_t end) {
    reweight(begin, end);
    if (!config_.free_space_only || amcl) return;
    for (size_t i = begin; i < end; ++i) {  // p(x | m) = 0 outside the free space
      const Eigen::Vector2i c = grid_.world_to_cell({particles_.x_m[i], particles_.y_m[i]});
      if (!grid_.is_free(c.x(), c.y())) particles_.weight[i] = 0.0;
    }
  });
  // The weights were normalised, so their sum is the mean likelihood of the observation.
  const double mean_likelihood = normalize_weights(particles_.weight);
  if (!(mean_likelihood > 0.0) || !std::isfinite(mean_likelihood)) {
    init_from_sampler(particles_, config_.particles, free_cells_, rng_);  // lost everything: start over
    ++stats_.reinitializations;
  } else if (amcl) {
    // nav2's w_avg: the mean of the weights after the observation, before normalisation.
    amcl_recovery_.update(mean_likelihood / static_cast<double>(particles_.size()));
  } else if (kind == UpdateKind::kLidar) {
    update_recovery(mean_likelihood);
  }
  // The estimate is the weighted posterior's, taken before resampling: resampling adds no
  // information, and the particles it injects uniformly (recovery) would drag a mean across
  // the map before any observation has weighed them.
  estimate_ = current_estimate();
  const bool resampled = amcl ? resample_amcl() : resample_if_needed();
  stats_.particles_min = stats_.particles_min == 0 ? particles_.size() : std::min(stats_.particles_min, particles_.size());
  stats_.particles_max = std::max(stats_.particles_max, particles_.size());
  stats_.particles_sum += particles_.size();
  ++(kind == UpdateKind::kLidar      ? stats_.lidar_updates
     : kind == UpdateKind::kSemantic ? stats_.semantic_updates
                                     : stats_.text_updates);
  if (on_update) on_update({t_s, kind, resampled});
}

void Localizer::update_recovery(double mean_likelihood) {
  if (config_.recovery.mode != RecoveryMode::kAugmented) return;
  // Augmented MCL (Thrun et al., Table 8.3), on the LiDAR likelihood only: the semantic
  // model's likelihoods have another scale.
  if (w_slow_ == 0.0) {
    w_slow_ = w_fast_ = mean_likelihood;
    return;
  }
  w_slow_ += config_.recovery.alpha_slow * (mean_likelihood - w_slow_);
  w_fast_ += config_.recovery.alpha_fast * (mean_likelihood - w_fast_);
}

double Localizer::injection_fraction() const {
  switch (config_.recovery.mode) {
    case RecoveryMode::kNone:
      return 0.0;
    case RecoveryMode::kFixed:
      return config_.recovery.fraction;
    case RecoveryMode::kAugmented:
      if (w_slow_ <= 0.0) return 0.0;
      return std::clamp(1.0 - w_fast_ / w_slow_, 0.0, config_.recovery.max_fraction);
  }
  return 0.0;
}

bool Localizer::resample_if_needed() {
  const size_t n = particles_.size();
  const double neff = effective_sample_size(particles_.weight);
  const double inject = injection_fraction();
  // Augmented MCL also resamples when it wants to inject (1% or more): a kidnapped robot's
  // particles can all be equally wrong, and then the effective sample size stays high.
  const bool augmented_wants = config_.recovery.mode == RecoveryMode::kAugmented && inject >= 0.01;
  if (neff >= config_.resampling.min_effective_fraction * static_cast<double>(n) && !augmented_wants)
    return false;
  // The new set's size: the configured count, or what KLD-sampling asks for the belief's spread.
  const KldConfig& kld = config_.resampling.kld;
  std::vector<size_t> keep;
  size_t total = config_.particles;
  // KLD-sampling assumes the particles represent the belief; while augmented MCL injects, the
  // observations say they do not (a kidnapped robot), and the search needs the whole set.
  const bool shrink = kld.enabled && !augmented_wants;
  if (shrink) {
    // Its own stream: where KLD keeps every particle, the filter draws exactly what it draws
    // without KLD-sampling, so results change only where the set shrinks.
    Rng draws = Rng::for_stream(config_.seed, kKldStream, stats_.resamplings);
    keep = kld_resample(particles_, kld, config_.particles, draws);
    total = keep.size();
  }
  const auto injected = std::min(total, static_cast<size_t>(std::llround(inject * static_cast<double>(total))));
  if (shrink && total < config_.particles) {
    keep.resize(total - injected);  // the draws are in random order: a prefix is a sample too
  } else {
    keep = low_variance_resample(particles_.weight, total - injected, rng_);
  }
  scratch_.resize(total);
  for (size_t m = 0; m < keep.size(); ++m) scratch_.set_pose(m, particles_.pose(keep[m]));
  for (size_t m = keep.size(); m < total; ++m) scratch_.set_pose(m, free_cells_.sample(rng_));
  std::swap(particles_, scratch_);
  particles_.set_uniform_weights();
  ++stats_.resamplings;
  stats_.injected_particles += injected;
  if (injected > 0 && config_.recovery.mode == RecoveryMode::kAugmented) w_slow_ = w_fast_ = 0.0;  // as AMCL
  return true;
}

// nav2 resamples at every resample_interval-th filter update, whatever the effective sample size,
// to between min_particles and max_particles (the run's count) by its KLD-sampling.
bool Localizer::resample_amcl() {
  const auto interval = static_cast<uint64_t>(std::max(1, config_.amcl.resample_interval));
  if (++amcl_filter_updates_ % interval != 0) return false;
  const AmclResampleLimits limits{std::min(config_.amcl.min_particles, config_.particles), config_.particles,
                                  config_.amcl.pf_err, config_.amcl.pf_z};
  const size_t injected =
      amcl_resample(particles_, limits, amcl_recovery_.injection_probability(), free_cells_, rng_, scratch_);
  std::swap(particles_, scratch_);
  amcl_recovery_.after_resampling();
  ++stats_.resamplings;
  stats_.injected_particles += injected;
  return true;
}

PoseEstimate Localizer::current_estimate() const {
  if (config_.method == Method::kAmcl)
    return estimate_pose_of_heaviest_cluster(particles_, config_.estimate, pool_.get());
  return estimate_pose(particles_, config_.estimate, pool_.get());
}

void Localizer::process(const LogRecord& record) {
  const double t_s = record_time_s(record);
  if (pending_frame_ && t_s != pending_frame_->t_s) flush_frame();
  if (!first_t_s_) first_t_s_ = t_s;
  if (initialized_ && !stats_.initialized_t_s) stats_.initialized_t_s = t_s;
  maybe_initialize(t_s);
  std::visit(Overloaded{
                 [&](const OdomRecord& r) { handle_odometry(r); },
                 [&](const ScanRecord& r) {
                   for (const MergedScan& merged : assembler_.add(r)) handle_scan(merged);
                 },
                 [&](const DetectionsRecord& r) {
                   if (!pending_frame_) pending_frame_ = interpreter_.start_frame(t_s);
                   interpreter_.add(r, *pending_frame_);
                 },
                 [](const GroundTruthRecord&) {},  // evaluation only: never used to localize
                 [&](const TextRecord& r) { handle_text(r); },
             },
             record);
}

void Localizer::finish() {
  if (pending_frame_) flush_frame();
}

void Localizer::handle_odometry(const OdomRecord& odom) {
  ++stats_.odometry_records;
  if (!last_odom_) {
    last_odom_ = odom.pose;
    odom_at_last_lidar_ = odom.pose;
    return;
  }
  const Pose2 increment = between(*last_odom_, odom.pose);  // yaw difference wrapped
  last_odom_ = odom.pose;
  if (!initialized_) return;
  chunk_ = compose(chunk_, increment);
  // amcl draws its noise once per filter update instead (handle_amcl_scan).
  if (config_.method != Method::kAmcl && config_.update.moved_enough(chunk_)) draw_motion_noise();
}

void Localizer::apply_pending_motion() {
  if (chunk_ == applied_) return;
  const Pose2 rest = between(applied_, chunk_);
  for_each_block([&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) particles_.set_pose(i, compose(particles_.pose(i), rest));
  });
  applied_ = chunk_;
}

// Samples the motion model for the odometry travelled since the last draw. Each particle is
// x = x0 (+) applied, so it restarts from x0 = x (+) applied^-1 with a noisy chunk.
void Localizer::draw_motion_noise() {
  const Pose2 undo = inverse(applied_);
  const uint64_t draw = noise_draws_++;
  pool_->run(block_count(particles_.size()), [&](size_t b) {
    Rng rng = Rng::for_stream(config_.seed, kMotionStream, draw, b);
    for (size_t i = block_begin(b); i < block_end(b, particles_.size()); ++i) {
      particles_.set_pose(i, motion_.sample(compose(particles_.pose(i), undo), chunk_, rng));
    }
  });
  chunk_ = applied_ = Pose2{};
}

void Localizer::handle_scan(const MergedScan& scan) {
  ++stats_.merged_scans;
  if (!initialized_) return;
  if (config_.method == Method::kAmcl) {
    handle_amcl_scan(scan);
    return;
  }
  const Pose2 odom_now = last_odom_.value_or(Pose2{});
  if (had_lidar_update_ && !config_.update.moved_enough(between(odom_at_last_lidar_, odom_now))) return;
  had_lidar_update_ = true;
  odom_at_last_lidar_ = odom_now;
  BeamEnds ends = scan.ends;
  if (uses_semantics(config_.method) && config_.lidar.mask_dynamic) {
    std::vector<DetectionCone> cones;
    for (const TimedCone& c : dynamic_cones_) {
      if (scan.t_s - c.t_s <= config_.lidar.mask_max_age_s) cones.push_back(c.cone);
    }
    ends = mask_beams(ends, cones);
  }
  dynamic_cones_.clear();  // used at this LiDAR update only
  ends = subsample_beams(ends, config_.lidar.max_beams);
  if (ends.size() == 0) return;
  correct(scan.t_s, UpdateKind::kLidar,
          [&](size_t begin, size_t end) { beam_end_.reweight(particles_, begin, end, ends); });
}

// nav2's laserReceived: the first scan weighs the particles where they are; a later one only once
// the odometry moved update_min_d or turned update_min_a since the last filter update, and then
// the motion model first moves the particles by all of that odometry, with one noise draw
// (odometryUpdate).
void Localizer::handle_amcl_scan(const MergedScan& scan) {
  const Pose2 odom_now = last_odom_.value_or(Pose2{});
  if (had_lidar_update_ && !config_.amcl.moved_enough(odom_at_last_lidar_, odom_now)) return;
  had_lidar_update_ = true;
  odom_at_last_lidar_ = odom_now;
  const BeamEnds ends = subsample_beams(scan.ends, config_.amcl.max_beams);
  if (ends.size() == 0) return;
  draw_motion_noise();
  correct(scan.t_s, UpdateKind::kLidar,
          [&](size_t begin, size_t end) { likelihood_field_->reweight(particles_, begin, end, ends); });
}

void Localizer::flush_frame() {
  DetectionFrame frame = std::move(*pending_frame_);
  pending_frame_.reset();
  ++stats_.detection_frames;
  stats_.unknown_class_detections += static_cast<size_t>(frame.unknown_class_detections);
  // Dynamic objects mask beams at the next LiDAR update; stale ones are dropped.
  std::erase_if(dynamic_cones_,
                [&](const TimedCone& c) { return frame.t_s - c.t_s > config_.lidar.mask_max_age_s; });
  for (const DetectionCone& cone : frame.dynamic_cones) dynamic_cones_.push_back({frame.t_s, cone});
  if (!initialized_ && room_inference_) {
    room_inference_->add_frame(frame.class_counts);
    if (room_inference_->frames() >= config_.rooms.frames) initialize(frame.t_s);
  }
  if (!initialized_ || !semantic_ || frame.cues.empty()) return;
  const Pose2 odom_now = last_odom_.value_or(Pose2{});
  if (config_.semantic.gate_on_motion && had_semantic_update_ &&
      !config_.update.moved_enough(between(odom_at_last_semantic_, odom_now))) {
    return;
  }
  had_semantic_update_ = true;
  odom_at_last_semantic_ = odom_now;
  correct(frame.t_s, UpdateKind::kSemantic,
          [&](size_t begin, size_t end) { semantic_->reweight(particles_, begin, end, frame.cues); });
}

void Localizer::handle_text(const TextRecord& text) {
  if (!initialized_) return;
  if (text_model_) {
    const std::vector<TextModel::Cue> cues = text_model_->cues(text, config_.text.min_confidence);
    // Gated as the semantic update: a sign in view for seconds is read many times over.
    const Pose2 odom_now = last_odom_.value_or(Pose2{});
    if (!cues.empty() &&
        (!had_text_update_ || config_.update.moved_enough(between(odom_at_last_text_, odom_now)))) {
      had_text_update_ = true;
      odom_at_last_text_ = odom_now;
      correct(text.t_s, UpdateKind::kText,
              [&](size_t begin, size_t end) { text_model_->reweight(particles_, begin, end, cues); });
    }
  }
  if (!signs_) return;
  apply_pending_motion();  // the re-seeded particles stand for the pose now
  Rng rng = Rng::for_stream(config_.seed, kTextStream, text_records_++);
  const double explained = config_.text.explained_weight;
  const size_t moved = signs_->apply(text, particles_, rng, explained);
  if (moved == 0) return;
  stats_.text_reseeded_particles += moved;
  estimate_ = current_estimate();
}

void Localizer::maybe_initialize(double t_s) {
  if (!initialized_ && first_t_s_ && t_s - *first_t_s_ >= config_.rooms.max_wait_s) initialize(t_s);
}

// Hierarchical initialisation (Sec. III-F): particles only in rooms of the inferred category;
// uniform over the free space when the classifier is unsure or no room of the category has
// a free cell (so it can never loop looking for one).
void Localizer::initialize(double t_s) {
  const RoomInference::Decision d = room_inference_->decide();
  CellSampler rooms;
  if (d.confident) rooms = CellSampler::free_cells_in_category(grid_, level_, d.category);
  if (!rooms.empty()) {
    // A mixture: most particles in the category's rooms, the rest uniform (a wrong category
    // is then not a dead end).
    const double share = std::clamp(config_.rooms.uniform_fraction, 0.0, 1.0);
    const auto uniform = static_cast<size_t>(std::llround(share * static_cast<double>(config_.particles)));
    init_from_mixture(particles_, config_.particles, rooms, free_cells_, uniform, rng_);
    stats_.initialization = "rooms of category \"" + d.category + "\" (p = " + std::to_string(d.probability) +
                            ", " + std::to_string(d.frames) + " frames), " + std::to_string(uniform) +
                            " particles uniform";
  } else {
    init_from_sampler(particles_, config_.particles, free_cells_, rng_);
    stats_.initialization = d.frames == 0 ? "global (no detection frame to classify)"
                            : !d.confident
                                ? "global (room classifier unsure: \"" + d.category +
                                      "\" p = " + std::to_string(d.probability) + ")"
                                : "global (no free cell in a room of category \"" + d.category + "\")";
  }
  std::string untrained;
  for (const std::string& c : rooms_->untrained_categories()) untrained += (untrained.empty() ? "" : ", ") + c;
  if (!untrained.empty()) stats_.initialization += "; the classifier was never trained on: " + untrained;
  initialized_ = true;
  stats_.initialized_t_s = t_s;
  chunk_ = applied_ = Pose2{};
  estimate_ = estimate_pose(particles_, config_.estimate, pool_.get());
}

}  // namespace floorcue
