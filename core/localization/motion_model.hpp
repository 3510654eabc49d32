#pragma once

#include <variant>

#include "core/localization/pose2.hpp"
#include "core/localization/random.hpp"

namespace floorcue {

// Motion models: sample a successor of `start` given the odometry increment `u` (the motion
// between two odometry poses in the frame of the first: between(odom_a, odom_b)). The noise
// is proportional to the motion, so a robot standing still does not diffuse.

// The omnidirectional model of the paper (Sec. III-A; the reference's MixedFSR): the
// increment is (forward, side, rotation) and each component gets zero-mean Gaussian noise
// with a standard deviation proportional to its magnitude.
struct OmniMotionConfig {
  // sigma_odom of Table II. The paper writes (0.15 m, 0.15 m, 0.15 rad); in its code (and
  // here) they are ratios: the std of the forward noise is sigma_forward * |forward|, in
  // metres per metre travelled, and so on.
  double sigma_forward = 0.15;
  double sigma_side = 0.15;
  double sigma_yaw = 0.15;  // radians per radian turned
};

class OmniMotionModel {
 public:
  explicit OmniMotionModel(OmniMotionConfig config = {}) : config_(config) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const;
  [[nodiscard]] const OmniMotionConfig& config() const { return config_; }

 private:
  OmniMotionConfig config_;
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
};

class DiffDriveMotionModel {
 public:
  explicit DiffDriveMotionModel(DiffDriveMotionConfig config = {}) : config_(config) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const;

 private:
  DiffDriveMotionConfig config_;
};

// Either model, chosen by configuration.
class MotionModel {
 public:
  explicit MotionModel(OmniMotionModel m = OmniMotionModel()) : model_(m) {}
  explicit MotionModel(DiffDriveMotionModel m) : model_(m) {}
  [[nodiscard]] Pose2 sample(const Pose2& start, const Pose2& u, Rng& rng) const {
    return std::visit([&](const auto& m) { return m.sample(start, u, rng); }, model_);
  }

 private:
  std::variant<OmniMotionModel, DiffDriveMotionModel> model_;
};

}  // namespace floorcue
