// What the node-level rostests share: q_ob from config/task.yaml, and a suite fixture
// holding a node handle, a spinner and a tf listener for the whole suite.
#pragma once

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
