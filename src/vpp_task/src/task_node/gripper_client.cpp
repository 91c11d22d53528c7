#include "vpp_task/node/gripper_client.h"

#include <algorithm>

#include "vpp_ros/waits.h"
#include "vpp_task/sequence.h"
#include "vpp_world/gripper_rating.h"

namespace vpp_task_node {

using vpp_task::Outcome;
using vpp_task::TaskFailure;

GripperClient::GripperClient(ros::NodeHandle& nh, const std::string& action,
                             const GripperClientConfig& config, JointMonitor& joints, PhaseTimes& phases,
                             std::function<void()> poll, std::function<void(double)> on_hold)
    : config_(config),
      joints_(joints),
      phases_(phases),
      poll_(std::move(poll)),
      on_hold_(std::move(on_hold)),
      client_(nh, action, true) {}

void GripperClient::send(double opening) {
  control_msgs::GripperCommandGoal g;
  g.command.position = opening;
  g.command.max_effort = config_.force;
  {
    std::lock_guard<std::mutex> l(mutex_);
    goal_ = opening;
  }
  client_.sendGoal(g);
  sent_ = true;
}

void GripperClient::startGrip(double opening, const std::string& what) {
  stalled_ = false;
  on_hold_(-1);
  send(opening);
  ROS_DEBUG("task: %s: %.1f mm, not waited for", what.c_str(), opening * 1e3);
}

void GripperClient::release(double opening, double clear_by, const std::string& what) {
  const double t0 = now();
  const double clear_at = std::min(held_gap_ + clear_by, opening);
  startGrip(opening, what);
  const auto clear = [&] {
    const auto gap = joints_.freshGap();
    return gap && *gap >= clear_at;
  };
  const bool ended = vpp_ros::waitUntil([&] { return clear() || client_.getState().isDone(); },
                                        config_.result_timeout, config_.result_timeout, poll_);
  if (!ended)
    throw TaskFailure(Outcome::kGripperFailed, what + ": the fingers did not open clear of the object");
  if (!clear() && client_.getState() != actionlib::SimpleClientGoalState::SUCCEEDED)
    throw TaskFailure(Outcome::kGripperFailed,
                      what + ": the gripper refused or failed: " + client_.getState().getText());
  phases_.s[kManipulation] += now() - t0;
}

bool GripperClient::grip(double opening, const std::string& what) {
  const double t0 = now();
  send(opening);
  if (!vpp_ros::waitUntil([&] { return client_.getState().isDone(); }, config_.result_timeout,
                          config_.result_timeout, poll_))
    throw TaskFailure(Outcome::kGripperFailed, what + ": the gripper did not finish");
  if (client_.getState() != actionlib::SimpleClientGoalState::SUCCEEDED)
    throw TaskFailure(Outcome::kGripperFailed,
                      what + ": the gripper refused or failed: " + client_.getState().getText());
  phases_.s[kManipulation] += now() - t0;
  // Stalled short of the commanded gap while closing: something is between the fingers,
  // and the fingers hold it as long as they stay near the gap they stalled at.
  const control_msgs::GripperCommandResult result = *client_.getResult();
  stalled_ = result.stalled && result.position > opening;
  if (stalled_) {
    held_gap_ = result.position;
    ROS_INFO("task: %s: the fingers stopped on something %.1f mm apart", what.c_str(), held_gap_ * 1e3);
  }
  on_hold_(stalled_ ? held_gap_ : -1);
  return stalled_;
}

void GripperClient::startClose(double opening, const std::string& what) {
  stalled_ = false;
  on_hold_(-1);
  send(opening);
  closing_to_ = opening;
  ROS_DEBUG("task: %s: closing to %.1f mm, polled", what.c_str(), opening * 1e3);
}

bool GripperClient::closeDone(bool* holding) {
  if (closing_to_ < 0 || !client_.getState().isDone()) return false;
  const double opening = closing_to_;
  closing_to_ = -1;
  const auto result = client_.getResult();
  stalled_ = client_.getState() == actionlib::SimpleClientGoalState::SUCCEEDED && result && result->stalled &&
             result->position > opening;
  if (stalled_) held_gap_ = result->position;
  on_hold_(stalled_ ? held_gap_ : -1);
  *holding = stalled_;
  return true;
}

bool GripperClient::holding() {
  if (!stalled_) return false;
  joints_.awaitRestingFingers();
  const bool held = joints_.fingerGap() >= held_gap_ - config_.hold_slip;
  if (!held) on_hold_(-1);
  return held;
}

bool GripperClient::lostHold() {
  const auto gap = joints_.freshGap();
  return gap && *gap < held_gap_ - config_.hold_slip;
}

double GripperClient::planningOpening() {
  const bool opening = sent_ && !client_.getState().isDone();
  const auto gap = joints_.freshGap();
  if (!gap) return 0.0;
  double goal;
  {
    std::lock_guard<std::mutex> l(mutex_);
    goal = goal_;
  }
  return std::clamp(std::max(*gap + 0.002, opening ? goal : 0.0), 0.001, vpp_world::kGripperStroke);
}

}  // namespace vpp_task_node
