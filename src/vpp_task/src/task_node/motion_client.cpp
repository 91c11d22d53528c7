#include "vpp_task/node/motion_client.h"

#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/PlanCartesian.h>
#include <vpp_msgs/PlanSequence.h>
#include <vpp_msgs/PlanToJoints.h>
#include <vpp_msgs/PlanToPose.h>

#include <algorithm>
#include <cstdio>

#include "vpp_task/grasp.h"
#include "vpp_task/node/service_call.h"
#include "vpp_task/part_grasp.h"

namespace vpp_task_node {

MotionClient::MotionClient(const MotionClientConfig& config, const vpp_motion::Kinematics& tool,
                           vpp_ros::BoundedCalls& calls, JointMonitor& joints, ArmClient& arm,
                           GripperClient& gripper, PhaseTimes& phases,
                           std::function<void(const std::string&, const std::string&)> feedback)
    : config_(config),
      tool_(tool),
      calls_(calls),
      joints_(joints),
      arm_(arm),
      gripper_(gripper),
      phases_(phases),
      feedback_(std::move(feedback)) {}

void MotionClient::setObstacles(const std::vector<vpp_task::ObjectFace>& objects) {
  obstacles_.clear();
  for (const auto& o : objects) {
    Eigen::Isometry3d centre = o.pose;
    centre.translation() = o.centre();
    vpp_msgs::Box b;
    char name[64];
    std::snprintf(name, sizeof name, "object seen at (%.3f, %.3f)", centre.translation().x(),
                  centre.translation().y());
    b.name = name;
    b.pose = tf2::toMsg(centre);
    b.size.x = o.size.x(), b.size.y = o.size.y(), b.size.z = o.size.z();
    if (o.exact && !o.part.empty()) {  // a part's bounds (a grasp box need not hold the part)
      b.part = o.part;
      b.part_pose = tf2::toMsg(o.part_pose);
    }
    if (!o.heights.empty()) {
      b.pose = tf2::toMsg(vpp_task::levelCentreFrame(o));  // the heights' frame: z up
      b.cell_size = o.height_cell;
      b.cells_x = static_cast<uint32_t>(o.height_cells_x);
      b.heights = o.heights;
    }
    obstacles_.push_back(b);
  }
}

void MotionClient::fillScene(vpp_msgs::PlanOptions* o) {
  o->obstacles = obstacles_;
  o->finger_opening = gripper_.planningOpening();
}

void MotionClient::checkPlan(const vpp_msgs::MotionPlan& p, const std::string& what, double t0) {
  phases_.s[kPlanning] += now() - t0;
  if (p.error_code != vpp_msgs::MotionPlan::SUCCESS)
    throw vpp_task::PlanFailure(
        what + ": planning failed (" + std::to_string(p.error_code) + "): " + p.message, p.error_code);
}

// On the straight lines too, though they are planned without the object.
void MotionClient::run(const trajectory_msgs::JointTrajectory& t, const std::string& what) {
  if (gripper_.closedOnSomething())
    arm_.run(t, what, [this] { return gripper_.lostHold(); });
  else
    arm_.run(t, what);
}

template <class PlanService>
void MotionClient::planAndRun(const char* service, PlanService& s, Phase phase, const std::string& what) {
  double t0 = now();
  const vpp_motion::ArmVector start = joints_.joints();
  s.request.start.assign(start.begin(), start.end());
  fillScene(&s.request.options);
  callService(calls_, service, s, what);
  if (phase == kExecution && s.response.plan.error_code == vpp_msgs::MotionPlan::START_IN_COLLISION) {
    phases_.s[kPlanning] += now() - t0;
    feedback_("recover", what + ": " + s.response.plan.message + "; backing off " +
                             std::to_string(static_cast<int>(config_.back_off * 1000)) + " mm");
    moveLine(vpp_task::backOff(tool_.tipPose(joints_.joints()), config_.back_off), "back off");
    t0 = now();
    const vpp_motion::ArmVector backed_off = joints_.joints();
    s.request.start.assign(backed_off.begin(), backed_off.end());
    callService(calls_, service, s, what);
  }
  checkPlan(s.response.plan, what, t0);
  phases_.current = phase;
  run(s.response.plan.trajectory, what);
}

void MotionClient::moveJoints(const vpp_motion::ArmVector& goal, double held_edge, const std::string& what) {
  vpp_msgs::PlanToJoints s;
  s.request.goal.assign(goal.begin(), goal.end());
  s.request.options.margin = -1;
  s.request.options.held_object_edge = held_edge;
  planAndRun("vpp_motion/plan_to_joints", s, kExecution, what);
}

void MotionClient::moveTool(const Eigen::Isometry3d& pose, double held_edge, const std::string& what) {
  vpp_msgs::PlanToPose s;
  s.request.goal.header.frame_id = "world";
  s.request.goal.pose = tf2::toMsg(pose);
  s.request.options.margin = -1;
  s.request.options.held_object_edge = held_edge;
  planAndRun("vpp_motion/plan_to_pose", s, kExecution, what);
}

void MotionClient::moveLine(const Eigen::Isometry3d& pose, const std::string& what) {
  vpp_msgs::PlanCartesian s;
  s.request.goal.header.frame_id = "world";
  s.request.goal.pose = tf2::toMsg(pose);
  s.request.options.margin = 0.0;
  s.request.options.velocity_scale = config_.line_speed_scale;
  planAndRun("vpp_motion/plan_cartesian", s, kManipulation, what);
}

void MotionClient::moveBlended(const std::vector<vpp_task::TaskPorts::Move>& moves, const std::string& what) {
  const double t0 = now();
  vpp_msgs::PlanSequence s;
  const vpp_motion::ArmVector start = joints_.joints();
  s.request.start.assign(start.begin(), start.end());
  s.request.blend = true;
  for (const auto& m : moves) {
    vpp_msgs::PlanStep step;
    fillScene(&step.options);
    if (m.line) {
      step.pose.header.frame_id = "world";
      step.pose.pose = tf2::toMsg(m.pose);
      step.options.margin = 0.0;
      step.options.velocity_scale = config_.line_speed_scale;
    } else {
      step.joints.assign(m.goal.begin(), m.goal.end());
      step.options.margin = -1;
      step.options.held_object_edge = m.held_edge;
      step.options.held_object_centre.x = m.held_centre.x();
      step.options.held_object_centre.y = m.held_centre.y();
      step.options.held_object_centre.z = m.held_centre.z();
      if (m.held_edge > 0 && !m.held_part.empty()) {
        step.options.held_part = m.held_part;
        step.options.held_part_pose = tf2::toMsg(m.held_part_pose);
      }
    }
    s.request.steps.push_back(step);
  }
  callService(calls_, "vpp_motion/plan_sequence", s, what);
  checkPlan(s.response.plan, what, t0);
  const auto& ends = s.response.step_ends;
  double lines = 0;
  for (size_t k = 0; k < moves.size() && k < ends.size(); ++k)
    if (moves[k].line) lines += ends[k] - (k > 0 ? ends[k - 1] : 0.0);
  const double duration = s.response.plan.duration, before = phases_.s[kExecution];
  phases_.current = kExecution;
  run(s.response.plan.trajectory, what);
  if (!(duration > 0)) return;
  const double manipulation = (phases_.s[kExecution] - before) * std::clamp(lines / duration, 0.0, 1.0);
  phases_.s[kExecution] -= manipulation;
  phases_.s[kManipulation] += manipulation;
}

}  // namespace vpp_task_node
