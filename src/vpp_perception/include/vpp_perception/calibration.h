// Camera calibration from views of a checkerboard (replacing the report's MATLAB step,
// report 3.1.3): OpenCV's corner finder and calibrateCamera.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vpp_perception/types.h"
#include "vpp_world/checkerboard.h"

namespace vpp_perception {

using Checkerboard = vpp_world::Checkerboard;

struct CalibrationResult {
  bool ok = false;
  std::string message;
  Intrinsics intrinsics;  // fx, fy, cx, cy and k1, k2, p1, p2, k3
  double rms_px = 0;      // reprojection RMS over all corners
  int views_used = 0;
};

// Finds the board in each RGB view (views where it is not found are skipped) and
// calibrates; estimates distortion unless `fix_distortion`.
CalibrationResult calibrateFromViews(const std::vector<cv::Mat>& views, const Checkerboard& board,
                                     bool fix_distortion);

}  // namespace vpp_perception
