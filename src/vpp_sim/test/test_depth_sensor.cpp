// The depth sensor model on synthetic frames of planes: its noise at three ranges, its range
// limits, the stereo shadow's width and side, grazing surfaces and dark pixels.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "vpp_sim/depth_sensor.h"

namespace {

using vpp_sim::DepthImage;
using vpp_sim::DepthSensor;
using vpp_sim::RgbImage;

const vpp_world::PinholeIntrinsics kCamera = vpp_world::intrinsicsFromFovy(60, 1024, 1024);

// The depth of the plane {X : n.X = d} (camera frame) at every pixel; 0 where it is behind.
DepthImage planeDepth(const Eigen::Vector3d& n, double d) {
  DepthImage img{kCamera.width, kCamera.height, {}};
  img.metres.resize(static_cast<size_t>(img.width) * img.height);
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const Eigen::Vector3d ray((u - kCamera.cx) / kCamera.fx, (v - kCamera.cy) / kCamera.fy, 1);
      const double z = d / n.dot(ray);
      img.metres[static_cast<size_t>(v) * img.width + u] = z > 0 ? static_cast<float>(z) : 0.0f;
    }
  return img;
}

RgbImage grey(uint8_t level) {
  return RgbImage{kCamera.width, kCamera.height,
                  std::vector<uint8_t>(static_cast<size_t>(3) * kCamera.width * kCamera.height, level)};
}

TEST(DepthSensor, TheNoiseOfAFacingPlaneGrowsWithTheSquareOfItsRange) {
  const vpp_world::DepthSensorSpec spec;
  DepthSensor sensor(spec, kCamera, 7);
  for (const double z : {0.15, 0.43, 0.8}) {
    const DepthImage ideal = planeDepth(Eigen::Vector3d::UnitZ(), z);
    DepthImage noisy;
    sensor.apply(ideal, grey(128), &noisy);
    double sum = 0, sum2 = 0;
    for (const float m : noisy.metres) {
      ASSERT_GT(m, 0) << "a bright facing plane in range has no hole";
      sum += m - z;
      sum2 += (m - z) * (m - z);
    }
    const double n = noisy.metres.size(), mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    const double sigma = z * z * spec.subpixel_rms / (spec.focal_px * spec.baseline);
    EXPECT_NEAR(sd, sigma, 0.02 * sigma) << "at " << z << " m";
    EXPECT_NEAR(mean, 0, 0.01 * sigma) << "at " << z << " m";
  }
  EXPECT_NEAR(spec.sigma(0.43), 1.26e-3, 0.01e-3) << "the table from q_ob";
}

TEST(DepthSensor, NothingNearerThanMinRangeOrFartherThanMaxRangeIsRead) {
  DepthSensor sensor(vpp_world::DepthSensorSpec{}, kCamera, 7);
  for (const double z : {0.05, 1.2}) {
    DepthImage out;
    sensor.apply(planeDepth(Eigen::Vector3d::UnitZ(), z), grey(128), &out);
    for (const float m : out.metres) ASSERT_EQ(m, 0.0f) << "at " << z << " m";
    EXPECT_EQ(sensor.lastHoles().range, static_cast<int64_t>(out.metres.size()));
  }
}

TEST(DepthSensor, TheBackgroundLeftOfANearerObjectIsShadowedByTheBaselinesDisparity) {
  vpp_world::DepthSensorSpec spec;
  spec.subpixel_rms = 0;
  DepthSensor sensor(spec, kCamera, 7);
  const double far = 0.43, near = 0.30;
  DepthImage scene = planeDepth(Eigen::Vector3d::UnitZ(), far);
  for (int v = 400; v < 600; ++v)
    for (int u = 400; u < 600; ++u) scene.metres[static_cast<size_t>(v) * scene.width + u] = near;
  DepthImage out;
  sensor.apply(scene, grey(128), &out);
  const double width = kCamera.fx * spec.baseline * (1 / near - 1 / far);  // 16.1 px
  const int v = 500;
  int left = 0, right = 0;
  for (int u = 300; u < 400; ++u) left += out.at(u, v) == 0;
  for (int u = 601; u < 700; ++u) right += out.at(u, v) == 0;
  EXPECT_NEAR(left, width, 1.5) << "left of the object (its outline pixel included)";
  EXPECT_EQ(right, 0) << "right of it the right imager sees the background";
  EXPECT_EQ(out.at(500, v), static_cast<float>(near)) << "the object itself";
  EXPECT_EQ(out.at(250, v), static_cast<float>(far)) << "the background away from it";
  EXPECT_GT(sensor.lastHoles().shadow, 180 * 15);
  EXPECT_GT(sensor.lastHoles().grazing, 0) << "the outline, its normal taken across the jump";
}

TEST(DepthSensor, ASurfaceSeenBeyondTheGrazingAngleReadsNothingAndOneSeenAt60DegreesDoes) {
  vpp_world::DepthSensorSpec spec;
  DepthSensor sensor(spec, kCamera, 7);
  for (const double tilt_deg : {60.0, 82.0}) {
    // A plane through (0, 0, 0.4) whose normal is tilted from the optical axis about x.
    const double t = tilt_deg * M_PI / 180;
    const Eigen::Vector3d n(0, std::sin(t), -std::cos(t));
    DepthImage out;
    sensor.apply(planeDepth(n, n.dot(Eigen::Vector3d(0, 0, 0.4))), grey(128), &out);
    const bool read = out.at(512, 512) > 0;
    EXPECT_EQ(read, tilt_deg < spec.grazing_deg) << "tilted " << tilt_deg << " deg";
  }
}

TEST(DepthSensor, DarkPixelsReadNothingWithTheirProbability) {
  vpp_world::DepthSensorSpec spec;
  DepthSensor sensor(spec, kCamera, 7);
  DepthImage out;
  sensor.apply(planeDepth(Eigen::Vector3d::UnitZ(), 0.4), grey(5), &out);
  const double holes = static_cast<double>(sensor.lastHoles().dark) / out.metres.size();
  EXPECT_NEAR(holes, spec.dark_hole_fraction, 0.01);
  sensor.apply(planeDepth(Eigen::Vector3d::UnitZ(), 0.4), grey(40), &out);
  EXPECT_EQ(sensor.lastHoles().dark, 0) << "40 / 255 is not dark";
}

TEST(DepthSensor, FramesOfAnotherSizeAreRefused) {
  DepthSensor sensor(vpp_world::DepthSensorSpec{}, kCamera, 7);
  DepthImage small{10, 10, std::vector<float>(100, 0.4f)};
  DepthImage out;
  EXPECT_THROW(sensor.apply(small, grey(128), &out), std::invalid_argument);
}

}  // namespace
