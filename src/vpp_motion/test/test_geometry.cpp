#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "vpp_motion/geometry.h"

using vpp_motion::Capsule;

TEST(Geometry, PointBoxDistanceOutsideAndInside) {
  const auto box = vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)), {0.2, 0.4, 0.6});
  EXPECT_NEAR(vpp_motion::pointSolidDistance({1.3, 0, 0}, box), 0.2, 1e-12);
  EXPECT_NEAR(vpp_motion::pointSolidDistance({1.0, 0, 0}, box), -0.1, 1e-12);
  EXPECT_NEAR(vpp_motion::pointSolidDistance({1.2, 0.3, 0}, box), std::hypot(0.1, 0.1), 1e-12);
}

TEST(Geometry, PointCylinderDistance) {
  const auto cyl = vpp_motion::makeCylinder(Eigen::Isometry3d::Identity(), 0.1, 0.4);
  EXPECT_NEAR(vpp_motion::pointSolidDistance({0.3, 0, 0}, cyl), 0.2, 1e-12);
  EXPECT_NEAR(vpp_motion::pointSolidDistance({0, 0, 0.5}, cyl), 0.3, 1e-12);
  EXPECT_NEAR(vpp_motion::pointSolidDistance({0, 0, 0}, cyl), -0.1, 1e-12);
}

TEST(Geometry, CapsuleSolidMatchesDenseSampling) {
  // The golden-section minimum against brute force along the segment, rotated boxes.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.3;
    const auto box = vpp_motion::makeBox(
        pose, Eigen::Vector3d(0.2, 0.3, 0.1) + 0.1 * Eigen::Vector3d::Random().cwiseAbs());
    Capsule c{Eigen::Vector3d(u(rng), u(rng), u(rng)), Eigen::Vector3d(u(rng), u(rng), u(rng)), 0.05};
    double brute = 1e9;
    for (int i = 0; i <= 20000; ++i)
      brute = std::min(brute, vpp_motion::pointSolidDistance(c.a + (c.b - c.a) * (i / 20000.0), box));
    const double d = vpp_motion::capsuleSolidDistance(c, box);
    EXPECT_LE(d, brute - 0.05 + 1e-9);  // never more than the truth
    EXPECT_GE(d, brute - 0.05 - 1e-3 * (c.b - c.a).norm() - 1e-9);
    EXPECT_LE(vpp_motion::capsuleSolidAabbGap(c, box), std::max(brute - 0.05, 0.0) + 1e-12);
  }
}

TEST(Geometry, CapsuleCapsuleParallelCrossedAndDegenerate) {
  Capsule a{{0, 0, 0}, {1, 0, 0}, 0.1}, b{{0, 1, 0}, {1, 1, 0}, 0.2};
  EXPECT_NEAR(vpp_motion::capsuleCapsuleDistance(a, b), 0.7, 1e-12);
  Capsule c{{0.5, -1, 0.5}, {0.5, 1, 0.5}, 0.1};
  EXPECT_NEAR(vpp_motion::capsuleCapsuleDistance(a, c), 0.3, 1e-12);
  Capsule s{{2, 0, 0}, {2, 0, 0}, 0.5};
  EXPECT_NEAR(vpp_motion::capsuleCapsuleDistance(a, s), 0.4, 1e-12);
  EXPECT_LT(vpp_motion::capsuleCapsuleDistance(a, Capsule{{0.5, 0, 0.05}, {0.5, 0, 0.05}, 0.01}), 0);
}

TEST(Geometry, FloorIsTheHalfSpaceBelowZero) {
  const auto floor = vpp_motion::makeFloor();
  EXPECT_NEAR(vpp_motion::capsuleSolidDistance(Capsule{{0, 0, 0.3}, {1, 0, 0.1}, 0.05}, floor), 0.05, 1e-12);
}
