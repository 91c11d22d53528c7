#include "vpp_perception/part_pose.h"

#include <cmath>

namespace vpp_perception {

namespace {
constexpr double kInlier = 0.003;  // m
}  // namespace

DepthFit depthFit(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                  const std::vector<Eigen::Vector3d>& points) {
  DepthFit f;
  if (points.empty()) return f;
  const Eigen::Isometry3d part_T_world = world_T_part.inverse();
  int in = 0;
  for (const auto& p : points) {
    const double d = std::abs(part.distance(part_T_world * p));
    f.mean_distance += d;
    in += d <= kInlier;
  }
  f.mean_distance /= points.size();
  f.inlier_fraction = static_cast<double>(in) / points.size();
  return f;
}

PartPose refinePartPose(const DepthObject& object, const vpp_world::PartCatalogue& parts,
                        PartTracker* tracker, const cv::Mat& grey, const DepthView& depth) {
  PartPose out;
  if (!object.known()) return out;
  const PartHypothesis& h = object.hypotheses.front();
  const vpp_world::PartSpec& part = parts.parts[h.part];
  out.part = h.part;
  out.world_T_part = h.world_T_part;
  out.fit = depthFit(part, h.world_T_part, object.cluster.points);
  if (tracker) {
    out.track = tracker->refine(grey, &depth, depth.world_T_camera.inverse() * h.world_T_part);
    if (out.track.ok) {
      const Eigen::Isometry3d tracked = depth.world_T_camera * out.track.camera_T_part;
      const DepthFit fit = depthFit(part, tracked, object.cluster.points);
      // No slack: the edges can slide it along a cylinder's axis, or turn a prism, while the
      // depth's fit worsens only a little.
      if (fit.mean_distance <= out.fit.mean_distance) {
        out.world_T_part = tracked;
        out.fit = fit;
        out.tracked = true;
      }
    }
  }
  out.camera_T_part = depth.world_T_camera.inverse() * out.world_T_part;
  return out;
}

}  // namespace vpp_perception
