#include "vpp_eval/part_pose_error.h"

#include <algorithm>
#include <cmath>

namespace vpp_eval {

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
