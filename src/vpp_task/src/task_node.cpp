// task_node: the pick-and-place of the report's section 2.5 with an IBVS second look, as an
// action over the simulator's (or a robot's) interfaces, perception and motion. It never
// reads ground truth. A composition of one adapter per interface (src/task_node/): the
// sequence (vpp_task::PickPlaceSequence) drives them through TaskPorts. Interface:
// vpp_task/README.md.
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/MotionLimits.h>
#include <vpp_msgs/ServoToCube.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "format.h"
#include "vpp_motion/collision_model.h"
#include "vpp_ros/node_main.h"
#include "vpp_task/grasp.h"
#include "vpp_task/node/arm_client.h"
#include "vpp_task/node/belt_monitor.h"
#include "vpp_task/node/clock_watch.h"
#include "vpp_task/node/goal_record.h"
#include "vpp_task/node/goal_server.h"
#include "vpp_task/node/gripper_client.h"
#include "vpp_task/node/joint_monitor.h"
#include "vpp_task/node/motion_client.h"
#include "vpp_task/node/perception_client.h"
#include "vpp_task/node/phases.h"
#include "vpp_task/node/service_call.h"
#include "vpp_task/node/servo_runner.h"
#include "vpp_task/sequence.h"
#include "vpp_task/task_node_params.h"
#include "vpp_world/camera_mount.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/part_model.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/tag_model.h"
#include "vpp_world/task_config.h"

namespace {

using namespace vpp_task_node;
using vpp_task::Outcome;
using Failure = vpp_task::TaskFailure;

// The running goal's client canceled it: not a TaskFailure, so no retry catches it.
struct GoalCanceled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class TaskNode : public vpp_task::TaskPorts {
 public:
  TaskNode(ros::NodeHandle& nh, vpp_ros::ParamReader& params, const std::string& urdf,
           const std::string& config_dir)
      : camera_kin_(urdf, "camera_optical"),
        tool_kin_(urdf, "tool"),
        finger_model_(tool_kin_, urdf, vpp_world::SceneSpec{}),
        cube_(vpp_world::loadCubeSpec(config_dir + "/cube.yaml")),
        scene_(vpp_world::loadSceneSpec(config_dir + "/scene.yaml", params.flag("conveyor"))),
        config_(vpp_world::loadTaskConfig(config_dir + "/task.yaml")),
        tags_(vpp_world::loadTagSpec(config_dir + "/tags.yaml")),
        parts_(vpp_world::loadPartCatalogue(config_dir + "/parts.yaml")),
        tf_listener_(tf_buffer_),
        calls_(params.number("service_timeout"), kMaxAbandonedCalls, "task"),
        joints_(nh, params.text("finger_joint"), config_.joint_state_max_age),
        arm_(nh, params.text("arm_action"), armConfig(params), joints_, phases_, [this] { poll(); }),
        gripper_(
            nh, params.text("gripper_action"),
            {params.number("grip_force"), config_.gripper_result_timeout, config_.hold_slip}, joints_,
            phases_, [this] { poll(); }, [this](double gap) { onHold(gap); }),
        perception_(nh, config_, tags_, parts_, params.number("dark_frame_wait"), calls_, phases_, arm_,
                    tf_buffer_),
        motion_({params.number("line_speed_scale"), config_.back_off}, tool_kin_, calls_, joints_, arm_,
                gripper_, phases_, [this](const std::string& s, const std::string& m) { feedback(s, m); }),
        servo_(nh, {params.number("servo_rms_px"), params.number("servo_timeout"), config_.servo_lost_frames},
               camera_kin_, tool_kin_, toolToCamera(), cube_, tags_, perception_, joints_, arm_, phases_),
        belt_(nh, scene_.conveyor.enabled ? params.text("belt_encoder") : "", params.text("belt_joint")),
        goals_(nh, params.integer("max_waiting_goals"), record_) {
    vpp_task::SequenceConfig& sc = sequence_config_;
    sc.q_observe = config_.q_observe;
    sc.edge = cube_.edge;
    sc.top_face_min_cos = config_.top_face_min_cos;
    sc.open = vpp_world::kGripperStroke;
    sc.pregrasp_distance = params.number("pregrasp_distance");
    sc.grasp_offset = params.number("grasp_height_offset");
    sc.lift = params.number("lift");
    sc.above_place = params.number("above_place");
    sc.final_look_height = params.number("final_look_height");
    sc.max_pick_attempts = params.integer("max_pick_attempts");
    sc.verify_tolerance = params.number("verify_tolerance");
    sc.verify_yaw_tolerance = params.number("verify_yaw_tolerance") * M_PI / 180;
    sc.max_cubes = params.integer("max_cubes");
    sc.camera_in_tool = toolToCamera();
    sc.scene = scene_;
    sc.conveyor.use_encoder = belt_.enabled();
    sc.conveyor.meet_lead = params.number("conveyor_meet_lead");
    sc.conveyor.window_end = params.number("conveyor_window_end");
    sc.conveyor.grasp.descent_speed = params.number("conveyor_descent_speed");
    sc.conveyor.wait = params.number("conveyor_wait");
    if (scene_.conveyor.enabled)
      ROS_INFO(
          "task: a conveyor in the cell; a cube's motion from %s",
          belt_.enabled() ? ("the encoder on " + params.text("belt_encoder")).c_str() : "the frames alone");
    dependency_timeout_ = params.number("dependency_timeout");
    servo_srv_ = nh.advertiseService("vpp_task/servo_to_cube", &TaskNode::onServo, this);
    put_down_ = params.text("put_down");
    if (put_down_ != "origin" && !scene_.places.count(put_down_))
      throw std::invalid_argument("~put_down '" + put_down_ +
                                  "' is neither origin nor a place of scene.yaml");
    // The worker holds busy_ (no servo request) until the world the last process left is
    // settled; then it answers that process's goals and starts the server.
    std::unique_lock<std::mutex> started(start_mutex_);
    worker_ = std::thread([this] { work(); });
    start_cv_.wait(started, [this] { return worker_holds_busy_; });
  }

  ~TaskNode() override {
    goals_.close();
    if (worker_.joinable()) worker_.join();
  }

 private:
  ArmClientConfig armConfig(vpp_ros::ParamReader& params) const {
    ArmClientConfig c;
    c.result_timeout = config_.arm_result_timeout;
    c.servo_horizon = params.number("servo_horizon");
    c.servo_acceleration = params.number("servo_acceleration");
    return c;
  }

  // The camera's pose in the tool frame (both fixed on the gripper).
  Eigen::Isometry3d toolToCamera() const {
    std::vector<Eigen::Isometry3d> links;
    tool_kin_.linkPoses({}, vpp_world::kGripperStroke, &links);
    return links[tool_kin_.linkIndex("tool")].inverse() * links[tool_kin_.linkIndex("camera_optical")];
  }

  // The one thread that runs goals: first the settling a restart needs, then each goal in turn.
  void work() {
    std::string settled = "the goal had not yet moved the arm";
    {
      std::lock_guard<std::mutex> busy(busy_);
      {
        std::lock_guard<std::mutex> l(start_mutex_);
        worker_holds_busy_ = true;
      }
      start_cv_.notify_all();
      if (record_.interrupted()) settled = resume();
    }
    goals_.start(settled);
    vpp_msgs::PickPlaceGoalConstPtr goal;
    while (goals_.next(&goal)) goals_.finish(execute(goal));
  }

  // At every round of every wait: a canceled goal stops here, once (the sequence's run()
  // stops the arm); a stalled simulated clock is reported.
  void poll() {
    if (goals_.cancelRequested() && cancellable_.exchange(false))
      throw GoalCanceled("canceled by the client, mid-move");
    if (const auto said = clock_.poll()) feedback("recover", *said);
  }

  // The gap the fingers stalled at on what they close on (the record's object), or -1: nothing held.
  void onHold(double gap) {
    if (gap < 0 || !record_.held()) {
      record_.setHeld(std::nullopt);
      return;
    }
    vpp_task::HeldObject h = *record_.held();
    h.gap = gap;
    record_.setHeld(h);
  }

  // The last process died in a goal: the arm stopped, whatever the fingers still hold put
  // down (~put_down), the arm back at q_ob, before any goal runs. Returns what was done.
  std::string resume() {
    ROS_WARN("task: restarted in the middle of a goal%s: settling the arm first",
             record_.held() ? " with an object in the fingers" : "");
    try {
      waitForDependencies();
      stop();
      std::string why, account = "the arm was stopped";
      if (record_.held() && !putDownHeld(&why, &account)) {
        ROS_ERROR("task: restart: %s", why.c_str());
        return account + "; " + why + " (the next goal tries again first)";  // the record stays
      }
      if (vpp_motion::linfDistance(joints(), config_.q_observe) > 0.002) {
        try {
          moveLine(vpp_task::backOff(tool_kin_.tipPose(joints()), sequence_config_.lift), "restart: lift");
        } catch (const Failure& f) {
          ROS_WARN("task: restart: %s; planning home from here", f.what());
        }
        grip(sequence_config_.open, "restart: open");
        moveJoints(config_.q_observe, 0, "restart: home");
      }
      record_.setGoalActive(false);
      ROS_INFO("task: restart: the arm is at q_ob with the fingers empty");
      return account + ", and is at q_ob with the fingers empty";
    } catch (const std::exception& e) {
      ROS_ERROR("task: restart: the arm could not be settled: %s", e.what());
      return std::string("the arm could not be settled: ") + e.what();
    }
  }

  // With an object on record in the fingers: closes on it again (the gap says whether it
  // is still there) and puts it down at ~put_down. False, saying why, when it could not;
  // `account` (if given) gets what was done.
  bool putDownHeld(std::string* why, std::string* account = nullptr) {
    std::string ignored;
    if (!account) account = &ignored;
    const double gap = joints_.fingerGap();
    const double edge = 0.003;  // m: fingers this near closed or fully open hold nothing
    if (gap <= edge || gap >= vpp_world::kGripperStroke - edge ||
        (record_.held()->gap >= 0 && gap > record_.held()->gap + edge)) {
      ROS_INFO("task: the fingers are %.1f mm apart: the object on record is not held", gap * 1e3);
      record_.setHeld(std::nullopt);
      *account += ", the fingers held nothing";
      return true;
    }
    if (!grip(0.0, "close on the object held")) {  // nothing there: forgotten
      *account += ", the fingers closed on nothing";
      return true;
    }
    const vpp_task::HeldObject h = *record_.held();  // with the gap they stalled at now
    const bool origin = put_down_ == "origin";
    const Eigen::Vector3d target = origin ? h.pickedTarget(cube_.edge) : scene_.places.at(put_down_);
    const double yaw = origin ? vpp_task::faceYaw(h.picked.pose) : 0.0;
    const vpp_task::SequenceResult r =
        vpp_task::PickPlaceSequence(tool_kin_, sequence_config_, *this, &finger_model_)
            .putDown(h, target, yaw);
    if (!r.success) {
      *why = "putting down the object held failed: " + r.message;
      return false;
    }
    ROS_INFO("task: the object held %s at %s", r.message.c_str(),
             origin ? "where it was picked" : put_down_.c_str());
    *account +=
        std::string(", the object held was put down ") + (origin ? "where it was picked" : "at " + put_down_);
    put_down_seen_ = r.last_seen;
    return true;
  }

  // TaskPorts, by delegation.
  vpp_motion::ArmVector joints() override { return joints_.joints(); }
  void moveJoints(const vpp_motion::ArmVector& goal, double held_edge, const std::string& what) override {
    motion_.moveJoints(goal, held_edge, what);
  }
  void moveTool(const Eigen::Isometry3d& pose, double held_edge, const std::string& what) override {
    motion_.moveTool(pose, held_edge, what);
  }
  void moveLine(const Eigen::Isometry3d& pose, const std::string& what) override {
    motion_.moveLine(pose, what);
  }
  void moveBlended(const std::vector<Move>& moves, const std::string& what) override {
    motion_.moveBlended(moves, what);
  }
  bool grip(double opening, const std::string& what) override { return gripper_.grip(opening, what); }
  void startGrip(double opening, const std::string& what) override { gripper_.startGrip(opening, what); }
  void release(double opening, double clear_by, const std::string& what) override {
    gripper_.release(opening, clear_by, what);
  }
  bool holding() override { return gripper_.holding(); }
  vpp_task::ObjectFace detect(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                              const Eigen::Vector3d* near) override {
    return perception_.detect(what, placed, near);
  }
  std::vector<vpp_task::ObjectFace> facesSeen() override { return perception_.facesSeen(); }
  void setObstacles(const std::vector<vpp_task::ObjectFace>& objects) override {
    motion_.setObstacles(objects);
  }
  vpp_task::ServoOutcome servo(const vpp_task::ObjectFace& face, const Eigen::Isometry3d& pregrasp) override {
    if (perception_.part()) return servoOnModel(pregrasp);
    const ServoRun r = servo_.run(face, pregrasp);
    return {r.final_rms_px, r.iterations, r.moved};
  }
  // A part's second look is position-based, on its tracked model: the look from the pre-grasp
  // put the pre-grasp at `pregrasp`; the arm moves there unless already within 1.5 mm and 1 deg,
  // and the sequence's second look then gives the pose the approach uses.
  vpp_task::ServoOutcome servoOnModel(const Eigen::Isometry3d& pregrasp) {
    const Eigen::Isometry3d tool = tool_kin_.tipPose(joints());
    const double off = (tool.translation() - pregrasp.translation()).norm();
    const double turn = Eigen::AngleAxisd(tool.linear().transpose() * pregrasp.linear()).angle();
    if (off < kModelServoMetres && turn < kModelServoRadians) return {0, 0, false};
    feedback("servo",
             vpp_task::detail::format("PBVS on the tracked model: %.1f mm, %.1f deg to the pre-grasp",
                                      off * 1e3, turn * 180 / M_PI));
    moveTool(pregrasp, 0, "PBVS to the pre-grasp");
    return {0, 1, true};
  }
  static constexpr double kModelServoMetres = 0.0015, kModelServoRadians = M_PI / 180;

  vpp_task::MovingGraspResult graspMoving(const vpp_task::ObjectFace& face, double seen_at,
                                          const Eigen::Vector3d& velocity,
                                          const Eigen::Isometry3d& tool_in_face,
                                          const vpp_task::MovingGraspConfig& config) override {
    return servo_.runMoving(face, seen_at, velocity, tool_in_face, config, gripper_, belt_);
  }
  std::optional<vpp_task::BeltReading> belt() override { return belt_.latest(); }
  double now() override { return vpp_task_node::now(); }
  double lastLookStamp() override {
    const auto look = perception_.currentLook();
    return look ? look->header.stamp.toSec() : now();
  }
  void stop() override { arm_.stop(); }
  void closingOn(const vpp_task::HeldObject& object) override { record_.setHeld(object); }
  void feedback(const std::string& state, const std::string& msg) override {
    vpp_msgs::PickPlaceFeedback f;
    f.state = state;
    f.message = msg;
    goals_.publishFeedback(f);
    ROS_INFO("task: %s: %s", state.c_str(), msg.c_str());
    if (goals_.cancelRequested() && cancellable_.exchange(false))
      throw GoalCanceled("canceled by the client, before " + state);
  }

  // The second look alone (vpp_msgs/ServoToCube), from wherever the arm is.
  bool onServo(vpp_msgs::ServoToCube::Request&, vpp_msgs::ServoToCube::Response& res) {
    std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
    if (!busy.owns_lock()) {
      res.message = "refused: a pick_place goal or another servo request is running";
      return true;
    }
    try {
      const vpp_task::ObjectFace face_world = detect("servo: look", {}, nullptr);
      if (-face_world.pose.linear().col(2).z() < config_.top_face_min_cos)
        throw Failure(Outcome::kGraspFailed, "servo: the face seen is not the top one");
      const Eigen::Isometry3d pregrasp =
          vpp_task::backOff(vpp_task::graspToolPose(face_world, tool_kin_.tipPose(joints()).linear().col(0)),
                            sequence_config_.pregrasp_distance);
      const ServoRun r = servo_.run(face_world, pregrasp);
      res.final_rms_px = r.final_rms_px;
      res.initial_rms_px = r.first_rms_px;
      res.iterations = r.iterations;
      res.success = r.final_rms_px < servo_.rmsGoal();
      char buf[120];
      std::snprintf(buf, sizeof buf, "%s: %.2f px to %.2f px in %d iterations",
                    res.success ? "converged" : "timed out", res.initial_rms_px, res.final_rms_px,
                    res.iterations);
      res.message = buf;
    } catch (const std::exception& e) {
      stop();
      res.success = false;
      res.message = e.what();
    }
    ROS_INFO("task: servo_to_cube: %s", res.message.c_str());
    return true;
  }

  // The actions and services a goal needs, each waited for in wall time (a loaded machine
  // starts nodes seconds apart; a stalled clock must not make the wait endless).
  void waitForDependencies() {
    const std::string after = " after " + std::to_string(dependency_timeout_) + " s";
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(dependency_timeout_);
    while (!(arm_.connected() && gripper_.connected())) {
      if (!ros::ok() || ros::WallTime::now() > give_up)
        throw Failure(Outcome::kNotReady, "the arm's or the gripper's action server is not up" + after);
      ros::WallDuration(0.05).sleep();
    }
    for (const char* service : {"perception/detect", "vpp_motion/plan_to_joints", "vpp_motion/plan_to_pose",
                                "vpp_motion/plan_cartesian", "vpp_motion/limits"})
      if (!ros::service::waitForService(service, ros::Duration(dependency_timeout_)))
        throw Failure(Outcome::kNotReady, std::string("service ") + service + " is not up" + after);
    if (perception_.part() &&
        !ros::service::waitForService("perception/detect_parts", ros::Duration(dependency_timeout_)))
      throw Failure(Outcome::kNotReady, "service perception/detect_parts is not up" + after +
                                            " (perception_node serves it with ~parts_config)");
    // The motion node's acceleration ranks the grasps by their moves' times, and its margin
    // is kept at the pre-grasp.
    vpp_msgs::MotionLimits limits;
    callService(calls_, "vpp_motion/limits", limits, "the motion node's limits");
    sequence_config_.move_acceleration = limits.response.acceleration;
    sequence_config_.planned_margin = limits.response.margin;
    // A goal sent as the system starts may come before the first joint state.
    while (!joints_.ready()) {
      if (!ros::ok() || ros::WallTime::now() > give_up)
        throw Failure(Outcome::kNotReady, "no joint state with the arm's joints and " +
                                              joints_.fingerJoint() + " on joint_states" + after);
      ros::WallDuration(0.02).sleep();
    }
  }

  // The goal's sequence (or its refusal) and its result; nothing is left in the fingers.
  vpp_msgs::PickPlaceResult execute(const vpp_msgs::PickPlaceGoalConstPtr& goal) {
    std::lock_guard<std::mutex> busy(busy_);
    vpp_msgs::PickPlaceResult result;
    result.verified_err = -1;
    phases_.clear();
    double start = now();
    const std::string region = goal->use_target ? "the target" : goal->region.empty() ? "bowl" : goal->region;
    vpp_task::SequenceGoal g;
    g.yaw = goal->yaw;
    g.all_cubes = goal->all_cubes;
    g.stack = goal->stack;
    g.onto_cube = goal->onto_cube;
    g.named_cube = goal->use_tag;
    tf2::fromMsg(goal->row_step, g.row_step);
    g.from_conveyor = goal->from_conveyor;
    g.count = goal->count;
    vpp_task::SequenceResult r;
    bool put_down_failed = false;
    int target = PerceptionClient::kAnyObject;
    try {
      if (!goal->object.empty()) {
        const vpp_world::PartSpec* part = parts_.find(goal->object);
        if (!part) {
          std::string kinds;
          for (const auto& p : parts_.parts) kinds += (kinds.empty() ? "" : ", ") + p.name;
          throw Failure(Outcome::kInvalidGoal,
                        "object '" + goal->object + "' is no part of config/parts.yaml (" + kinds + ")");
        }
        if (goal->use_tag || goal->onto_cube)
          throw Failure(Outcome::kInvalidGoal,
                        "a goal naming a part (object) is not one with use_tag or onto_cube");
        perception_.setPart(part, goal->yaw);
        g.named_cube = true;
      }
      if (goal->use_tag) {
        target = perception_.tagObject(goal->tag_id);
        if (target < 0)
          throw Failure(
              Outcome::kInvalidGoal,
              "tag id " + std::to_string(goal->tag_id) + " is on no tagged cube or box (config/tags.yaml: " +
                  std::to_string(tags_.cube_count) + " tagged cubes and " + std::to_string(tags_.box_count) +
                  " boxes, object k's ids those of the first of its kind + 6 k)");
      }
      perception_.setTarget(target);
      if (goal->onto_cube && !goal->use_target)
        throw Failure(Outcome::kInvalidGoal,
                      "onto_cube needs use_target: the target's x and y choose the cube below");
      if (goal->use_target) {
        tf2::fromMsg(goal->target, g.target);
      } else {
        const auto place_it = scene_.places.find(region);
        if (place_it == scene_.places.end())
          throw Failure(Outcome::kInvalidGoal, "unknown target region '" + region + "'");
        g.target = place_it->second;
        const auto approach = scene_.place_approach.find(region);
        if (approach != scene_.place_approach.end()) g.above_place = approach->second;
      }
      waitForDependencies();
      record_.setGoalActive(true);
      std::string why;
      if (record_.held() && !putDownHeld(&why)) {
        put_down_failed = true;
        throw Failure(Outcome::kStillHolding, "the fingers still hold an object from before: " + why);
      }
      phases_.clear();  // the cycle starts once everything it needs is up
      start = now();
      motion_.setObstacles({});
      cancellable_ = true;
      r = vpp_task::PickPlaceSequence(tool_kin_, sequence_config_, *this, &finger_model_).run(g);
      cancellable_ = false;
      motion_.setObstacles({});
      if (r.success) r.message += " in " + region;
      if (r.success && !goal->object.empty()) r.message = goal->object + ": " + r.message;
      if (r.success && goal->use_tag)
        r.message = tags_.objectName(target) + " (tag " + std::to_string(goal->tag_id) + ") " + r.message;
    } catch (const std::exception& ex) {
      cancellable_ = false;
      stop();
      r.success = false;
      const auto* f = dynamic_cast<const Failure*>(&ex);
      r.outcome = f ? f->outcome : Outcome::kInternal;
      r.message = ex.what();
    }
    perception_.setTarget(PerceptionClient::kAnyObject);
    perception_.setPart(nullptr);
    // Nothing is left in the fingers at a goal's end: a failure while holding puts it down.
    if (!r.success && record_.held() && !put_down_failed) {
      std::string why;
      try {
        if (holding())
          r.message += putDownHeld(&why) ? std::string("; the object held was put down (") + put_down_ + ")"
                                         : "; " + why;
      } catch (const std::exception& e) {
        r.message += std::string("; the object held could not be put down: ") + e.what();
      }
    }
    record_.setGoalActive(false);
    if (!r.success) ROS_WARN("task: failed: %s", r.message.c_str());
    result.success = r.success;
    result.error_code = static_cast<uint8_t>(r.outcome);
    result.message = r.message;
    result.cubes_placed = r.cubes_placed;
    result.cube_messages = r.cube_messages;
    for (const auto o : r.cube_outcomes) result.cube_outcomes.push_back(static_cast<uint8_t>(o));
    if (put_down_seen_) r.last_seen = put_down_seen_;
    put_down_seen_.reset();
    if (r.last_seen) result.last_seen.push_back(tf2::toMsg(*r.last_seen));
    result.pick_attempts = r.pick_attempts;
    result.ibvs_iterations = r.ibvs_iterations;
    result.ibvs_final_rms_px = r.ibvs_final_rms_px;
    result.verified_err = r.verified_err;
    result.total_time = now() - start;
    result.phase_time.assign(phases_.s.begin(), phases_.s.end());
    return result;
  }

  static constexpr int kMaxAbandonedCalls = 4;  // per service (vpp_ros::BoundedCalls)

  vpp_motion::Kinematics camera_kin_, tool_kin_;
  vpp_motion::CollisionModel finger_model_;  // the robot alone: grasps against neighbours
  vpp_world::CubeSpec cube_;
  vpp_world::SceneSpec scene_;
  vpp_world::TaskConfig config_;
  vpp_world::TagSpec tags_;
  vpp_world::PartCatalogue parts_;
  vpp_task::SequenceConfig sequence_config_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  PhaseTimes phases_;
  ClockWatch clock_;
  GoalRecord record_;  // read before any adapter starts
  vpp_ros::BoundedCalls calls_;
  JointMonitor joints_;
  ArmClient arm_;
  GripperClient gripper_;
  PerceptionClient perception_;
  MotionClient motion_;
  ServoRunner servo_;
  BeltMonitor belt_;
  GoalServer goals_;
  ros::ServiceServer servo_srv_;
  std::mutex busy_;                               // one goal or servo request at a time
  std::string put_down_;                          // ~put_down
  std::optional<Eigen::Vector3d> put_down_seen_;  // the object put down, as its final look saw it
  double dependency_timeout_ = 60;
  std::atomic<bool> cancellable_{false};  // the sequence runs: the next step throws GoalCanceled
  std::thread worker_;
  std::mutex start_mutex_;
  std::condition_variable start_cv_;
  bool worker_holds_busy_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  // The node waits for the camera's info and the joints while it starts.
  return vpp_ros::runNode(
      argc, argv, {"vpp_task", vpp_task::taskNodeParams(), 3, true},
      [](ros::NodeHandle& nh, ros::NodeHandle&, vpp_ros::ParamReader& params) {
        const std::string mount = params.text("camera_mount");
        // The URDF's text, with the calibrated camera mount when there is one.
        const std::string urdf = vpp_world::urdfWithCameraMount(params.required("urdf"), mount);
        if (!mount.empty())
          ROS_INFO("task_node: the camera mount of %s (hand-eye calibration)", mount.c_str());
        const std::string config_dir = params.required("config_dir");
        return vpp_ros::StartedNode{std::make_shared<TaskNode>(nh, params, urdf, config_dir), {}};
      });
}
