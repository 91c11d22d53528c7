#include "vpp_task/grasp.h"

#include <cmath>

namespace vpp_task {

Eigen::Vector3d cubeCentre(const Eigen::Isometry3d& face, double edge) {
  return face * Eigen::Vector3d(0.5 * edge, 0.5 * edge, 0.5 * edge);
}

Eigen::Isometry3d graspToolPose(const Eigen::Isometry3d& face, double edge,
                                const Eigen::Vector3d& preferred_x) {
  Eigen::Isometry3d best = Eigen::Isometry3d::Identity();
  double best_dot = -2;
  for (int k = 0; k < 4; ++k) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = face.linear() * Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = cubeCentre(face, edge);
    const double d = t.linear().col(0).dot(preferred_x.normalized());
    if (d > best_dot) best_dot = d, best = t;
  }
  return best;
}

Eigen::Isometry3d backOff(const Eigen::Isometry3d& tool, double distance) {
  Eigen::Isometry3d t = tool;
  t.translation() -= distance * tool.linear().col(2);
  return t;
}

Eigen::Isometry3d placeToolPose(const Eigen::Isometry3d& tool_to_face, double edge,
                                const Eigen::Vector3d& centre, double yaw) {
  // The face at the target: z (into the cube) pointing down, x at `yaw`.
  Eigen::Isometry3d face = Eigen::Isometry3d::Identity();
  face.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  face.translation() = centre - face.linear() * Eigen::Vector3d(0.5 * edge, 0.5 * edge, 0.5 * edge);
  return face * tool_to_face.inverse();
}

Eigen::Isometry3d topFace(const Eigen::Isometry3d& any_face, double edge) {
  const Eigen::Matrix3d axes = any_face.linear();
  int up = 0;
  double best = -2;
  Eigen::Vector3d n_up = Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 3; ++k) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d a = sign * axes.col(k);
      if (a.z() > best) best = a.z(), up = k, n_up = a;
    }
  }
  const Eigen::Vector3d x = axes.col((up + 1) % 3);
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear().col(0) = x;
  f.linear().col(2) = -n_up;
  f.linear().col(1) = f.linear().col(2).cross(x);
  const Eigen::Vector3d c = cubeCentre(any_face, edge);
  f.translation() = c - 0.5 * edge * (f.linear().col(0) + f.linear().col(1)) + 0.5 * edge * n_up;
  return f;
}

double faceYaw(const Eigen::Isometry3d& face) {
  const Eigen::Vector3d x = face.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace vpp_task
