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
#include "vpp_motion/fcl_world.h"
#include "vpp_motion/motion_node_params.h"
#include "vpp_motion/path_check.h"
#include "vpp_motion/plan_policy.h"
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
        scene_(vpp_world::loadSceneSpec(config_dir + "/scene.yaml", params.flag("conveyor"))),
        workspace_(vpp_world::loadWorkspaceBox(config_dir + "/sim.yaml")),
        parts_(vpp_world::loadPartCatalogue(config_dir + "/parts.yaml")),
        model_(kin_, urdf, scene_, &workspace_) {
    defaults_.planner = params.choice("planner");
    defaults_.timeout_s = params.number("timeout");
    defaults_.margin = params.number("margin");
    acceleration_ = params.number("acceleration");
    velocity_margin_ = params.number("velocity_margin");
    const int nodes = params.integer("baseline_prm_nodes");
    const int neighbours = params.integer("baseline_prm_neighbours");
    const std::string roadmap_dir = params.text("roadmap_dir");
    vpp_motion::BaselinePrmParams sp;
    sp.nodes = nodes;
    sp.neighbours = neighbours;
    sp.margin = defaults_.margin;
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
          res.margin = defaults_.margin;
          res.acceleration = acceleration_;
          res.velocity_margin = velocity_margin_;
          return true;
        });
    ROS_INFO(
        "motion_node: ready (planner %s, timeout %.2f s, margin %.3f m, acceleration %.2f rad/s^2, "
        "velocities %.0f "
        "%% of the URDF's)",
        defaults_.planner.c_str(), defaults_.timeout_s, defaults_.margin, acceleration_,
        100 * velocity_margin_);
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

  // The request's own obstacles as boxes, a part's solids inside its box; false with a message
  // when one is nonsense.
  bool obstaclesOf(const std::vector<vpp_msgs::Box>& in, std::vector<vpp_motion::Solid>* solids,
                   std::vector<std::string>* names, std::string* why) const {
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
      vpp_motion::Solid box = vpp_motion::makeBox(pose, size);
      if (!b.part.empty()) {
        const vpp_world::PartSpec* part = parts_.find(b.part);
        Eigen::Isometry3d part_pose;
        if (!part) {
          *why = "obstacle '" + name + "': '" + b.part + "' is no part of parts.yaml";
          return false;
        }
        if (!poseOf(b.part_pose, &part_pose)) {
          *why =
              "obstacle '" + name + "': a part_pose with NaN values or a quaternion that is not unit length";
          return false;
        }
        for (const Eigen::Vector3d& p : part->hullPoints())
          if (vpp_motion::pointSolidDistance(part_pose * p, box) > kPartOutsideBox) {
            *why = "obstacle '" + name + "': the " + b.part + " at part_pose reaches outside its box";
            return false;
          }
        box.exact = vpp_motion::partShape(*part, part_pose, parts_.pose_allowance);
      }
      if (!b.heights.empty()) {
        const int cells_y = b.cells_x > 0 ? static_cast<int>(b.heights.size() / b.cells_x) : 0;
        if (!b.part.empty() || pose.linear().col(2).z() < kUpright ||
            static_cast<size_t>(cells_y) * b.cells_x != b.heights.size() ||
            !(box.exact = vpp_motion::columnsShape(box, b.cell_size, static_cast<int>(b.cells_x), cells_y,
                                                   b.heights, parts_.pose_allowance))) {
          *why = "obstacle '" + name +
                 "': heights need no part, the box's z up, cells_x a divisor of their count, a cell_size > 0 "
                 "whose grid fits the box, and finite values";
          return false;
        }
      }
      solids->push_back(box);
      names->push_back(name);
    }
    return true;
  }

  // A request's options in the core's terms, the node's defaults filled in; false with a
  // message when nonsense. The model is not touched: use() sets it.
  bool optionsOf(const vpp_msgs::PlanOptions& in, vpp_motion::ResolvedOptions* o, std::string* why) {
    vpp_motion::RequestOptions r;
    r.planner = in.planner;
    r.timeout_s = in.timeout;
    r.margin = in.margin;
    r.velocity_scale = in.velocity_scale;
    r.held_object_edge = in.held_object_edge;
    r.held_object_centre =
        Eigen::Vector3d(in.held_object_centre.x, in.held_object_centre.y, in.held_object_centre.z);
    r.finger_opening = in.finger_opening;
    return obstaclesOf(in.obstacles, &r.obstacles, &r.names, why) && heldPartOf(in, &r, why) &&
           vpp_motion::resolveOptions(r, defaults_, o, why);
  }

  // The held part's solids inside its cube; false with a message when it is no part, its pose
  // is nonsense or it reaches out of the cube.
  bool heldPartOf(const vpp_msgs::PlanOptions& in, vpp_motion::RequestOptions* r, std::string* why) const {
    if (in.held_part.empty()) return true;
    const vpp_world::PartSpec* part = parts_.find(in.held_part);
    Eigen::Isometry3d pose;
    if (!part || !poseOf(in.held_part_pose, &pose) || !(in.held_object_edge > 0)) {
      *why = "held_part '" + in.held_part +
             "': needs a part of parts.yaml, a held_part_pose without NaN and with a unit quaternion, and a "
             "held_object_edge > 0";
      return false;
    }
    const double half =
        0.5 * in.held_object_edge + vpp_motion::CollisionModel::kHeldCubeSlack + kPartOutsideBox;
    for (const Eigen::Vector3d& p : part->hullPoints())
      if (((pose * p) - r->held_object_centre).lpNorm<Eigen::Infinity>() > half) {
        *why = "held_part '" + in.held_part + "' at held_part_pose reaches outside the held cube";
        return false;
      }
    r->held_shape = vpp_motion::heldPartShape(*part, pose, parts_.pose_allowance);
    r->held_part = in.held_part;
    r->held_part_pose = pose;
    return true;
  }

  // The model as the request's plans and checks see it; its boxes for rviz.
  void use(const vpp_msgs::PlanOptions& in, const vpp_motion::ResolvedOptions& o) {
    vpp_motion::applyOptions(o, &model_);
    request_boxes_ = in.obstacles;
  }

  // Times the path, checks the result and fills the answer.
  void answer(const std::vector<ArmVector>& path, const vpp_motion::ResolvedOptions& o,
              vpp_msgs::MotionPlan* out) {
    const auto limits = vpp_motion::timingLimits(kin_, acceleration_, o.velocity_scale * velocity_margin_);
    const vpp_motion::TimedPath timed = vpp_motion::timeAndCheck(path, limits, o.plan.margin, model_);
    if (timed.code != MotionError::kOk) {
      out->error_code = static_cast<int>(timed.code);
      out->message = timed.message;
      return;
    }
    fillTrajectory(timed.trajectory, vpp_motion::pathJointMotion(path), out);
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

  void fill(const vpp_motion::PlanOutcome& r, const vpp_motion::ResolvedOptions& o,
            vpp_msgs::MotionPlan* plan) {
    plan->planning_time = r.plan_s + r.smooth_s;
    if (r.code != MotionError::kOk) {
      plan->error_code = static_cast<int>(r.code);
      plan->message = r.message;
      return;
    }
    answer(r.path, o, plan);
  }

  // What every request carries: the start and the options.
  struct Common {
    ArmVector start{};
    vpp_motion::ResolvedOptions options;
  };
  bool common(const std::vector<double>& start, const vpp_msgs::PlanOptions& options, Common* c,
              std::string* why) {
    if (!startOf(start, &c->start, why) || !optionsOf(options, &c->options, why)) return false;
    use(options, c->options);
    return true;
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
    serve("plan_to_joints", ok, why, &res.plan,
          [&] { fill(planner_->planToJoints(c.start, goal, c.options.plan), c.options, &res.plan); });
    return true;
  }

  bool onPlanToPose(vpp_msgs::PlanToPose::Request& req, vpp_msgs::PlanToPose::Response& res) {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    Common c;
    Eigen::Isometry3d goal;
    std::string why;
    const bool ok = common(req.start, req.options, &c, &why) && toPose(req.goal, &goal, &why);
    serve("plan_to_pose", ok, why, &res.plan,
          [&] { fill(planner_->planToPose(c.start, goal, c.options.plan), c.options, &res.plan); });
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
      co.margin = c.options.plan.margin;
      if (req.step > 0) co.step = req.step;
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = vpp_motion::planCartesian(kin_, model_, c.start, goal, co);
      res.plan.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      res.plan.fraction = r.fraction;
      if (r.code != MotionError::kOk) {
        res.plan.error_code = static_cast<int>(r.code);
        res.plan.message = r.message;
      } else {
        answer(r.path, c.options, &res.plan);
      }
    });
    return true;
  }

  // One step's path from `from`, planned as its own service plans it; false with the refusal
  // in `out` (naming the step) otherwise.
  bool planStep(size_t k, const vpp_msgs::PlanStep& step, const ArmVector& from, std::vector<ArmVector>* path,
                vpp_motion::ResolvedOptions* resolved, vpp_msgs::MotionPlan* out) {
    const std::string which = "step " + std::to_string(k + 1) + ": ";
    std::string why;
    ArmVector goal;
    Eigen::Isometry3d pose;
    const bool line = step.joints.empty();
    if (!optionsOf(step.options, resolved, &why) ||
        (line ? !toPose(step.pose, &pose, &why) : !toArm(step.joints, &goal, "joints", &why))) {
      refuse(which + why, out);
      return false;
    }
    use(step.options, *resolved);
    const vpp_motion::PlanOptions& o = resolved->plan;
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
      std::vector<vpp_motion::ResolvedOptions> steps(req.steps.size());
      double length = 0;
      for (size_t k = 0; k < req.steps.size(); ++k) {
        std::vector<ArmVector> path;
        if (!planStep(k, req.steps[k], q, &path, &steps[k], &res.plan)) return;
        moves.push_back({path, vpp_motion::timingLimits(kin_, acceleration_,
                                                        steps[k].velocity_scale * velocity_margin_)});
        length += vpp_motion::pathJointMotion(path);
        q = path.back();
      }
      int applied = -1;
      double required = 0;
      const vpp_motion::RegionCheck free = [&](int region, const ArmVector& at) {
        if (region != applied) {
          const vpp_motion::RegionRequirement need = vpp_motion::regionRequirement(region, steps);
          vpp_motion::ResolvedOptions o = steps[need.options_of];
          o.held_object_edge = need.held_object_edge;
          o.held_object_centre = need.held_object_centre;
          o.held_shape = need.held_shape;
          use(req.steps[need.options_of].options, o);
          required = need.clearance;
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
  vpp_world::PartCatalogue parts_;     // the parts a request's boxes may stand for
  vpp_motion::CollisionModel model_;
  std::unique_ptr<vpp_motion::MotionPlanner> planner_;
  vpp_motion::PlanDefaults defaults_;
  double acceleration_ = 2;
  double velocity_margin_ = 1;  // of the URDF's velocity limits, every trajectory
  ros::Subscriber joints_sub_;
  ros::Publisher path_pub_;
  std::vector<vpp_msgs::Box> request_boxes_;  // the last request's obstacles, for rviz
  ros::ServiceServer joints_srv_, pose_srv_, cartesian_srv_, sequence_srv_, limits_srv_;
  std::mutex mutex_, plan_mutex_;
  static constexpr size_t kMaxRequestObstacles = 64;
  static constexpr double kPartOutsideBox = 0.001;  // m: a part's box is bounded to its hull's points
  static constexpr double kUpright = 0.999;         // a height map's box: its z within 2.6 deg of world z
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
