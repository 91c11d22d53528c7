// The system tests' independent check of a rendered cube: the centroid of the largest blue
// region of an RGB frame with its holes (the dot) filled, as the report's section 2.2 finds it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace vpp_test {

inline bool blueFaceCentroid(const cv::Mat& rgb, Eigen::Vector2d* centroid) {
  std::vector<cv::Mat> ch;
  cv::split(rgb, ch);
  cv::Mat red_or_green, diff;
  cv::max(ch[0], ch[1], red_or_green);
  cv::subtract(ch[2], red_or_green, diff, cv::noArray(), CV_16S);
  const cv::Mat mask = (ch[2] > 100) & (diff > 60);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return false;
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i) {
    if (cv::contourArea(contours[i]) > cv::contourArea(contours[best])) best = i;
  }
  cv::Mat filled = cv::Mat::zeros(mask.size(), CV_8U);
  cv::drawContours(filled, contours, static_cast<int>(best), 255, cv::FILLED);
  const cv::Moments mo = cv::moments(filled, true);
  if (mo.m00 < 100) return false;
  *centroid = Eigen::Vector2d(mo.m10 / mo.m00, mo.m01 / mo.m00);
  return true;
}

}  // namespace vpp_test
