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

namespace {

vpp_motion::Solid randomBox(std::mt19937* rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(u(*rng), u(*rng), u(*rng), u(*rng)).normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(u(*rng), u(*rng), u(*rng)) * spread;
  const Eigen::Vector3d size(0.05 + 0.1 * std::abs(u(*rng)), 0.05 + 0.2 * std::abs(u(*rng)),
                             0.02 + 0.1 * std::abs(u(*rng)));
  return vpp_motion::makeBox(pose, size);
}

// The smallest distance to `s` over a grid of n x n points on each face of `box`: at least
// the true distance of disjoint shapes.
double sampledSurfaceDistance(const vpp_motion::Solid& box, const vpp_motion::Solid& s, int n) {
  double best = 1e9;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d local;
          local[axis] = side;
          local[(axis + 1) % 3] = 2.0 * i / n - 1;
          local[(axis + 2) % 3] = 2.0 * j / n - 1;
          best = std::min(best, vpp_motion::pointSolidDistance(box.pose * box.half.cwiseProduct(local), s));
        }
      }
    }
  }
  return best;
}

}  // namespace

TEST(Geometry, BoxBoxMatchesDenseSamplingOfDisjointBoxes) {
  std::mt19937 rng(5);
  int disjoint = 0;
  for (int k = 0; k < 150; ++k) {
    const auto a = randomBox(&rng, 0.25), b = randomBox(&rng, 0.25);
    const double sampled = std::min(sampledSurfaceDistance(a, b, 60), sampledSurfaceDistance(b, a, 60));
    if (sampled < 0.005) continue;  // overlapping or nearly: the next test's concern
    ++disjoint;
    const double d = vpp_motion::boxSolidDistance(a, b);
    EXPECT_LE(d, sampled + 1e-9) << k;  // never more than the truth
    // The grids' spacing (at most 5 mm here) bounds how far above the truth sampling can be.
    EXPECT_GE(d, sampled - 0.006) << k;
    EXPECT_NEAR(d, vpp_motion::boxSolidDistance(b, a), 1e-9);
  }
  EXPECT_GT(disjoint, 60);
}

TEST(Geometry, OverlappingBoxesAreNotApartEvenWithNoCornerInside) {
  // A bar through the middle of a plate: no corner of either lies inside the other.
  const auto plate = vpp_motion::makeBox(Eigen::Isometry3d::Identity(), {0.4, 0.4, 0.02});
  const auto bar = vpp_motion::makeBox(Eigen::Isometry3d::Identity(), {0.02, 0.02, 0.5});
  EXPECT_LE(vpp_motion::boxSolidDistance(bar, plate), 0.0);
  EXPECT_LE(vpp_motion::boxSolidDistance(plate, bar), 0.0);
  // A corner 1 cm deep inside.
  const auto cube = vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(0.2, 0.2, 0.035)),
                                        Eigen::Vector3d::Constant(0.05));
  EXPECT_LT(vpp_motion::boxSolidDistance(cube, plate), 0.0);
  // Face to face, 3 cm apart, and edge over a face.
  const auto above = vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.065)),
                                         Eigen::Vector3d::Constant(0.05));
  EXPECT_NEAR(vpp_motion::boxSolidDistance(above, plate), 0.03, 1e-4);
  Eigen::Isometry3d tilted(Eigen::Translation3d(0, 0, 0.01 + 0.03 + 0.025 * std::sqrt(2.0)));
  tilted.rotate(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(
      vpp_motion::boxSolidDistance(vpp_motion::makeBox(tilted, Eigen::Vector3d::Constant(0.05)), plate), 0.03,
      1e-4);
}

TEST(Geometry, BoxAgainstTheFloorAndACylinder) {
  Eigen::Isometry3d tilted(Eigen::Translation3d(0, 0, 0.1));
  tilted.rotate(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()));
  const auto box = vpp_motion::makeBox(tilted, Eigen::Vector3d::Constant(0.1));
  EXPECT_NEAR(vpp_motion::boxSolidDistance(box, vpp_motion::makeFloor()), 0.1 - 0.05 * std::sqrt(2.0), 1e-12);
  // A cylinder counts as its enclosing box: never farther than the true cylinder.
  const auto cyl = vpp_motion::makeCylinder(Eigen::Isometry3d(Eigen::Translation3d(0.3, 0, 0.1)), 0.05, 0.2);
  const double d = vpp_motion::boxSolidDistance(
      vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1)), Eigen::Vector3d::Constant(0.1)),
      cyl);
  EXPECT_LE(d, 0.3 - 0.05 - 0.05);
  EXPECT_NEAR(d, 0.3 - 0.05 - 0.05, 5e-4);  // the segment search's tolerance: 1e-3 of a 0.2 m edge
}
