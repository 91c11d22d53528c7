// perception/debug_image's picture: every candidate's outline, M1..M4 on the faces with a
// pose, the status of the others; labels never print over each other.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vpp_perception/detector.h"

namespace vpp_perception {

// The labels' boxes, each moved down (by its own height) from where it was wanted until it
// overlaps none placed before it; boxes in the order given.
std::vector<cv::Rect> placeLabels(const std::vector<cv::Rect>& wanted);

// A copy of `rgb` (CV_8UC3) with the detections drawn; candidates with corners that are
// not finite or far outside the image are skipped.
cv::Mat drawDetections(const cv::Mat& rgb, const Detections& d);

}  // namespace vpp_perception
