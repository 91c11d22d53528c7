// The pick_place action: a plain ActionServer with the node's own queue (SimpleActionServer
// orders goals by their stamps, so one goal stamped in wall time, from a client up before
// /use_sim_time, recalls every later goal). Goals are taken in arrival order up to
// max_waiting; a waiting goal canceled is dropped untouched, the running one is told
// (cancelRequested) and ends CANCELED. The ids of the goals taken go on the GoalRecord, and
// the goals of a process that died are answered before the server's first status (which
// would make their clients call them LOST).
#pragma once

#include <actionlib/server/action_server.h>
#include <vpp_msgs/PickPlaceAction.h>

#include <atomic>
#include <mutex>
#include <string>

#include "vpp_task/goal_queue.h"
#include "vpp_task/node/goal_record.h"

namespace vpp_task_node {

class GoalServer {
 public:
  using Server = actionlib::ActionServer<vpp_msgs::PickPlaceAction>;
  using GoalHandle = Server::GoalHandle;

  GoalServer(ros::NodeHandle& nh, int max_waiting, GoalRecord& record);
  ~GoalServer() { close(); }
  // Answers the last process's goals (`settled`: what was done about the one it ran), then
  // takes goals.
  void start(const std::string& settled);
  // The next goal, accepted and running; false once closed.
  bool next(vpp_msgs::PickPlaceGoalConstPtr* goal);
  // The running goal's end: succeeded, canceled (when its client asked) or aborted.
  void finish(const vpp_msgs::PickPlaceResult& result);
  void close() { waiting_.close(); }
  void publishFeedback(const vpp_msgs::PickPlaceFeedback& f);
  bool cancelRequested() const { return cancel_requested_; }

 private:
  void onGoal(GoalHandle goal);
  void onCancel(GoalHandle goal);
  void recordGoals();  // goals_mutex_ held
  void answerOrphans(const std::string& settled);

  ros::NodeHandle nh_;
  GoalRecord& record_;
  Server server_;
  vpp_task::GoalQueue<GoalHandle> waiting_;  // goals taken, not started
  std::mutex goals_mutex_;                   // active_, has_active_, the record's goals
  GoalHandle active_;
  bool has_active_ = false;
  std::atomic<bool> cancel_requested_{false};
  ros::Publisher orphan_pub_;  // the last process's goals' results
};

}  // namespace vpp_task_node
