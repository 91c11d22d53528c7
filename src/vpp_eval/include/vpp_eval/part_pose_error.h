// A part's pose error against ground truth, up to the part's symmetries (evaluation only):
// the position error of its origin and the least angle between the estimated and the true
// orientation over the rotations that map the part onto itself (for a cylinder, the angle
// between the axes: it turns about its own freely).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "vpp_world/part_model.h"

namespace vpp_eval {

struct PartPoseError {
  double position = 0;  // m
  double angle = 0;     // rad
};

PartPoseError partPoseError(const vpp_world::PartSpec& part, const std::vector<Eigen::Matrix3d>& symmetries,
                            const Eigen::Isometry3d& world_T_estimate,
                            const Eigen::Isometry3d& world_T_truth);

}  // namespace vpp_eval
