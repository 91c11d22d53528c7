// What outlives the task's process, on the parameter server beside the node's own
// parameters: <node>_state/goal_active while a goal runs, <node>_state/held while the
// fingers close on or hold an object, running_goal and waiting_goals (the ids of the goals
// taken and not yet answered). A respawned task reads it to settle the arm and answer the
// goals its clients still wait on.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vpp_task/sequence.h"

namespace vpp_task_node {

class GoalRecord {
 public:
  // Reads what the last process left.
  GoalRecord();
  // The last process died in a goal or holding something.
  bool interrupted() const { return interrupted_; }
  const std::string& orphanRunning() const { return orphan_running_; }
  const std::vector<std::string>& orphanWaiting() const { return orphan_waiting_; }

  const std::optional<vpp_task::HeldObject>& held() const { return held_; }
  void setHeld(const std::optional<vpp_task::HeldObject>& held);
  void setGoalActive(bool active);
  // The goal running ("" for none) and those waiting.
  void setGoals(const std::string& running, const std::vector<std::string>& waiting);

 private:
  bool interrupted_ = false;
  std::string orphan_running_;
  std::vector<std::string> orphan_waiting_;
  std::optional<vpp_task::HeldObject> held_;
};

}  // namespace vpp_task_node
