// The arm's control_msgs/FollowJointTrajectory action: planned trajectories run to their
// end (watching a held object on the way), servo velocity steps streamed as short
// trajectories, and the arm brought to rest. Its waits poll on wall time (vpp_ros::waitUntil).
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "vpp_task/node/joint_monitor.h"
#include "vpp_task/node/phases.h"
#include "vpp_task/servo_loop.h"

namespace vpp_task_node {

struct ArmClientConfig {
  double result_timeout = 120;      // s, wall: longest wait for one trajectory's result
  double servo_horizon = 0.1;       // s: each servo step moves this long, then comes to rest
  double servo_acceleration = 4.0;  // rad/s^2
};

class ArmClient {
 public:
  // `poll` runs at every round of every wait and may throw (a canceled goal).
  ArmClient(ros::NodeHandle& nh, const std::string& action, const ArmClientConfig& config,
            JointMonitor& joints, PhaseTimes& phases, std::function<void()> poll);
  bool connected() const { return client_.isServerConnected(); }
  // Trajectories sent, ever: a camera frame is current while none follow it.
  uint64_t goalsSent() const { return goals_; }

  // Runs `t` to its end, its time added to the current phase. With `lost_hold`, it is
  // asked at every round: when it says the object is gone the arm is braked and
  // ObjectDropped thrown. Throws ArmFailure with the controller's code when it refuses or fails.
  void run(const trajectory_msgs::JointTrajectory& t, const std::string& what,
           const std::function<bool()>& lost_hold = {});

  // Servoing streams short trajectories, as a joint_trajectory_controller takes them: each
  // replaces the last at the current setpoint, moves at the commanded velocity for
  // servo_horizon, then comes to rest at servo_acceleration, so a stream that stops ends
  // with the arm still. The command's change per step is limited so that the spline from
  // the last one stays within servo_acceleration too (a cubic that changes velocity by dv
  // over h peaks at 4 dv / h).
  void commandVelocity(const vpp_motion::ArmVector& wanted);
  // Brings the arm to rest near where it is (from a servo's velocity, at servo_acceleration).
  void stop();
  // Brings the arm to rest from a planned trajectory: cancelled, the controller brakes
  // along the way it was going within its acceleration limit (joint_trajectory_controller's
  // stop trajectory), then holds.
  void brake();

 private:
  using Client = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
  void send(const control_msgs::FollowJointTrajectoryGoal& g);
  void sendServoTrajectory(const std::vector<vpp_task::ServoWaypoint>& points);
  bool waitDone(double sim_timeout, double wall_timeout, const std::function<void()>& check = {});

  // s: a joint state this long before a trajectory's end, at rest, is taken as its end (at
  // the 8 rad/s^2 the trajectories brake at, 0.005 s out is 0.04 rad/s and 0.1 mrad away).
  static constexpr double kEndSlack = 0.005;
  static constexpr double kCancelWait = 5.0;  // s, wall: for the controller to end a canceled goal

  const ArmClientConfig config_;
  JointMonitor& joints_;
  PhaseTimes& phases_;
  const std::function<void()> poll_;
  Client client_;
  std::atomic<bool> sent_{false};  // cancelGoal before any goal is an error
  std::atomic<uint64_t> goals_{0};
  vpp_motion::ArmVector servo_velocity_{};  // rad/s, the last servo command
};

}  // namespace vpp_task_node
