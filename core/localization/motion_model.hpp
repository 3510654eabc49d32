#pragma once

#include <variant>

#include "core/common/pose2.hpp"
#include "core/localization/random.hpp"

namespace floorcue {

// Motion models: sample a successor of `start` given the odometry increment `u` (the motion
// between two odometry poses in the frame of the first: between(odom_a, odom_b)). The
// localizer calls sample() once per d_xy / d_theta of odometry (Table II), so the noise
// parameters are per such update.

// A small noise every update gets, whatever the motion: real odometry errs also where the
// proportional terms are near zero (a slow drift while driving straight, a slip at the start
// of a turn). It is drawn only when the robot moved, so a standing robot does not diffuse.
struct MotionNoiseFloor {
  double translation_m = 0.0;  // std of each of forward and side, per update
  double rotation_rad = 0.0;   // std of the rotation, per update
};

// The omnidirectional model with cross-coupled noise of nav2 AMCL and Beluga
// (OmniMotionModel): the increment is a translation of length t along bearing b in the
// start frame, a sideways (strafe) error perpendicular to it, and a rotation r. Variances:
//   rotation   alpha1 r^2 + alpha2 t^2
//   along      alpha3 t^2 + alpha4 r^2
//   strafe     alpha5 t^2 + alpha4 r^2
// so driving straight gets heading and lateral noise, which the paper's per-component model
// (below) cannot give. nav2's code puts alpha1 into the translation and alpha4 into the
// rotation, against its own documentation; floorcue follows the documented meaning.
struct OmniMotionConfig {
  double alpha1 = 0.0225;  // rotation from rotation (rad^2 / rad^2)
  double alpha2 = 0.0225;  // rotation from translation (rad^2 / m^2)
  double alpha3 = 0.0225;  // translation from translation (m^2 / m^2)
  double alpha4 = 0.0225;  // translation (along and strafe) from rotation (m^2 / rad^2)
  double alpha5 = 0.0225;  // strafe from translation (m^2 / m^2)
  MotionNoiseFloor floor;
};

class OmniMotionModel {
 public:
  explicit OmniMotionModel(OmniMotionConfig config = {}) : config_(config) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const;
  [[nodiscard]] const OmniMotionConfig& config() const { return config_; }

 private:
  OmniMotionConfig config_;
};

// The paper's omnidirectional model (Sec. III-A; the reference's MixedFSR), kept as an
// ablation: each of (forward, side, rotation) gets zero-mean Gaussian noise with a standard
// deviation proportional to that component alone. A straight drive gets no heading and no
// lateral noise, so a cloud cannot follow real heading drift (issue 17's measurements).
struct PaperOmniMotionConfig {
  // sigma_odom of Table II. The paper writes (0.15 m, 0.15 m, 0.15 rad); in its code (and
  // here) they are ratios: the std of the forward noise is sigma_forward * |forward|, in
  // metres per metre travelled, and so on.
  double sigma_forward = 0.15;
  double sigma_side = 0.15;
  double sigma_yaw = 0.15;  // radians per radian turned
  MotionNoiseFloor floor;
};

class PaperOmniMotionModel {
 public:
  explicit PaperOmniMotionModel(PaperOmniMotionConfig config = {}) : config_(config) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const;

 private:
  PaperOmniMotionConfig config_;
};

// The odometry motion model of Probabilistic Robotics (Thrun et al., Table 5.6) for
// robots that cannot move sideways: the increment is (rot1, trans, rot2), each perturbed
// with a std of sqrt(alpha_i a^2 + alpha_j b^2). As in AMCL, a backward motion is not
// treated as a turn by pi when computing the rotation noise.
struct DiffDriveMotionConfig {
  double alpha1 = 0.2;  // rotation noise from rotation (rad^2 / rad^2)
  double alpha2 = 0.2;  // rotation noise from translation (rad^2 / m^2)
  double alpha3 = 0.2;  // translation noise from translation (m^2 / m^2)
  double alpha4 = 0.2;  // translation noise from rotation (m^2 / rad^2)
  MotionNoiseFloor floor;
};

class DiffDriveMotionModel {
 public:
  explicit DiffDriveMotionModel(DiffDriveMotionConfig config = {}) : config_(config) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const;

 private:
  DiffDriveMotionConfig config_;
};

// One model, chosen by configuration.
class MotionModel {
 public:
  explicit MotionModel(OmniMotionModel m = OmniMotionModel()) : model_(m) {}
  explicit MotionModel(PaperOmniMotionModel m) : model_(m) {}
  explicit MotionModel(DiffDriveMotionModel m) : model_(m) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const {
    return std::visit([&](const auto& m) { return m.sample(start, u, rng); }, model_);
  }

 private:
  std::variant<OmniMotionModel, PaperOmniMotionModel, DiffDriveMotionModel> model_;
};

}  // namespace floorcue
