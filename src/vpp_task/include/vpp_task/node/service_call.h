// A bounded service call of the task (vpp_ros::BoundedCalls::callTwice) that throws a
// TaskFailure naming the step when neither call is answered.
#pragma once

#include <string>

#include "vpp_ros/bounded_calls.h"
#include "vpp_task/sequence.h"

namespace vpp_task_node {

template <class Service>
void callService(vpp_ros::BoundedCalls& calls, const std::string& name, Service& s, const std::string& what) {
  std::string why;
  if (!calls.callTwice(name, s, &why))
    throw vpp_task::TaskFailure(vpp_task::Outcome::kNotReady,
                                what + ": the call to " + name + " failed twice (" + why + ")");
}

}  // namespace vpp_task_node
