// The URDF against the published KUKA iiwa 14 R820 and 2F-85 facts (../shared/FACTS.md).
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>

#include "vpp_world/gripper_rating.h"

namespace {

urdf::ModelInterfaceSharedPtr loadUrdf() {
  urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(VPP_URDF);
  if (!m) throw std::runtime_error("cannot parse " VPP_URDF);
  return m;
}

double deg(double d) { return d * M_PI / 180.0; }

}  // namespace

TEST(Urdf, HasSevenRevoluteArmJointsWithTheDataSheetLimits) {
  const auto m = loadUrdf();
  const double limit_deg[7] = {170, 120, 170, 120, 170, 120, 175};
  const double speed_deg[7] = {85, 85, 100, 75, 130, 135, 135};
  int revolute = 0;
  for (const auto& kv : m->joints_) revolute += kv.second->type == urdf::Joint::REVOLUTE;
  EXPECT_EQ(revolute, 7);
  for (int i = 0; i < 7; ++i) {
    const auto j = m->getJoint("iiwa_joint_" + std::to_string(i + 1));
    ASSERT_TRUE(j) << i;
    ASSERT_EQ(j->type, urdf::Joint::REVOLUTE);
    ASSERT_TRUE(j->limits);
    EXPECT_NEAR(j->limits->upper, deg(limit_deg[i]), 1e-5) << j->name;
    EXPECT_NEAR(j->limits->lower, -deg(limit_deg[i]), 1e-5) << j->name;
    EXPECT_NEAR(j->limits->velocity, deg(speed_deg[i]), 1e-5) << j->name;
    EXPECT_GT(j->limits->effort, 0) << j->name;
    EXPECT_NEAR(std::hypot(j->axis.x, j->axis.y), 0.0, 1e-12) << j->name << " turns about its local z";
  }
}

TEST(Urdf, LinkMassesAreThePublicDescriptions) {
  const auto m = loadUrdf();
  const double mass[8] = {5, 4, 4, 3, 2.7, 1.7, 1.8, 0.3};
  for (int i = 0; i < 8; ++i) {
    const auto l = m->getLink("iiwa_link_" + std::to_string(i));
    ASSERT_TRUE(l && l->inertial) << i;
    EXPECT_DOUBLE_EQ(l->inertial->mass, mass[i]);
    EXPECT_GT(l->inertial->ixx, 0);
    EXPECT_FALSE(l->collision_array.empty()) << l->name << " needs collision geometry";
  }
}

TEST(Urdf, HasA2F85GripperWithAn85mmStroke) {
  const auto m = loadUrdf();
  const auto left = m->getJoint("gripper_finger_left_joint");
  const auto right = m->getJoint("gripper_finger_right_joint");
  ASSERT_TRUE(left && right);
  ASSERT_EQ(left->type, urdf::Joint::PRISMATIC);
  ASSERT_EQ(right->type, urdf::Joint::PRISMATIC);
  EXPECT_NEAR(2 * (left->limits->upper - left->limits->lower), vpp_world::kGripperStroke, 1e-9);
  ASSERT_TRUE(right->mimic);
  EXPECT_EQ(right->mimic->joint_name, "gripper_finger_left_joint");
  // The finger's effort limit is the 2F-85's rated maximum grip force.
  EXPECT_EQ(left->limits->effort, vpp_world::kGripperMaxForce);
  double gripper_mass = 0;
  for (const char* name : {"gripper_base", "gripper_finger_left", "gripper_finger_right"}) {
    gripper_mass += m->getLink(name)->inertial->mass;
  }
  EXPECT_NEAR(gripper_mass, 0.9, 1e-9);
  // Each finger's collision box is its pad: kPadWidth along x, kPadHeight along z.
  for (const char* name : {"gripper_finger_left", "gripper_finger_right"}) {
    const auto link = m->getLink(name);
    ASSERT_EQ(link->collision_array.size(), 1u) << name;
    const auto box = std::dynamic_pointer_cast<urdf::Box>(link->collision_array[0]->geometry);
    ASSERT_TRUE(box) << name;
    EXPECT_NEAR(box->dim.x, vpp_world::kPadWidth, 1e-9) << name;
    EXPECT_NEAR(box->dim.z, vpp_world::kPadHeight, 1e-9) << name;
  }
}

TEST(Urdf, HasToolAndRep103CameraFrames) {
  const auto m = loadUrdf();
  for (const char* name : {"world", "iiwa_link_ee", "tool", "camera_link", "camera_optical"}) {
    EXPECT_TRUE(m->getLink(name)) << name;
  }
  // camera_link -> camera_optical is the standard REP-103 rotation (z forward, x right,
  // y down from x forward, y left, z up).
  const auto j = m->getJoint("camera_optical_joint");
  ASSERT_TRUE(j);
  double r, p, y;
  j->parent_to_joint_origin_transform.rotation.getRPY(r, p, y);
  EXPECT_NEAR(r, -M_PI / 2, 1e-9);
  EXPECT_NEAR(p, 0, 1e-9);
  EXPECT_NEAR(y, -M_PI / 2, 1e-9);
}
