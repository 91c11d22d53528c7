#include "vpp_task/node/belt_monitor.h"

#include <cmath>

namespace vpp_task_node {

BeltMonitor::BeltMonitor(ros::NodeHandle& nh, const std::string& topic, const std::string& joint)
    : topic_(topic), joint_(joint) {
  if (!topic_.empty()) sub_ = nh.subscribe(topic_, 20, &BeltMonitor::onState, this);
}

void BeltMonitor::onState(const sensor_msgs::JointState::ConstPtr& m) {
  for (size_t k = 0; k < m->name.size(); ++k) {
    if (m->name[k] != joint_) continue;
    if (k >= m->position.size() || !std::isfinite(m->position[k])) {
      ROS_WARN_THROTTLE(5, "task: %s: the belt joint '%s' has no position; ignored", topic_.c_str(),
                        joint_.c_str());
      return;
    }
    vpp_task::BeltReading r;
    r.stamp = m->header.stamp.toSec();
    r.travel = m->position[k];
    r.speed = k < m->velocity.size() && std::isfinite(m->velocity[k]) ? m->velocity[k] : 0.0;
    std::lock_guard<std::mutex> l(mutex_);
    latest_ = r;
    received_ = ros::WallTime::now();
    return;
  }
}

std::optional<vpp_task::BeltReading> BeltMonitor::latest(double max_age) {
  std::lock_guard<std::mutex> l(mutex_);
  if (!latest_) return std::nullopt;
  const bool fresh = ros::Time::now().toSec() - latest_->stamp <= max_age ||
                     (ros::WallTime::now() - received_).toSec() <= max_age;
  return fresh ? latest_ : std::nullopt;
}

}  // namespace vpp_task_node
