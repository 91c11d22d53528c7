// rostest (robot_adapters.test): the task node's adapters that speak to the robot, perception
// and motion, driven one by one (no task node, no sequence) against the simulator, the
// perception node and the motion node: a cube seen, approached, servoed on, grasped and
// lifted, each step checked against ground truth. Ground truth is read by the test only.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "task_test_util.h"
#include "vpp_ros/waits.h"
#include "vpp_task/grasp.h"
#include "vpp_task/node/arm_client.h"
#include "vpp_task/node/gripper_client.h"
#include "vpp_task/node/joint_monitor.h"
#include "vpp_task/node/motion_client.h"
#include "vpp_task/node/perception_client.h"
#include "vpp_task/node/servo_runner.h"
#include "vpp_world/tag_model.h"

namespace {

using namespace vpp_task_node;

// The camera's pose in the tool frame, from the URDF.
Eigen::Isometry3d toolToCamera(const vpp_motion::Kinematics& tool) {
  std::vector<Eigen::Isometry3d> links;
  tool.linkPoses({}, vpp_world::kGripperStroke, &links);
  return links[tool.linkIndex("tool")].inverse() * links[tool.linkIndex("camera_optical")];
}

struct RobotAdapters : ::testing::Test {
  ros::NodeHandle nh;
  vpp_world::TaskConfig config = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml");
  vpp_world::TagSpec tags = vpp_world::loadTagSpec(VPP_CONFIG_DIR "/tags.yaml");
  vpp_world::PartCatalogue parts = vpp_world::loadPartCatalogue(VPP_CONFIG_DIR "/parts.yaml");
  vpp_motion::Kinematics tool{VPP_URDF, "tool"}, camera{VPP_URDF, "camera_optical"};
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener{tf};
  PhaseTimes phases;
  vpp_ros::BoundedCalls calls{10.0, 4, "test"};
  JointMonitor joints{nh, "gripper_finger_left_joint", config.joint_state_max_age};
  ArmClient arm{nh, "arm_controller/follow_joint_trajectory", ArmClientConfig{}, joints, phases, {}};
  double held_gap = -1;
  GripperClient gripper{nh, "gripper_controller/gripper_cmd",      GripperClientConfig{}, joints, phases,
                        {}, [this](double gap) {
        held_gap = gap; }};
  PerceptionClient perception{nh, config, tags, parts, 5.0, calls, phases, arm, tf};
  MotionClient motion{MotionClientConfig{},
                      tool,
                      calls,
                      joints,
                      arm,
                      gripper,
                      phases,
                      [](const std::string&, const std::string&) {}};
  ServoRunner servo{nh,
                    ServoRunnerConfig{},
                    camera,
                    tool,
                    toolToCamera(tool),
                    vpp_test::cube(),
                    tags,
                    perception,
                    joints,
                    arm,
                    phases};

  void SetUp() override {
    ASSERT_TRUE(
        vpp_ros::waitUntil([&] { return joints.ready() && arm.connected() && gripper.connected(); }, 0, 120));
    for (const char* s : {"perception/detect", "vpp_motion/plan_to_joints", "vpp_motion/plan_cartesian"})
      ASSERT_TRUE(ros::service::waitForService(s, ros::Duration(120))) << s;
  }
};

TEST_F(RobotAdapters, ACubeIsSeenApproachedServoedOnGraspedAndLifted) {
  vpp_test::spawnRandom(1, 12);
  const Eigen::Vector3d cube_at = vpp_test::truth().at(0).translation();
  motion.moveJoints(config.q_observe, 0, "observe");
  EXPECT_LT(vpp_motion::linfDistance(joints.joints(), config.q_observe), 0.002) << "the arm ran the plan";
  EXPECT_GT(phases.s[kExecution], 0.5) << "its time counted";
  EXPECT_FALSE(gripper.grip(vpp_world::kGripperStroke, "open")) << "nothing between the fingers";
  EXPECT_FALSE(gripper.holding());

  const vpp_task::ObjectFace seen = perception.detect("look", {}, nullptr);
  EXPECT_LT((seen.centre() - cube_at).norm(), 0.003) << "the face in world, through tf at the frame's stamp";
  EXPECT_EQ(perception.facesSeen().size(), 1u);
  EXPECT_EQ(perception.servoObject(), -1) << "a marked cube";
  ASSERT_TRUE(perception.currentLook()) << "the arm has not moved since the look";

  const vpp_task::ObjectFace top = vpp_task::topFace(seen);
  const Eigen::Isometry3d grasp = vpp_task::graspToolPose(top, tool.tipPose(joints.joints()).linear().col(0));
  const Eigen::Isometry3d pregrasp = vpp_task::backOff(grasp, 0.20);
  motion.moveTool(pregrasp, 0, "pre-grasp");
  EXPECT_FALSE(perception.currentLook()) << "the arm moved";
  EXPECT_LT((tool.tipPose(joints.joints()).translation() - pregrasp.translation()).norm(), 0.002);
  const ServoRun servoed = servo.run(top, pregrasp);
  EXPECT_GE(servoed.iterations, 1);
  EXPECT_LT(servoed.final_rms_px, ServoRunnerConfig{}.rms_goal_px) << "converged on the cube's corners";

  motion.moveLine(vpp_task::backOff(grasp, 0.01), "approach");
  ASSERT_TRUE(gripper.grip(0.0, "close")) << "the fingers stalled on the cube";
  EXPECT_NEAR(held_gap, vpp_test::cube().edge, 0.004) << "the gap they stopped at is the cube's";
  EXPECT_TRUE(gripper.holding());
  EXPECT_TRUE(gripper.closedOnSomething());
  motion.moveLine(vpp_task::backOff(tool.tipPose(joints.joints()), 0.10), "lift");
  EXPECT_TRUE(gripper.holding());
  EXPECT_FALSE(gripper.lostHold());
  EXPECT_GT(vpp_test::truth().at(0).translation().z(), cube_at.z() + 0.08)
      << "the cube came up with the fingers";

  motion.moveLine(vpp_task::backOff(tool.tipPose(joints.joints()), -0.098), "down");
  gripper.release(vpp_test::cube().edge + 0.01, 0.002, "release");
  EXPECT_FALSE(gripper.closedOnSomething());
  EXPECT_EQ(held_gap, -1) << "nothing held after the release";
  arm.stop();
  EXPECT_TRUE(joints.atRest());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_adapters");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
