// carriesTag: a cluster with a decoded tag on it is a tagged object (PartDetector::detect
// reports it unknown); a tag beside it, or above it, is not on it. findDepthObjects' support
// plane on a synthetic depth view.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "vpp_perception/part_detector.h"

namespace {

using vpp_perception::DepthCluster;

DepthCluster cluster(double x, double y, double yaw) {
  DepthCluster c;
  c.centre = {x, y};
  c.length = 0.060, c.width = 0.040, c.height = 0.030;
  c.yaw = yaw;
  return c;
}

vpp_perception::SupportPlane table() {
  vpp_perception::SupportPlane p;
  p.offset = 0.15;  // the table's top at z 0.15
  return p;
}

TEST(PartDetector, AClusterWithATagOnItsSideCarriesIt) {
  // On the long side (20 mm across from the centre), 1 mm out, halfway up.
  const Eigen::Vector2d across(-std::sin(0.5), std::cos(0.5));
  const Eigen::Vector2d at = Eigen::Vector2d(0.50, 0.00) + 0.021 * across;
  EXPECT_TRUE(vpp_perception::carriesTag(cluster(0.50, 0.00, 0.5), table(),
                                         {Eigen::Vector3d(at.x(), at.y(), 0.165)}));
  // On its top, among tags elsewhere.
  EXPECT_TRUE(
      vpp_perception::carriesTag(cluster(0.60, 0.10, 0.0), table(),
                                 {Eigen::Vector3d(0.3, 0.3, 0.17), Eigen::Vector3d(0.61, 0.11, 0.18)}));
}

TEST(PartDetector, ATagBesideOrAboveAClusterIsNotOnIt) {
  EXPECT_FALSE(vpp_perception::carriesTag(cluster(0.50, 0.00, 0.0), table(), {{0.50, 0.04, 0.165}}))
      << "40 mm beside it, across";
  EXPECT_FALSE(vpp_perception::carriesTag(cluster(0.60, 0.10, 0.0), table(), {{0.60, 0.10, 0.19}}))
      << "40 mm above its top";
  EXPECT_FALSE(vpp_perception::carriesTag(cluster(0.60, 0.10, 0.0), table(), {})) << "no tag";
}

// A camera looking straight down 20 cm above a table's top (z 0.15, its edge at x 0.35) just
// past its edge: more than half the view is the floor (z 0) beyond it; a 40 x 60 x 30 mm box
// stands on the table. The table is the support plane, the box an object on it.
TEST(DepthObjects, NearTheTablesEdgeTheTableIsTheSupportPlaneNotTheLargerFloor) {
  constexpr int kSize = 200;
  constexpr double kTable = 0.15, kEdge = 0.35, kBoxTop = kTable + 0.03;
  const Eigen::Vector2d box(0.40, -0.13);
  vpp_perception::DepthView view;
  view.width = view.height = kSize;
  view.k = {200, 200, 100, 100, kSize, kSize};
  view.world_T_camera.translation() = Eigen::Vector3d(0.345, -0.13, kTable + 0.20);
  view.world_T_camera.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // optical z down, v toward -x
  std::vector<float> metres(kSize * kSize);
  int floor_pixels = 0;
  for (int v = 0; v < kSize; ++v)
    for (int u = 0; u < kSize; ++u) {
      const Eigen::Vector3d ray =
          view.world_T_camera.linear() * Eigen::Vector3d((u - 100) / 200.0, (v - 100) / 200.0, 1);
      const Eigen::Vector3d c = view.world_T_camera.translation();
      auto at = [&](double z) { return c + ray * ((c.z() - z) / -ray.z()); };
      double z = 0;
      const Eigen::Vector3d top = at(kBoxTop), table = at(kTable);
      if (std::abs(top.x() - box.x()) <= 0.02 && std::abs(top.y() - box.y()) <= 0.03)
        z = kBoxTop;
      else if (table.x() >= kEdge)
        z = kTable;
      else
        ++floor_pixels;
      metres[static_cast<size_t>(v) * kSize + u] = static_cast<float>(c.z() - z);  // depth along optical z
    }
  ASSERT_GT(floor_pixels, kSize * kSize / 2) << "the floor holds most of the view";
  view.metres = metres.data();
  const vpp_perception::DepthScene scene = vpp_perception::findDepthObjects(view, {}, {}, 3);
  ASSERT_TRUE(scene.plane_found);
  EXPECT_NEAR(scene.plane.offset / scene.plane.normal.z(), kTable, 0.002) << "the table's top";
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_LT((scene.objects[0].cluster.centre - box).norm(), 0.003);
  EXPECT_NEAR(scene.objects[0].cluster.height, 0.03, 0.003);
}

// A part lying on its +x side, leaning 4 deg off it about a horizontal axis and 2 mm high (as
// the tracker may leave it): rested, it lies on that side again, its turn on the table and its
// origin's x, y kept; leaning 10 deg, it is not rested.
TEST(DepthObjects, APoseLeaningOffItsRestingFaceIsRestedOnThePlaneWithItsTurnKept) {
  vpp_world::RestingFace side;
  side.normal = {1, 0, 0};
  side.origin_height = 0.02;
  const vpp_perception::SupportPlane plane = table();
  const Eigen::Isometry3d resting = vpp_perception::restingPose(side, plane, 0.50, -0.10, 0.7);
  EXPECT_NEAR(resting.translation().z(), 0.17, 1e-12);
  EXPECT_NEAR((resting.linear() * side.normal).z(), -1, 1e-12) << "face down";
  auto leaning = [&](double degrees) {
    Eigen::Isometry3d p = resting;
    p.linear() = Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d(0.6, 0.8, 0)) * resting.linear();
    p.translation().z() += 0.002;
    return p;
  };
  Eigen::Isometry3d rested;
  ASSERT_TRUE(vpp_perception::restOnPlane(side, plane, leaning(4), 6 * M_PI / 180, &rested));
  EXPECT_LT(Eigen::AngleAxisd(rested.linear().transpose() * resting.linear()).angle(), 1e-9);
  EXPECT_LT((rested.translation() - resting.translation()).norm(), 1e-9);
  EXPECT_FALSE(vpp_perception::restOnPlane(side, plane, leaning(10), 6 * M_PI / 180, &rested));
  Eigen::Isometry3d lost = resting;
  lost.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(vpp_perception::restOnPlane(side, plane, lost, 6 * M_PI / 180, &rested)) << "not finite";
}

// An unknown object's height map: a wedge's triangle, 70 x 50 mm and 40 mm tall, seen from
// above, turned 0.5 rad: cells under the triangle are 40 mm, the rectangle's far corners air;
// a cell the depth left empty inside it takes its neighbours' height.
TEST(DepthObjects, AClustersHeightMapIsItsShapeAndFillsItsHoles) {
  vpp_perception::SupportPlane plane;
  plane.offset = 0.15;
  vpp_perception::DepthCluster c;
  c.centre = Eigen::Vector2d(0.5, 0.1), c.yaw = 0.5, c.length = 0.07, c.width = 0.05;
  const Eigen::Vector2d x(std::cos(c.yaw), std::sin(c.yaw)), y(-x.y(), x.x());
  for (double a = -0.035; a <= 0.035; a += 0.001)
    for (double b = 0; b <= 0.05; b += 0.001) {
      if (std::abs(a) > 0.035 * (1 - b / 0.05)) continue;
      if (std::abs(a - 0.010) < 0.0055 && std::abs(b - 0.015) < 0.0055) continue;  // cell (4, 1) unseen
      const Eigen::Vector2d p = c.centre + a * x + (b - 0.025) * y;
      c.points.emplace_back(p.x(), p.y(), 0.19);
    }
  const vpp_perception::HeightMap m = vpp_perception::clusterHeights(c, plane, 0.01);
  ASSERT_EQ(m.cells_x, 7);
  ASSERT_EQ(m.cells_y, 5);
  ASSERT_EQ(m.heights.size(), 35u);
  const auto at = [&](int i, int j) { return m.heights[j * m.cells_x + i]; };
  EXPECT_NEAR(at(3, 0), 0.04, 1e-6);  // the base's middle
  EXPECT_NEAR(at(4, 1), 0.04, 1e-6);  // the hole, filled
  EXPECT_NEAR(at(3, 4), 0.04, 1e-6);  // the apex
  EXPECT_EQ(at(0, 4), 0.0f);          // the far corners: air
  EXPECT_EQ(at(6, 4), 0.0f);
  EXPECT_TRUE(vpp_perception::clusterHeights(c, plane, 0).heights.empty());
}

}  // namespace
