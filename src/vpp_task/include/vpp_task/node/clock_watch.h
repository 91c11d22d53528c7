// A simulated clock that has not moved for kStall of wall time since it was last seen
// moving is reported once, and reported again when it moves.
#pragma once

#include <ros/time.h>

#include <cstdio>
#include <optional>
#include <string>

namespace vpp_task_node {

class ClockWatch {
 public:
  static constexpr double kStall = 1.0;  // s of wall time without a /clock tick
  // What to report now, if anything.
  std::optional<std::string> poll() {
    const ros::Time t = ros::Time::now();
    const ros::WallTime w = ros::WallTime::now();
    char buf[160];
    if (t != seen_) {
      const bool was_stalled = stalled_;
      const double stood = (w - seen_wall_).toSec();
      seen_ = t, seen_wall_ = w, stalled_ = false;
      if (!was_stalled) return std::nullopt;
      std::snprintf(buf, sizeof buf, "the simulated clock moves again after %.1f s of wall time; going on",
                    stood);
      return std::string(buf);
    }
    if (stalled_ || (w - seen_wall_).toSec() <= kStall) return std::nullopt;
    stalled_ = true;
    std::snprintf(buf, sizeof buf,
                  "the simulated clock has stood still for %.1f s of wall time; waiting for it (the arm "
                  "moves only as it does)",
                  kStall);
    return std::string(buf);
  }

 private:
  ros::Time seen_;
  ros::WallTime seen_wall_;
  bool stalled_ = false;
};

}  // namespace vpp_task_node
