#include "vpp_perception/segmentation.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace vpp_perception {

cv::Mat blueness(const cv::Mat& rgb, const SegmentationOptions& o) {
  CV_Assert(rgb.type() == CV_8UC3);
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3, 1.0 / 255.0);
  std::vector<cv::Mat> ch;
  cv::split(f, ch);
  cv::Mat score;
  if (o.method == SegmentationOptions::Method::kBlueChannel) {
    score = ch[2];
  } else {
    cv::Mat sum = ch[0] + ch[1] + ch[2] + 1e-6;
    cv::divide(ch[2], sum, score);
    // Pixels too dark to have a reliable colour score zero.
    score.setTo(0, ch[2] < o.min_blue / 255.0);
  }
  return score;
}

std::vector<FaceRegion> segmentBlueFaces(const cv::Mat& rgb, const SegmentationOptions& o) {
  const cv::Mat score = blueness(rgb, o);
  const double threshold =
      o.method == SegmentationOptions::Method::kBlueChannel ? o.blue_threshold : o.chroma_threshold;
  const cv::Mat mask = score > threshold;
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
    r.filled = cv::Mat::zeros(rgb.size(), CV_8U);
    cv::drawContours(r.filled, contours, static_cast<int>(i), 255, cv::FILLED);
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
