// The pipeline on synthetic images drawn here: a blue face with a red border and dot.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "test_camera.h"
#include "vpp_perception/detector.h"

using namespace vpp_perception;
using vpp_perception_test::camera;
using vpp_perception_test::cube;

namespace {

// Draws a face (border, blue region, dot) at `pose` with 16x sub-pixel precision.
void drawFace(cv::Mat* img, const Eigen::Isometry3d& pose, const Intrinsics& k, double light = 1.0) {
  const auto c = cube();
  auto px = [&](double x, double y) {
    const Point2 p = k.project(pose * Eigen::Vector3d(x, y, 0));
    return cv::Point(static_cast<int>(std::lround(p.x() * 16)), static_cast<int>(std::lround(p.y() * 16)));
  };
  const double e = c.edge, b = c.border_width;
  const cv::Scalar red(230 * light, 15 * light, 15 * light), blue(20 * light, 40 * light, 230 * light);
  std::vector<cv::Point> outer = {px(0, 0), px(e, 0), px(e, e), px(0, e)};
  std::vector<cv::Point> inner = {px(b, b), px(e - b, b), px(e - b, e - b), px(b, e - b)};
  cv::fillConvexPoly(*img, outer, red, cv::LINE_AA, 4);
  cv::fillConvexPoly(*img, inner, blue, cv::LINE_AA, 4);
  std::vector<cv::Point> dot;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    dot.push_back(px(c.dot_inset + c.dot_radius * std::cos(a), c.dot_inset + c.dot_radius * std::sin(a)));
  }
  cv::fillConvexPoly(*img, dot, red, cv::LINE_AA, 4);
}

cv::Mat background() { return cv::Mat(1024, 1024, CV_8UC3, cv::Scalar(210, 170, 120)); }

Eigen::Isometry3d pose(double x, double y, double z, double yaw, double tilt = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() =
      (Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  return t;
}

}  // namespace

// OpenCV's polygon fill covers both end pixels, so a drawn face is about one pixel larger
// than its polygon: accuracy is tested on MuJoCo's renderer (vpp_eval test_perception_rendered.cpp); here
// only that each corner method finds the face and a pose close to it.
TEST(Detector, FindsTheFaceAndItsPoseOnADrawnImage) {
  const Intrinsics k = camera();
  for (double tilt : {0.0, 0.4}) {
    cv::Mat img = background();
    const Eigen::Isometry3d truth = pose(0.02, -0.03, 0.3, 0.7, tilt);
    drawFace(&img, truth, k);
    for (CornerOptions::Method cm : {CornerOptions::Method::kSubpixelEdges, CornerOptions::Method::kHarris}) {
      DetectorOptions o;
      o.corners.method = cm;
      const Detections d = detectCubes(img, k, cube(), o);
      ASSERT_EQ(d.valid(), 1) << "tilt " << tilt;
      const FaceDetection& f = d.faces[d.chosen];
      const auto model = vpp_world::blueCornersInFaceFrame(cube());
      double corner_err = 0;
      for (int i = 0; i < 4; ++i)
        corner_err = std::max(corner_err, (f.corners[i] - k.project(truth * model[i])).norm());
      EXPECT_LT(corner_err, 2.0) << "tilt " << tilt;
      EXPECT_LT((f.camera_T_face.translation() - truth.translation()).norm(), 0.006) << "tilt " << tilt;
    }
  }
}

TEST(Detector, GivesAClearStatusAndNoPoseForBadViews) {
  const Intrinsics k = camera();
  DetectorOptions o;
  // Nothing in view.
  EXPECT_EQ(detectCubes(background(), k, cube(), o).faces.size(), 0u);
  // Black image (camera covered): said to be dark, not empty.
  const Detections black = detectCubes(cv::Mat::zeros(1024, 1024, CV_8UC3), k, cube(), o);
  EXPECT_EQ(black.valid(), 0);
  EXPECT_TRUE(black.dark);
  EXPECT_FALSE(detectCubes(background(), k, cube(), o).dark);
  // Cut by the image border.
  cv::Mat cut = background();
  drawFace(&cut, pose(0.17, 0.0, 0.3, 0.3), k);
  const Detections dc = detectCubes(cut, k, cube(), o);
  ASSERT_EQ(dc.faces.size(), 1u);
  EXPECT_EQ(dc.faces[0].status, FaceStatus::kCutByBorder);
  EXPECT_EQ(dc.chosen, -1);
  // Nearly edge-on.
  cv::Mat edge = background();
  drawFace(&edge, pose(0.0, 0.0, 0.3, 0.0, 1.45), k);
  const Detections de = detectCubes(edge, k, cube(), o);
  EXPECT_EQ(de.valid(), 0);
  // Two faces side by side (touching cubes): both found, each on its own.
  cv::Mat two = background();
  drawFace(&two, pose(-0.05, 0.0, 0.3, 0.0), k);
  drawFace(&two, pose(0.0, 0.0, 0.3, 0.0), k);
  EXPECT_EQ(detectCubes(two, k, cube(), o).valid(), 2);
  // Wrong encoding or size: refused loudly.
  EXPECT_THROW(detectCubes(cv::Mat::zeros(1024, 1024, CV_8UC1), k, cube(), o), std::invalid_argument);
  EXPECT_THROW(detectCubes(cv::Mat::zeros(480, 640, CV_8UC3), k, cube(), o), std::invalid_argument);
  EXPECT_THROW(detectCubes(cv::Mat(), k, cube(), o), std::invalid_argument);
}

TEST(Detector, ChromaticitySurvivesDimLightWhereTheSeedThresholdDoesNot) {
  const Intrinsics k = camera();
  cv::Mat dim = background() * 0.4;
  drawFace(&dim, pose(0.0, 0.0, 0.3, 0.5), k, 0.4);
  DetectorOptions chroma;
  EXPECT_FALSE(darkFrame(dim)) << "dim is not dark";
  EXPECT_EQ(detectCubes(dim, k, cube(), chroma).valid(), 1);
  DetectorOptions seed;
  seed.segmentation.method = SegmentationOptions::Method::kBlueChannel;
  EXPECT_EQ(detectCubes(dim, k, cube(), seed).valid(), 0) << "B / 255 > 0.7 fails at 40% light";
}
