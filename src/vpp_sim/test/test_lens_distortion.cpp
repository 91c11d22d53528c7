// The lens put into frames against OpenCV's own distortion model (projectPoints, undistort).
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "vpp_sim/lens_distortion.h"

namespace {

using vpp_sim::LensDistortion;
using vpp_sim::RgbImage;

vpp_world::PinholeIntrinsics camera(double f, int w, int h) {
  vpp_world::PinholeIntrinsics k;
  k.fx = k.fy = f, k.cx = (w - 1) / 2.0, k.cy = (h - 1) / 2.0, k.width = w, k.height = h;
  return k;
}

const std::array<double, 5> kBarrel = {-0.15, 0.04, 0.0008, -0.0005, 0.0};

TEST(LensDistortion, EachPixelSamplesTheRayOpenCvProjectsThere) {
  const auto render = camera(300, 320, 240);
  auto lens = render;
  lens.fx = 310, lens.cx = 162;  // a calibration need not equal the render's camera
  const LensDistortion d(render, lens, kBarrel);
  const cv::Matx33d k(lens.fx, 0, lens.cx, 0, lens.fy, lens.cy, 0, 0, 1);
  for (int v = 10; v < 240; v += 37) {
    for (int u = 5; u < 320; u += 41) {
      const auto src = d.source(u, v);
      // The ray the render shows at that source pixel, projected through the lens.
      const std::vector<cv::Point3d> ray = {
          {(src[0] - render.cx) / render.fx, (src[1] - render.cy) / render.fy, 1.0}};
      std::vector<cv::Point2d> px;
      cv::projectPoints(ray, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k,
                        std::vector<double>(kBarrel.begin(), kBarrel.end()), px);
      EXPECT_NEAR(px[0].x, u, 1e-3) << u << "," << v;
      EXPECT_NEAR(px[0].y, v, 1e-3) << u << "," << v;
    }
  }
}

TEST(LensDistortion, OpenCvsUndistortRecoversTheRender) {
  const auto k = camera(300, 320, 240);
  RgbImage ideal;
  ideal.width = 320, ideal.height = 240;
  ideal.data.assign(3 * 320 * 240, 0);
  cv::Mat img(240, 320, CV_8UC3, ideal.data.data());
  for (int y = 0; y < 240; y += 20) cv::rectangle(img, cv::Rect(0, y, 320, 10), cv::Scalar(255, 128, 40), -1);
  cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);  // edges the interpolation can follow
  const LensDistortion d(k, k, kBarrel);
  RgbImage distorted;
  d.apply(ideal, &distorted);
  const cv::Mat dist_img(240, 320, CV_8UC3, distorted.data.data());
  EXPECT_GT(cv::norm(dist_img, img, cv::NORM_L1) / img.total(), 10.0) << "the lens changed nothing";
  const cv::Matx33d km(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Mat back;
  cv::undistort(dist_img, back, km, std::vector<double>(kBarrel.begin(), kBarrel.end()), km);
  const cv::Rect inner(20, 20, 280, 200);
  cv::Mat diff;
  cv::absdiff(back(inner), img(inner), diff);
  EXPECT_LT(cv::mean(diff)[0], 3.0);
}

TEST(LensDistortion, RefusesAnotherSize) {
  const auto k = camera(300, 320, 240);
  EXPECT_THROW(LensDistortion(k, camera(300, 640, 480), kBarrel), std::invalid_argument);
  auto zero = k;
  zero.fx = 0;
  EXPECT_THROW(LensDistortion(k, zero, kBarrel), std::invalid_argument);
  const LensDistortion d(k, k, kBarrel);
  RgbImage small, out;
  small.width = 10, small.height = 10, small.data.assign(300, 0);
  EXPECT_THROW(d.apply(small, &out), std::invalid_argument);
}

}  // namespace
