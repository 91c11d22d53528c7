// Waits that end whatever the clock does: polled on wall time (actionlib's and ROS's own
// waits count ros::Time, which stands still with a stalled simulated clock), bounded both
// in simulated and in wall time.
#pragma once

#include <functional>

namespace vpp_ros {

// Polls `done` every 5 ms until it holds (true), or `sim_timeout` s of ros::Time (0: no
// bound) or `wall_timeout` s of wall time have passed, or ROS shuts down (false). `poll`
// runs at every round before the bounds are checked and may throw to end the wait.
bool waitUntil(const std::function<bool()>& done, double sim_timeout, double wall_timeout,
               const std::function<void()>& poll = {});

}  // namespace vpp_ros
