#include <gtest/gtest.h>

#include "vpp_task/grasp.h"

namespace {

// A cube's top face (the report's object frame) for a cube resting on its bottom at yaw.
Eigen::Isometry3d topFace(const Eigen::Vector3d& centre, double yaw, double e) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  f.translation() = centre - f.linear() * Eigen::Vector3d(e / 2, e / 2, e / 2);
  return f;
}

}  // namespace

TEST(Grasp, ToolAtTheCubesCentrePointingIntoTheFaceWristTurnedLeast) {
  const double e = 0.05;
  const Eigen::Isometry3d face = topFace({0.55, 0.05, 0.175}, 0.4, e);
  const Eigen::Isometry3d g = vpp_task::graspToolPose(face, e, Eigen::Vector3d(1, 0, 0));
  EXPECT_LT((g.translation() - Eigen::Vector3d(0.55, 0.05, 0.175)).norm(), 1e-12);
  EXPECT_LT((g.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_GT(g.linear().col(0).x(), std::cos(M_PI / 4));  // within 45 deg of the preferred x
  const Eigen::Isometry3d pre = vpp_task::backOff(g, 0.2);
  EXPECT_NEAR(pre.translation().z(), 0.375, 1e-12);
}

// A cube gripped 1 cm above its centre is held as itself, centred 1 cm below the pads; a tee
// standing on its pipe end, gripped 67 mm up (its box 80 mm high, its reach 35 mm), as the
// 80 mm cube reaching from 13 mm above the pads to 67 mm below them.
TEST(Grasp, TheHeldCubeIsCentredOnTheObjectNotThePads) {
  const double e = 0.05;
  vpp_task::ObjectFace cube{topFace({0, 0, 0.01}, 0, e), Eigen::Vector3d::Constant(e)};
  const vpp_task::HeldCube c = vpp_task::heldCube(cube);
  EXPECT_NEAR(c.edge, e, 1e-12);
  EXPECT_LT((c.centre - Eigen::Vector3d(0, 0, 0.01)).norm(), 1e-12);
  // The tee's grasp box in the tool frame: face z along the tool's z (into the object, down),
  // its top 13 mm above the pads.
  vpp_task::ObjectFace tee;
  tee.size = Eigen::Vector3d(0.070, 0.026, 0.080);
  tee.pose.translation() = Eigen::Vector3d(-0.035, -0.013, -0.013);
  tee.grip_height = 0.067;
  tee.reach = 0.035;
  const vpp_task::HeldCube t = vpp_task::heldCube(tee);
  EXPECT_NEAR(t.edge, 0.080, 1e-12);
  EXPECT_LT((t.centre - Eigen::Vector3d(0, 0, 0.027)).norm(), 1e-12);
}

TEST(Grasp, PlacingPutsTheCubeWhereAskedWithTheYawAsked) {
  const double e = 0.05;
  for (double yaw_from : {-2.0, 0.4, 1.7}) {
    const Eigen::Isometry3d face = topFace({0.5, -0.1, 0.175}, yaw_from, e);
    const Eigen::Isometry3d g = vpp_task::graspToolPose(face, e, Eigen::Vector3d(1, 0, 0));
    const Eigen::Isometry3d tool_to_face = g.inverse() * face;
    for (double yaw_to : {-1.0, 0.0, 2.5}) {
      const Eigen::Vector3d target(0.30, 0.62, 0.365);
      const Eigen::Isometry3d place = vpp_task::placeToolPose(tool_to_face, e, target, yaw_to);
      const Eigen::Isometry3d placed_face = place * tool_to_face;  // the cube moves with the tool
      EXPECT_LT((vpp_task::cubeCentre(placed_face, e) - target).norm(), 1e-12);
      EXPECT_NEAR(std::remainder(vpp_task::faceYaw(placed_face) - yaw_to, 2 * M_PI), 0, 1e-12);
      EXPECT_LT((placed_face.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);  // grasped face up
      EXPECT_LT((place.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);        // tool down
    }
  }
}

TEST(Grasp, TheTopFaceFromASideFace) {
  const double e = 0.05;
  const Eigen::Isometry3d top = topFace({0.5, -0.1, 0.175}, 0.7, e);
  // A side face of the same cube: the top face turned about the cube's x axis by 90 deg.
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = vpp_task::cubeCentre(top, e);
  body.linear() = top.linear();
  Eigen::Isometry3d side = body * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) *
                           Eigen::Translation3d(-e / 2, -e / 2, -e / 2);
  ASSERT_LT((vpp_task::cubeCentre(side, e) - body.translation()).norm(), 1e-12);
  const Eigen::Isometry3d found = vpp_task::topFace(side, e);
  EXPECT_LT((vpp_task::cubeCentre(found, e) - body.translation()).norm(), 1e-12);
  EXPECT_LT((found.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  // Its edges are the cube's: the yaw equals the true top face's up to quarter turns.
  const double d = std::remainder(vpp_task::faceYaw(found) - 0.7, M_PI / 2);
  EXPECT_NEAR(d, 0, 1e-9);
}

// A 40 x 60 x 30 mm box standing on its 40 x 30 side (60 mm tall), seen by a side face:
// its top face is 40 x 30 and 60 deep, and the grasp closes across the 30 mm side.
TEST(Grasp, ABoxSeenFromTheSideHasItsTopFaceSizesAndIsGraspedAcrossTheNarrowSide) {
  const Eigen::Vector3d size(0.04, 0.06, 0.03);  // along the box's body axes
  // The body: its y axis up, turned 0.4 rad about world z.
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(0.55, 0.02, 0.1 + 0.03);
  body.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  ASSERT_NEAR(body.linear().col(1).z(), 1, 1e-12);
  // The face on its body +x side: face x along body y, face y against body z, z into the box.
  Eigen::Isometry3d side_in_body = Eigen::Isometry3d::Identity();
  side_in_body.linear().col(0) = Eigen::Vector3d::UnitY();
  side_in_body.linear().col(1) = -Eigen::Vector3d::UnitZ();
  side_in_body.linear().col(2) = -Eigen::Vector3d::UnitX();
  side_in_body.translation() = Eigen::Vector3d(size.x() / 2, -size.y() / 2, size.z() / 2);
  const vpp_task::ObjectFace side{body * side_in_body, Eigen::Vector3d(size.y(), size.z(), size.x())};
  ASSERT_LT((side.centre() - body.translation()).norm(), 1e-12);
  const vpp_task::ObjectFace top = vpp_task::topFace(side);
  EXPECT_LT((top.centre() - body.translation()).norm(), 1e-12);
  EXPECT_LT((top.pose.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_NEAR(top.size.z(), size.y(), 1e-12) << "the depth is the box's height";
  EXPECT_NEAR(top.size.x() * top.size.y(), size.x() * size.z(), 1e-12);
  EXPECT_NEAR(top.graspWidth(), 0.03, 1e-12);
  // Both grasps whatever the preferred x: the fingers (tool y) along the body's z (30 mm).
  for (double a = 0; a < 2 * M_PI; a += 0.3) {
    const Eigen::Isometry3d g = vpp_task::graspToolPose(top, Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    EXPECT_GT(std::abs(g.linear().col(1).dot(body.linear().col(2))), 1 - 1e-12) << a;
    EXPECT_LT((g.translation() - body.translation()).norm(), 1e-12);
  }
  // Put down at a centre and yaw: the top face (its extents) lands there, face down.
  const Eigen::Isometry3d grasp = vpp_task::graspToolPose(top, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d target(0.3, -0.4, 0.2);
  const Eigen::Isometry3d put = vpp_task::placeToolPose(grasp.inverse() * top.pose, top.size, target, 1.1);
  const vpp_task::ObjectFace placed{put * grasp.inverse() * top.pose, top.size};
  EXPECT_LT((placed.centre() - target).norm(), 1e-12);
  EXPECT_NEAR(std::remainder(vpp_task::faceYaw(placed.pose) - 1.1, 2 * M_PI), 0, 1e-12);
}

// Tilted about the closing axis, the pads stay on the same two faces (the closing axis is
// unchanged) and the top edge nearest the palm is as far from it as untilted: the tool point
// moves back along the approach by half the cube's depth along it, less half its height.
TEST(Grasp, ATiltedGraspKeepsItsClosingAxisAndThePalmClearOfTheTopEdge) {
  const double e = 0.05;
  const Eigen::Isometry3d face = topFace({0.5, 0.45, 0.025}, 0.7, e);
  const Eigen::Isometry3d g = vpp_task::graspToolPose(face, e, Eigen::Vector3d(1, 0, 0));
  const vpp_task::ObjectFace object{face, Eigen::Vector3d::Constant(e)};
  for (double tilt : {0.0, 0.3, -0.6}) {
    const Eigen::Isometry3d t = vpp_task::tiltedGrasp(g, tilt, object);
    EXPECT_LT((t.linear().col(1) - g.linear().col(1)).norm(), 1e-12) << "the closing axis";
    EXPECT_NEAR(std::acos(t.linear().col(2).dot(g.linear().col(2))), std::abs(tilt), 1e-9);
    // The cube's corners, deepest toward the palm along the approach: as deep as untilted.
    double deepest = 1e9;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner = face * Eigen::Vector3d((c & 1) * e, (c >> 1 & 1) * e, (c >> 2 & 1) * e);
      deepest = std::min(deepest, (t.inverse() * corner).z());
    }
    EXPECT_NEAR(deepest, -e / 2, 1e-9) << "tilt " << tilt;
    // The pads' centre stays on the line through the cube's centre along the approach.
    const Eigen::Vector3d centre = t.inverse() * vpp_task::cubeCentre(face, e);
    EXPECT_LT(centre.head<2>().norm(), 1e-9);
  }
}

// Two 50 mm squares with centres 60 mm apart are 10 mm apart; one turned 45 deg reaches 35 mm
// toward the other; a rod 160 mm long overlaps a square its centre is 100 mm from.
TEST(Grasp, FootprintsAreApartByTheGapBetweenTheirRectangles) {
  using vpp_task::ObjectFace;
  const auto box = [](double x, double y, double yaw, double sx, double sy) {
    return vpp_task::objectAt(
        Eigen::Translation3d(x, y, 0.175) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()),
        Eigen::Vector3d(sx, sy, 0.05));
  };
  const ObjectFace a = box(0.5, 0.0, 0.0, 0.05, 0.05);
  EXPECT_TRUE(vpp_task::footprintsCloserThan(a, box(0.56, 0.0, 0.0, 0.05, 0.05), 0.012));
  EXPECT_FALSE(vpp_task::footprintsCloserThan(a, box(0.56, 0.0, 0.0, 0.05, 0.05), 0.008));
  EXPECT_TRUE(vpp_task::footprintsCloserThan(a, box(0.56, 0.0, M_PI / 4, 0.05, 0.05), 0.001));
  EXPECT_FALSE(vpp_task::footprintsCloserThan(a, box(0.5, 0.07, M_PI / 4, 0.05, 0.05), 0.005));
  const ObjectFace rod = box(0.5, 0.1, M_PI / 2, 0.16, 0.02);  // 160 mm along y, about y 0.1
  EXPECT_TRUE(vpp_task::footprintsCloserThan(a, rod, 0.001));
  EXPECT_FALSE(vpp_task::footprintsCloserThan(box(0.54, 0.0, 0.0, 0.05, 0.05), rod, 0.001));
}

// A disc of 56 mm radius 90 mm from a 50 mm square's centre is 9 mm from it; the square turned
// 45 deg reaches 35 mm toward it, into the disc.
TEST(Grasp, ADiscIsApartFromAFootprintByTheGapToItsNearestPoint) {
  const auto box = [](double x, double y, double yaw) {
    return vpp_task::objectAt(
        Eigen::Translation3d(x, y, 0.175) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()),
        Eigen::Vector3d::Constant(0.05));
  };
  const Eigen::Vector2d c(0.5, 0.0);
  EXPECT_TRUE(vpp_task::discCloserThan(c, 0.056, box(0.5, 0.09, 0.0), 0.010));
  EXPECT_FALSE(vpp_task::discCloserThan(c, 0.056, box(0.5, 0.09, 0.0), 0.008));
  EXPECT_TRUE(vpp_task::discCloserThan(c, 0.056, box(0.59, 0.0, M_PI / 4), 0.0));
  EXPECT_FALSE(vpp_task::discCloserThan(c, 0.056, box(0.59, 0.0, 0.0), 0.005)) << "square on: 9 mm";
  EXPECT_TRUE(vpp_task::discCloserThan(c, 0.01, box(0.5, 0.0, 0.3), 0.0)) << "inside it";
}
