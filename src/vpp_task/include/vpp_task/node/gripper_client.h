// The gripper's control_msgs/GripperCommand action (the ROS-Industrial 2F-85 server's
// semantics: `stalled` when an object stopped the fingers) and what the fingers hold: an
// object is held while the fingers stay within hold_slip of the gap they stalled at.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <control_msgs/GripperCommandAction.h>

#include <functional>
#include <mutex>
#include <string>

#include "vpp_task/node/joint_monitor.h"
#include "vpp_task/node/phases.h"

namespace vpp_task_node {

struct GripperClientConfig {
  double force = 20;           // N, every goal's max_effort
  double result_timeout = 30;  // s: longest wait for one goal's result
  double hold_slip = 0.005;    // m: fingers this far inside the gap they stalled at have lost it
};

class GripperClient {
 public:
  // `poll` runs at every round of every wait and may throw; `on_hold` is told the gap the
  // fingers stalled at on a close (m), or -1 when a goal leaves nothing held.
  GripperClient(ros::NodeHandle& nh, const std::string& action, const GripperClientConfig& config,
                JointMonitor& joints, PhaseTimes& phases, std::function<void()> poll,
                std::function<void(double)> on_hold);
  bool connected() const { return client_.isServerConnected(); }

  // Fingers to `opening` (m), waited for; true when they stalled on something short of it.
  bool grip(double opening, const std::string& what);
  // Fingers to `opening` without waiting (nothing held afterwards); the next goal replaces it.
  void startGrip(double opening, const std::string& what);
  // Opens to `opening`, returning once the fingers are measured `clear_by` wider than where
  // they stalled on the object (or the goal ended); the goal runs on.
  void release(double opening, double clear_by, const std::string& what);
  // A close that is polled for rather than waited for (a grasp on the move), and whether it
  // has ended: then `holding`, whether the fingers stalled on something short of `opening`.
  void startClose(double opening, const std::string& what);
  bool closeDone(bool* holding);
  // The last close stalled and the fingers, at rest, are still near that gap.
  bool holding();
  // The last close stalled (an object is watched for in transit).
  bool closedOnSomething() const { return stalled_; }
  // A fresh reading with the fingers closed past the held gap by more than hold_slip.
  bool lostHold();
  // The opening a plan request carries (m): a fresh reading, a little wider, or where a
  // running goal is opening them to, if wider; 0 (fully open) without a reading.
  double planningOpening();

 private:
  using Client = actionlib::SimpleActionClient<control_msgs::GripperCommandAction>;
  void send(double opening);

  const GripperClientConfig config_;
  JointMonitor& joints_;
  PhaseTimes& phases_;
  const std::function<void()> poll_;
  const std::function<void(double)> on_hold_;
  Client client_;
  std::mutex mutex_;  // goal_
  double goal_ = 0;   // m: the last goal's opening
  bool sent_ = false;
  bool stalled_ = false;    // the last close stalled on something
  double held_gap_ = 0;     // m, where
  double closing_to_ = -1;  // m: the polled close's opening (-1: none running)
};

}  // namespace vpp_task_node
