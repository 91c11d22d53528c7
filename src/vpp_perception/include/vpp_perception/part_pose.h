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
  int hypothesis = -1;  // which of the object's it was refined from
  Eigen::Isometry3d world_T_part = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_T_part = Eigen::Isometry3d::Identity();
  DepthFit fit;
  bool tracked = false;             // the tracker's pose was kept (else the depth hypothesis)
  double projection_error_deg = 0;  // ViSP's, of the pose kept
  PartTrackResult track;            // the tracker's run from the hypothesis kept
};

// The object's pose: its best few distinct hypotheses (up to kRefinedHypotheses), each as it
// is and refined by `tracker` (built for that part) on `grey` and `depth`; of those whose fit
// to the cluster's points is within 0.05 mm of the best fit, the one whose edges best match
// the image (least projection error) is kept. Depth alone cannot tell a standing prism's turn
// (its top is flat) where its edges can; edges alone slide along a cylinder where depth cannot.
constexpr int kRefinedHypotheses = 3;
PartPose refinePartPose(const DepthObject& object, const vpp_world::PartCatalogue& parts,
                        PartTracker* tracker, const cv::Mat& grey, const DepthView& depth);

}  // namespace vpp_perception
