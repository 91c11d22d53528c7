// Evaluation only (make bench-task, make bench-chaos): what the simulator says of the robot
// against the scene, from its ground truth and joint states. The task never includes this.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <vpp_msgs/SceneContacts.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "vpp_world/robot_limits.h"

namespace vpp_eval {

// The simulator's count of the robot's contacts with the scene (ground_truth/scene_contacts).
class SceneContacts {
 public:
  explicit SceneContacts(ros::NodeHandle& nh)
      : sub_(nh.subscribe("ground_truth/scene_contacts", 10, &SceneContacts::onContacts, this)) {}
  // The count now and the last pair, from a message stamped at or after `after`; false when
  // none comes within 10 s of wall time.
  bool read(const ros::Time& after, uint64_t* count, std::string* last) {
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(10);
    while (ros::ok() && ros::WallTime::now() < give_up) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (seen_ && stamp_ >= after) {
          *count = count_, *last = last_;
          return true;
        }
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

 private:
  void onContacts(const vpp_msgs::SceneContacts::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex_);
    seen_ = true, stamp_ = m->header.stamp, count_ = m->count, last_ = m->last;
  }
  ros::Subscriber sub_;
  std::mutex mutex_;
  bool seen_ = false;
  ros::Time stamp_;
  uint64_t count_ = 0;
  std::string last_;
};

// Joint states beyond the URDF's limits (position, or velocity by more than `slack`), counted
// per joint state since the last reset, the worst described; and the largest measured speed
// as a fraction of its limit (the simulated arm's PD servo overshoots its setpoint's speed,
// which the simulator holds within the limits).
class JointLimitWatch {
 public:
  JointLimitWatch(ros::NodeHandle& nh, const std::vector<vpp_world::JointLimit>& limits, double slack = 0.01)
      : limits_(limits),
        slack_(slack),
        sub_(nh.subscribe("joint_states", 50, &JointLimitWatch::onJoints, this)) {}

  void reset() {
    std::lock_guard<std::mutex> l(mutex_);
    count_ = 0, worst_ = 0, worst_text_.clear(), max_speed_ratio_ = 0;
  }
  double maxSpeedRatio() {
    std::lock_guard<std::mutex> l(mutex_);
    return max_speed_ratio_;
  }
  int count(std::string* worst) {
    std::lock_guard<std::mutex> l(mutex_);
    *worst = worst_text_;
    return count_;
  }

 private:
  void onJoints(const sensor_msgs::JointState::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex_);
    bool beyond = false;
    for (size_t k = 0; k < m->name.size() && k < m->position.size(); ++k)
      for (const auto& lim : limits_) {
        if (lim.name != m->name[k]) continue;
        const double q = m->position[k];
        const double over_q = std::max(lim.lower - q, q - lim.upper);
        const double v = k < m->velocity.size() ? std::abs(m->velocity[k]) : 0.0;
        max_speed_ratio_ = std::max(max_speed_ratio_, v / lim.velocity);
        const double over_v = v / lim.velocity - (1 + slack_);
        if (over_q > 1e-4 || over_v > 0) {
          beyond = true;
          const double badness = std::max(over_q, over_v);
          if (badness > worst_) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%s at %.4f rad, %.3f rad/s (limits [%.4f, %.4f], %.3f rad/s)",
                          lim.name.c_str(), q, v, lim.lower, lim.upper, lim.velocity);
            worst_ = badness, worst_text_ = buf;
          }
        }
      }
    count_ += beyond;
  }

  std::vector<vpp_world::JointLimit> limits_;
  double slack_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  int count_ = 0;
  double worst_ = 0, max_speed_ratio_ = 0;
  std::string worst_text_;
};

}  // namespace vpp_eval
