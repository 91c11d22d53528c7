#include "vpp_sim/camera_schedule.h"

namespace vpp_sim {

void CameraSchedule::subscriberConnected(const std::string& node) { ++subscribers_[node]; }

void CameraSchedule::subscriberDisconnected(const std::string& node) {
  auto it = subscribers_.find(node);
  if (it == subscribers_.end()) return;
  if (--it->second <= 0) subscribers_.erase(it);
}

void CameraSchedule::demand(const std::string& node, bool active, double not_before) {
  demands_[node] = Demand{active, not_before};
}

bool CameraSchedule::streaming() const {
  for (const auto& s : subscribers_) {
    if (!demands_.count(s.first)) return true;
  }
  return false;
}

bool CameraSchedule::wants(double t) const {
  if (streaming()) return true;
  for (const auto& d : demands_) {
    // A demand counts only while its node is still connected to the images.
    if (d.second.active && t >= d.second.not_before && subscribers_.count(d.first)) return true;
  }
  return false;
}

}  // namespace vpp_sim
