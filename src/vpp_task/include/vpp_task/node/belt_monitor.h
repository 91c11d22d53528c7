// The conveyor's encoder: the latest reading of the belt joint on a sensor_msgs/JointState
// topic (vpp_sim's conveyor/joint_states; a real cell's encoder driver), its own lock.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <mutex>
#include <optional>
#include <string>

#include "vpp_task/moving_grasp.h"

namespace vpp_task_node {

class BeltMonitor {
 public:
  // An empty `topic`: no encoder (latest() is always empty).
  BeltMonitor(ros::NodeHandle& nh, const std::string& topic, const std::string& joint);
  // The latest reading, if one came within `max_age` s of simulated (or wall) time.
  std::optional<vpp_task::BeltReading> latest(double max_age = 0.5);
  bool enabled() const { return !topic_.empty(); }

 private:
  void onState(const sensor_msgs::JointState::ConstPtr& m);
  const std::string topic_, joint_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  std::optional<vpp_task::BeltReading> latest_;
  ros::WallTime received_;
};

}  // namespace vpp_task_node
