#include <gtest/gtest.h>

#include <random>

#include "vpp_motion/collision_model.h"
#include "vpp_world/task_config.h"

namespace {

struct Fixture : ::testing::Test {
  vpp_motion::Kinematics kin{VPP_URDF};
  vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  vpp_motion::CollisionModel model{kin, VPP_URDF, scene};
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
};

}  // namespace

TEST_F(Fixture, ObserveConfigurationIsFreeWithTheDefaultMargin) {
  vpp_motion::ClosestPair worst;
  const double c = model.clearance(q_ob, 0.5, &worst);
  std::printf("q_ob clearance %.4f m (%s vs %s)\n", c, worst.first.c_str(), worst.second.c_str());
  EXPECT_GT(c, 0.02);
  EXPECT_TRUE(model.isFree(q_ob, 0.02));
  EXPECT_TRUE(model.isFree({}, 0.02));
}

TEST_F(Fixture, ArmThroughTheTableIsFound) {
  // Reaching down at the table centre until the gripper is inside the table top.
  auto q = q_ob;
  q[1] = 1.2;
  vpp_motion::ClosestPair worst;
  const double c = model.clearance(q, 0.5, &worst);
  EXPECT_LT(c, 0);
  EXPECT_EQ(worst.second.rfind("table", 0), 0u) << worst.second;  // its top or its base
  EXPECT_FALSE(model.isFree(q, 0.02));
}

TEST_F(Fixture, GripperInsideTheShelfIsFound) {
  // The tool at the shelf's middle, between its boards.
  std::mt19937 rng(1);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.30, 0.62, 0.24);
  target.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // z along +x
  const auto ik = kin.solveIk(target, q_ob, {}, &rng);
  ASSERT_TRUE(ik.ok);
  vpp_motion::ClosestPair worst;
  model.clearance(ik.q, 0.5, &worst);
  EXPECT_LT(worst.distance, 0.02);
  EXPECT_NE(worst.second.find("shelf"), std::string::npos) << worst.second;
}

TEST_F(Fixture, SelfCollisionIsFound) {
  // Elbow folded, wrist turned back: a finger in the robot's base, everything else above
  // the floor. An empty scene keeps obstacles out of the verdict.
  const vpp_motion::CollisionModel bare(kin, VPP_URDF, vpp_world::SceneSpec{});
  const vpp_motion::ArmVector q{-2.89, 1.52, 0.70, -2.09, -0.56, 1.53, 1.28};
  vpp_motion::ClosestPair worst;
  EXPECT_LT(bare.clearance(q, 0.5, &worst), -0.02);
  EXPECT_EQ(worst.first, "iiwa_link_0/0");
  EXPECT_NE(worst.second.find("gripper_finger"), std::string::npos) << worst.second;
  EXPECT_TRUE(bare.isFree(q_ob, 0.02));
  for (const auto& p : model.excludedPairs())
    std::printf("excluded: %s - %s\n", p.first.c_str(), p.second.c_str());
}

TEST_F(Fixture, HeldCubeAddsItsSphere) {
  vpp_motion::ArmVector q = q_ob;
  const double without = model.clearance(q);
  model.setHeldCube(0.05);
  EXPECT_EQ(model.capsules().back().name, "held_cube");
  EXPECT_LE(model.clearance(q), without);
  model.setHeldCube(0);
  EXPECT_NE(model.capsules().back().name, "held_cube");
  EXPECT_DOUBLE_EQ(model.clearance(q), without);
}

TEST_F(Fixture, ARequestsObstacleIsCheckedUntilReplaced) {
  // A cube under the tool at q_ob, 5 cm below it: found, named, and gone when replaced.
  const Eigen::Vector3d tool = kin.tipPose(q_ob).translation();
  const double without = model.clearance(q_ob);
  const auto cube =
      vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(tool - Eigen::Vector3d(0, 0, 0.05))),
                          Eigen::Vector3d::Constant(0.045));
  model.setRequestObstacles({cube}, {"cube 2"});
  EXPECT_EQ(model.requestObstacles(), 1u);
  vpp_motion::ClosestPair worst;
  EXPECT_LT(model.clearance(q_ob, 0.5, &worst), 0.04);
  EXPECT_EQ(worst.second, "cube 2");
  EXPECT_FALSE(model.isFree(q_ob, 0.04));
  EXPECT_LT(model.safeStep(q_ob, vpp_motion::ArmVector{0, 0.1}, 0.0, 1e-3, 1.0), 1.0)
      << "the step towards it is bounded by it";
  model.setRequestObstacles({}, {});
  EXPECT_EQ(model.requestObstacles(), 0u);
  EXPECT_DOUBLE_EQ(model.clearance(q_ob), without);
  EXPECT_EQ(model.obstacleNames().back(), "floor") << "the scene's obstacles are kept";
}

TEST_F(Fixture, DisplacementBoundHoldsForEveryCapsuleEnd) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  model.setHeldCube(0.05);
  for (int n = 0; n < 300; ++n) {
    vpp_motion::ArmVector q, dq;
    for (int i = 0; i < 7; ++i) q[i] = 2 * u(rng), dq[i] = 0.05 * u(rng);
    auto q2 = q;
    for (int i = 0; i < 7; ++i) q2[i] += dq[i];
    const auto c1 = model.worldCapsules(q), c2 = model.worldCapsules(q2);
    const double bound = model.displacementBound(dq);
    for (size_t k = 0; k < c1.size(); ++k) {
      EXPECT_LE((c1[k].a - c2[k].a).norm(), bound + 1e-12);
      EXPECT_LE((c1[k].b - c2[k].b).norm(), bound + 1e-12);
    }
  }
}

// The simulator's workspace box (config/sim.yaml): with it, the arm reaching behind the
// base past x = -0.5 m is in collision with the box's wall; without it, that is free.
TEST_F(Fixture, TheWorkspaceBoxWallsAreObstaclesWhenGiven) {
  const auto box = vpp_world::loadWorkspaceBox(std::string(VPP_CONFIG_DIR) + "/sim.yaml");
  vpp_motion::CollisionModel boxed(kin, VPP_URDF, scene, &box);
  EXPECT_TRUE(boxed.isFree(q_ob, 0.02)) << "the observe pose is well inside";
  auto behind = q_ob;
  behind[0] = M_PI * 0.95;  // the flange about 0.6 m behind the base
  EXPECT_TRUE(model.isFree(behind, 0.02));
  vpp_motion::ClosestPair worst;
  EXPECT_LT(boxed.clearance(behind, 0.5, &worst), 0);
  EXPECT_EQ(worst.second, "workspace/x_min");
  EXPECT_FALSE(boxed.isFree(behind, 0.02));
  auto up = q_ob;
  up[1] = up[3] = up[5] = 0;  // standing straight up: the fingertips near the ceiling, 1.5 m
  vpp_motion::ClosestPair top;
  const double c = boxed.clearance(up, 0.5, &top);
  std::printf("straight up: %.3f m to %s\n", c, top.second.c_str());
  EXPECT_LT(c, model.clearance(up));
  EXPECT_EQ(top.second, "workspace/z_max");
}
