// Internal: the POSIT implementation used by pose.cpp.
#pragma once

#include <vector>

#include "vpp_perception/pose.h"

namespace vpp_perception {

// Poses of the reference point's frame (object[0] must be the origin), one per branch
// that stayed valid, each the best its iteration reached; x are normalised image
// coordinates.
std::vector<PoseResult> positCoplanar(const std::vector<Eigen::Vector3d>& object,
                                      const std::vector<Eigen::Vector2d>& x, bool seed_variant);

// Gauss-Newton refinement of a pose on the reprojection error (normalised coordinates).
void polishPose(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector2d>& x,
                Eigen::Isometry3d* pose);

}  // namespace vpp_perception
