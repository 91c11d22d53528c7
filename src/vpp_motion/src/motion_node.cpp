// motion_node: vpp_motion's planning as ROS services (a thin adapter over the core). Its
// interface (services, topics, parameters, bad input) is documented in vpp_motion/README.md.
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>
#include <vpp_msgs/MotionLimits.h>
#include <vpp_msgs/PlanCartesian.h>
#include <vpp_msgs/PlanSequence.h>
#include <vpp_msgs/PlanToJoints.h>
#include <vpp_msgs/PlanToPose.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "vpp_motion/blend.h"
#include "vpp_motion/cartesian.h"
#include "vpp_motion/motion_node_params.h"
#include "vpp_motion/path_check.h"
#include "vpp_motion/planner.h"
#include "vpp_motion/time_parameterization.h"
#include "vpp_ros/node_main.h"

namespace {

using vpp_motion::ArmVector;
using vpp_motion::MotionError;

std::string fileText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class MotionNode {
 public:
  MotionNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, vpp_ros::ParamReader& params, const std::string& urdf,
             const std::string& config_dir)
      : kin_(urdf),
        scene_(vpp_world::loadSceneSpec(config_dir + "/scene.yaml")),
        workspace_(vpp_world::loadWorkspaceBox(config_dir + "/sim.yaml")),
        model_(kin_, urdf, scene_, &workspace_) {
    default_planner_ = params.choice("planner");
    default_timeout_ = params.number("timeout");
    default_margin_ = params.number("margin");
    acceleration_ = params.number("acceleration");
    velocity_margin_ = params.number("velocity_margin");
    const int nodes = params.integer("baseline_prm_nodes");
    const int neighbours = params.integer("baseline_prm_neighbours");
    const std::string roadmap_dir = params.text("roadmap_dir");
    vpp_motion::BaselinePrmParams sp;
    sp.nodes = nodes;
    sp.neighbours = neighbours;
    sp.margin = default_margin_;
    sp.cache_dir = roadmap_dir;
    sp.scene_key = fileText(urdf) + fileText(config_dir + "/scene.yaml") + fileText(config_dir + "/sim.yaml");
    planner_ = std::make_unique<vpp_motion::MotionPlanner>(kin_, model_, sp);
    joints_sub_ = nh.subscribe("joint_states", 10, &MotionNode::onJoints, this);
    path_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("planned_path", 1, true);
    joints_srv_ = pnh.advertiseService("plan_to_joints", &MotionNode::onPlanToJoints, this);
    pose_srv_ = pnh.advertiseService("plan_to_pose", &MotionNode::onPlanToPose, this);
    cartesian_srv_ = pnh.advertiseService("plan_cartesian", &MotionNode::onPlanCartesian, this);
    sequence_srv_ = pnh.advertiseService("plan_sequence", &MotionNode::onPlanSequence, this);
    limits_srv_ = pnh.advertiseService<vpp_msgs::MotionLimits::Request, vpp_msgs::MotionLimits::Response>(
        "limits", [this](auto&, auto& res) {
          res.margin = default_margin_;
          res.acceleration = acceleration_;
          res.velocity_margin = velocity_margin_;
          return true;
        });
    ROS_INFO(
        "motion_node: ready (planner %s, timeout %.2f s, margin %.3f m, acceleration %.2f rad/s^2, "
        "velocities %.0f "
        "%% of the URDF's)",
        default_planner_.c_str(), default_timeout_, default_margin_, acceleration_, 100 * velocity_margin_);
  }

 private:
  void onJoints(const sensor_msgs::JointState::ConstPtr& msg) {
    const auto& names = vpp_world::armJointNames();
    if (msg->name.size() != msg->position.size()) return;  // malformed: ignored
    ArmVector q;
    int found = 0;
    for (size_t k = 0; k < names.size(); ++k) {
      for (size_t i = 0; i < msg->name.size(); ++i) {
        if (msg->name[i] == names[k]) {
          q[k] = msg->position[i];
          ++found;
        }
      }
    }
    if (found != vpp_world::kArmJoints) return;  // another publisher's joints
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = q;
    have_current_ = true;
  }

  static constexpr double kMeasuredLimitSlack = 0.01;  // rad (the simulator accepts a first point 0.02 off)

  // The request's start, or the current joints; false with a message otherwise.
  bool startOf(const std::vector<double>& given, ArmVector* q, std::string* why) {
    if (given.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!have_current_) {
        *why = "no start given and no /joint_states with the arm's joints received yet";
        return false;
      }
      // A position-controlled arm holding at a joint limit reads a hair beyond it (the
      // bench saw 2 of 100 requests refused for it): within kMeasuredLimitSlack the
      // measured start is taken as at the limit; a given start stays strict.
      if (!kin_.withinLimits(current_, kMeasuredLimitSlack)) {
        *why = "the arm's measured joints are NaN or more than " + std::to_string(kMeasuredLimitSlack) +
               " rad beyond their limits";
        return false;
      }
      *q = kin_.clampToLimits(current_);
      return true;
    }
    return toArm(given, q, "start", why);
  }

  static bool toArm(const std::vector<double>& v, ArmVector* q, const char* what, std::string* why) {
    if (v.size() != static_cast<size_t>(vpp_world::kArmJoints)) {
      *why = std::string(what) + " must have 7 values (iiwa_joint_1..7), got " + std::to_string(v.size());
      return false;
    }
    for (int i = 0; i < vpp_world::kArmJoints; ++i) {
      if (!std::isfinite(v[i])) {
        *why = std::string(what) + " has a NaN or infinite value";
        return false;
      }
      (*q)[i] = v[i];
    }
    return true;
  }

  static bool toPose(const geometry_msgs::PoseStamped& in, Eigen::Isometry3d* out, std::string* why) {
    if (!in.header.frame_id.empty() && in.header.frame_id != "world" && in.header.frame_id != "/world") {
      *why = "goal must be in frame 'world', got '" + in.header.frame_id + "'";
      return false;
    }
    if (!poseOf(in.pose, out)) {
      *why = "goal pose has NaN values or a quaternion that is not unit length";
      return false;
    }
    return true;
  }

  // False for NaN values or a quaternion that is not unit length.
  static bool poseOf(const geometry_msgs::Pose& in, Eigen::Isometry3d* out) {
    const auto& p = in.position;
    const auto& o = in.orientation;
    const Eigen::Quaterniond quat(o.w, o.x, o.y, o.z);
    if (!std::isfinite(p.x + p.y + p.z + o.w + o.x + o.y + o.z) || std::abs(quat.norm() - 1) > 1e-3)
      return false;
    *out = Eigen::Isometry3d::Identity();
    out->translation() = Eigen::Vector3d(p.x, p.y, p.z);
    out->linear() = quat.normalized().toRotationMatrix();
    return true;
  }

  // The request's own obstacles as boxes; false with a message when one is nonsense.
  static bool obstaclesOf(const std::vector<vpp_msgs::Box>& in, std::vector<vpp_motion::Solid>* solids,
                          std::vector<std::string>* names, std::string* why) {
    if (in.size() > kMaxRequestObstacles) {
      *why = std::to_string(in.size()) + " obstacles in one request, at most " +
             std::to_string(kMaxRequestObstacles);
      return false;
    }
    for (size_t k = 0; k < in.size(); ++k) {
      const auto& b = in[k];
      const Eigen::Vector3d size(b.size.x, b.size.y, b.size.z);
      Eigen::Isometry3d pose;
      const std::string name = b.name.empty() ? "obstacle " + std::to_string(k) : b.name;
      if (!poseOf(b.pose, &pose) || !size.allFinite() || !(size.minCoeff() > 0) ||
          !(size.maxCoeff() <= 2.0)) {
        *why = "obstacle '" + name +
               "': a pose with NaN values or a quaternion that is not unit length, or a " +
               "size outside (0, 2] m";
        return false;
      }
      solids->push_back(vpp_motion::makeBox(pose, size));
      names->push_back(name);
    }
    return true;
  }

  // Options with the node's defaults filled in; false with a message when nonsense.
  bool optionsOf(const vpp_msgs::PlanOptions& in, vpp_motion::PlanOptions* o, double* velocity_scale,
                 std::string* why) {
    o->planner = in.planner.empty() ? default_planner_ : in.planner;
    o->timeout_s = in.timeout == 0 ? default_timeout_ : in.timeout;
    o->margin = in.margin < 0 ? default_margin_ : in.margin;
    *velocity_scale = in.velocity_scale == 0 ? 1.0 : in.velocity_scale;
    if (!vpp_motion::isKnownPlanner(o->planner)) {
      *why = "unknown planner '" + o->planner + "'";
      return false;
    }
    if (!(o->timeout_s > 0) || !std::isfinite(o->timeout_s) || !std::isfinite(o->margin) ||
        !(*velocity_scale > 0 && *velocity_scale <= 1) ||
        !(in.held_cube_edge >= 0 && in.held_cube_edge < 0.3)) {
      *why =
          "options out of range: timeout > 0, margin finite, velocity_scale in (0, 1], held_cube_edge in [0, "
          "0.3)";
      return false;
    }
    if (!(in.finger_opening >= 0 && in.finger_opening <= vpp_world::kGripperStroke)) {
      *why = "finger_opening must be in [0, " + std::to_string(vpp_world::kGripperStroke) +
             "] m (0: fully open)";
      return false;
    }
    std::vector<vpp_motion::Solid> solids;
    std::vector<std::string> names;
    if (!obstaclesOf(in.obstacles, &solids, &names, why)) return false;
    if (!solids.empty() && o->planner == "baseline_prm") {
      *why = "baseline_prm plans on its fixed roadmap: obstacles of a request need another planner";
      return false;
    }
    model_.setHeldCube(in.held_cube_edge);
    model_.setFingerOpening(in.finger_opening > 0 ? in.finger_opening : vpp_world::kGripperStroke);
    model_.setRequestObstacles(solids, names);
    request_boxes_ = in.obstacles;
    return true;
  }

  // Times the path, checks the result and fills the answer.
  void answer(const std::vector<ArmVector>& path, double velocity_scale, double margin,
              vpp_msgs::MotionPlan* out) {
    const auto limits = vpp_motion::timingLimits(kin_, acceleration_, velocity_scale * velocity_margin_);
    const auto traj = vpp_motion::timeParameterize(path, limits);
    // The spline between the knots bends a little off the checked path: sampled again.
    for (double t = 0; t <= traj.back().t; t += 0.005) {
      if (!model_.isFree(vpp_motion::sampleTrajectory(traj, t), 0.25 * margin - 1e-9)) {
        out->error_code = static_cast<int>(MotionError::kNoPath);
        out->message = "the timed trajectory leaves the checked path by more than margin / 4";
        return;
      }
    }
    fillTrajectory(traj, vpp_motion::pathJointMotion(path), out);
  }

  void fillTrajectory(const std::vector<vpp_motion::TimedPoint>& traj, double path_length,
                      vpp_msgs::MotionPlan* out) {
    out->trajectory.joint_names = vpp_world::armJointNames();
    for (const auto& p : traj) {
      trajectory_msgs::JointTrajectoryPoint pt;
      pt.positions.assign(p.q.begin(), p.q.end());
      pt.velocities.assign(p.qd.begin(), p.qd.end());
      pt.time_from_start = ros::Duration(p.t);
      out->trajectory.points.push_back(pt);
    }
    out->path_length = path_length;
    out->duration = traj.back().t;
    out->error_code = 0;
    publishPath(traj);
  }

  void publishPath(const std::vector<vpp_motion::TimedPoint>& traj) {
    visualization_msgs::MarkerArray arr;
    visualization_msgs::Marker line;
    line.header.frame_id = "world";
    line.header.stamp = ros::Time::now();
    line.ns = "planned_tool_path";
    line.type = visualization_msgs::Marker::LINE_STRIP;
    line.scale.x = 0.005;
    line.color.r = 0.1f, line.color.g = 0.8f, line.color.b = 0.2f, line.color.a = 1.0f;
    line.pose.orientation.w = 1;
    for (const auto& p : traj) {
      const Eigen::Vector3d x = kin_.tipPose(p.q).translation();
      geometry_msgs::Point pt;
      pt.x = x.x(), pt.y = x.y(), pt.z = x.z();
      line.points.push_back(pt);
    }
    // The request's own obstacles beside it (translucent orange); DELETEALL clears the last ones.
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    clear.ns = "request_obstacles";
    arr.markers.insert(arr.markers.begin(), clear);
    for (size_t k = 0; k < request_boxes_.size(); ++k) {
      visualization_msgs::Marker box;
      box.header = line.header;
      box.ns = "request_obstacles";
      box.id = static_cast<int>(k);
      box.type = visualization_msgs::Marker::CUBE;
      box.pose = request_boxes_[k].pose;
      box.scale = request_boxes_[k].size;
      box.color.r = 1.0f, box.color.g = 0.5f, box.color.b = 0.1f, box.color.a = 0.5f;
      arr.markers.push_back(box);
    }
    arr.markers.push_back(line);
    path_pub_.publish(arr);
  }

  void finish(const char* service, const vpp_msgs::MotionPlan& plan) {
    if (plan.error_code == 0) {
      ROS_INFO("%s: planned in %.1f ms, %.2f rad, %.2f s trajectory", service, plan.planning_time * 1e3,
               plan.path_length, plan.duration);
    } else {
      ROS_WARN("%s: refused (%s): %s", service,
               vpp_motion::motionErrorName(static_cast<MotionError>(plan.error_code)), plan.message.c_str());
    }
  }

  static void refuse(const std::string& why, vpp_msgs::MotionPlan* plan) {
    plan->error_code = static_cast<int>(MotionError::kInvalidRequest);
    plan->message = why;
  }

  void fill(const vpp_motion::PlanOutcome& r, double velocity_scale, double margin,
            vpp_msgs::MotionPlan* plan) {
    plan->planning_time = r.plan_s + r.smooth_s;
    if (r.code != MotionError::kOk) {
      plan->error_code = static_cast<int>(r.code);
      plan->message = r.message;
      return;
    }
    answer(r.path, velocity_scale, margin, plan);
  }

  // What every request carries: the start and the options.
  struct Common {
    ArmVector start{};
    vpp_motion::PlanOptions options;
    double scale = 1;
  };
  bool common(const std::vector<double>& start, const vpp_msgs::PlanOptions& options, Common* c,
              std::string* why) {
    return startOf(start, &c->start, why) && optionsOf(options, &c->options, &c->scale, why);
  }

  // Plans when the request parsed, refuses it otherwise; logs the outcome.
  template <class Plan>
  void serve(const char* service, bool parsed, const std::string& why, vpp_msgs::MotionPlan* out, Plan plan) {
    if (parsed) {
      plan();
    } else {
      refuse(why, out);
    }
    finish(service, *out);
  }

  bool onPlanToJoints(vpp_msgs::PlanToJoints::Request& req, vpp_msgs::PlanToJoints::Response& res) {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    Common c;
    ArmVector goal;
    std::string why;
    const bool ok = common(req.start, req.options, &c, &why) && toArm(req.goal, &goal, "goal", &why);
    serve("plan_to_joints", ok, why, &res.plan, [&] {
      fill(planner_->planToJoints(c.start, goal, c.options), c.scale, c.options.margin, &res.plan);
    });
    return true;
  }

  bool onPlanToPose(vpp_msgs::PlanToPose::Request& req, vpp_msgs::PlanToPose::Response& res) {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    Common c;
    Eigen::Isometry3d goal;
    std::string why;
    const bool ok = common(req.start, req.options, &c, &why) && toPose(req.goal, &goal, &why);
    serve("plan_to_pose", ok, why, &res.plan, [&] {
      fill(planner_->planToPose(c.start, goal, c.options), c.scale, c.options.margin, &res.plan);
    });
    return true;
  }

  bool onPlanCartesian(vpp_msgs::PlanCartesian::Request& req, vpp_msgs::PlanCartesian::Response& res) {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    Common c;
    Eigen::Isometry3d goal;
    std::string why;
    bool ok = common(req.start, req.options, &c, &why) && toPose(req.goal, &goal, &why);
    if (ok && !(req.step >= 0 && req.step < 0.1)) {
      ok = false;
      why = "step must be in [0, 0.1) m";
    }
    serve("plan_cartesian", ok, why, &res.plan, [&] {
      vpp_motion::CartesianOptions co;
      co.margin = c.options.margin;
      if (req.step > 0) co.step = req.step;
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = vpp_motion::planCartesian(kin_, model_, c.start, goal, co);
      res.plan.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      res.plan.fraction = r.fraction;
      if (r.code != MotionError::kOk) {
        res.plan.error_code = static_cast<int>(r.code);
        res.plan.message = r.message;
      } else {
        answer(r.path, c.scale, c.options.margin, &res.plan);
      }
    });
    return true;
  }

  // One step's path from `from`, planned as its own service plans it; false with the refusal
  // in `out` (naming the step) otherwise.
  bool planStep(size_t k, const vpp_msgs::PlanStep& step, const ArmVector& from, std::vector<ArmVector>* path,
                double* scale, double* margin, vpp_msgs::MotionPlan* out) {
    const std::string which = "step " + std::to_string(k + 1) + ": ";
    vpp_motion::PlanOptions o;
    std::string why;
    ArmVector goal;
    Eigen::Isometry3d pose;
    const bool line = step.joints.empty();
    if (!optionsOf(step.options, &o, scale, &why) ||
        (line ? !toPose(step.pose, &pose, &why) : !toArm(step.joints, &goal, "joints", &why))) {
      refuse(which + why, out);
      return false;
    }
    *margin = o.margin;
    MotionError code;
    std::string message;
    if (line) {
      vpp_motion::CartesianOptions co;
      co.margin = o.margin;
      const auto r = vpp_motion::planCartesian(kin_, model_, from, pose, co);
      code = r.code, message = r.message, *path = r.path;
    } else {
      const auto r = planner_->planToJoints(from, goal, o);
      code = r.code, message = r.message, *path = r.path;
    }
    if (code != MotionError::kOk) {
      out->error_code = static_cast<int>(code);
      out->message = which + message;
      return false;
    }
    return true;
  }

  bool onPlanSequence(vpp_msgs::PlanSequence::Request& req, vpp_msgs::PlanSequence::Response& res) {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    ArmVector q;
    std::string why;
    bool ok = startOf(req.start, &q, &why);
    if (ok && (req.steps.empty() || req.steps.size() > kMaxSequenceSteps)) {
      ok = false;
      why = "a sequence has 1 to " + std::to_string(kMaxSequenceSteps) + " steps, got " +
            std::to_string(req.steps.size());
    }
    serve("plan_sequence", ok, why, &res.plan, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<vpp_motion::ChainMove> moves;
      std::vector<double> margins;
      double length = 0;
      for (size_t k = 0; k < req.steps.size(); ++k) {
        std::vector<ArmVector> path;
        double scale = 1, margin = 0;
        if (!planStep(k, req.steps[k], q, &path, &scale, &margin, &res.plan)) return;
        moves.push_back({path, vpp_motion::timingLimits(kin_, acceleration_, scale * velocity_margin_)});
        margins.push_back(margin);
        length += vpp_motion::pathJointMotion(path);
        q = path.back();
      }
      // A step alone is checked as its own service checks its spline (a quarter of its
      // margin); an overlap by the larger margin of its two steps, holding the larger cube.
      int applied = -1;
      double required = 0;
      const vpp_motion::RegionCheck free = [&](int region, const ArmVector& at) {
        if (region != applied) {
          const size_t k = region / 2;
          vpp_msgs::PlanOptions o = req.steps[k].options;
          required = 0.25 * margins[k];
          if (region % 2 == 1) {
            const size_t wider = margins[k + 1] > margins[k] ? k + 1 : k;
            o = req.steps[wider].options;
            o.held_cube_edge =
                std::max(req.steps[k].options.held_cube_edge, req.steps[k + 1].options.held_cube_edge);
            required = margins[wider];
          }
          vpp_motion::PlanOptions unused;
          double scale;
          std::string ignored;
          optionsOf(o, &unused, &scale, &ignored);  // parsed once already
          applied = region;
        }
        return model_.isFree(at, required - 1e-9);
      };
      const vpp_motion::Chain chain = vpp_motion::blendChain(moves, free, req.blend);
      const double blocked = vpp_motion::firstBlockedTime(chain, free);
      res.plan.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (blocked >= 0) {
        res.plan.error_code = static_cast<int>(MotionError::kNoPath);
        res.plan.message = "the timed motion leaves its checked paths by more than margin / 4 at " +
                           std::to_string(blocked) + " s";
        return;
      }
      fillTrajectory(chain.traj, length, &res.plan);
      res.step_ends = chain.move_ends;
      res.overlaps = chain.overlaps;
    });
    return true;
  }

  vpp_motion::Kinematics kin_;
  vpp_world::SceneSpec scene_;
  vpp_world::WorkspaceBox workspace_;  // its walls are obstacles: the simulator refuses leaving it
  vpp_motion::CollisionModel model_;
  std::unique_ptr<vpp_motion::MotionPlanner> planner_;
  std::string default_planner_;
  double default_timeout_ = 1, default_margin_ = 0.02, acceleration_ = 2;
  double velocity_margin_ = 1;  // of the URDF's velocity limits, every trajectory
  ros::Subscriber joints_sub_;
  ros::Publisher path_pub_;
  std::vector<vpp_msgs::Box> request_boxes_;  // the last request's obstacles, for rviz
  ros::ServiceServer joints_srv_, pose_srv_, cartesian_srv_, sequence_srv_, limits_srv_;
  std::mutex mutex_, plan_mutex_;
  static constexpr size_t kMaxRequestObstacles = 64;
  static constexpr size_t kMaxSequenceSteps = 8;
  ArmVector current_{};
  bool have_current_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  // Planning holds one service at a time; joint states keep arriving meanwhile.
  return vpp_ros::runNode(
      argc, argv, {"vpp_motion", vpp_motion::motionNodeParams(), 2},
      [](ros::NodeHandle& nh, ros::NodeHandle& pnh, vpp_ros::ParamReader& params) {
        const std::string urdf = params.required("urdf"), config_dir = params.required("config_dir");
        return vpp_ros::StartedNode{std::make_shared<MotionNode>(nh, pnh, params, urdf, config_dir), {}};
      });
}
