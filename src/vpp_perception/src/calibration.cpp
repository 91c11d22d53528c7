#include "vpp_perception/calibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vpp_perception {

CalibrationResult calibrateFromViews(const std::vector<cv::Mat>& views, const Checkerboard& board,
                                     bool fix_distortion) {
  CalibrationResult r;
  if (views.empty()) {
    r.message = "no views";
    return r;
  }
  std::vector<cv::Point3f> model;
  for (int y = 0; y < board.inner_rows; ++y) {
    for (int x = 0; x < board.inner_cols; ++x) {
      model.emplace_back(static_cast<float>((x + 1) * board.square),
                         static_cast<float>((y + 1) * board.square), 0.f);
    }
  }
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  const cv::Size pattern(board.inner_cols, board.inner_rows);
  for (const cv::Mat& v : views) {
    cv::Mat grey;
    cv::cvtColor(v, grey, cv::COLOR_RGB2GRAY);
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(grey, pattern, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      continue;
    }
    cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    object.push_back(model);
    image.push_back(corners);
  }
  r.views_used = static_cast<int>(image.size());
  if (r.views_used < 3) {
    r.message = "the board was found in " + std::to_string(r.views_used) + " views; at least 3 are needed";
    return r;
  }
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  int flags = 0;
  if (fix_distortion)
    flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
  r.rms_px = cv::calibrateCamera(object, image, views[0].size(), k, d, rvecs, tvecs, flags);
  r.intrinsics.fx = k.at<double>(0, 0);
  r.intrinsics.fy = k.at<double>(1, 1);
  r.intrinsics.cx = k.at<double>(0, 2);
  r.intrinsics.cy = k.at<double>(1, 2);
  r.intrinsics.width = views[0].cols;
  r.intrinsics.height = views[0].rows;
  for (int i = 0; i < 5 && i < static_cast<int>(d.total()); ++i) r.intrinsics.distortion[i] = d.at<double>(i);
  r.ok = true;
  r.message = "ok";
  return r;
}

}  // namespace vpp_perception
