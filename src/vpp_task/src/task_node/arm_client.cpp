#include "vpp_task/node/arm_client.h"

#include <algorithm>

#include "vpp_ros/waits.h"
#include "vpp_task/sequence.h"
#include "vpp_world/robot_limits.h"

namespace vpp_task_node {

ArmClient::ArmClient(ros::NodeHandle& nh, const std::string& action, const ArmClientConfig& config,
                     JointMonitor& joints, PhaseTimes& phases, std::function<void()> poll)
    : config_(config), joints_(joints), phases_(phases), poll_(std::move(poll)), client_(nh, action, true) {}

void ArmClient::send(const control_msgs::FollowJointTrajectoryGoal& g) {
  client_.sendGoal(g);
  sent_ = true;
  ++goals_;
}

bool ArmClient::waitDone(double sim_timeout, double wall_timeout, const std::function<void()>& check) {
  return vpp_ros::waitUntil([&] { return client_.getState().isDone(); }, sim_timeout, wall_timeout,
                            [&] {
                              if (poll_) poll_();
                              if (check) check();
                            });
}

void ArmClient::run(const trajectory_msgs::JointTrajectory& t, const std::string& what,
                    const std::function<bool()>& lost_hold) {
  const double t0 = now();
  control_msgs::FollowJointTrajectoryGoal g;
  g.trajectory = t;
  send(g);
  // Where the trajectory ends, less one joint-state period (a reading at rest then counts).
  const ros::Time ends = ros::Time::now() +
                         (t.points.empty() ? ros::Duration(0) : t.points.back().time_from_start) -
                         ros::Duration(kEndSlack);
  const bool done = waitDone(0, config_.result_timeout, [&] {
    if (lost_hold && lost_hold()) {
      brake();
      throw vpp_task::ObjectDropped(what +
                                    ": the cube slipped out of the gripper; the arm was brought to rest");
    }
  });
  if (!done) {
    client_.cancelGoal();
    throw vpp_task::TaskFailure(vpp_task::Outcome::kArmFailed, what + ": the arm did not finish");
  }
  const auto r = client_.getResult();
  const actionlib::SimpleClientGoalState state = client_.getState();
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED || r->error_code != 0) {
    const std::string why = r->error_string.empty() ? state.getText() : r->error_string;
    throw vpp_task::ArmFailure(what + ": the arm refused or failed (" + state.toString() + "): " + why,
                               r->error_code);
  }
  joints_.awaitRestingJoints(ends);
  phases_.s[phases_.current] += now() - t0;
}

void ArmClient::commandVelocity(const vpp_motion::ArmVector& wanted) {
  if (client_.getState() == actionlib::SimpleClientGoalState::REJECTED)
    ROS_WARN_THROTTLE(1, "task: a servo step was refused: %s", client_.getState().getText().c_str());
  const vpp_motion::ArmVector q = joints_.joints();
  const double dv = config_.servo_acceleration * config_.servo_horizon / 4;
  for (int j = 0; j < 7; ++j)
    servo_velocity_[j] = std::clamp(wanted[j], servo_velocity_[j] - dv, servo_velocity_[j] + dv);
  sendServoTrajectory(vpp_task::servoStepTrajectory(q, servo_velocity_, config_.servo_horizon,
                                                    config_.servo_horizon, config_.servo_acceleration));
}

void ArmClient::sendServoTrajectory(const std::vector<vpp_task::ServoWaypoint>& points) {
  control_msgs::FollowJointTrajectoryGoal g;
  g.trajectory.joint_names = vpp_world::armJointNames();
  for (const vpp_task::ServoWaypoint& w : points) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions.assign(w.position.begin(), w.position.end());
    p.velocities.assign(w.velocity.begin(), w.velocity.end());
    p.time_from_start = ros::Duration(w.time);
    g.trajectory.points.push_back(p);
  }
  send(g);
}

void ArmClient::stop() {
  vpp_motion::ArmVector q;
  try {
    q = joints_.joints();
  } catch (const vpp_task::TaskFailure&) {
    // No joint state to stop from: the controller holds where it is.
    if (sent_) client_.cancelGoal();
    return;
  }
  // Already still: the last goal (a servo step ends at rest) is done and the joints rest.
  if (sent_ && client_.getState().isDone() && joints_.atRest()) {
    servo_velocity_ = vpp_motion::ArmVector{};
    return;
  }
  if (std::all_of(servo_velocity_.begin(), servo_velocity_.end(), [](double v) { return v == 0; })) {
    brake();
    return;
  }
  const auto points =
      vpp_task::servoStepTrajectory(q, servo_velocity_, 0, config_.servo_horizon, config_.servo_acceleration);
  servo_velocity_ = vpp_motion::ArmVector{};
  sendServoTrajectory(points);
  waitDone(points.back().time + 0.5, points.back().time + 5.0);
  joints_.awaitRestingJoints();
}

void ArmClient::brake() {
  if (!sent_) {
    joints_.awaitRestingJoints();
    return;
  }
  client_.cancelGoal();
  // The controller brakes from where it is when it takes the cancel: until it says the goal
  // is done, a state at rest may be one from before a trajectory it has yet to start.
  if (!vpp_ros::waitUntil([&] { return client_.getState().isDone(); }, 0, kCancelWait))
    ROS_WARN("task: the arm's controller did not end the canceled trajectory within %.1f s", kCancelWait);
  joints_.awaitRestingJoints();
}

}  // namespace vpp_task_node
