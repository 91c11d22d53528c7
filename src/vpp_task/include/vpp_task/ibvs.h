// The second look as image-based visual servoing (report 2.5, done here with ViSP): four
// point features, the ordered corners M1..M4 of the face's blue region, driven to where
// they appear from the desired camera-to-face pose; the camera twist that does it, and
// that twist as joint velocities of the arm through the motion library's Jacobian.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "vpp_motion/kinematics.h"
#include "vpp_world/camera_model.h"

namespace vpp_task {

using Twist = Eigen::Matrix<double, 6, 1>;  // (v, w) of the camera, in the camera frame
using Corners = std::array<Eigen::Vector2d, 4>;

struct IbvsParams {
  // Interaction matrix: kMean (of the current and desired ones, Malis 2004: the
  // straightest image trajectories and the best-conditioned start; the default),
  // kCurrent or kDesired.
  enum class Interaction { kCurrent, kDesired, kMean } interaction = Interaction::kMean;
  // vpAdaptiveGain: lambda(e) = (l0 - linf) exp(-slope0 |e| / (l0 - linf)) + linf.
  double gain_at_zero = 2.0, gain_at_infinity = 0.5, gain_slope_at_zero = 30.0;
  double max_linear = 0.10;   // m/s: the twist is scaled down to stay within
  double max_angular = 0.50;  // rad/s
};

struct IbvsStep {
  Twist twist = Twist::Zero();
  double rms_px = 0;  // RMS distance of the four corners from their desired pixels
};

class IbvsController {
 public:
  // `face_points`: the four feature points in the face frame (M1..M4 of the blue
  // region); `desired_camera_to_face`: the face's pose in the camera frame at the goal.
  IbvsController(const vpp_world::PinholeIntrinsics& camera,
                 const std::array<Eigen::Vector3d, 4>& face_points,
                 const Eigen::Isometry3d& desired_camera_to_face, const IbvsParams& params = {});
  ~IbvsController();

  // One control step from the detected corners (pixels, undistorted) and the current
  // estimate of the face pose in the camera frame (for the points' depths).
  IbvsStep step(const Corners& corners_px, const Eigen::Isometry3d& camera_to_face);

  const Corners& desiredCorners() const { return desired_px_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Corners desired_px_;
};

// RMS pixel distance between two sets of corners.
double cornerRms(const Corners& a, const Corners& b);

struct JointGuard {
  double limit_zone = 0.15;     // rad: joint rates toward a limit fade out over this distance
  double velocity_scale = 0.5;  // of the URDF's velocity limits
  double damping = 1e-3;        // of the damped least-squares inverse
};

// Joint velocities realising the camera twist: qd = J^T (J J^T + d^2 I)^-1 [R v; R w]
// with J the camera frame's world Jacobian (`camera_kin` solves for `camera_optical`);
// rates toward a joint limit fade to zero in the last `limit_zone`, and the whole vector
// is scaled (direction kept) to stay within the velocity limits.
vpp_motion::ArmVector cameraTwistToJointVelocities(const vpp_motion::Kinematics& camera_kin,
                                                   const vpp_motion::ArmVector& q, const Twist& twist_camera,
                                                   const JointGuard& guard);

// A servo command as the short trajectory a joint_trajectory_controller takes: from q, the
// joint velocities held for `hold` s, then to rest at `acceleration` (rad/s^2) over at
// least `min_braking` s. hold = 0 is a stop. Times are from the trajectory's start.
struct ServoWaypoint {
  vpp_motion::ArmVector position{}, velocity{};
  double time = 0;
};
std::vector<ServoWaypoint> servoStepTrajectory(const vpp_motion::ArmVector& q,
                                               const vpp_motion::ArmVector& velocity, double hold,
                                               double min_braking, double acceleration);

}  // namespace vpp_task
