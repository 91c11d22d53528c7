// What the node-level rostests share: q_ob from config/task.yaml, and a suite fixture
// holding a node handle, a spinner and a tf listener for the whole suite.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include <vector>

#include "vpp_world/task_config.h"

namespace vpp_test {

inline std::vector<double> observeJoints() {
  const auto q = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  return std::vector<double>(q.begin(), q.end());
}

// The simulated arm to q_ob in 3 s through its trajectory action (a gtest assertion fails
// the caller if it cannot).
inline void moveToObserve() {
  actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction> arm(
      "arm_controller/follow_joint_trajectory", true);
  ASSERT_TRUE(arm.waitForServer(ros::Duration(60)));
  control_msgs::FollowJointTrajectoryGoal g;
  g.trajectory.joint_names = {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3", "iiwa_joint_4",
                              "iiwa_joint_5", "iiwa_joint_6", "iiwa_joint_7"};
  trajectory_msgs::JointTrajectoryPoint p;
  p.positions = observeJoints();
  p.time_from_start = ros::Duration(3.0);
  g.trajectory.points.push_back(p);
  arm.sendGoal(g);
  ASSERT_TRUE(arm.waitForResult(ros::Duration(60)));
  ASSERT_EQ(arm.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
}

class RosSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (nh_) return;
    nh_ = new ros::NodeHandle;
    spinner_ = new ros::AsyncSpinner(2);
    spinner_->start();
    tf_buffer_ = new tf2_ros::Buffer;
    tf_listener_ = new tf2_ros::TransformListener(*tf_buffer_);
  }
  static inline ros::NodeHandle* nh_ = nullptr;
  static inline ros::AsyncSpinner* spinner_ = nullptr;
  static inline tf2_ros::Buffer* tf_buffer_ = nullptr;
  static inline tf2_ros::TransformListener* tf_listener_ = nullptr;
};

}  // namespace vpp_test
