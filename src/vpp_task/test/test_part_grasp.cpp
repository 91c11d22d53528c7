// The grasp chosen for a part as it lies, and the box the sequence picks it by.
#include <gtest/gtest.h>

#include <cmath>

#include "vpp_task/part_grasp.h"

namespace {

const vpp_world::PartCatalogue& catalogue() {
  static const vpp_world::PartCatalogue c = vpp_world::loadPartCatalogue(VPP_CONFIG_DIR "/parts.yaml");
  return c;
}

// The part resting on its face whose outward normal is `normal` (part frame), at `xy`, turned `yaw`,
// on a surface at `surface_z`.
Eigen::Isometry3d resting(const vpp_world::PartSpec& p, const Eigen::Vector3d& normal, double yaw,
                          double surface_z = 0.8) {
  for (const auto& f : p.resting_faces) {
    if (f.normal.dot(normal) < std::cos(M_PI / vpp_world::kRingSegments) - 1e-9) continue;  // a side facet's
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * f.orientation()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(0.5, 0.1, surface_z + f.origin_height);
    return t;
  }
  ADD_FAILURE() << p.name << " has no resting face with normal " << normal.transpose();
  return Eigen::Isometry3d::Identity();
}

void expectLevelBox(const vpp_task::ObjectFace& f) {
  EXPECT_NEAR(f.pose.linear().col(2).z(), -1, 1e-9);  // z down
  EXPECT_NEAR(f.pose.linear().col(1).z(), 0, 1e-9);   // closing level
  EXPECT_GE(f.size.x(), f.size.y());                  // the fingers close across y
}

TEST(PartGrasp, LBracketOnItsSideIsTakenByItsUprightLeg) {
  const auto& p = *catalogue().find("l_bracket");
  const Eigen::Isometry3d pose = resting(p, {0, -1, 0}, 0.4);
  const auto g = vpp_task::partGraspBox(p, pose, 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_EQ(g.grasp, 1);  // the short leg: 25 mm up; the long leg's is 5 mm up
  expectLevelBox(g.face);
  EXPECT_NEAR(g.face.grip_height, 0.025, 1e-6);
  EXPECT_NEAR(g.face.size.y(), 0.030, 1e-6);  // across the extrusion
  EXPECT_NEAR(g.face.size.z(), 0.040, 1e-6);  // the upright leg's top
  // Centred over the grasp point, the top at the part's top.
  const Eigen::Vector3d c = pose * p.grasps[1].centre;
  EXPECT_NEAR((g.face.centre().head<2>() - c.head<2>()).norm(), 0, 1e-9);
  EXPECT_NEAR(g.face.pose.translation().z(), 0.84, 1e-9);
}

// Lying flat, the L's legs are 10 mm thick: it is taken across its long leg's 50 mm.
TEST(PartGrasp, FlatLBracketIsTakenAcrossItsLength) {
  const auto& p = *catalogue().find("l_bracket");
  const auto g = vpp_task::partGraspBox(p, resting(p, {0, 0, -1}, -0.3), 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_EQ(g.grasp, 3);
  EXPECT_NEAR(g.face.size.y(), 0.050, 1e-6);
  EXPECT_NEAR(g.face.grip_height, 0.024, 1e-6);
}

// Standing on its branch's end, the tee is taken by its pipe over the branch, not beside it,
// where the part would swing about the pads under its 27 mm lever.
TEST(PartGrasp, TeeStandingOnItsBranchIsTakenOverItsCentreOfMass) {
  const auto& p = *catalogue().find("t_fitting");
  const Eigen::Isometry3d pose = resting(p, {0, 0, 1}, 0.7);
  const auto g = vpp_task::partGraspBox(p, pose, 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_EQ(g.grasp, 3);
  expectLevelBox(g.face);
  EXPECT_NEAR(g.face.size.y(), 0.026, 1e-6);  // across the pipe
  const Eigen::Vector3d off = pose * p.com - g.face.centre();
  EXPECT_LT(std::abs(g.face.pose.linear().col(0).dot(off)), 1e-3);
}

// Lying with its branch level, the tee is taken by the branch; its pipe, 80 mm across the
// fingers, reaches beyond the grasp's box: its reach holds the pipe's ends.
TEST(PartGrasp, TeeLyingIsTakenByItsBranchAndReachesToItsPipesEnds) {
  const auto& p = *catalogue().find("t_fitting");
  const Eigen::Isometry3d pose = resting(p, {0, -1, 0}, 0.3);
  const auto g = vpp_task::partGraspBox(p, pose, 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_EQ(g.grasp, 2) << "on the branch";
  EXPECT_LT(0.5 * g.face.size.head<2>().norm(), 0.045) << "the box is the branch's";
  // From the branch's grasp, 26 mm up it, to the pipe's far side and ends: 39 mm and 40 mm.
  EXPECT_NEAR(g.face.reach, std::hypot(0.039, 0.040), 1e-3);
  EXPECT_EQ(vpp_task::topFace(g.face).reach, g.face.reach) << "kept by topFace";
}

// The lying tee's branch is squeezed at its axis, 11.5 mm up, the pads' centre at 24 mm: tilted
// 17 deg about the closing axis the grasp moves back 11 mm and the pads would hold the branch
// by their corners, so no tilt holds it; an upright cylinder, gripped at its grasp's height,
// and a box (no grasp height) hold tilted.
TEST(PartGrasp, ATiltedGraspHoldsOnlyWhereThePadsStillCoverTheGraspCentre) {
  const auto pick = [](const vpp_task::ObjectFace& top, double tilt) {
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    grasp.linear() = top.pose.linear();
    grasp.translation() = top.centre();
    return vpp_task::backOff(vpp_task::tiltedGrasp(grasp, tilt, top), top.grip_height - 0.5 * top.size.z());
  };
  const auto& tee = *catalogue().find("t_fitting");
  const auto lying = vpp_task::partGraspBox(tee, resting(tee, {0, -1, 0}, 0.3), 0.8);
  ASSERT_TRUE(lying.ok) << lying.why;
  const vpp_task::ObjectFace branch = vpp_task::topFace(lying.face);
  // Its axis 11.5 mm up (the tee leans onto the branch's end, 2 mm narrower than the pipe).
  EXPECT_NEAR(branch.grasp_height, 0.0115, 5e-4) << "kept by topFace";
  EXPECT_TRUE(vpp_task::tiltedGraspHolds(branch, pick(branch, 0.0)));
  for (double tilt : {0.3, -0.3, 0.6, -0.6})
    EXPECT_FALSE(vpp_task::tiltedGraspHolds(branch, pick(branch, tilt))) << tilt;
  const auto& cylinder = *catalogue().find("cylinder");
  const auto upright = vpp_task::partGraspBox(cylinder, resting(cylinder, {0, 0, -1}, 0.0), 0.8);
  ASSERT_TRUE(upright.ok) << upright.why;
  const vpp_task::ObjectFace top = vpp_task::topFace(upright.face);
  for (double tilt : {0.3, -0.3}) EXPECT_TRUE(vpp_task::tiltedGraspHolds(top, pick(top, tilt))) << tilt;
  vpp_task::ObjectFace box = top;
  box.grasp_height = -1;
  EXPECT_TRUE(vpp_task::tiltedGraspHolds(box, pick(box, 0.6)));
}

TEST(PartGrasp, UprightCylinderIsTakenHighAcrossItsDiameter) {
  const auto& p = *catalogue().find("cylinder");
  const auto g = vpp_task::partGraspBox(p, resting(p, {0, 0, -1}, 1.0), 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  expectLevelBox(g.face);
  EXPECT_NEAR(g.face.size.y(), 0.040, 1e-6);
  EXPECT_NEAR(g.face.size.z(), 0.070, 1e-6);
  EXPECT_NEAR(g.face.grip_height, 0.055,
              1e-6);  // the highest grasp, 5 mm up: the palm clears the top by 5 mm
  // Standing, it has every yaw: the one asked.
  const auto turned = vpp_task::partGraspBox(p, resting(p, {0, 0, -1}, 1.0), 0.8, -0.6);
  EXPECT_NEAR(vpp_task::faceYaw(turned.face.pose), -0.6, 1e-9);
}

// Standing on an end, the box is 60 mm tall: the pads close 15 mm above its middle, the palm
// 5 mm over its top.
TEST(PartGrasp, TallPartIsTakenHighEnoughForThePalm) {
  const auto& p = *catalogue().find("plain_box");
  const auto g = vpp_task::partGraspBox(p, resting(p, {0, -1, 0}, 0.2), 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_NEAR(g.face.size.z(), 0.060, 1e-6);
  EXPECT_NEAR(g.face.grip_height, 0.045, 1e-6);
  vpp_task::PartGraspLimits low_palm;
  low_palm.max_raise = 0.01;  // the 60 mm box needs 15
  const auto refused = vpp_task::partGraspBox(p, resting(p, {0, -1, 0}, 0.2), 0.8, std::nan(""), low_palm);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.why.find("palm"), std::string::npos) << refused.why;
}

TEST(PartGrasp, LyingCylinderClosesSquareToItsAxis) {
  const auto& p = *catalogue().find("cylinder");
  const Eigen::Isometry3d pose = resting(p, {1, 0, 0}, -0.7);
  const auto g = vpp_task::partGraspBox(p, pose, 0.8);
  ASSERT_TRUE(g.ok) << g.why;
  expectLevelBox(g.face);
  EXPECT_NEAR(g.face.pose.linear().col(1).dot(pose.linear().col(2)), 0, 1e-9);
  EXPECT_NEAR(g.face.size.y(), 0.040, 1e-6);
  EXPECT_NEAR(g.face.grip_height, 0.025,
              5e-4);  // its axis 20 mm up: raised for the palm over its 40 mm (a facet)
}

// The hexagon's pose seen is as good turned 60 deg: with a yaw, the box nearest it.
TEST(PartGrasp, SymmetricPartsBoxIsTheOneNearestTheYawAsked) {
  const auto& p = *catalogue().find("hex_prism");
  const Eigen::Isometry3d pose = resting(p, {0, 0, -1}, 0.2);
  const auto any = vpp_task::partGraspBox(p, pose, 0.8);
  ASSERT_TRUE(any.ok) << any.why;
  const double seen = vpp_task::faceYaw(any.face.pose);
  const auto near = vpp_task::partGraspBox(p, pose, 0.8, seen + M_PI / 3 + 0.05);
  ASSERT_TRUE(near.ok) << near.why;
  EXPECT_NEAR(std::remainder(vpp_task::faceYaw(near.face.pose) - seen - M_PI / 3, 2 * M_PI), 0, 1e-6);
  EXPECT_NEAR((near.face.centre() - any.face.centre()).norm(), 0, 1e-6);
  // The L-bracket has no symmetry: its box does not turn.
  const auto& l = *catalogue().find("l_bracket");
  const Eigen::Isometry3d lp = resting(l, {0, -1, 0}, 0.4);
  const double l_yaw = vpp_task::faceYaw(vpp_task::partGraspBox(l, lp, 0.8).face.pose);
  EXPECT_NEAR(vpp_task::faceYaw(vpp_task::partGraspBox(l, lp, 0.8, l_yaw + 2.0).face.pose), l_yaw, 1e-9);
}

TEST(PartGrasp, PartTippedOffEveryLevelGraspIsRefused) {
  const auto& p = *catalogue().find("l_bracket");
  Eigen::Isometry3d pose = resting(p, {0, -1, 0}, 0);
  pose.linear() =
      pose.linear() * Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 1, 1).normalized()).toRotationMatrix();
  const auto g = vpp_task::partGraspBox(p, pose, 0.8);
  EXPECT_FALSE(g.ok);
  EXPECT_NE(g.why.find("level"), std::string::npos) << g.why;
}

TEST(PartGrasp, BoundsAndFootprintBoxesStandOnTheSurface) {
  const auto& p = *catalogue().find("plain_box");
  const auto b = vpp_task::partBounds(p, resting(p, {0, 0, -1}, 0.3), 0.8);
  EXPECT_NEAR(b.pose.linear().col(2).z(), -1, 1e-9);
  EXPECT_NEAR(b.size.z(), 0.030, 1e-6);
  EXPECT_NEAR(b.size.head<2>().maxCoeff(), 0.060, 1e-6);
  EXPECT_NEAR(b.centre().z(), 0.815, 1e-9);
  const auto f = vpp_task::footprintBox({0.4, 0.2, 0.8}, 0.5, 0.06, 0.04, 0.03);
  EXPECT_NEAR((f.centre() - Eigen::Vector3d(0.4, 0.2, 0.815)).norm(), 0, 1e-9);
  EXPECT_NEAR(vpp_task::faceYaw(f.pose), 0.5, 1e-9);
}

}  // namespace
