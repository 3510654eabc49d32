#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace floorcue {

// Robust bearing-only triangulation of one object from many detection cones (core/audit/
// triangulation.hpp). A cone's centre is the detection's bearing b^ of paper Eq. (4).
struct TriangulationConfig {
  // Angular noise of a cone centre: the bbox columns' noise (a few pixels, ~0.01 rad) plus
  // the bisector of a partly seen object missing its centre. Residuals are in these units.
  double bearing_sigma_rad = 0.03;
  // Added in quadrature: this share of the cone's width (partly hidden objects).
  double width_sigma_share = 0.15;
  // Cauchy loss rho(s) = c^2 log(1 + s^2 / c^2) on residuals in sigmas: a confused class, a
  // false detection or a ray of a neighbour of the same class weighs little.
  double cauchy_scale = 2.0;
  // A ray is an inlier of the estimate when its residual is at most this many sigmas.
  double inlier_sigmas = 3.0;
  // Weak Gaussian prior about the start point (the mapped centre): keeps the direction along
  // parallel rays defined; far weaker than a handful of crossing rays.
  double prior_sigma_m = 1.0;
  int iterations = 20;  // IRLS / Gauss-Newton steps
};

// What `floorcue audit` looks for and how much evidence a finding needs (docs/audit.md).
// Defaults are tuned on the simulator's detector model (core/sim/sensor_rig.hpp).
struct AuditConfig {
  TriangulationConfig triangulation;
  // Detections farther than this from the camera are not associated (the paper's detector
  // sees objects up to a few metres; the simulator's up to 7 m).
  double max_range_m = 8.0;
  double min_range_m = 0.3;
  // A ray may be associated with a mapped object whose centre lies this close to it: the
  // paper's worst map error (Sec. III-B, 1.25 m) plus some. Once an object's place is well
  // estimated, the gate narrows to refine_gate_m about the estimate.
  double association_gate_m = 1.6;
  double refine_gate_m = 0.6;
  int association_rounds = 4;
  // Classes that are part of the building: a door is a gap in the floor plan's walls, so its
  // rectangle is not moved (a door elsewhere is a missing door and an unmapped one).
  std::vector<std::string> fixed_classes = {"door"};
  // A detection whose box reaches this close to the image's left or right edge shows the
  // object cut off, and its cone centre is not the object's: it is not used.
  double image_edge_px = 3.0;
  // A wall this much in front of a place (metres along the ray) hides it from the camera.
  double occlusion_tolerance_m = 0.3;
  // The same for the sample points of an object's rectangle (the part a camera sees of it).
  double sample_point_tolerance_m = 0.1;
  // Evidence a finding needs, consistent over time: detections in this many frames (camera
  // images at distinct times), from this many viewpoints (0.5 m cells of the camera) whose
  // bearings spread over at least this angle (a triangulation from one direction is not one).
  int min_frames = 10;
  int min_views = 3;
  double min_bearing_spread_rad = 0.35;
  // Moved: the estimate is at least this far from the mapped centre and that shift is
  // significant: (shift^T Cov^-1 shift) >= moved_chi2 (chi-square, 2 dof; 13.8 = 99.9 %).
  double min_shift_m = 0.2;
  double moved_chi2 = 13.8;
  double max_position_sd_m = 0.35;  // a proposal whose estimate is less certain is not made
  // Missing: in view (the visibility model's rule, Sec. III-D: a ray from the camera reaches
  // the object without crossing a wall, within the camera's field of view and
  // visible_range_m) in at least min_expected_frames frames, detected in at most
  // max_detected_fraction of them.
  double visible_range_m = 5.0;
  int min_expected_frames = 15;
  double max_detected_fraction = 0.15;
  // The per-frame detection rate an object that is there has at least (for the confidence
  // of a missing finding: 1 - (1 - rate)^frames in view without a detection).
  double min_detection_rate = 0.3;
  // Unmapped: RANSAC over pairs of unassociated rays of one class.
  int ransac_samples = 400;
  int max_unmapped_per_class = 10;
  // Findings at or above this confidence are applied by --write-map.
  double apply_confidence = 0.9;
  // Poses: a detection more than this far in time from every pose is not used; a log with
  // more than max_off_map_fraction of its poses off the level's free space is an error.
  double max_pose_gap_s = 0.5;
  double max_off_map_fraction = 0.2;
  uint64_t seed = 1;  // RANSAC's random engine (STYLE.md rule 6)
};

}  // namespace floorcue
