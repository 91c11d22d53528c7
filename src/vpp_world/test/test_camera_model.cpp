#include <gtest/gtest.h>

#include <cmath>

#include "vpp_world/camera_model.h"

using namespace vpp_world;

TEST(CameraModel, SeedCameraHasTheIdealFocalLength) {
  const CameraSpec spec = loadCameraSpec(VPP_CONFIG_DIR "/camera.yaml");
  const PinholeIntrinsics k = intrinsicsFromFovy(spec.fovy_deg, spec.width, spec.height);
  EXPECT_NEAR(k.fy, 512.0 / std::tan(M_PI / 6), 1e-9);  // 886.81 px, report 3.1.3
  EXPECT_NEAR(k.fx, k.fy, 1e-12);
  EXPECT_NEAR(k.cx, 511.5, 1e-12);
  EXPECT_NEAR(k.cy, 511.5, 1e-12);
}

TEST(CameraModel, ProjectionFollowsTheOpticalFrame) {
  const PinholeIntrinsics k = intrinsicsFromFovy(60, 1024, 1024);
  const Eigen::Vector2d c = project(k, {0, 0, 1});
  EXPECT_NEAR(c.x(), 511.5, 1e-12);
  // x right, y down: a point right of and below the axis lands right of and below centre.
  const Eigen::Vector2d p = project(k, {0.1, 0.05, 1});
  EXPECT_NEAR(p.x(), 511.5 + 0.1 * k.fx, 1e-9);
  EXPECT_NEAR(p.y(), 511.5 + 0.05 * k.fy, 1e-9);
  // The top edge of the image (v = -0.5) is at half the vertical field of view.
  const Eigen::Vector2d top = project(k, {0, -std::tan(M_PI / 6), 1});
  EXPECT_NEAR(top.y(), -0.5, 1e-9);
}
