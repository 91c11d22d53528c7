// The arm's joints and the finger gap from joint_states (the URDF's finger joint is half
// the gap), which may come in parts: an arm driver and a gripper driver each publish their
// own. Its own lock; the waits are bounded in wall time.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "vpp_motion/kinematics.h"

namespace vpp_task_node {

class JointMonitor {
 public:
  // `max_age` (s): a finger reading older than that both in simulated and in wall time is
  // no reading (a fast simulator makes the first short, a stalling one the second).
  JointMonitor(ros::NodeHandle& nh, const std::string& finger_joint, double max_age);
  const std::string& fingerJoint() const { return finger_joint_; }

  // The latest arm joints; throws TaskFailure (kNotReady) before the first.
  vpp_motion::ArmVector joints();
  // The arm at `stamp` (a camera frame's), interpolated between the joint states around it
  // over the last kHistory; the oldest or the latest kept outside them.
  vpp_motion::ArmVector jointsAt(const ros::Time& stamp);
  // The finger gap (m) from a fresh reading; throws TaskFailure (kNotReady) without one.
  double fingerGap();
  // The gap when the reading is fresh.
  std::optional<double> freshGap();
  // Arm joints and a fresh finger reading have arrived.
  bool ready();
  // The latest two joint states have every arm joint slower than kRestSpeed.
  bool atRest();
  // Waits (up to kRestWait of wall time) for a joint state that arrives from now on and
  // shows the arm at rest (when the driver sends velocities): an action's result may
  // overtake the motion's last joint states, and the next motion starts from these. A state
  // at rest already received, stamped at or after `ended` (a trajectory's end, simulated
  // time), is as good: at rest so near the end, the arm is within 0.1 mrad of it.
  void awaitRestingJoints(const ros::Time& ended = ros::Time());
  // Waits (up to kRestWait of wall time) for a finger reading from now on with the fingers still.
  void awaitRestingFingers();

 private:
  void onJoints(const sensor_msgs::JointState::ConstPtr& m);
  bool fresh() const;  // mutex_ held

  static constexpr double kRestSpeed = 0.05;         // rad/s: every arm joint slower is at rest
  static constexpr double kFingerRestSpeed = 0.002;  // m/s of gap change: the fingers are still
  // Wall time: a braking arm comes to rest in about 0.2 s of simulated time, which on a loaded
  // machine's slower simulation can take more than 0.5 s of wall time.
  static constexpr std::chrono::milliseconds kRestWait{3000};

  const std::string finger_joint_;
  const double max_age_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  vpp_motion::ArmVector joints_{};
  bool have_joints_ = false, arm_at_rest_ = false, fingers_at_rest_ = false, last_state_at_rest_ = false;
  ros::Time joints_stamp_;                 // the latest arm joint state's
  static constexpr double kHistory = 1.0;  // s of joint states kept for jointsAt
  std::deque<std::pair<ros::Time, vpp_motion::ArmVector>> history_;
  uint64_t joint_messages_ = 0, finger_messages_ = 0;
  double finger_gap_ = 0;
  ros::WallTime finger_received_;
  ros::Time finger_stamp_;
};

}  // namespace vpp_task_node
