#include "vpp_perception/segmentation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vpp_perception {

double bluenessThreshold(const SegmentationOptions& o) {
  return o.method == SegmentationOptions::Method::kBlueChannel ? o.blue_threshold : o.chroma_threshold;
}

float bluenessAt(const cv::Mat& rgb, double u, double v, const SegmentationOptions& o) {
  return bilinearAt(rgb, 3, u, v, [&](const uint8_t* p) { return bluenessOf(p, o); });
}

cv::Mat blueMask(const cv::Mat& rgb, const SegmentationOptions& o) {
  CV_Assert(rgb.type() == CV_8UC3);
  cv::Mat mask(rgb.size(), CV_8U);
  const bool seed = o.method == SegmentationOptions::Method::kBlueChannel;
  const int blue_min = static_cast<int>(std::ceil(o.blue_threshold * 255));
  // b / (r + g + b) > t  <=>  b (1 - t) > t (r + g), in integers scaled by 1024.
  const int t = static_cast<int>(std::lround(o.chroma_threshold * 1024));
  for (int v = 0; v < rgb.rows; ++v) {
    const uint8_t* p = rgb.ptr<uint8_t>(v);
    uint8_t* m = mask.ptr<uint8_t>(v);
    for (int u = 0; u < rgb.cols; ++u, p += 3) {
      const int r = p[0], g = p[1], b = p[2];
      const bool blue = seed ? b > blue_min : (b >= o.min_blue && b * (1024 - t) > t * (r + g));
      m[u] = blue ? 255 : 0;
    }
  }
  return mask;
}

bool darkFrame(const cv::Mat& rgb, double max_mean) {
  constexpr int kStride = 8;
  double sum = 0;
  long count = 0;
  for (int y = kStride / 2; y < rgb.rows; y += kStride) {
    const uint8_t* row = rgb.ptr<uint8_t>(y);
    for (int x = kStride / 2; x < rgb.cols; x += kStride, ++count)
      sum += row[3 * x] + row[3 * x + 1] + row[3 * x + 2];
  }
  return count > 0 && sum / (3.0 * count) < max_mean;
}

std::vector<FaceRegion> segmentBlueFaces(const cv::Mat& rgb, const SegmentationOptions& o) {
  const cv::Mat mask = blueMask(rgb, o);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  std::vector<FaceRegion> out;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // a hole, not an outer boundary
    const double area = cv::contourArea(contours[i]);
    if (area < o.min_area_px) continue;
    FaceRegion r;
    r.contour = contours[i];
    r.area = area;
    r.bbox = cv::boundingRect(contours[i]);
    r.touches_border = r.bbox.x <= 1 || r.bbox.y <= 1 || r.bbox.x + r.bbox.width >= rgb.cols - 1 ||
                       r.bbox.y + r.bbox.height >= rgb.rows - 1;
    // The dot: the largest hole of this region.
    for (int h = hierarchy[i][2]; h >= 0; h = hierarchy[h][0]) {
      const cv::Moments m = cv::moments(contours[h]);
      const double hole_area = std::abs(m.m00);
      if (hole_area > r.dot_area && hole_area > 3) {
        r.dot_area = hole_area;
        r.dot = Point2(m.m10 / m.m00, m.m01 / m.m00);
        r.has_dot = true;
      }
    }
    out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), [](const FaceRegion& a, const FaceRegion& b) { return a.area > b.area; });
  return out;
}

}  // namespace vpp_perception
