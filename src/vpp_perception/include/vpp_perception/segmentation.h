// Blue-face segmentation (report 2.2): a blue mask, its connected regions, and the red
// dot's hole centroid p_f.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "vpp_perception/types.h"

namespace vpp_perception {

struct SegmentationOptions {
  enum class Method {
    kBlueChannel,   // the report's: B / 255 > blue_threshold (fails under dim light)
    kChromaticity,  // default: b / (r + g + b) > chroma_threshold and B > min_blue
  };
  Method method = Method::kChromaticity;
  double blue_threshold = 0.7;    // kBlueChannel
  double chroma_threshold = 0.5;  // kChromaticity
  int min_blue = 20;              // kChromaticity: darker pixels are too noisy to judge
  double min_area_px = 400;       // smaller regions are ignored
};

struct FaceRegion {
  std::vector<cv::Point> contour;
  double area = 0;  // px, filled
  cv::Rect bbox;
  bool has_dot = false;
  Point2 dot{0, 0};  // centroid of the largest hole: p_f
  double dot_area = 0;
  bool touches_border = false;
};

// The threshold on blueness for the chosen method.
double bluenessThreshold(const SegmentationOptions& o);

// Blueness in 0..1 of one pixel (r, g, b bytes) by the chosen method: the continuous
// score the sub-pixel corner finder reads across edges.
inline float bluenessOf(const uint8_t* p, const SegmentationOptions& o) {
  if (o.method == SegmentationOptions::Method::kBlueChannel) return p[2] / 255.0f;
  if (p[2] < o.min_blue) return 0;
  return p[2] / static_cast<float>(p[0] + p[1] + p[2]);
}

// Bilinear interpolation of `value(pixel pointer)` over an 8-bit image of `channels`
// channels at a sub-pixel position (pixel centres at integers); -1 outside the image.
template <class PixelValue>
float bilinearAt(const cv::Mat& image, int channels, double u, double v, PixelValue value) {
  const int x = static_cast<int>(std::floor(u)), y = static_cast<int>(std::floor(v));
  if (x < 0 || y < 0 || x + 1 >= image.cols || y + 1 >= image.rows) return -1;
  const float a = static_cast<float>(u - x), b = static_cast<float>(v - y);
  const uint8_t* r0 = image.ptr<uint8_t>(y) + channels * x;
  const uint8_t* r1 = image.ptr<uint8_t>(y + 1) + channels * x;
  return (1 - a) * (1 - b) * value(r0) + a * (1 - b) * value(r0 + channels) + (1 - a) * b * value(r1) +
         a * b * value(r1 + channels);
}

// Bilinear blueness at a sub-pixel position; -1 outside the image.
float bluenessAt(const cv::Mat& rgb, double u, double v, const SegmentationOptions& o);

// Pixels above the threshold (CV_8U, 255 = blue), in one pass over the image.
cv::Mat blueMask(const cv::Mat& rgb, const SegmentationOptions& o);

// Mean byte value (of 255) below which a frame shows nothing: a covered lens or no light
// (a lit scene's frames average well over 40, dimmed to 40 % included).
constexpr double kDarkFrameMean = 8;

// Whether an 8-bit RGB frame's mean byte value, over a grid of every 8th pixel, is below
// `max_mean`.
bool darkFrame(const cv::Mat& rgb, double max_mean = kDarkFrameMean);

// The blue regions of an 8-bit RGB image, largest first.
std::vector<FaceRegion> segmentBlueFaces(const cv::Mat& rgb, const SegmentationOptions& o);

}  // namespace vpp_perception
