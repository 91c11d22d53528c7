#include "vpp_ros/bounded_calls.h"

#include "vpp_ros/waits.h"

namespace vpp_ros {

int BoundedCalls::abandoned(const std::string& name) { return abandonedCounter(name)->load(); }

void BoundedCalls::forget(const std::string& name) {
  std::lock_guard<std::mutex> l(mutex_);
  clients_.erase(name);
}

std::shared_ptr<std::atomic<int>> BoundedCalls::abandonedCounter(const std::string& name) {
  std::lock_guard<std::mutex> l(mutex_);
  auto& c = abandoned_[name];
  if (!c) c = std::make_shared<std::atomic<int>>(0);
  return c;
}

bool waitUntil(const std::function<bool()>& done, double sim_timeout, double wall_timeout,
               const std::function<void()>& poll) {
  const ros::Time t0 = ros::Time::now();
  const ros::WallTime w0 = ros::WallTime::now();
  while (ros::ok()) {
    if (done()) return true;
    if (poll) poll();
    if (sim_timeout > 0 && (ros::Time::now() - t0).toSec() > sim_timeout) return false;
    if ((ros::WallTime::now() - w0).toSec() > wall_timeout) return false;
    ros::WallDuration(0.005).sleep();
  }
  return false;
}

}  // namespace vpp_ros
