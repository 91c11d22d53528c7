#include "vpp_task/node/joint_monitor.h"

#include <cmath>

#include "vpp_task/sequence.h"
#include "vpp_world/robot_limits.h"

namespace vpp_task_node {

constexpr std::chrono::milliseconds JointMonitor::kRestWait;

JointMonitor::JointMonitor(ros::NodeHandle& nh, const std::string& finger_joint, double max_age)
    : finger_joint_(finger_joint), max_age_(max_age) {
  sub_ = nh.subscribe("joint_states", 10, &JointMonitor::onJoints, this);
}

void JointMonitor::onJoints(const sensor_msgs::JointState::ConstPtr& m) {
  if (m->name.size() != m->position.size()) return;
  vpp_motion::ArmVector q;
  int found = 0;
  std::lock_guard<std::mutex> l(mutex_);
  const bool velocities = m->velocity.size() == m->name.size();
  bool at_rest = true;
  for (size_t k = 0; k < m->name.size(); ++k) {
    for (int j = 0; j < 7; ++j)
      if (m->name[k] == vpp_world::armJointNames()[j]) {
        q[j] = m->position[k], ++found;
        if (velocities && std::abs(m->velocity[k]) > kRestSpeed) at_rest = false;
      }
    if (m->name[k] == finger_joint_ && std::isfinite(m->position[k])) {
      finger_gap_ = 2 * m->position[k];
      finger_received_ = ros::WallTime::now();
      finger_stamp_ = m->header.stamp;
      // Without velocities the fingers count as still: the gap alone is judged.
      fingers_at_rest_ = !velocities || !(std::abs(2 * m->velocity[k]) > kFingerRestSpeed);
      ++finger_messages_;
    }
  }
  if (found == 7) {  // else a gripper driver's own joint state
    joints_ = q;
    joints_stamp_ = m->header.stamp;
    if (!history_.empty() && m->header.stamp < history_.back().first) history_.clear();  // a clock rewound
    history_.emplace_back(m->header.stamp, q);
    while (!history_.empty() && (m->header.stamp - history_.front().first).toSec() > kHistory)
      history_.pop_front();
    have_joints_ = true;
    // Two states in a row: one alone may be a stopping arm's swing turning back.
    arm_at_rest_ = at_rest && last_state_at_rest_;
    last_state_at_rest_ = at_rest;
    ++joint_messages_;
  }
  cv_.notify_all();
}

vpp_motion::ArmVector JointMonitor::jointsAt(const ros::Time& stamp) {
  std::lock_guard<std::mutex> l(mutex_);
  if (history_.empty()) return joints_;
  if (stamp <= history_.front().first) return history_.front().second;
  for (size_t k = 1; k < history_.size(); ++k) {
    const auto& [t1, q1] = history_[k];
    if (stamp > t1) continue;
    const auto& [t0, q0] = history_[k - 1];
    const double span = (t1 - t0).toSec(), a = span > 0 ? (stamp - t0).toSec() / span : 1.0;
    vpp_motion::ArmVector q;
    for (int j = 0; j < 7; ++j) q[j] = q0[j] + a * (q1[j] - q0[j]);
    return q;
  }
  return history_.back().second;
}

bool JointMonitor::fresh() const {
  if (finger_received_.isZero()) return false;
  return (ros::Time::now() - finger_stamp_).toSec() <= max_age_ ||
         (ros::WallTime::now() - finger_received_).toSec() <= max_age_;
}

vpp_motion::ArmVector JointMonitor::joints() {
  std::lock_guard<std::mutex> l(mutex_);
  if (!have_joints_) throw vpp_task::TaskFailure(vpp_task::Outcome::kNotReady, "no joint states");
  return joints_;
}

double JointMonitor::fingerGap() {
  const auto gap = freshGap();
  if (!gap)
    throw vpp_task::TaskFailure(vpp_task::Outcome::kNotReady,
                                "no recent joint state of the finger joint '" + finger_joint_ + "'");
  return *gap;
}

std::optional<double> JointMonitor::freshGap() {
  std::lock_guard<std::mutex> l(mutex_);
  if (!fresh()) return std::nullopt;
  return finger_gap_;
}

bool JointMonitor::ready() {
  std::lock_guard<std::mutex> l(mutex_);
  return have_joints_ && fresh();
}

bool JointMonitor::atRest() {
  std::lock_guard<std::mutex> l(mutex_);
  return have_joints_ && arm_at_rest_;
}

void JointMonitor::awaitRestingJoints(const ros::Time& ended) {
  std::unique_lock<std::mutex> l(mutex_);
  if (!ended.isZero() && arm_at_rest_ && joints_stamp_ >= ended) return;
  const uint64_t seen = joint_messages_;
  if (!cv_.wait_for(l, kRestWait, [&] { return joint_messages_ > seen && arm_at_rest_; }))
    ROS_WARN("task: no joint state at rest within %.1f s of the motion's end",
             std::chrono::duration<double>(kRestWait).count());
}

void JointMonitor::awaitRestingFingers() {
  std::unique_lock<std::mutex> l(mutex_);
  const uint64_t seen = finger_messages_;
  if (!cv_.wait_for(l, kRestWait, [&] { return finger_messages_ > seen && fingers_at_rest_; }))
    ROS_WARN("task: no finger reading at rest within %.1f s",
             std::chrono::duration<double>(kRestWait).count());
}

}  // namespace vpp_task_node
