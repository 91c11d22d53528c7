// Camera calibration from views of a checkerboard (replacing the seed's MATLAB step,
// seed 3.1.3): OpenCV's corner finder and calibrateCamera.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vpp_perception/types.h"

namespace vpp_perception {

struct Checkerboard {
  int inner_cols = 8;    // inner corners along the board's x
  int inner_rows = 6;    // and y
  double square = 0.02;  // m
};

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
