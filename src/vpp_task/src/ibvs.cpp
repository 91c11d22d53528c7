#include "vpp_task/ibvs.h"

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpAdaptiveGain.h>
#include <visp3/vs/vpServo.h>

#include <algorithm>
#include <cmath>

namespace vpp_task {

struct IbvsController::Impl {
  vpCameraParameters cam;
  std::array<Eigen::Vector3d, 4> points;
  std::array<vpFeaturePoint, 4> s, sd;
  vpServo task;
  IbvsParams params;
};

namespace {

// A point's normalised image coordinates and depth in a feature (ViSP's convention).
void setFeature(vpFeaturePoint* f, const Eigen::Vector3d& p_camera) {
  f->buildFrom(p_camera.x() / p_camera.z(), p_camera.y() / p_camera.z(), p_camera.z());
}

}  // namespace

IbvsController::IbvsController(const vpp_world::PinholeIntrinsics& camera,
                               const std::array<Eigen::Vector3d, 4>& face_points,
                               const Eigen::Isometry3d& desired_camera_to_face, const IbvsParams& params)
    : impl_(new Impl) {
  impl_->cam.initPersProjWithoutDistortion(camera.fx, camera.fy, camera.cx, camera.cy);
  impl_->points = face_points;
  impl_->params = params;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = desired_camera_to_face * face_points[i];
    setFeature(&impl_->sd[i], p);
    setFeature(&impl_->s[i], p);
    desired_px_[i] = vpp_world::project(camera, p);
  }
  vpServo& t = impl_->task;
  t.setServo(vpServo::EYEINHAND_CAMERA);
  switch (params.interaction) {
    case IbvsParams::Interaction::kCurrent:
      t.setInteractionMatrixType(vpServo::CURRENT);
      break;
    case IbvsParams::Interaction::kDesired:
      t.setInteractionMatrixType(vpServo::DESIRED);
      break;
    case IbvsParams::Interaction::kMean:
      t.setInteractionMatrixType(vpServo::MEAN);
      break;
  }
  t.setLambda(vpAdaptiveGain(params.gain_at_zero, params.gain_at_infinity, params.gain_slope_at_zero));
  for (int i = 0; i < 4; ++i) t.addFeature(impl_->s[i], impl_->sd[i]);
}

IbvsController::~IbvsController() { impl_->task.kill(); }

IbvsStep IbvsController::step(const Corners& corners_px, const Eigen::Isometry3d& camera_to_face) {
  IbvsStep out;
  const vpCameraParameters& cam = impl_->cam;
  for (int i = 0; i < 4; ++i) {
    // Image measurement for x, y; the pose estimate only for the depth.
    const double x = (corners_px[i].x() - cam.get_u0()) / cam.get_px();
    const double y = (corners_px[i].y() - cam.get_v0()) / cam.get_py();
    const double z = (camera_to_face * impl_->points[i]).z();
    impl_->s[i].buildFrom(x, y, z > 1e-3 ? z : 1e-3);
  }
  const vpColVector v = impl_->task.computeControlLaw();
  for (int k = 0; k < 6; ++k) out.twist[k] = v[k];
  // Keep within the speed limits, direction unchanged.
  const double lin = out.twist.head<3>().norm(), ang = out.twist.tail<3>().norm();
  const double scale = std::min({1.0, impl_->params.max_linear / std::max(lin, 1e-12),
                                 impl_->params.max_angular / std::max(ang, 1e-12)});
  out.twist *= scale;
  out.rms_px = cornerRms(corners_px, desired_px_);
  return out;
}

double cornerRms(const Corners& a, const Corners& b) {
  double s = 0;
  for (int i = 0; i < 4; ++i) s += (a[i] - b[i]).squaredNorm();
  return std::sqrt(s / 4);
}

vpp_motion::ArmVector cameraTwistToJointVelocities(const vpp_motion::Kinematics& kin,
                                                   const vpp_motion::ArmVector& q, const Twist& twist_camera,
                                                   const JointGuard& guard) {
  Eigen::Isometry3d camera;
  vpp_motion::Jacobian J;
  kin.tipPoseAndJacobian(q, &camera, &J);
  Twist world;
  world.head<3>() = camera.linear() * twist_camera.head<3>();
  world.tail<3>() = camera.linear() * twist_camera.tail<3>();
  const Eigen::Matrix<double, 6, 6> A =
      J * J.transpose() + guard.damping * guard.damping * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 7, 1> qd = J.transpose() * A.ldlt().solve(world);
  vpp_motion::ArmVector out;
  double scale = 1;
  for (int i = 0; i < vpp_world::kArmJoints; ++i) {
    const auto& lim = kin.limits()[i];
    double v = qd[i];
    // Fade rates that push toward a limit inside the zone.
    const double room = v > 0 ? lim.upper - q[i] : q[i] - lim.lower;
    if (room < guard.limit_zone) v *= std::max(0.0, room / guard.limit_zone);
    out[i] = v;
    const double vmax = lim.velocity * guard.velocity_scale;
    if (std::abs(v) > vmax) scale = std::min(scale, vmax / std::abs(v));
  }
  for (double& v : out) v *= scale;
  return out;
}

std::vector<ServoWaypoint> servoStepTrajectory(const vpp_motion::ArmVector& q,
                                               const vpp_motion::ArmVector& velocity, double hold,
                                               double min_braking, double acceleration) {
  double fastest = 0;
  for (double v : velocity) fastest = std::max(fastest, std::abs(v));
  // To rest over v * T / 2 the spline decelerates evenly at v / T: T = 1.5 v / a is two
  // thirds of the limit, the rest a margin for the step's spline from the last command.
  const double braking = std::max(min_braking, 1.5 * fastest / acceleration);
  std::vector<ServoWaypoint> out;
  ServoWaypoint moving, rest;
  for (int j = 0; j < 7; ++j) {
    moving.position[j] = q[j] + velocity[j] * hold;
    moving.velocity[j] = velocity[j];
    rest.position[j] = moving.position[j] + velocity[j] * braking / 2;
  }
  moving.time = hold;
  rest.time = hold + braking;
  if (hold > 0) out.push_back(moving);
  out.push_back(rest);
  return out;
}

}  // namespace vpp_task
