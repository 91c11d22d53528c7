// vpp_motion's planning services (plan_to_joints, plan_to_pose, plan_cartesian,
// plan_sequence), each plan run on the arm from where the arm is (the task's own joint
// states, fresh after each motion; the planner's may lag). Every request carries the
// objects seen beside the one picked and the fingers' opening.
#pragma once

#include <vpp_msgs/Box.h>
#include <vpp_msgs/MotionPlan.h>
#include <vpp_msgs/PlanOptions.h>

#include <functional>
#include <string>
#include <vector>

#include "vpp_motion/kinematics.h"
#include "vpp_ros/bounded_calls.h"
#include "vpp_task/node/arm_client.h"
#include "vpp_task/node/gripper_client.h"
#include "vpp_task/node/joint_monitor.h"
#include "vpp_task/node/phases.h"
#include "vpp_task/sequence.h"

namespace vpp_task_node {

struct MotionClientConfig {
  double line_speed_scale = 1.0;  // of the straight lines' velocities
  double back_off = 0.05;         // m: straight back along the tool before a plan asked again
};

class MotionClient {
 public:
  // `feedback` tells the goal's client (it may throw: a canceled goal).
  MotionClient(const MotionClientConfig& config, const vpp_motion::Kinematics& tool,
               vpp_ros::BoundedCalls& calls, JointMonitor& joints, ArmClient& arm, GripperClient& gripper,
               PhaseTimes& phases, std::function<void(const std::string&, const std::string&)> feedback);

  // Planned moves keep the planner's margin; holding an object, the planner holds a cube
  // of `held_edge`. A joint-space plan refused because the arm starts closer than the
  // margin to something is asked again after back_off straight back along the tool axis.
  void moveJoints(const vpp_motion::ArmVector& goal, double held_edge, const std::string& what);
  void moveTool(const Eigen::Isometry3d& pose, double held_edge, const std::string& what);
  // Straight lines: approach, grasp and release happen near surfaces (margin 0).
  void moveLine(const Eigen::Isometry3d& pose, const std::string& what);
  // One plan_sequence request, run as one trajectory. Its time is the execution phase's,
  // the straight lines' share of it manipulation's.
  void moveBlended(const std::vector<vpp_task::TaskPorts::Move>& moves, const std::string& what);
  // The objects every later plan keeps clear of (boxes of their extents), until replaced.
  void setObstacles(const std::vector<vpp_task::ObjectFace>& objects);

 private:
  template <class PlanService>
  void planAndRun(const char* service, PlanService& s, Phase phase, const std::string& what);
  void fillScene(vpp_msgs::PlanOptions* o);
  void checkPlan(const vpp_msgs::MotionPlan& p, const std::string& what, double t0);
  void run(const trajectory_msgs::JointTrajectory& t, const std::string& what);

  const MotionClientConfig config_;
  const vpp_motion::Kinematics& tool_;
  vpp_ros::BoundedCalls& calls_;
  JointMonitor& joints_;
  ArmClient& arm_;
  GripperClient& gripper_;
  PhaseTimes& phases_;
  const std::function<void(const std::string&, const std::string&)> feedback_;
  std::vector<vpp_msgs::Box> obstacles_;
};

}  // namespace vpp_task_node
