// bench_plan's independent check counts what touches, and only that: a path through free
// space has no contact whether a cube is held or not, and the arm pushed into the table has.
#include <gtest/gtest.h>

#include <random>

#include "vpp_eval/mujoco_path_check.h"
#include "vpp_motion/collision_model.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/task_config.h"

namespace {

struct MujocoPathCheckTest : ::testing::Test {
  vpp_motion::Kinematics tool{VPP_URDF, "tool"};
  vpp_motion::CollisionModel model{tool, VPP_URDF, vpp_world::loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml")};
  vpp_eval::MujocoPathCheck check{VPP_URDF, VPP_CONFIG_DIR, model.excludedPairs()};
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
};

TEST_F(MujocoPathCheckTest, APathThroughFreeSpaceHasNoContactHoldingACubeOrNot) {
  const vpp_motion::ArmVector home{};  // straight up
  for (int i = 0; i <= 50; ++i) {
    vpp_motion::ArmVector q;
    for (int j = 0; j < 7; ++j) q[j] = home[j] + (q_ob[j] - home[j]) * i / 50.0;
    ASSERT_TRUE(model.isFree(q, 0.02)) << "the line from home to q_ob is free in the planner's model";
    EXPECT_EQ(check.contacts(q, nullptr), 0) << "step " << i;
    const Eigen::Isometry3d held = tool.tipPose(q);
    EXPECT_EQ(check.contacts(q, &held), 0) << "step " << i << ", holding a cube";
  }
}

TEST_F(MujocoPathCheckTest, TheToolPushedIntoTheTableTopHasContacts) {
  Eigen::Isometry3d into = tool.tipPose(q_ob);
  into.translation().z() = 0.145;  // 5 mm into the table top (0.13 to 0.15 m)
  std::mt19937 rng(1);
  const auto ik = tool.solveIk(into, q_ob, vpp_motion::IkOptions{}, &rng);
  ASSERT_TRUE(ik.ok);
  EXPECT_GT(check.contacts(ik.q, nullptr), 0);
  const Eigen::Isometry3d held = tool.tipPose(ik.q);
  EXPECT_GT(check.contacts(ik.q, &held), 0) << "and the cube held there is in the table too";
}

}  // namespace
