// A part's pose from one still view: its depth hypothesis refined by ViSP's model-based
// tracker, scored against the depth, the better kept. ROS-free.
#pragma once

#include <string>

#include "vpp_perception/depth_objects.h"
#include "vpp_perception/part_tracker.h"

namespace vpp_perception {

// How well a pose explains a cluster's points: their mean distance to the part's surface (m)
// and the fraction of them within 3 mm of it (the pose's confidence, 0..1).
struct DepthFit {
  double mean_distance = 0;
  double inlier_fraction = 0;
};
DepthFit depthFit(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                  const std::vector<Eigen::Vector3d>& points);

struct PartPose {
  int part = -1;
  Eigen::Isometry3d world_T_part = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_T_part = Eigen::Isometry3d::Identity();
  DepthFit fit;
  bool tracked = false;  // the tracker's pose was kept (else the depth hypothesis)
  PartTrackResult track;
};

// The object's best hypothesis, refined by `tracker` (built for that part) on `grey` and
// `depth`; the tracker's pose is kept when it fits the cluster's points at least as well.
PartPose refinePartPose(const DepthObject& object, const vpp_world::PartCatalogue& parts,
                        PartTracker* tracker, const cv::Mat& grey, const DepthView& depth);

}  // namespace vpp_perception
