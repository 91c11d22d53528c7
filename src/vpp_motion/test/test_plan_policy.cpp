// The motion node's policy in the core: a request's defaults and refusals, the model set
// only when asked, the spline held to a quarter of the margin, a blended chain's regions.
#include <gtest/gtest.h>

#include "vpp_motion/plan_policy.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/task_config.h"

namespace {

vpp_motion::PlanDefaults defaults() {
  vpp_motion::PlanDefaults d;
  d.planner = "prm";
  d.timeout_s = 2.0;
  d.margin = 0.03;
  return d;
}

TEST(PlanPolicy, AnEmptyRequestTakesTheDefaultsAndAFullOneKeepsItsOwn) {
  vpp_motion::ResolvedOptions o;
  std::string why;
  ASSERT_TRUE(vpp_motion::resolveOptions({}, defaults(), &o, &why)) << why;
  EXPECT_EQ(o.plan.planner, "prm");
  EXPECT_DOUBLE_EQ(o.plan.timeout_s, 2.0);
  EXPECT_DOUBLE_EQ(o.plan.margin, 0.03);
  EXPECT_DOUBLE_EQ(o.velocity_scale, 1.0);
  EXPECT_DOUBLE_EQ(o.finger_opening, vpp_world::kGripperStroke) << "0 asks for fully open";
  vpp_motion::RequestOptions r;
  r.planner = "rrtconnect";
  r.timeout_s = 0.5;
  r.margin = 0.0;  // a straight line near a surface
  r.velocity_scale = 0.5;
  r.held_object_edge = 0.05;
  r.finger_opening = 0.06;
  ASSERT_TRUE(vpp_motion::resolveOptions(r, defaults(), &o, &why)) << why;
  EXPECT_EQ(o.plan.planner, "rrtconnect");
  EXPECT_DOUBLE_EQ(o.plan.margin, 0.0);
  EXPECT_DOUBLE_EQ(o.velocity_scale, 0.5);
  EXPECT_DOUBLE_EQ(o.held_object_edge, 0.05);
  EXPECT_DOUBLE_EQ(o.finger_opening, 0.06);
}

TEST(PlanPolicy, NonsenseOptionsAreRefusedSayingWhy) {
  const auto refused = [](const vpp_motion::RequestOptions& r) {
    vpp_motion::ResolvedOptions o;
    std::string why;
    return vpp_motion::resolveOptions(r, defaults(), &o, &why) ? std::string() : why;
  };
  vpp_motion::RequestOptions r;
  r.planner = "astar";
  EXPECT_EQ(refused(r), "unknown planner 'astar'");
  r = {};
  r.timeout_s = -1;
  EXPECT_NE(refused(r).find("options out of range"), std::string::npos);
  r = {};
  r.margin = NAN;
  EXPECT_NE(refused(r).find("margin finite"), std::string::npos);
  r = {};
  r.velocity_scale = 1.5;
  EXPECT_NE(refused(r).find("velocity_scale in (0, 1]"), std::string::npos);
  r = {};
  r.held_object_edge = 0.3;
  EXPECT_NE(refused(r).find("held_object_edge"), std::string::npos);
  r = {};
  r.held_object_edge = 0.05, r.held_object_centre = Eigen::Vector3d(0, 0, 0.5);
  EXPECT_NE(refused(r).find("held_object_centre"), std::string::npos);
  r.held_object_centre.z() = NAN;
  EXPECT_NE(refused(r).find("held_object_centre"), std::string::npos);
  r = {};
  r.finger_opening = 0.1;
  EXPECT_NE(refused(r).find("finger_opening"), std::string::npos);
  r = {};
  r.planner = "baseline_prm";
  r.obstacles.push_back(vpp_motion::makeBox(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Constant(0.05)));
  EXPECT_NE(refused(r).find("fixed roadmap"), std::string::npos);
  r.planner = "prm";
  EXPECT_EQ(refused(r), "") << "the others plan around a request's obstacles";
}

TEST(PlanPolicy, AStepAloneKeepsAQuarterOfItsMarginAndAnOverlapTheLargerMarginAndCube) {
  std::vector<vpp_motion::ResolvedOptions> steps(3);
  steps[0].plan.margin = 0.0, steps[0].held_object_edge = 0.0;    // a line up off the table
  steps[1].plan.margin = 0.02, steps[1].held_object_edge = 0.05;  // the planned move holding the cube
  steps[2].plan.margin = 0.0, steps[2].held_object_edge = 0.0;    // the line down
  const auto alone = vpp_motion::regionRequirement(2, steps);
  EXPECT_EQ(alone.options_of, 1u);
  EXPECT_DOUBLE_EQ(alone.clearance, 0.005);
  EXPECT_DOUBLE_EQ(alone.held_object_edge, 0.05);
  const auto first_overlap = vpp_motion::regionRequirement(1, steps);
  EXPECT_EQ(first_overlap.options_of, 1u) << "the step of the larger margin";
  EXPECT_DOUBLE_EQ(first_overlap.clearance, 0.02);
  EXPECT_DOUBLE_EQ(first_overlap.held_object_edge, 0.05);
  const auto second_overlap = vpp_motion::regionRequirement(3, steps);
  EXPECT_EQ(second_overlap.options_of, 1u);
  EXPECT_DOUBLE_EQ(second_overlap.held_object_edge, 0.05) << "the larger cube of the two";
  EXPECT_DOUBLE_EQ(vpp_motion::regionRequirement(0, steps).clearance, 0.0);
}

// A cube gripped 1 cm above its centre, then a part gripped 27 mm above its box's centre:
// where the two moves overlap, the cube about the box that holds both.
TEST(PlanPolicy, AnOverlapOfTwoHeldCubesOffThePadsHoldsTheCubeAboutBoth) {
  std::vector<vpp_motion::ResolvedOptions> steps(2);
  steps[0].held_object_edge = 0.05, steps[0].held_object_centre = Eigen::Vector3d(0, 0, 0.01);
  steps[1].held_object_edge = 0.08, steps[1].held_object_centre = Eigen::Vector3d(0, 0, 0.027);
  const auto both = vpp_motion::regionRequirement(1, steps);
  EXPECT_NEAR(both.held_object_edge, 0.082, 1e-12);  // z from -0.015 to 0.067
  EXPECT_NEAR(both.held_object_centre.z(), 0.026, 1e-12);
  EXPECT_NEAR(both.held_object_centre.head<2>().norm(), 0, 1e-12);
  const auto alone = vpp_motion::regionRequirement(0, steps);
  EXPECT_DOUBLE_EQ(alone.held_object_edge, 0.05);
  EXPECT_DOUBLE_EQ(alone.held_object_centre.z(), 0.01);
}

TEST(PlanPolicy, ATimedPathThroughFreeSpaceIsKeptAndOneIntoTheTableRefused) {
  vpp_motion::Kinematics kin{VPP_URDF};
  vpp_motion::CollisionModel model{kin, VPP_URDF, vpp_world::loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml")};
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  const auto limits = vpp_motion::timingLimits(kin, 4.0);
  const auto kept = vpp_motion::timeAndCheck({vpp_motion::ArmVector{}, q_ob}, limits, 0.02, model);
  EXPECT_EQ(kept.code, vpp_motion::MotionError::kOk) << kept.message;
  ASSERT_FALSE(kept.trajectory.empty());
  EXPECT_GT(kept.trajectory.back().t, 0.1);
  // A2 and A4 bent on to put the wrist through the table top.
  vpp_motion::ArmVector down = q_ob;
  down[1] += 0.6, down[3] -= 0.2;
  ASSERT_FALSE(model.isFree(down, 0.0));
  const auto refused = vpp_motion::timeAndCheck({q_ob, down}, limits, 0.02, model);
  EXPECT_EQ(refused.code, vpp_motion::MotionError::kNoPath);
  EXPECT_TRUE(refused.trajectory.empty());
}

}  // namespace
