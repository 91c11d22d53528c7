// A part refined and tracked by ViSP's model-based tracker (vpMbGenericTracker) on its .cao
// model (config/parts/<name>.cao): moving edges, optionally KLT points and the registered
// depth's dense points, from an initial pose (the depth hypothesis); ROS-free, ViSP kept out of
// this header. It works on a window of the frame about the part: the box of the model's
// projection at the pose it starts from, with a margin of twice the edges' search range and 20 px.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "vpp_perception/depth_objects.h"
#include "vpp_world/camera_model.h"

namespace vpp_perception {

enum class PartFeatures { kEdges, kEdgesKlt, kEdgesDepth, kEdgesKltDepth };
const char* featuresName(PartFeatures f);  // "edges", "edges+klt", "edges+depth", "edges+klt+depth"

struct PartTrackerOptions {
  PartFeatures features = PartFeatures::kEdgesDepth;
  int passes = 3;       // tracker iterations on one frame when refining a still view
  int edge_range = 10;  // px: how far the moving edges search along their normals
  int edge_step = 3;    // px between moving-edge sites
  int depth_step = 3;   // px between the dense depth points used
  // ViSP's scan-line hidden-face test rasterises the model several times a pass: 4 to 30
  // times the pass's cost without it (bench_part_pose). Without it a face is seen when it
  // turns to the camera; what one limb of a part hides of another, the M-estimator's weights
  // and the depth fit that picks the pose kept answer for. ViSP 3.5's KLT needs it: without,
  // it finds too few points on a plain part ("Not enough key points to track").
  enum class Visibility { kAuto, kScanLine, kFacing };
  Visibility visibility = Visibility::kAuto;  // auto: the scan line with KLT only
};

struct PartTrackResult {
  bool ok = false;
  std::string why;  // when not ok
  Eigen::Isometry3d camera_T_part = Eigen::Isometry3d::Identity();
  double projection_error_deg = 0;  // ViSP's: the mean angle between model edges and image gradients
  int edge_features = 0, klt_features = 0, depth_features = 0;
};

class PartTracker {
 public:
  PartTracker(const std::string& cao_path, const vpp_world::PinholeIntrinsics& k,
              const PartTrackerOptions& options);
  ~PartTracker();
  PartTracker(const PartTracker&) = delete;
  PartTracker& operator=(const PartTracker&) = delete;

  // A still view: the pose refined from `camera_T_part` on this frame (`depth` registered to
  // `grey`, may be null when the features use none; both of the camera's size).
  PartTrackResult refine(const cv::Mat& grey, const DepthView* depth, const Eigen::Isometry3d& camera_T_part);
  // The next frame of a sequence, from the last pose, in the window of the last refine.
  PartTrackResult track(const cv::Mat& grey, const DepthView* depth);
  // ViSP's projection error of the model at `camera_T_part` on `grey` (deg; NaN when no edge
  // of it is in view), without tracking.
  double projectionError(const cv::Mat& grey, const Eigen::Isometry3d& camera_T_part);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vpp_perception
