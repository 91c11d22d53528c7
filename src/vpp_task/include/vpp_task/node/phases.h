// The goal's time by phase (simulated seconds), as PickPlace's phase_time reports it.
#pragma once

#include <ros/time.h>

#include <array>

namespace vpp_task_node {

enum Phase { kPerception = 0, kPlanning, kExecution, kManipulation, kServoing, kPhases };

struct PhaseTimes {
  std::array<double, kPhases> s{};
  Phase current = kExecution;  // what a trajectory now running counts as
  void clear() { s.fill(0); }
};

inline double now() { return ros::Time::now().toSec(); }

}  // namespace vpp_task_node
