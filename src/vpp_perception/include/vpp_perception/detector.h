// The perception pipeline, ROS-free: blue faces -> corners -> M1..M4 from the dot -> pose
// of each face in the camera optical frame, with a status for every candidate.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vpp_perception/corners.h"
#include "vpp_perception/ordering.h"
#include "vpp_perception/pose.h"
#include "vpp_perception/segmentation.h"
#include "vpp_world/cube_model.h"

namespace vpp_perception {

struct DetectorOptions {
  SegmentationOptions segmentation;
  CornerOptions corners;
  OrderingOptions ordering;
  PoseMethod pose_method = PoseMethod::kVisp;
  double max_reprojection_px = 2.0;  // a pose fitting worse is refused (kPoseFailed)
};

struct FaceDetection {
  FaceStatus status = FaceStatus::kOk;
  Quad corners{};  // M1..M4 when ordered, else as found
  Point2 dot{0, 0};
  double area_px = 0;
  Eigen::Isometry3d camera_T_face = Eigen::Isometry3d::Identity();  // report 1.2 object frame
  Eigen::Isometry3d camera_T_cube = Eigen::Isometry3d::Identity();  // cube centre, face axes
  double reprojection_rms_px = 0;
};

struct Detections {
  std::vector<FaceDetection> faces;  // every candidate, largest first
  int chosen = -1;                   // the face to grasp (largest valid), -1 if none
  bool dark = false;                 // darkFrame: nothing was looked for
  int valid() const;
};

// Corners found in a distorted image, moved to where an ideal camera with the same K
// would have seen them (the pose methods assume an ideal pinhole).
Quad undistortQuad(const Quad& q, const Intrinsics& k);

// `rgb` must be CV_8UC3 with the size in `k`; throws std::invalid_argument otherwise.
Detections detectCubes(const cv::Mat& rgb, const Intrinsics& k, const vpp_world::CubeSpec& cube,
                       const DetectorOptions& o);

}  // namespace vpp_perception
