#include "vpp_task/node/goal_record.h"

#include <ros/ros.h>

namespace vpp_task_node {

namespace {

ros::NodeHandle record() { return ros::NodeHandle(ros::this_node::getName() + "_state"); }

}  // namespace

GoalRecord::GoalRecord() {
  ros::NodeHandle pnh = record();
  bool active = false;
  pnh.param("goal_active", active, false);
  pnh.param("running_goal", orphan_running_, std::string());
  pnh.param("waiting_goals", orphan_waiting_, std::vector<std::string>());
  std::vector<double> numbers;
  if (pnh.getParam("held", numbers)) {
    vpp_task::HeldObject h;
    if (vpp_task::HeldObject::fromNumbers(numbers, &h))
      held_ = h;
    else
      ROS_WARN("task_node: %s is not 26 finite numbers; ignored", pnh.resolveName("held").c_str());
  }
  interrupted_ = active || held_.has_value();
}

void GoalRecord::setHeld(const std::optional<vpp_task::HeldObject>& held) {
  held_ = held;
  ros::NodeHandle pnh = record();
  if (held)
    pnh.setParam("held", held->toNumbers());
  else if (pnh.hasParam("held"))
    pnh.deleteParam("held");
}

void GoalRecord::setGoalActive(bool active) {
  if (active)
    record().setParam("goal_active", true);
  else
    record().deleteParam("goal_active");
}

void GoalRecord::setGoals(const std::string& running, const std::vector<std::string>& waiting) {
  ros::NodeHandle pnh = record();
  if (!running.empty())
    pnh.setParam("running_goal", running);
  else
    pnh.deleteParam("running_goal");
  if (waiting.empty())
    pnh.deleteParam("waiting_goals");
  else
    pnh.setParam("waiting_goals", waiting);
}

}  // namespace vpp_task_node
