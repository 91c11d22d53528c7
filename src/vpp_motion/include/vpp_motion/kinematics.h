// The arm's kinematics from the URDF (through kdl_parser): forward kinematics of every
// link, the tool frame's Jacobian, and inverse kinematics within the joint limits.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "vpp_world/robot_limits.h"

namespace vpp_motion {

using ArmVector = std::array<double, vpp_world::kArmJoints>;
using Jacobian = Eigen::Matrix<double, 6, vpp_world::kArmJoints>;  // rows: linear, angular (world)

struct IkOptions {
  double position_tolerance = 1e-6;     // m
  double orientation_tolerance = 1e-6;  // rad
  int max_iterations = 60;              // per attempt
  int max_attempts = 40;                // the initial guess first, then random restarts
  double null_space_gain = 0.05;        // pull towards mid-range, in the Jacobian's null space
};

struct IkResult {
  bool ok = false;
  ArmVector q{};
  double position_error = 0, orientation_error = 0;
  int attempts = 0, iterations = 0;
};

class Kinematics {
 public:
  // Reads the URDF (a path or the XML text, vpp_world::isUrdfText); `tip` is the frame IK
  // solves for. Throws vpp_world::ConfigError.
  explicit Kinematics(const std::string& urdf, const std::string& tip = "tool");
  ~Kinematics();

  const std::vector<vpp_world::JointLimit>& limits() const { return limits_; }
  bool withinLimits(const ArmVector& q, double slack = 0) const;
  // Uniform within the joint limits.
  ArmVector randomConfiguration(std::mt19937* rng) const;
  ArmVector clampToLimits(const ArmVector& q) const;

  // The tip frame in `world`.
  Eigen::Isometry3d tipPose(const ArmVector& q) const;
  void tipPoseAndJacobian(const ArmVector& q, Eigen::Isometry3d* pose, Jacobian* jac) const;

  // Every link of the URDF (by index, names from linkNames()) in `world`; the gripper's
  // fingers at `finger_opening` (m, pad to pad).
  const std::vector<std::string>& linkNames() const;
  int linkIndex(const std::string& name) const;  // -1 when absent
  void linkPoses(const ArmVector& q, double finger_opening, std::vector<Eigen::Isometry3d>* poses) const;
  // The link's parent link (-1 for the root) and the arm joint (0..6) moving it relative to
  // that parent, -1 when the joint is fixed or a finger.
  int parentLink(int link) const;
  int armJointOfLink(int link) const;
  // Distance between consecutive arm joint origins, fixed by the URDF: jointSpacing()[i] from
  // joint i to joint i+1 (i = 0..5), jointSpacing()[6] from joint 7 to the tip.
  const std::vector<double>& jointSpacing() const { return joint_spacing_; }

  // IK for the tip: the attempt from `initial_guess` first, then random restarts drawn with `rng`.
  IkResult solveIk(const Eigen::Isometry3d& target, const ArmVector& initial_guess, const IkOptions& options,
                   std::mt19937* rng) const;
  // Up to `count` distinct solutions (apart by > 0.1 rad), nearest to `initial_guess` first.
  std::vector<ArmVector> solveIkMany(const Eigen::Isometry3d& target, const ArmVector& initial_guess,
                                     int count, const IkOptions& options, std::mt19937* rng) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<vpp_world::JointLimit> limits_;
  std::vector<double> joint_spacing_;
  bool attempt(const Eigen::Isometry3d& target, ArmVector* q, const IkOptions& options, IkResult* r) const;
};

// Pose error as (position m, rotation rad) between two frames.
Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& current);

// Largest absolute joint difference (rad) and Euclidean joint distance.
double linfDistance(const ArmVector& a, const ArmVector& b);
double l2Distance(const ArmVector& a, const ArmVector& b);

}  // namespace vpp_motion
