// The workspace's control_msgs are wire-identical to control_msgs 1.5: every generated
// type's md5sum is the one a real ROS system reports (../shared/FACTS.md), so real
// controllers, drivers and clients connect to the simulator and the task.
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <control_msgs/JointTolerance.h>
#include <gtest/gtest.h>
#include <ros/message_traits.h>

namespace {

template <class M>
std::string md5() {
  return ros::message_traits::MD5Sum<M>::value();
}

TEST(ControlMsgs, FollowJointTrajectoryTypesHaveTheRealMd5sums) {
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryAction>(), "bc4f9b743838566551c0390c65f1a248");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionGoal>(), "cff5c1d533bf2f82dd0138d57f4304bb");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionResult>(), "c4fb3b000dc9da4fd99699380efcc5d9");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryActionFeedback>(), "d8920dc4eae9fc107e00999cce4be641");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryGoal>(), "69636787b6ecbde4d61d711979bc7ecb");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryResult>(), "493383b18409bfb604b4e26c676401d2");
  EXPECT_EQ(md5<control_msgs::FollowJointTrajectoryFeedback>(), "10817c60c2486ef6b33e97dcd87f4474");
  EXPECT_EQ(md5<control_msgs::JointTolerance>(), "f544fe9c16cf04547e135dd6063ff5be");
}

TEST(ControlMsgs, GripperCommandTypesHaveTheRealMd5sums) {
  EXPECT_EQ(md5<control_msgs::GripperCommandAction>(), "950b2a6ebe831f5d4f4ceaba3d8be01e");
  EXPECT_EQ(md5<control_msgs::GripperCommandActionGoal>(), "aa581f648a35ed681db2ec0bf7a82bea");
  EXPECT_EQ(md5<control_msgs::GripperCommandActionResult>(), "143702cb2df0f163c5283cedc5efc6b6");
  EXPECT_EQ(md5<control_msgs::GripperCommandActionFeedback>(), "653dff30c045f5e6ff3feb3409f4558d");
  EXPECT_EQ(md5<control_msgs::GripperCommand>(), "680acaff79486f017132a7f198d40f08");
  EXPECT_EQ(md5<control_msgs::GripperCommandGoal>(), "86fd82f4ddc48a4cb6856cfa69217e43");
  EXPECT_EQ(md5<control_msgs::GripperCommandResult>(), "e4cbff56d3562bcf113da5a5adeef91f");
  EXPECT_EQ(md5<control_msgs::GripperCommandFeedback>(), "e4cbff56d3562bcf113da5a5adeef91f");
}

// The result codes a client compares against.
TEST(ControlMsgs, FollowJointTrajectoryErrorCodesAreControlMsgs) {
  using R = control_msgs::FollowJointTrajectoryResult;
  EXPECT_EQ(R::SUCCESSFUL, 0);
  EXPECT_EQ(R::INVALID_GOAL, -1);
  EXPECT_EQ(R::INVALID_JOINTS, -2);
  EXPECT_EQ(R::OLD_HEADER_TIMESTAMP, -3);
  EXPECT_EQ(R::PATH_TOLERANCE_VIOLATED, -4);
  EXPECT_EQ(R::GOAL_TOLERANCE_VIOLATED, -5);
}

}  // namespace
