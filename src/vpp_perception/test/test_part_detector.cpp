// carriesTag: a cluster with a decoded tag on it is a tagged object (PartDetector::detect
// reports it unknown); a tag beside it, or above it, is not on it.
#include <gtest/gtest.h>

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

}  // namespace
