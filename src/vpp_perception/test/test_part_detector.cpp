// unmatchTaggedObjects: a known object with a decoded tag on it is a tagged object, reported
// unknown, the known ones first; a tag beside it, or above it, changes nothing.
#include <gtest/gtest.h>

#include "vpp_perception/part_detector.h"

namespace {

using vpp_perception::PartObservation;
using vpp_perception::PartScene;

PartObservation object(int part, double x, double y, double yaw) {
  PartObservation o;
  o.part = part;
  o.face = part >= 0 ? 0 : -1;
  o.cluster.centre = {x, y};
  o.cluster.length = 0.060, o.cluster.width = 0.040, o.cluster.height = 0.030;
  o.cluster.yaw = yaw;
  return o;
}

PartScene scene() {
  PartScene s;
  s.plane_found = true;
  s.plane.offset = 0.15;  // the table's top at z 0.15
  s.objects = {object(4, 0.50, 0.00, 0.5), object(1, 0.60, 0.10, 0.0), object(-1, 0.45, -0.10, 0.0)};
  return s;
}

TEST(PartDetector, AKnownObjectWithATagOnItsSideBecomesUnknownAfterTheKnownOnes) {
  PartScene s = scene();
  // On the first object's long side (20 mm across from its centre), 1 mm out, halfway up.
  const Eigen::Vector2d across(-std::sin(0.5), std::cos(0.5));
  const Eigen::Vector2d at = Eigen::Vector2d(0.50, 0.00) + 0.021 * across;
  EXPECT_EQ(vpp_perception::unmatchTaggedObjects({Eigen::Vector3d(at.x(), at.y(), 0.165)}, &s), 1);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].part, 1);   // the known one left, first
  EXPECT_EQ(s.objects[1].part, -1);  // then the unknown ones in the scene's order
  EXPECT_EQ(s.objects[1].face, -1);
  EXPECT_NEAR(s.objects[1].cluster.centre.x(), 0.50, 1e-12);
  EXPECT_EQ(s.objects[2].part, -1);
  EXPECT_NEAR(s.objects[2].cluster.centre.x(), 0.45, 1e-12);
}

TEST(PartDetector, ATagBesideOrAboveAnObjectChangesNothing) {
  PartScene s = scene();
  const std::vector<Eigen::Vector3d> tags = {{0.50, 0.04, 0.165},    // 40 mm beside the first, across
                                             {0.60, 0.10, 0.19},     // 40 mm above the second's top
                                             {0.45, -0.10, 0.165}};  // on the unknown one
  EXPECT_EQ(vpp_perception::unmatchTaggedObjects(tags, &s), 0);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].part, 4);
  EXPECT_EQ(s.objects[1].part, 1);
  EXPECT_EQ(s.objects[2].part, -1);
}

}  // namespace
