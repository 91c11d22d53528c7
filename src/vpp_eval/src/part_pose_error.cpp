#include "vpp_eval/part_pose_error.h"

#include <algorithm>
#include <cmath>

namespace vpp_eval {

std::vector<Eigen::Matrix3d> partSymmetries(const vpp_world::PartSpec& part) {
  const std::vector<Eigen::Vector3d> pts = part.hullPoints();
  auto maps = [&](const Eigen::Matrix3d& r) {
    for (const auto& p : pts) {
      const Eigen::Vector3d q = r * p;
      bool found = false;
      for (const auto& o : pts) found |= (o - q).norm() < 1e-6;
      if (!found) return false;
    }
    return true;
  };
  std::vector<Eigen::Matrix3d> out;
  const Eigen::Matrix3d flips[3] = {Eigen::Matrix3d::Identity(),
                                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix()};
  for (const auto& flip : flips)
    for (int n = 1; n <= 12; ++n)
      for (int k = 0; k < n; ++k) {
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(2 * M_PI * k / n, Eigen::Vector3d::UnitZ()).toRotationMatrix() * flip;
        bool known = false;
        for (const auto& o : out) known |= (o - r).norm() < 1e-9;
        if (!known && maps(r)) out.push_back(r);
      }
  return out;
}

PartPoseError partPoseError(const vpp_world::PartSpec& part, const std::vector<Eigen::Matrix3d>& symmetries,
                            const Eigen::Isometry3d& est, const Eigen::Isometry3d& truth) {
  PartPoseError e;
  e.position = (est.translation() - truth.translation()).norm();
  if (part.shape == "cylinder") {
    const double c =
        std::abs((est.linear() * Eigen::Vector3d::UnitZ()).dot(truth.linear() * Eigen::Vector3d::UnitZ()));
    e.angle = std::acos(std::min(1.0, c));
    return e;
  }
  e.angle = M_PI;
  for (const auto& s : symmetries) {
    const Eigen::AngleAxisd d(truth.linear().transpose() * est.linear() * s);
    e.angle = std::min(e.angle, std::abs(d.angle()));
  }
  return e;
}

}  // namespace vpp_eval
