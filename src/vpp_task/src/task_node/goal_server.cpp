#include "vpp_task/node/goal_server.h"

#include <memory>
#include <set>

namespace vpp_task_node {

GoalServer::GoalServer(ros::NodeHandle& nh, int max_waiting, GoalRecord& record)
    : nh_(nh),
      record_(record),
      server_(
          nh, "pick_place", [this](GoalHandle g) { onGoal(g); }, [this](GoalHandle g) { onCancel(g); },
          false),
      waiting_(max_waiting) {}

void GoalServer::start(const std::string& settled) {
  answerOrphans(settled);
  server_.start();
  ROS_INFO("task_node: ready (pick_place action)");
}

bool GoalServer::next(vpp_msgs::PickPlaceGoalConstPtr* goal) {
  GoalHandle g;
  if (!waiting_.pop(&g)) return false;
  std::lock_guard<std::mutex> l(goals_mutex_);
  active_ = g;
  has_active_ = true;
  g.setAccepted();
  recordGoals();
  *goal = g.getGoal();
  return true;
}

void GoalServer::finish(const vpp_msgs::PickPlaceResult& result) {
  std::lock_guard<std::mutex> l(goals_mutex_);
  if (cancel_requested_ && !result.success) {
    vpp_msgs::PickPlaceResult canceled = result;
    canceled.error_code = vpp_msgs::PickPlaceResult::CANCELED;
    active_.setCanceled(canceled, result.message);
  } else if (result.success) {
    active_.setSucceeded(result);
  } else {
    active_.setAborted(result, result.message);
  }
  has_active_ = false;
  cancel_requested_ = false;
  active_ = GoalHandle();
  recordGoals();
}

void GoalServer::publishFeedback(const vpp_msgs::PickPlaceFeedback& f) {
  std::lock_guard<std::mutex> l(goals_mutex_);
  if (has_active_) active_.publishFeedback(f);
}

void GoalServer::recordGoals() {
  record_.setGoals(has_active_ ? active_.getGoalID().id : "", waiting_.ids());
}

void GoalServer::onGoal(GoalHandle goal) {
  std::lock_guard<std::mutex> l(goals_mutex_);
  const std::string id = goal.getGoalID().id;
  const std::size_t ahead = waiting_.ids().size() + (has_active_ ? 1 : 0);
  if (!waiting_.push(id, goal)) {
    vpp_msgs::PickPlaceResult r;
    r.verified_err = -1;
    r.error_code = vpp_msgs::PickPlaceResult::QUEUE_FULL;
    r.message =
        "refused: " + std::to_string(ahead) + " goals are already running or waiting (~max_waiting_goals)";
    ROS_WARN("task: goal %s %s", id.c_str(), r.message.c_str());
    goal.setRejected(r, r.message);
    return;
  }
  recordGoals();
  if (ahead > 0) ROS_INFO("task: goal %s waits behind %zu", id.c_str(), ahead);
}

void GoalServer::onCancel(GoalHandle goal) {
  std::lock_guard<std::mutex> l(goals_mutex_);
  GoalHandle waiting;
  if (waiting_.remove(goal.getGoalID().id, &waiting)) {
    vpp_msgs::PickPlaceResult r;
    r.verified_err = -1;
    r.error_code = vpp_msgs::PickPlaceResult::CANCELED;
    r.message = "canceled before it started: nothing was done";
    waiting.setCanceled(r, r.message);
    recordGoals();
  } else if (has_active_ && active_.getGoalID().id == goal.getGoalID().id) {
    cancel_requested_ = true;
    ROS_WARN("task: goal %s canceled: it stops at its next step", goal.getGoalID().id.c_str());
  }
}

void GoalServer::answerOrphans(const std::string& settled) {
  const std::string& running = record_.orphanRunning();
  const std::vector<std::string>& waiting = record_.orphanWaiting();
  if (running.empty() && waiting.empty()) return;
  // Answered once every client of those goals (its node named in the goal's id) has
  // connected, or after 3 s.
  std::set<std::string> callers;
  for (const auto& id : waiting) callers.insert(vpp_task::goalCaller(id));
  if (!running.empty()) callers.insert(vpp_task::goalCaller(running));
  callers.erase("");
  struct Connected {
    std::mutex mutex;
    std::set<std::string> names;
  };
  const auto connected = std::make_shared<Connected>();  // outlives this call with the publisher
  orphan_pub_ = nh_.advertise<vpp_msgs::PickPlaceActionResult>(
      "pick_place/result", 10, [connected](const ros::SingleSubscriberPublisher& p) {
        std::lock_guard<std::mutex> l(connected->mutex);
        connected->names.insert(p.getSubscriberName());
      });
  auto allConnected = [&] {
    std::lock_guard<std::mutex> l(connected->mutex);
    if (connected->names.empty()) return false;
    for (const auto& c : callers)
      if (!connected->names.count(c)) return false;
    return true;
  };
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(3);
  while (ros::ok() && !allConnected() && ros::WallTime::now() < give_up) ros::WallDuration(0.02).sleep();
  auto answer = [this](const std::string& id, const std::string& text) {
    vpp_msgs::PickPlaceActionResult m;
    m.header.stamp = ros::Time::now();
    m.status.goal_id.id = id;
    m.status.status = actionlib_msgs::GoalStatus::ABORTED;
    m.status.text = text;
    m.result.success = false;
    m.result.error_code = vpp_msgs::PickPlaceResult::INTERRUPTED;
    m.result.message = text;
    m.result.verified_err = -1;
    orphan_pub_.publish(m);
    ROS_WARN("task: goal %s of the last process: %s", id.c_str(), text.c_str());
  };
  if (!running.empty()) answer(running, "the task node was restarted during this goal; " + settled);
  for (const auto& id : waiting)
    answer(id, "the task node was restarted before this goal started: nothing was done; send it again");
  record_.setGoals("", {});
}

}  // namespace vpp_task_node
