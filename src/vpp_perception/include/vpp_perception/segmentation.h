// Blue-face segmentation (seed 2.2): a blue mask, its connected regions with the red
// dot's hole filled, and the hole's centroid p_f.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "vpp_perception/types.h"

namespace vpp_perception {

struct SegmentationOptions {
  enum class Method {
    kBlueChannel,   // the seed's: B / 255 > blue_threshold (fails under dim light)
    kChromaticity,  // default: b / (r + g + b) > chroma_threshold and B > min_blue
  };
  Method method = Method::kChromaticity;
  double blue_threshold = 0.7;    // kBlueChannel
  double chroma_threshold = 0.5;  // kChromaticity
  int min_blue = 20;              // kChromaticity: darker pixels are too noisy to judge
  double min_area_px = 400;       // smaller regions are ignored
};

struct FaceRegion {
  cv::Mat filled;  // CV_8U mask of the region with its holes filled (full image size)
  std::vector<cv::Point> contour;
  double area = 0;  // px, filled
  cv::Rect bbox;
  bool has_dot = false;
  Point2 dot{0, 0};  // centroid of the largest hole: p_f
  double dot_area = 0;
  bool touches_border = false;
};

// Per-pixel blueness in 0..1 (CV_32F) by the chosen method: the continuous score the
// sub-pixel corner finder reads across edges.
cv::Mat blueness(const cv::Mat& rgb, const SegmentationOptions& o);

// The blue regions of an 8-bit RGB image, largest first.
std::vector<FaceRegion> segmentBlueFaces(const cv::Mat& rgb, const SegmentationOptions& o);

}  // namespace vpp_perception
