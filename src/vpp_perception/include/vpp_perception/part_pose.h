// A part's pose from one still view: its depth hypothesis refined by ViSP's model-based
// tracker, scored against the depth, the better kept. ROS-free.
#pragma once

#include <cmath>
#include <string>

#include "vpp_perception/depth_objects.h"
#include "vpp_perception/part_tracker.h"

namespace vpp_perception {

// How well a pose explains a cluster's points: their mean distance to the part's surface (m),
// the fraction of them within 3 mm of it (the pose's confidence, 0..1) and the mean's standard
// error (m).
struct DepthFit {
  double mean_distance = 0;
  double inlier_fraction = 0;
  double standard_error = 0;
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
  bool rested = false;              // ... with its lean off the resting face dropped (restOnPlane)
  double projection_error_deg = 0;  // ViSP's, of the pose kept
  PartTrackResult track;            // the tracker's run from the hypothesis kept
};

// The object's pose: its best few distinct hypotheses (up to kRefinedHypotheses), each as it
// is, refined by `tracker` (built for that part) on `grey` and `depth`, and that refined pose
// rested on its face on `plane` (a part at rest lies on a face; the tracker can lean it a few
// degrees at no cost to any score, a tee rolled about its pipe), and of those:
// - kBestFit (the default): a rested one whose score (mean distance, with see-through) is within
//   the best's standard error of the best, the best of those; else the one the cluster's points
//   fit best;
// - kEdgesAmongFits: of those whose fit is within 0.05 mm of the best, the one whose edges
//   best match the image (least ViSP projection error).
// bench_part_pose measures both: neither keeps every angle error under 1 deg (results.md).
constexpr int kRefinedHypotheses = 3;
constexpr double kMaxRestTilt = 15 * M_PI / 180;  // a refined pose leaning more is not rested
enum class PoseSelection { kBestFit, kEdgesAmongFits };

PartPose refinePartPose(const DepthObject& object, const SupportPlane& plane,
                        const vpp_world::PartCatalogue& parts, PartTracker* tracker, const cv::Mat& grey,
                        const DepthView& depth, PoseSelection selection = PoseSelection::kBestFit);

}  // namespace vpp_perception
