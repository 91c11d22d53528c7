// Eye-in-hand calibration, ROS-free: where the camera sits on the hand, from pairs of hand
// poses (forward kinematics) and target poses seen by the camera (ViSP's
// vpHandEyeCalibration: Tsai-Lenz / Procrustes rotation, linear translation, VVS refinement).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace vpp_perception {

struct HandEyeSample {
  Eigen::Isometry3d base_T_hand;      // the hand link in the robot's base frame
  Eigen::Isometry3d camera_T_target;  // the target (a tag board) in the camera optical frame
};

struct HandEyeResult {
  bool ok = false;
  std::string why;  // when not ok
  Eigen::Isometry3d hand_T_camera = Eigen::Isometry3d::Identity();
  int poses = 0;
  // How well the samples agree: the target's pose in the base frame through each sample,
  // RMS distance from their mean (mm) and RMS angle from their mean rotation (deg).
  double residual_mm = 0, residual_deg = 0;
};

// Needs >= 3 samples whose hand rotations differ about at least two axes.
HandEyeResult calibrateEyeInHand(const std::vector<HandEyeSample>& samples);

// The spread of base_T_target over the samples for a given mount (HandEyeResult's residuals).
void handEyeResiduals(const std::vector<HandEyeSample>& samples, const Eigen::Isometry3d& hand_T_camera,
                      double* residual_mm, double* residual_deg);

// `n` camera poses looking at `target` from a spherical cap above it: distance 0.3 to
// 0.4 m, tilt from the vertical 15 to 40 deg on a golden-angle spiral, each rolled about
// its optical axis by up to 25 deg; `down` is the camera's straight-down orientation
// (its image axes are kept near those). Deterministic in n.
std::vector<Eigen::Isometry3d> handEyeViews(const Eigen::Vector3d& target, int n,
                                            const Eigen::Matrix3d& down);
// View i of n, made easier to reach by `softer`: 0 as planned, 1 without its roll and 40 %
// less tilted, 1.5 rolled half the other way and 60 % less tilted (fallbacks for a view the
// arm cannot reach).
Eigen::Isometry3d handEyeView(const Eigen::Vector3d& target, int i, int n, const Eigen::Matrix3d& down,
                              double softer);
// The `softer` values a view is tried at, in turn, until the arm reaches one.
constexpr double kHandEyeFallbacks[] = {0.0, 1.0, 1.5};

// Distance (mm) and angle (deg) between two poses.
double translationErrorMm(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace vpp_perception
