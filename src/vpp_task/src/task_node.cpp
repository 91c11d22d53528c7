// task_node: the pick-and-place of seed 2.5 with an IBVS second look, as an action over
// the simulator's (or a robot's) interfaces, perception and motion. It never reads ground
// truth. Interface: vpp_task/README.md.
#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/action_server.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/CubeDetections.h>
#include <vpp_msgs/DetectCubes.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/PlanCartesian.h>
#include <vpp_msgs/PlanSequence.h>
#include <vpp_msgs/PlanToJoints.h>
#include <vpp_msgs/PlanToPose.h>
#include <vpp_msgs/ServoStatus.h>
#include <vpp_msgs/ServoToCube.h>
#include <vpp_msgs/TagDetections.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "vpp_motion/motion_node_params.h"
#include "vpp_ros/node_main.h"
#include "vpp_task/face_tracking.h"
#include "vpp_task/goal_queue.h"
#include "vpp_task/grasp.h"
#include "vpp_task/ibvs.h"
#include "vpp_task/sequence.h"
#include "vpp_task/servo_loop.h"
#include "vpp_task/task_node_params.h"
#include "vpp_world/camera_mount.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/tag_model.h"
#include "vpp_world/task_config.h"

namespace {

using TrajectoryClient = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
using GripperClient = actionlib::SimpleActionClient<control_msgs::GripperCommandAction>;
// A plain ActionServer with the node's own queue: SimpleActionServer orders goals by their
// stamps, so one goal stamped in wall time (a client up before /use_sim_time) recalls every
// later goal.
using Server = actionlib::ActionServer<vpp_msgs::PickPlaceAction>;
using GoalHandle = Server::GoalHandle;

Eigen::Isometry3d toEigen(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d t;
  tf2::fromMsg(p, t);
  return t;
}

using vpp_task::ArmFailure;
static_assert(ArmFailure::kGoalToleranceViolated ==
                  control_msgs::FollowJointTrajectoryResult::GOAL_TOLERANCE_VIOLATED,
              "the core's code mirrors the action's");
using vpp_task::NoCubeSeen;
using Failure = vpp_task::TaskFailure;
using Retryable = vpp_task::RetryableFailure;
constexpr vpp_task::Outcome kNotReady = vpp_task::Outcome::kNotReady,
                            kInvalidGoal = vpp_task::Outcome::kInvalidGoal,
                            kGripperFailed = vpp_task::Outcome::kGripperFailed,
                            kPerceptionFailed = vpp_task::Outcome::kPerceptionFailed;
struct GoalCanceled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Simulated-time stopwatch adding into one of the phases.
enum Phase { kPerception = 0, kPlanning, kExecution, kManipulation, kServoing, kPhases };

class TaskNode : public vpp_task::TaskPorts {
 public:
  TaskNode(ros::NodeHandle& nh, vpp_ros::ParamReader& params, const std::string& urdf,
           const std::string& config_dir)
      : nh_(nh),
        camera_kin_(urdf, "camera_optical"),
        tool_kin_(urdf, "tool"),
        finger_model_(tool_kin_, urdf, vpp_world::SceneSpec{}),
        cube_(vpp_world::loadCubeSpec(config_dir + "/cube.yaml")),
        scene_(vpp_world::loadSceneSpec(config_dir + "/scene.yaml")),
        config_(vpp_world::loadTaskConfig(config_dir + "/task.yaml")),
        tags_(vpp_world::loadTagSpec(config_dir + "/tags.yaml")),
        tf_listener_(tf_buffer_),
        arm_(nh, params.text("arm_action"), true),
        gripper_(nh, params.text("gripper_action"), true),
        server_(
            nh, "pick_place", [this](GoalHandle g) { onGoal(g); }, [this](GoalHandle g) { onCancel(g); },
            false),
        waiting_(params.integer("max_waiting_goals")) {
    for (int i = 0; i < 7; ++i) q_observe_[i] = config_.q_observe[i];
    vpp_task::SequenceConfig& sc = sequence_config_;
    sc.q_observe = q_observe_;
    sc.edge = cube_.edge;
    sc.top_face_min_cos = config_.top_face_min_cos;
    sc.open = vpp_world::kGripperStroke;
    pregrasp_distance_ = params.number("pregrasp_distance");
    sc.pregrasp_distance = pregrasp_distance_;
    sc.grasp_offset = params.number("grasp_height_offset");
    servo_rms_px_ = params.number("servo_rms_px");
    servo_timeout_ = params.number("servo_timeout");
    grip_force_ = params.number("grip_force");
    sc.lift = params.number("lift");
    sc.above_place = params.number("above_place");
    sc.final_look_height = params.number("final_look_height");
    // The motion node's acceleration ranks the grasps by their moves' times, and its margin
    // is kept at the pre-grasp: its own parameters, or their defaults.
    ros::param::param<double>(
        "vpp_motion/acceleration", sc.move_acceleration,
        vpp_ros::findSpec(vpp_motion::motionNodeParams(), "acceleration").number_default);
    ros::param::param<double>("vpp_motion/margin", sc.planned_margin,
                              vpp_ros::findSpec(vpp_motion::motionNodeParams(), "margin").number_default);
    dependency_timeout_ = params.number("dependency_timeout");
    dark_frame_wait_ = params.number("dark_frame_wait");
    service_timeout_ = params.number("service_timeout");
    sc.max_pick_attempts = params.integer("max_pick_attempts");
    line_speed_scale_ = params.number("line_speed_scale");
    sc.verify_tolerance = params.number("verify_tolerance");
    sc.verify_yaw_tolerance = params.number("verify_yaw_tolerance") * M_PI / 180;
    sc.max_cubes = params.integer("max_cubes");
    finger_joint_ = params.text("finger_joint");
    servo_horizon_ = params.number("servo_horizon");
    servo_acceleration_ = params.number("servo_acceleration");
    // The camera's pose in the tool frame (both fixed on the gripper).
    std::vector<Eigen::Isometry3d> links;
    tool_kin_.linkPoses({}, vpp_world::kGripperStroke, &links);
    tool_to_camera_ =
        links[tool_kin_.linkIndex("tool")].inverse() * links[tool_kin_.linkIndex("camera_optical")];
    sc.camera_in_tool = tool_to_camera_;
    sc.scene = scene_;
    camera_info_sub_ = nh.subscribe("camera/camera_info", 1, &TaskNode::onCameraInfo, this);
    joints_sub_ = nh.subscribe("joint_states", 10, &TaskNode::onJoints, this);
    servo_status_pub_ = nh.advertise<vpp_msgs::ServoStatus>("vpp_task/servo_status", 20);
    servo_srv_ = nh.advertiseService("vpp_task/servo_to_cube", &TaskNode::onServo, this);
    put_down_ = params.text("put_down");
    if (put_down_ != "origin" && !scene_.places.count(put_down_))
      throw std::invalid_argument("~put_down '" + put_down_ +
                                  "' is neither origin nor a place of scene.yaml");
    loadRecord();
    // The worker holds busy_ (no servo request) until the world the last process left is
    // settled; then it answers that process's goals and starts the server.
    std::unique_lock<std::mutex> started(start_mutex_);
    worker_ = std::thread([this] { work(); });
    start_cv_.wait(started, [this] { return worker_holds_busy_; });
  }

  ~TaskNode() override {
    waiting_.close();
    if (worker_.joinable()) worker_.join();
  }

 private:
  // What outlives the process, on the parameter server beside the node's own parameters
  // (<node>_state/goal_active while a goal runs, <node>_state/held while the fingers close
  // on or hold an object, running_goal and waiting_goals: the ids of the goals taken and not
  // yet answered): a respawned task reads it.
  static ros::NodeHandle record() { return ros::NodeHandle(ros::this_node::getName() + "_state"); }

  void loadRecord() {
    ros::NodeHandle pnh = record();
    bool active = false;
    pnh.param("goal_active", active, false);
    pnh.param("running_goal", orphan_running_, std::string());
    pnh.param("waiting_goals", orphan_waiting_, std::vector<std::string>());
    std::vector<double> numbers;
    if (pnh.getParam("held", numbers)) {
      vpp_task::HeldObject h;
      if (vpp_task::HeldObject::fromNumbers(numbers, &h))
        held_ = h;
      else
        ROS_WARN("task_node: %s is not 22 finite numbers; ignored", pnh.resolveName("held").c_str());
    }
    interrupted_ = active || held_.has_value();
  }

  void recordHeld(const std::optional<vpp_task::HeldObject>& h) {
    held_ = h;
    ros::NodeHandle pnh = record();
    if (h)
      pnh.setParam("held", h->toNumbers());
    else if (pnh.hasParam("held"))
      pnh.deleteParam("held");
  }

  void closingOn(const vpp_task::HeldObject& object) override { recordHeld(object); }

  // Writes the ids of the goal running and those waiting (goals_mutex_ held).
  void recordGoals() {
    ros::NodeHandle pnh = record();
    if (has_active_)
      pnh.setParam("running_goal", active_.getGoalID().id);
    else
      pnh.deleteParam("running_goal");
    const std::vector<std::string> waiting = waiting_.ids();
    if (waiting.empty())
      pnh.deleteParam("waiting_goals");
    else
      pnh.setParam("waiting_goals", waiting);
  }

  // Goals are taken in arrival order, whatever their stamps, up to ~max_waiting_goals.
  void onGoal(GoalHandle goal) {
    std::lock_guard<std::mutex> l(goals_mutex_);
    const std::string id = goal.getGoalID().id;
    const std::size_t ahead = waiting_.ids().size() + (has_active_ ? 1 : 0);
    if (!waiting_.push(id, goal)) {
      vpp_msgs::PickPlaceResult r;
      r.verified_err = -1;
      r.message =
          "refused: " + std::to_string(ahead) + " goals are already running or waiting (~max_waiting_goals)";
      ROS_WARN("task: goal %s %s", id.c_str(), r.message.c_str());
      goal.setRejected(r, r.message);
      return;
    }
    recordGoals();
    if (ahead > 0) ROS_INFO("task: goal %s waits behind %zu", id.c_str(), ahead);
  }

  // A waiting goal is dropped untouched; the running one stops at its next step (feedback),
  // puts down what it holds and ends PREEMPTED.
  void onCancel(GoalHandle goal) {
    std::lock_guard<std::mutex> l(goals_mutex_);
    GoalHandle waiting;
    if (waiting_.remove(goal.getGoalID().id, &waiting)) {
      vpp_msgs::PickPlaceResult r;
      r.verified_err = -1;
      r.message = "canceled before it started: nothing was done";
      waiting.setCanceled(r, r.message);
      recordGoals();
    } else if (has_active_ && active_.getGoalID().id == goal.getGoalID().id) {
      cancel_requested_ = true;
      ROS_WARN("task: goal %s canceled: it stops at its next step", goal.getGoalID().id.c_str());
    }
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
      if (interrupted_) settled = resume();
    }
    answerOrphans(settled);
    server_.start();
    ROS_INFO("task_node: ready (pick_place action)");
    GoalHandle goal;
    while (waiting_.pop(&goal)) {
      {
        std::lock_guard<std::mutex> l(goals_mutex_);
        active_ = goal;
        has_active_ = true;
        goal.setAccepted();
        recordGoals();
      }
      const vpp_msgs::PickPlaceResult result = execute(goal.getGoal());
      std::lock_guard<std::mutex> l(goals_mutex_);
      if (cancel_requested_ && !result.success) {
        vpp_msgs::PickPlaceResult canceled = result;
        canceled.error_code = vpp_msgs::PickPlaceResult::CANCELED;
        goal.setCanceled(canceled, result.message);
      } else if (result.success)
        goal.setSucceeded(result);
      else
        goal.setAborted(result, result.message);
      has_active_ = false;
      cancel_requested_ = false;
      active_ = GoalHandle();
      recordGoals();
    }
  }

  // The last process's goals, which its clients still wait on, get their account before the
  // server's first status (which would make the clients call them LOST).
  void answerOrphans(const std::string& settled) {
    if (orphan_running_.empty() && orphan_waiting_.empty()) return;
    // Answered once every client of those goals (its node named in the goal's id) has
    // connected, or after 3 s.
    std::set<std::string> callers;
    for (const auto& id : orphan_waiting_) callers.insert(vpp_task::goalCaller(id));
    if (!orphan_running_.empty()) callers.insert(vpp_task::goalCaller(orphan_running_));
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
    if (!orphan_running_.empty())
      answer(orphan_running_, "the task node was restarted during this goal; " + settled);
    for (const auto& id : orphan_waiting_)
      answer(id, "the task node was restarted before this goal started: nothing was done; send it again");
    ros::NodeHandle pnh = record();
    pnh.deleteParam("running_goal");
    pnh.deleteParam("waiting_goals");
  }

  // The last process died in a goal: the arm stopped, whatever the fingers still hold put
  // down (~put_down), the arm back at q_ob, before any goal runs. Returns what was done.
  std::string resume() {
    ROS_WARN("task: restarted in the middle of a goal%s: settling the arm first",
             held_ ? " with an object in the fingers" : "");
    try {
      waitForDependencies();
      stop();
      std::string why, account = "the arm was stopped";
      if (held_ && !putDownHeld(&why, &account)) {
        ROS_ERROR("task: restart: %s", why.c_str());
        return account + "; " + why + " (the next goal tries again first)";  // the record stays
      }
      if (vpp_motion::linfDistance(joints(), q_observe_) > 0.002) {
        try {
          moveLine(vpp_task::backOff(tool_kin_.tipPose(joints()), sequence_config_.lift), "restart: lift");
        } catch (const Failure& f) {
          ROS_WARN("task: restart: %s; planning home from here", f.what());
        }
        grip(sequence_config_.open, "restart: open");
        moveJoints(q_observe_, 0, "restart: home");
      }
      record().deleteParam("goal_active");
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
    const double gap = fingerGap();
    const double edge = 0.003;  // m: fingers this near closed or fully open hold nothing
    if (gap <= edge || gap >= vpp_world::kGripperStroke - edge ||
        (held_->gap >= 0 && gap > held_->gap + edge)) {
      ROS_INFO("task: the fingers are %.1f mm apart: the object on record is not held", gap * 1e3);
      recordHeld(std::nullopt);
      *account += ", the fingers held nothing";
      return true;
    }
    if (!grip(0.0, "close on the object held")) {  // nothing there: forgotten
      *account += ", the fingers closed on nothing";
      return true;
    }
    const vpp_task::HeldObject h = *held_;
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

  // The arm's joints and the finger gap (the URDF's finger joint is half the gap); joint
  // states may come in parts (an arm driver and a gripper driver each publish their own).
  void onJoints(const sensor_msgs::JointState::ConstPtr& m) {
    if (m->name.size() != m->position.size()) return;
    vpp_motion::ArmVector q;
    int found = 0;
    std::lock_guard<std::mutex> l(mutex_);
    for (size_t k = 0; k < m->name.size(); ++k) {
      for (int j = 0; j < 7; ++j)
        if (m->name[k] == vpp_world::armJointNames()[j]) q[j] = m->position[k], ++found;
      if (m->name[k] == finger_joint_ && std::isfinite(m->position[k])) {
        finger_gap_ = 2 * m->position[k];
        finger_received_ = ros::WallTime::now();
        finger_stamp_ = m->header.stamp;
        // Without velocities the fingers count as still: the gap alone is judged.
        fingers_at_rest_ =
            m->velocity.size() != m->name.size() || !(std::abs(2 * m->velocity[k]) > kFingerRestSpeed);
        ++finger_messages_;
      }
    }
    if (found != 7) {  // a gripper driver's own joint state
      joints_cv_.notify_all();
      return;
    }
    joints_ = q;
    joints_stamp_ = m->header.stamp;
    have_joints_ = true;
    arm_at_rest_ = true;
    if (m->velocity.size() == m->name.size()) {
      for (size_t k = 0; k < m->name.size(); ++k) {
        for (int j = 0; j < 7; ++j)
          if (m->name[k] == vpp_world::armJointNames()[j] && std::abs(m->velocity[k]) > kRestSpeed)
            arm_at_rest_ = false;
      }
    }
    ++joint_messages_;
    joints_cv_.notify_all();
  }

  // Waits (up to kRestWait of wall time) for a joint state that arrives from now on and
  // shows the arm at rest (when the driver sends velocities): an action's result may
  // overtake the motion's last joint states, and the next motion starts from these. A state
  // at rest already received, stamped at or after `ended` (a trajectory's end, simulated
  // time), is as good: at rest so near the end, the arm is within 0.1 mrad of it.
  void awaitRestingJoints(const ros::Time& ended = ros::Time()) {
    std::unique_lock<std::mutex> l(mutex_);
    if (!ended.isZero() && arm_at_rest_ && joints_stamp_ >= ended) return;
    const uint64_t seen = joint_messages_;
    if (!joints_cv_.wait_for(l, kRestWait, [&] { return joint_messages_ > seen && arm_at_rest_; }))
      ROS_WARN("task: no joint state at rest within %.1f s of the motion's end",
               std::chrono::duration<double>(kRestWait).count());
  }

  // A finger reading is stale when it is older than joint_state_max_age both in simulated
  // and in wall time: a simulator running many times faster than wall time makes the first
  // short, one that stalls a moment makes the second; a dead driver makes both. Call with
  // mutex_ held.
  bool fingerReadingFresh() const {
    if (finger_received_.isZero()) return false;
    const double max_age = config_.joint_state_max_age;
    return (ros::Time::now() - finger_stamp_).toSec() <= max_age ||
           (ros::WallTime::now() - finger_received_).toSec() <= max_age;
  }

  // The finger gap (m) from a recent joint state.
  double fingerGap() {
    std::lock_guard<std::mutex> l(mutex_);
    if (!fingerReadingFresh())
      throw Failure(kNotReady, "no recent joint state of the finger joint '" + finger_joint_ + "'");
    return finger_gap_;
  }

  // Holding: the last close stalled on something and the fingers have not closed past the
  // gap they stalled at (by more than hold_slip) since. Judged on fingers at rest: an object
  // that slipped out as a motion ended leaves them still closing, short of that gap for a moment.
  bool holding() override {
    if (!last_close_stalled_) return false;
    awaitRestingFingers();
    const bool held = fingerGap() >= held_gap_ - config_.hold_slip;
    if (!held) recordHeld(std::nullopt);
    return held;
  }

  // Waits (up to kRestWait of wall time) for a finger reading that arrives from now on and
  // shows the fingers still.
  void awaitRestingFingers() {
    std::unique_lock<std::mutex> l(mutex_);
    const uint64_t seen = finger_messages_;
    if (!joints_cv_.wait_for(l, kRestWait, [&] { return finger_messages_ > seen && fingers_at_rest_; }))
      ROS_WARN("task: no finger reading at rest within %.1f s",
               std::chrono::duration<double>(kRestWait).count());
  }

  void onDetections(const vpp_msgs::CubeDetections::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex_);
    detections_ = m;
  }

  void onTags(const vpp_msgs::TagDetections::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mutex_);
    tag_detections_ = m;
  }

  // The latest joint state has every arm joint slower than kRestSpeed.
  bool atRest() {
    std::lock_guard<std::mutex> l(mutex_);
    return have_joints_ && arm_at_rest_;
  }

  vpp_motion::ArmVector joints() override {
    std::lock_guard<std::mutex> l(mutex_);
    if (!have_joints_) throw Failure(kNotReady, "no joint states");
    return joints_;
  }

  void feedback(const std::string& state, const std::string& msg) override {
    vpp_msgs::PickPlaceFeedback f;
    f.state = state;
    f.message = msg;
    {
      std::lock_guard<std::mutex> l(goals_mutex_);
      if (has_active_) active_.publishFeedback(f);
    }
    ROS_INFO("task: %s: %s", state.c_str(), msg.c_str());
    throwIfCanceled("before " + state);
  }

  double now() const { return ros::Time::now().toSec(); }

  // A persistent connection to `service`, made on first use (a call then costs no lookup at
  // the master and no new connection); *reused when it was made by an earlier call.
  template <class Service>
  ros::ServiceClient serviceClient(const std::string& service, bool* reused) {
    std::lock_guard<std::mutex> l(calls_mutex_);
    ros::ServiceClient& c = service_clients_[service];
    *reused = c.isValid();
    if (!*reused) c = ros::NodeHandle().serviceClient<Service>(service, true);
    return c;
  }

  void forgetClient(const std::string& service) {
    std::lock_guard<std::mutex> l(calls_mutex_);
    service_clients_.erase(service);
  }

  // The count of callOnce's calls to `service` given up on and not answered yet.
  std::shared_ptr<std::atomic<int>> abandonedCalls(const std::string& service) {
    std::lock_guard<std::mutex> l(calls_mutex_);
    auto& c = abandoned_calls_[service];
    if (!c) c = std::make_shared<std::atomic<int>>(0);
    return c;
  }

  // A service call that fails or does not answer within ~service_timeout (wall time; the
  // server restarting, a dropped connection, a hung planner) is asked once more, after the
  // service is back (within ~service_timeout, at least 5 s); the requests are stateless, so
  // asking twice is safe.
  // Throws a Failure naming `what` when neither answers.
  template <class Service>
  void callService(const std::string& name, Service& s, const std::string& what) {
    std::string why;
    if (callOnce(name, s, &why)) return;
    // A respawned node takes seconds to serve again (perception: 5.3 s in CI after SIGKILL).
    const double wait = std::max(5.0, service_timeout_);
    ROS_WARN("task: %s: the call to %s failed or timed out; waiting up to %.0f s for it and asking once more",
             what.c_str(), name.c_str(), wait);
    if (!ros::service::waitForService(name, ros::Duration(wait))) {
      why = "not advertised again within " + std::to_string(static_cast<int>(wait)) + " s";
    } else if (callOnce(name, s, &why)) {
      return;
    }
    throw Failure(kNotReady, what + ": the call to " + name + " failed twice (" + why + ")");
  }

  // One call on its own thread, so that a server that never answers cannot hold the task:
  // after the timeout the thread is left to finish on its own copy of the request. Threads
  // left so are counted per service; with kMaxAbandonedCalls of them still waiting, a call
  // to that service is refused at once, so a server that never answers costs at most that
  // many threads.
  template <class Service>
  // `why`: the reason when it returns false.
  bool callOnce(const std::string& name, Service& s, std::string* why) {
    const std::shared_ptr<std::atomic<int>> abandoned = abandonedCalls(name);
    if (*abandoned >= kMaxAbandonedCalls) {
      *why = "not called: " + std::to_string(abandoned->load()) + " earlier calls have not been answered";
      ROS_ERROR("task: %s: %s", name.c_str(), why->c_str());
      return false;
    }
    struct Call {
      Service service;
      std::promise<bool> answered;
      std::mutex mutex;
      bool finished = false, given_up = false;  // under mutex
    };
    auto call = std::make_shared<Call>();
    call->service = s;
    std::future<bool> done = call->answered.get_future();
    bool reused = false;
    ros::ServiceClient client = serviceClient<Service>(name, &reused);
    std::thread([client, call, abandoned]() mutable {
      const bool ok = client.call(call->service);
      std::lock_guard<std::mutex> l(call->mutex);
      call->finished = true;
      if (call->given_up) --*abandoned;
      call->answered.set_value(ok);
    }).detach();
    if (done.wait_for(std::chrono::duration<double>(service_timeout_)) != std::future_status::ready) {
      std::lock_guard<std::mutex> l(call->mutex);
      if (!call->finished) {
        call->given_up = true;
        ++*abandoned;
        forgetClient(name);  // the next call on a connection of its own, not queued behind this one
        char buf[64];
        std::snprintf(buf, sizeof buf, "no answer within %.0f s", service_timeout_);
        *why = buf;
        ROS_ERROR("task: %s: %s", name.c_str(), buf);
        return false;
      }
    }
    if (!done.get()) {
      forgetClient(name);
      // The server restarted since the connection was made: once more on a new one.
      if (reused) return callOnce(name, s, why);
      *why = "the call failed (no server, or the connection dropped)";
      return false;
    }
    s.response = call->service.response;
    return true;
  }

  // Waits for `client`'s goal to end (waitUntil: until `done`), polling on wall time:
  // actionlib's own waits count in ros::Time and never end while a simulated clock stands
  // still. Bounded by `sim_timeout` (s, simulated; 0: none) and `wall_timeout` (s); `check`
  // runs at every poll and may throw.
  template <class Client>
  bool waitDone(Client& client, double sim_timeout, double wall_timeout,
                const std::function<void()>& check = {}) {
    return waitUntil([&] { return client.getState().isDone(); }, sim_timeout, wall_timeout, check);
  }

  bool waitUntil(const std::function<bool()>& done, double sim_timeout, double wall_timeout,
                 const std::function<void()>& check = {}) {
    const ros::Time t0 = ros::Time::now();
    const ros::WallTime w0 = ros::WallTime::now();
    while (ros::ok()) {
      if (done()) return true;
      throwIfCanceled("mid-move");
      if (check) check();
      watchClock();
      if (sim_timeout > 0 && (ros::Time::now() - t0).toSec() > sim_timeout) return false;
      if ((ros::WallTime::now() - w0).toSec() > wall_timeout) return false;
      ros::WallDuration(0.005).sleep();
    }
    return false;
  }

  // The running goal's client canceled it: the sequence stops here, once (not a TaskFailure,
  // so no retry catches it; the sequence's run() stops the arm).
  void throwIfCanceled(const std::string& where) {
    if (cancel_requested_ && cancellable_.exchange(false))
      throw GoalCanceled("canceled by the client, " + where);
  }

  // Reports, once, a simulated clock that has not moved for kClockStall of wall time since
  // it was last seen moving, and reports it moving again.
  void watchClock() {
    const ros::Time t = ros::Time::now();
    const ros::WallTime w = ros::WallTime::now();
    if (t != clock_seen_) {
      if (clock_stalled_) {
        char buf[120];
        std::snprintf(buf, sizeof buf, "the simulated clock moves again after %.1f s of wall time; going on",
                      (w - clock_seen_wall_).toSec());
        feedback("recover", buf);
      }
      clock_seen_ = t, clock_seen_wall_ = w, clock_stalled_ = false;
    } else if (!clock_stalled_ && (w - clock_seen_wall_).toSec() > kClockStall) {
      clock_stalled_ = true;
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "the simulated clock has stood still for %.1f s of wall time; waiting for it (the arm "
                    "moves only as it does)",
                    kClockStall);
      feedback("recover", buf);
    }
  }

  // Runs a trajectory to its end. Holding an object, the fingers are watched on the way:
  // when they lose it the arm is brought to rest and CubeDropped thrown.
  void run(const trajectory_msgs::JointTrajectory& t, const std::string& what) {
    const double t0 = now();
    control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory = t;
    arm_.sendGoal(g);
    // Where the trajectory ends, less one joint-state period (a reading at rest then counts).
    const ros::Time ends = ros::Time::now() +
                           (t.points.empty() ? ros::Duration(0) : t.points.back().time_from_start) -
                           ros::Duration(kEndSlack);
    arm_goal_sent_ = true;
    ++arm_goals_;
    // On the straight lines too, though they are planned without the object.
    const bool watch_hold = last_close_stalled_;
    const bool done = waitDone(arm_, 0, config_.arm_result_timeout, [&] {
      if (watch_hold && lostHold()) {
        brake();
        throw vpp_task::CubeDropped(what +
                                    ": the cube slipped out of the gripper; the arm was brought to rest");
      }
    });
    if (!done) {
      arm_.cancelGoal();
      throw Failure(vpp_task::Outcome::kArmFailed, what + ": the arm did not finish");
    }
    const auto r = arm_.getResult();
    const actionlib::SimpleClientGoalState state = arm_.getState();
    if (state != actionlib::SimpleClientGoalState::SUCCEEDED || r->error_code != 0) {
      const std::string why = r->error_string.empty() ? state.getText() : r->error_string;
      throw ArmFailure(what + ": the arm refused or failed (" + state.toString() + "): " + why,
                       r->error_code);
    }
    awaitRestingJoints(ends);
    phase_[current_phase_] += now() - t0;
  }

  // Fingers (in a recent joint state) closed 5 mm past the held cube's edge: it is gone.
  bool lostHold() {
    std::lock_guard<std::mutex> l(mutex_);
    return fingerReadingFresh() && finger_gap_ < held_gap_ - config_.hold_slip;
  }

  std::vector<vpp_task::ObjectFace> facesSeen() override { return faces_seen_; }

  void setObstacles(const std::vector<vpp_task::ObjectFace>& objects) override {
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
      obstacles_.push_back(b);
    }
  }

  // What every plan request of the task carries: the cubes beside the one picked, and the
  // fingers' opening (a fresh reading, a little wider, or where a running gripper goal is
  // opening them to, if wider; fully open without a reading).
  void fillScene(vpp_msgs::PlanOptions* o) {
    o->obstacles = obstacles_;
    const bool opening = gripper_goal_sent_ && !gripper_.getState().isDone();
    std::lock_guard<std::mutex> l(mutex_);
    const double gap = std::max(finger_gap_ + 0.002, opening ? finger_goal_ : 0.0);
    o->finger_opening = fingerReadingFresh() ? std::clamp(gap, 0.001, vpp_world::kGripperStroke) : 0.0;
  }

  void checkPlan(const vpp_msgs::MotionPlan& p, const std::string& what, double t0) {
    phase_[kPlanning] += now() - t0;
    if (p.error_code != 0)
      throw vpp_task::PlanFailure(
          what + ": planning failed (" + std::to_string(p.error_code) + "): " + p.message, p.error_code);
  }

  // Asks `service` for a plan from where the arm is (the task's joint states, fresh after
  // each motion; the planner's own may lag) and runs it. A joint-space plan refused because
  // the arm was left closer than the margin to something (an aborted step near the shelf,
  // say) is asked again after 5 cm straight back along the tool axis.
  template <class PlanService>
  void planAndRun(const char* service, PlanService& s, Phase phase, const std::string& what) {
    double t0 = now();
    const vpp_motion::ArmVector start = joints();
    s.request.start.assign(start.begin(), start.end());
    fillScene(&s.request.options);
    callService(service, s, what);
    if (phase == kExecution && s.response.plan.error_code == vpp_msgs::MotionPlan::START_IN_COLLISION) {
      phase_[kPlanning] += now() - t0;
      feedback("recover", what + ": " + s.response.plan.message + "; backing off " +
                              std::to_string(static_cast<int>(config_.back_off * 1000)) + " mm");
      moveLine(vpp_task::backOff(tool_kin_.tipPose(joints()), config_.back_off), "back off");
      t0 = now();
      const vpp_motion::ArmVector backed_off = joints();
      s.request.start.assign(backed_off.begin(), backed_off.end());
      callService(service, s, what);
    }
    checkPlan(s.response.plan, what, t0);
    current_phase_ = phase;
    run(s.response.plan.trajectory, what);
  }

  void moveJoints(const vpp_motion::ArmVector& goal, double held_edge, const std::string& what) override {
    vpp_msgs::PlanToJoints s;
    s.request.goal.assign(goal.begin(), goal.end());
    s.request.options.margin = -1;
    s.request.options.held_cube_edge = held_edge;
    planAndRun("vpp_motion/plan_to_joints", s, kExecution, what);
  }

  void moveTool(const Eigen::Isometry3d& pose, double held_edge, const std::string& what) override {
    vpp_msgs::PlanToPose s;
    s.request.goal.header.frame_id = "world";
    s.request.goal.pose = tf2::toMsg(pose);
    s.request.options.margin = -1;
    s.request.options.held_cube_edge = held_edge;
    planAndRun("vpp_motion/plan_to_pose", s, kExecution, what);
  }

  // Straight lines: approach, grasp and release happen near surfaces (margin 0).
  void moveLine(const Eigen::Isometry3d& pose, const std::string& what) override {
    vpp_msgs::PlanCartesian s;
    s.request.goal.header.frame_id = "world";
    s.request.goal.pose = tf2::toMsg(pose);
    s.request.options.margin = 0.0;
    s.request.options.velocity_scale = line_speed_scale_;
    planAndRun("vpp_motion/plan_cartesian", s, kManipulation, what);
  }

  // One plan_sequence request from where the arm is, run as one trajectory. Its time is the
  // execution phase's, the straight lines' share of it manipulation's.
  void moveBlended(const std::vector<Move>& moves, const std::string& what) override {
    const double t0 = now();
    vpp_msgs::PlanSequence s;
    const vpp_motion::ArmVector start = joints();
    s.request.start.assign(start.begin(), start.end());
    s.request.blend = true;
    for (const Move& m : moves) {
      vpp_msgs::PlanStep step;
      fillScene(&step.options);
      if (m.line) {
        step.pose.header.frame_id = "world";
        step.pose.pose = tf2::toMsg(m.pose);
        step.options.margin = 0.0;
        step.options.velocity_scale = line_speed_scale_;
      } else {
        step.joints.assign(m.goal.begin(), m.goal.end());
        step.options.margin = -1;
        step.options.held_cube_edge = m.held_edge;
      }
      s.request.steps.push_back(step);
    }
    callService("vpp_motion/plan_sequence", s, what);
    checkPlan(s.response.plan, what, t0);
    const auto& ends = s.response.step_ends;
    double lines = 0;
    for (size_t k = 0; k < moves.size() && k < ends.size(); ++k)
      if (moves[k].line) lines += ends[k] - (k > 0 ? ends[k - 1] : 0.0);
    const double duration = s.response.plan.duration, before = phase_[kExecution];
    current_phase_ = kExecution;
    run(s.response.plan.trajectory, what);
    if (!(duration > 0)) return;
    const double manipulation = (phase_[kExecution] - before) * std::clamp(lines / duration, 0.0, 1.0);
    phase_[kExecution] -= manipulation;
    phase_[kManipulation] += manipulation;
  }

  void sendGripper(const control_msgs::GripperCommandGoal& g) {
    {
      std::lock_guard<std::mutex> l(mutex_);
      finger_goal_ = g.command.position;
    }
    gripper_.sendGoal(g);
    gripper_goal_sent_ = true;
  }

  // An opening (nothing held afterwards); the next grip's goal replaces it if still running.
  void startGrip(double opening, const std::string& what) override {
    control_msgs::GripperCommandGoal g;
    g.command.position = opening;
    g.command.max_effort = grip_force_;
    last_close_stalled_ = false;
    recordHeld(std::nullopt);
    sendGripper(g);
    ROS_DEBUG("task: %s: %.1f mm, not waited for", what.c_str(), opening * 1e3);
  }

  // The release: the arm may leave once the fingers are measured clear of the object; the
  // gripper's goal runs on, and the next one replaces it.
  void release(double opening, double clear_by, const std::string& what) override {
    const double t0 = now();
    const double clear_at = std::min(held_gap_ + clear_by, opening);
    startGrip(opening, what);
    const auto clear = [&] {
      std::lock_guard<std::mutex> l(mutex_);
      return fingerReadingFresh() && finger_gap_ >= clear_at;
    };
    const bool ended = waitUntil([&] { return clear() || gripper_.getState().isDone(); },
                                 config_.gripper_result_timeout, config_.gripper_result_timeout);
    if (!ended) throw Failure(kGripperFailed, what + ": the fingers did not open clear of the object");
    if (!clear() && gripper_.getState() != actionlib::SimpleClientGoalState::SUCCEEDED)
      throw Failure(kGripperFailed,
                    what + ": the gripper refused or failed: " + gripper_.getState().getText());
    phase_[kManipulation] += now() - t0;
  }

  bool grip(double opening, const std::string& what) override {
    const double t0 = now();
    control_msgs::GripperCommandGoal g;
    g.command.position = opening;
    g.command.max_effort = grip_force_;
    sendGripper(g);
    if (!waitDone(gripper_, config_.gripper_result_timeout, config_.gripper_result_timeout))
      throw Failure(kGripperFailed, what + ": the gripper did not finish");
    if (gripper_.getState() != actionlib::SimpleClientGoalState::SUCCEEDED)
      throw Failure(kGripperFailed,
                    what + ": the gripper refused or failed: " + gripper_.getState().getText());
    phase_[kManipulation] += now() - t0;
    // Stalled short of the commanded gap while closing: something is between the fingers,
    // and the fingers hold it as long as they stay near the gap they stalled at.
    const control_msgs::GripperCommandResult result = *gripper_.getResult();
    last_close_stalled_ = result.stalled && result.position > opening;
    if (last_close_stalled_) {
      held_gap_ = result.position;
      ROS_INFO("task: %s: the fingers stopped on something %.1f mm apart", what.c_str(), held_gap_ * 1e3);
      if (held_) {
        held_->gap = held_gap_;
        recordHeld(held_);
      }
    } else {
      recordHeld(std::nullopt);
    }
    return last_close_stalled_;
  }

  // The chosen face in world from a fresh frame (rendered after the call: an image
  // already on its way may predate the last change); up to three frames before giving up.
  // Cubes within 3 cm of a point of `placed` are passed over (perception's choice is the
  // largest face, which may be a cube already put down in view); with `near`, the face
  // seen from the front nearest that point (world) is taken instead.
  vpp_task::ObjectFace detect(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                              const Eigen::Vector3d* near) override {
    const ros::Time asked = ros::Time::now();
    std::string why;
    bool answered = false, dark = false;
    ros::WallTime dark_since;
    for (int attempt = 0; attempt < config_.detection_attempts; ++attempt) {
      const double t0 = now();
      vpp_msgs::DetectCubes s;
      s.request.timeout = std::min(config_.detection_timeout, 0.5 * service_timeout_);
      s.request.not_before = asked;  // s, wall, within the call's
      callService("perception/detect", s, what);
      phase_[kPerception] += now() - t0;
      const auto& d = s.response.detections;
      if (d.header.stamp < asked) {
        why = "only frames from before the request";
        continue;
      }
      // Dark frames (a covered lens) are waited out, up to ~dark_frame_wait, not counted.
      dark = d.status == vpp_msgs::CubeDetections::DARK_FRAME;
      if (dark) {
        const ros::WallTime t = ros::WallTime::now();
        if (dark_since.isZero()) {
          dark_since = t;
          ROS_WARN("task: %s: the camera's frames are dark; waiting up to %.0f s for light", what.c_str(),
                   dark_frame_wait_);
        }
        why = d.message;
        if ((t - dark_since).toSec() < dark_frame_wait_) {
          --attempt;
          ros::WallDuration(0.1).sleep();
        }
        continue;
      }
      if (!s.response.success || d.chosen < 0) {
        why = d.message.empty() ? "no face to grasp" : d.message;
        answered = true;
        continue;
      }
      const Eigen::Isometry3d camera = cameraInWorld(d.header);
      rememberFaces(d, camera);
      const std::vector<vpp_task::FaceSighting> seen = sightings(d, target_cube_);
      const int k = near ? vpp_task::trackFace(seen, camera.inverse() * *near, 1.0)
                         : vpp_task::firstFaceAwayFrom(seen, camera, placed, 0.03);
      if (k < 0) {
        why = target_cube_ >= 0 && std::none_of(seen.begin(), seen.end(), [](const auto& f) { return f.ok; })
                  ? "no tag of " + tags_.objectName(target_cube_) + " in view"
              : near ? "no face seen from the front"
                     : "only cubes already placed";
        answered = true;
        continue;
      }
      // The servo follows the kind of cube this face is on: a tagged cube by its tag.
      servo_cube_ = d.faces[k].tag_id < 0 ? -1 : tagCube(d.faces[k].tag_id);
      servo_tag_ = d.faces[k].tag_id;
      last_look_ = boost::make_shared<const vpp_msgs::CubeDetections>(d);
      last_look_arm_goals_ = arm_goals_;
      return objectFace(d.faces[k], camera);
    }
    // Still dark: not "no cube", which would end an all_cubes goal as done.
    if (dark)
      throw Failure(kPerceptionFailed, what + ": no cube seen: the frames stayed dark for " +
                                           std::to_string(int(std::round(dark_frame_wait_))) + " s (" + why +
                                           ")");
    const std::string message = what + ": no cube seen in three frames (" + why + ")";
    if (answered) throw NoCubeSeen(message);
    throw Failure(kPerceptionFailed, message);
  }

  static vpp_task::ObjectFace objectFace(const vpp_msgs::CubeFace& f, const Eigen::Isometry3d& camera) {
    return {camera * toEigen(f.face_pose), Eigen::Vector3d(f.size.x, f.size.y, f.size.z)};
  }

  // One face per object of the frame (world), perception's order (largest first).
  void rememberFaces(const vpp_msgs::CubeDetections& d, const Eigen::Isometry3d& camera) {
    faces_seen_.clear();
    std::vector<Eigen::Vector3d> centres;
    for (const auto& f : d.faces) {
      if (f.status != vpp_msgs::CubeFace::OK) continue;
      Eigen::Vector3d c;
      tf2::fromMsg(f.cube_pose.position, c);
      c = camera * c;
      bool again = false;
      const double least_side = std::min({f.size.x, f.size.y, f.size.z});
      for (const auto& seen : centres) again = again || (seen - c).norm() < 0.5 * least_side;
      if (again) continue;
      centres.push_back(c);
      faces_seen_.push_back(objectFace(f, camera));
    }
  }

  // Waits up to kTfWait of wall time for the transform at the frame's stamp: after the node
  // was stopped a while (SIGSTOP) its listener works through seconds of queued tf first,
  // and a wait in simulated time would be a fraction of that.
  Eigen::Isometry3d cameraInWorld(const std_msgs::Header& h) {
    const ros::WallTime give_up = ros::WallTime::now() + kTfWait;
    while (ros::ok() && ros::WallTime::now() < give_up &&
           !tf_buffer_.canTransform("world", h.frame_id, h.stamp))
      ros::WallDuration(0.01).sleep();
    try {
      return tf2::transformToEigen(tf_buffer_.lookupTransform("world", h.frame_id, h.stamp));
    } catch (const tf2::TransformException& e) {
      throw Failure(kNotReady, std::string("no transform world <- ") + h.frame_id + ": " + e.what());
    }
  }

  // The tagged cube carrying tag `id`; -1 for none.
  int tagCube(int id) const {
    int cube = -1;
    return tags_.findTag(id, &cube, nullptr) ? cube : -1;
  }

  // The faces of a frame as sightings; with `only_cube` >= 0 only that tagged cube's count
  // (the others are not ok), with kMarkedOnly only the marked cubes'.
  static constexpr int kAnyCube = -1, kMarkedOnly = -2;
  std::vector<vpp_task::FaceSighting> sightings(const vpp_msgs::CubeDetections& d, int only_cube) const {
    std::vector<vpp_task::FaceSighting> out;
    for (const auto& f : d.faces) {
      vpp_task::FaceSighting s;
      const bool counts = only_cube == kAnyCube || (only_cube == kMarkedOnly && f.tag_id < 0) ||
                          (only_cube >= 0 && f.tag_id >= 0 && tagCube(f.tag_id) == only_cube);
      s.ok = f.status == vpp_msgs::CubeFace::OK && counts;
      tf2::fromMsg(f.cube_pose.position, s.cube_centre);
      s.face_z = toEigen(f.face_pose).linear().col(2);
      out.push_back(s);
    }
    return out;
  }

  // The camera's intrinsics, from whatever CameraInfo the camera driver publishes.
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& m) {
    if (m->K[0] <= 0 || m->K[4] <= 0 || m->width == 0 || m->height == 0) {
      ROS_WARN_THROTTLE(10, "task: camera_info without a focal length or size; ignored");
      return;
    }
    std::lock_guard<std::mutex> l(mutex_);
    intrinsics_.fx = m->K[0], intrinsics_.fy = m->K[4], intrinsics_.cx = m->K[2], intrinsics_.cy = m->K[5];
    intrinsics_.width = static_cast<int>(m->width), intrinsics_.height = static_cast<int>(m->height);
  }

  vpp_world::PinholeIntrinsics intrinsics() {
    std::lock_guard<std::mutex> l(mutex_);
    if (intrinsics_.fx <= 0) throw Failure(kNotReady, "no camera_info has arrived");
    return intrinsics_;
  }

  // Servoing streams short trajectories on the arm's FollowJointTrajectory action, as a
  // joint_trajectory_controller takes them: each replaces the last at the current setpoint,
  // moves at the commanded velocity for servo_horizon, then comes to rest at
  // servo_acceleration, so a stream that stops ends with the arm still. The command's
  // change per step is limited so that the spline from the last one stays within
  // servo_acceleration too (a cubic that changes velocity by dv over h peaks at 4 dv / h).
  void commandVelocity(const vpp_motion::ArmVector& wanted) {
    if (arm_.getState() == actionlib::SimpleClientGoalState::REJECTED)
      ROS_WARN_THROTTLE(1, "task: a servo step was refused: %s", arm_.getState().getText().c_str());
    const vpp_motion::ArmVector q = joints();
    const double dv = servo_acceleration_ * servo_horizon_ / 4;
    for (int j = 0; j < 7; ++j)
      servo_velocity_[j] = std::clamp(wanted[j], servo_velocity_[j] - dv, servo_velocity_[j] + dv);
    sendServoTrajectory(vpp_task::servoStepTrajectory(q, servo_velocity_, servo_horizon_, servo_horizon_,
                                                      servo_acceleration_));
  }

  void sendServoTrajectory(const std::vector<vpp_task::ServoWaypoint>& points) {
    control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory.joint_names = vpp_world::armJointNames();
    for (const vpp_task::ServoWaypoint& w : points) {
      trajectory_msgs::JointTrajectoryPoint p;
      p.positions.assign(w.position.begin(), w.position.end());
      p.velocities.assign(w.velocity.begin(), w.velocity.end());
      p.time_from_start = ros::Duration(w.time);
      g.trajectory.points.push_back(p);
    }
    arm_.sendGoal(g);
    arm_goal_sent_ = true;
    ++arm_goals_;
  }

  // Brings the arm to rest near where it is (from a servo's velocity, at servo_acceleration).
  void stop() override {
    vpp_motion::ArmVector q;
    try {
      q = joints();
    } catch (const Failure&) {
      // No joint state to stop from: the controller holds where it is.
      if (arm_goal_sent_) arm_.cancelGoal();
      return;
    }
    // Already still: the last goal (a servo step ends at rest) is done and the joints rest.
    if (arm_goal_sent_ && arm_.getState().isDone() && atRest()) {
      servo_velocity_ = vpp_motion::ArmVector{};
      return;
    }
    if (std::all_of(servo_velocity_.begin(), servo_velocity_.end(), [](double v) { return v == 0; })) {
      brake();
      return;
    }
    const auto points =
        vpp_task::servoStepTrajectory(q, servo_velocity_, 0, servo_horizon_, servo_acceleration_);
    servo_velocity_ = vpp_motion::ArmVector{};
    sendServoTrajectory(points);
    waitDone(arm_, points.back().time + 0.5, points.back().time + 5.0);
    awaitRestingJoints();
  }

  // Brings the arm to rest from a planned trajectory: cancelled, the controller brakes
  // along the way it was going within its acceleration limit (joint_trajectory_controller's
  // stop trajectory), then holds.
  void brake() {
    if (arm_goal_sent_) arm_.cancelGoal();
    awaitRestingJoints();
  }

  // IBVS from the pre-grasp: the chosen face's corners to where they appear from the
  // pre-grasp pose. Returns the final RMS error (px).
  vpp_task::ServoOutcome servo(const vpp_task::ObjectFace& face, const Eigen::Isometry3d& pregrasp) override {
    vpp_task::ServoOutcome out;
    out.final_rms_px = servoLoop(face, pregrasp, &out.iterations, nullptr, &out.moved);
    return out;
  }

  // The servo loop's ports over perception's detections (a tagged cube's: perception/tags)
  // and the arm's action.
  class ServoAdapter : public vpp_task::ServoPorts {
   public:
    // Subscribed to the detections only while servoing: a simulated camera renders frames
    // only for someone who needs them (vpp_msgs/FrameDemand). `tag_cube` >= 0: the faces
    // are that tagged cube's, from its tags.
    ServoAdapter(TaskNode& node, int tag_cube) : node_(node), tag_cube_(tag_cube) {
      std::lock_guard<std::mutex> l(node_.mutex_);
      if (tag_cube_ >= 0) {
        sub_ = node.nh_.subscribe("perception/tags", 2, &TaskNode::onTags, &node);
        if (node_.tag_detections_) last_.stamp = node_.tag_detections_->header.stamp;
      } else {
        sub_ = node.nh_.subscribe("perception/detections", 2, &TaskNode::onDetections, &node);
        if (node_.detections_) last_.stamp = node_.detections_->header.stamp;
      }
    }
    ~ServoAdapter() override { sub_.shutdown(); }
    double now() override { return node_.now(); }
    // Also ends after ~servo_timeout of wall time without a frame: a stalled clock.
    bool nextFrame(double deadline, vpp_task::ServoFrame* frame) override {
      while (ros::ok() && now() < deadline &&
             (ros::WallTime::now() - last_frame_wall_).toSec() < node_.servo_timeout_) {
        if (tag_cube_ >= 0 ? tagFrame(frame) : cubeFrame(frame)) {
          last_frame_wall_ = ros::WallTime::now();
          return true;
        }
        ros::WallDuration(0.002).sleep();
      }
      return false;
    }
    // The message in `slot` when it is newer than the last frame taken, else null.
    template <class Message>
    boost::shared_ptr<const Message> takeNewer(const boost::shared_ptr<const Message>& slot) {
      boost::shared_ptr<const Message> d;
      {
        std::lock_guard<std::mutex> l(node_.mutex_);
        d = slot;
      }
      if (!d || d->header.stamp <= last_.stamp) return nullptr;
      last_ = d->header;
      return d;
    }
    static vpp_task::Corners corners(const boost::array<double, 8>& uv) {
      vpp_task::Corners c;
      for (int i = 0; i < 4; ++i) c[i] = Eigen::Vector2d(uv[2 * i], uv[2 * i + 1]);
      return c;
    }
    bool cubeFrame(vpp_task::ServoFrame* frame) {
      vpp_msgs::CubeDetections::ConstPtr d;
      // The first frame is the look's that chose the face when the arm has not moved since.
      if (!first_taken_ && node_.last_look_ && node_.last_look_arm_goals_ == node_.arm_goals_) {
        d = node_.last_look_;
        last_ = d->header;
      } else {
        d = takeNewer(node_.detections_);
      }
      first_taken_ = true;
      if (!d) return false;
      frame->faces = node_.sightings(*d, kMarkedOnly);
      frame->corners.clear();
      frame->poses.clear();
      for (const auto& f : d->faces) {
        frame->corners.push_back(corners(f.corners));
        frame->poses.push_back(toEigen(f.face_pose));
      }
      frame->status = d->message;
      return true;
    }
    // The tagged object's faces, each from its tag (vpp_world::faceInTagFrame).
    bool tagFrame(vpp_task::ServoFrame* frame) {
      const vpp_msgs::TagDetections::ConstPtr d = takeNewer(node_.tag_detections_);
      if (!d) return false;
      *frame = vpp_task::ServoFrame{};
      for (const auto& t : d->tags) {
        if (node_.tagCube(t.id) != tag_cube_) continue;
        const Eigen::Vector3d size = node_.tags_.faceSizeOfTag(t.id);
        const Eigen::Isometry3d face = toEigen(t.pose) * vpp_world::faceInTagFrame(size);
        vpp_task::FaceSighting s;
        s.ok = t.status == vpp_msgs::TagDetection::OK;
        s.cube_centre = face * (0.5 * size);
        s.face_z = face.linear().col(2);
        frame->faces.push_back(s);
        frame->corners.push_back(corners(t.corners));
        frame->poses.push_back(face);
      }
      frame->status = frame->faces.empty() ? "no tag of " + node_.tags_.objectName(tag_cube_) +
                                                 (d->message.empty() ? "" : " (" + d->message + ")")
                                           : d->message;
      return true;
    }
    vpp_motion::ArmVector joints() override { return node_.joints(); }
    void commandVelocity(const vpp_motion::ArmVector& qd) override { node_.commandVelocity(qd); }
    void stop() override { node_.stop(); }
    void report(const vpp_task::ServoReport& step) override {
      vpp_msgs::ServoStatus status;
      status.header = last_;
      status.iteration = step.iteration;
      status.rms_px = step.rms_px;
      status.camera_twist.linear.x = step.twist[0], status.camera_twist.linear.y = step.twist[1],
      status.camera_twist.linear.z = step.twist[2];
      status.camera_twist.angular.x = step.twist[3], status.camera_twist.angular.y = step.twist[4],
      status.camera_twist.angular.z = step.twist[5];
      node_.servo_status_pub_.publish(status);
    }

   private:
    TaskNode& node_;
    int tag_cube_;
    ros::Subscriber sub_;
    std_msgs::Header last_;
    bool first_taken_ = false;
    ros::WallTime last_frame_wall_ = ros::WallTime::now();
  };

  double servoLoop(const vpp_task::ObjectFace& face_world, const Eigen::Isometry3d& pregrasp, int* iterations,
                   double* first_rms = nullptr, bool* moved = nullptr) {
    const double t0 = now();
    const Eigen::Isometry3d desired = (pregrasp * tool_to_camera_).inverse() * face_world.pose;
    // A tagged cube is servoed on its tag's corners, a marked one on its blue face's.
    const int tag_cube = servo_cube_;
    vpp_task::IbvsController ibvs(intrinsics(),
                                  tag_cube >= 0 ? vpp_world::tagCornersInFaceFrame(tags_, servo_tag_)
                                                : vpp_world::blueCornersInFaceFrame(cube_),
                                  desired);
    vpp_task::ServoLoopConfig c;
    c.rms_goal_px = servo_rms_px_;
    c.timeout_s = servo_timeout_;
    c.max_lost_frames = config_.servo_lost_frames;
    ServoAdapter ports(*this, tag_cube);
    const vpp_task::ServoLoopResult r =
        vpp_task::runServoLoop(ports, camera_kin_, ibvs, face_world.centre(), c);
    phase_[kServoing] += now() - t0;
    *iterations = r.iterations;
    if (first_rms) *first_rms = r.first_rms_px;
    if (moved) *moved = r.moved;
    return r.iterations > 0 ? r.final_rms_px : 1e9;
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
        throw Failure(vpp_task::Outcome::kGraspFailed, "servo: the face seen is not the top one");
      const Eigen::Isometry3d pregrasp =
          vpp_task::backOff(vpp_task::graspToolPose(face_world, tool_kin_.tipPose(joints()).linear().col(0)),
                            pregrasp_distance_);
      res.final_rms_px = servoLoop(face_world, pregrasp, &res.iterations, &res.initial_rms_px);
      res.success = res.final_rms_px < servo_rms_px_;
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
    const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(dependency_timeout_);
    while (!(arm_.isServerConnected() && gripper_.isServerConnected())) {
      if (!ros::ok() || ros::WallTime::now() > give_up)
        throw Failure(kNotReady, "the arm's or the gripper's action server is not up after " +
                                     std::to_string(dependency_timeout_) + " s");
      ros::WallDuration(0.05).sleep();
    }
    for (const char* service : {"perception/detect", "vpp_motion/plan_to_joints", "vpp_motion/plan_to_pose",
                                "vpp_motion/plan_cartesian"})
      if (!ros::service::waitForService(service, ros::Duration(dependency_timeout_)))
        throw Failure(kNotReady, std::string("service ") + service + " is not up after " +
                                     std::to_string(dependency_timeout_) + " s");
    // A goal sent as the stack starts may come before the first joint state.
    for (;;) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (have_joints_ && fingerReadingFresh()) break;
      }
      if (!ros::ok() || ros::WallTime::now() > give_up)
        throw Failure(kNotReady, "no joint state with the arm's joints and " + finger_joint_ +
                                     " on joint_states after " + std::to_string(dependency_timeout_) + " s");
      ros::WallDuration(0.02).sleep();
    }
  }

  vpp_msgs::PickPlaceResult execute(const vpp_msgs::PickPlaceGoalConstPtr& goal) {
    std::lock_guard<std::mutex> busy(busy_);
    vpp_msgs::PickPlaceResult result;
    result.verified_err = -1;
    phase_.fill(0);
    double start = now();
    const std::string region = goal->use_target ? "the target" : goal->region.empty() ? "bowl" : goal->region;
    vpp_task::SequenceGoal g;
    g.yaw = goal->yaw;
    g.all_cubes = goal->all_cubes;
    g.stack = goal->stack;
    g.onto_cube = goal->onto_cube;
    g.named_cube = goal->use_tag;
    tf2::fromMsg(goal->row_step, g.row_step);
    vpp_task::SequenceResult r;
    bool put_down_failed = false;
    target_cube_ = kAnyCube;
    servo_cube_ = -1;
    try {
      if (goal->use_tag) {
        target_cube_ = tagCube(goal->tag_id);
        if (target_cube_ < 0)
          throw Failure(kInvalidGoal, "tag id " + std::to_string(goal->tag_id) +
                                          " is on no tagged cube or box (config/tags.yaml: " +
                                          std::to_string(tags_.cube_count) + " tagged cubes and " +
                                          std::to_string(tags_.box_count) +
                                          " boxes, object k's ids those of the first of its kind + 6 k)");
      }
      if (goal->onto_cube && !goal->use_target)
        throw Failure(kInvalidGoal, "onto_cube needs use_target: the target's x and y choose the cube below");
      if (goal->use_target) {
        tf2::fromMsg(goal->target, g.target);
      } else {
        const auto place_it = scene_.places.find(region);
        if (place_it == scene_.places.end())
          throw Failure(kInvalidGoal, "unknown target region '" + region + "'");
        g.target = place_it->second;
        const auto approach = scene_.place_approach.find(region);
        if (approach != scene_.place_approach.end()) g.above_place = approach->second;
      }
      waitForDependencies();
      record().setParam("goal_active", true);
      std::string why;
      if (held_ && !putDownHeld(&why)) {
        put_down_failed = true;
        throw Failure(vpp_task::Outcome::kStillHolding,
                      "the fingers still hold an object from before: " + why);
      }
      phase_.fill(0);  // the cycle starts once everything it needs is up
      start = now();
      obstacles_.clear();
      cancellable_ = true;
      r = vpp_task::PickPlaceSequence(tool_kin_, sequence_config_, *this, &finger_model_).run(g);
      cancellable_ = false;
      obstacles_.clear();
      if (r.success) r.message += " in " + region;
      if (r.success && goal->use_tag)
        r.message =
            tags_.objectName(target_cube_) + " (tag " + std::to_string(goal->tag_id) + ") " + r.message;
    } catch (const std::exception& ex) {
      cancellable_ = false;
      stop();
      r.success = false;
      const auto* f = dynamic_cast<const Failure*>(&ex);
      r.outcome = f ? f->outcome : vpp_task::Outcome::kInternal;
      r.message = ex.what();
    }
    target_cube_ = kAnyCube;
    put_down_seen_.reset();
    // Nothing is left in the fingers at a goal's end: a failure while holding puts it down.
    if (!r.success && held_ && !put_down_failed) {
      std::string why;
      try {
        if (holding())
          r.message += putDownHeld(&why) ? std::string("; the object held was put down (") + put_down_ + ")"
                                         : "; " + why;
      } catch (const std::exception& e) {
        r.message += std::string("; the object held could not be put down: ") + e.what();
      }
    }
    record().deleteParam("goal_active");
    if (!r.success) ROS_WARN("task: failed: %s", r.message.c_str());
    result.success = r.success;
    result.error_code = static_cast<uint8_t>(r.outcome);
    result.message = r.message;
    result.cubes_placed = r.cubes_placed;
    result.cube_messages = r.cube_messages;
    if (put_down_seen_) r.last_seen = put_down_seen_;
    if (r.last_seen) result.last_seen.push_back(tf2::toMsg(*r.last_seen));
    result.pick_attempts = r.pick_attempts;
    result.ibvs_iterations = r.ibvs_iterations;
    result.ibvs_final_rms_px = r.ibvs_final_rms_px;
    result.verified_err = r.verified_err;
    result.total_time = now() - start;
    result.phase_time.assign(phase_.begin(), phase_.end());
    return result;
  }

  ros::NodeHandle nh_;
  vpp_motion::Kinematics camera_kin_, tool_kin_;
  vpp_motion::CollisionModel finger_model_;       // the robot alone: grasps against neighbours
  std::vector<vpp_task::ObjectFace> faces_seen_;  // world, the last detection's objects
  std::vector<vpp_msgs::Box> obstacles_;          // sent with every plan of the current pick
  vpp_world::CubeSpec cube_;
  vpp_world::SceneSpec scene_;
  vpp_world::TaskConfig config_;
  vpp_world::TagSpec tags_;  // the tagged cubes
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  TrajectoryClient arm_;
  std::atomic<bool> arm_goal_sent_{false};  // cancelGoal before any goal is an error
  GripperClient gripper_;
  Server server_;
  ros::Subscriber joints_sub_;
  ros::ServiceServer servo_srv_;
  std::mutex busy_;           // one goal or servo request at a time
  std::string finger_joint_;  // the URDF's finger joint in joint_states: half the gap (m)
  double finger_gap_ = 0;
  double finger_goal_ = 0;  // m: the last gripper goal's opening
  bool gripper_goal_sent_ = false;
  ros::WallTime finger_received_;
  ros::Time finger_stamp_;
  std::condition_variable joints_cv_;
  uint64_t joint_messages_ = 0;
  ros::Time joints_stamp_;  // the latest arm joint state's
  uint64_t arm_goals_ = 0;  // arm goals sent, ever: a look's frame is current while none follow it
  uint64_t last_look_arm_goals_ = 0;
  vpp_msgs::CubeDetections::ConstPtr last_look_;  // the last detect's frame that gave a face
  bool arm_at_rest_ = false;
  static constexpr double kRestSpeed = 0.05;  // rad/s: every arm joint slower is at rest
  // s: a joint state this long before a trajectory's end, at rest, is taken as its end (at
  // the 8 rad/s^2 the trajectories brake at, 0.005 s out is 0.04 rad/s and 0.1 mrad away).
  static constexpr double kEndSlack = 0.005;
  static constexpr std::chrono::milliseconds kRestWait{500};
  static constexpr int kMaxAbandonedCalls = 4;  // per service: callOnce
  const ros::WallDuration kTfWait{5.0};
  std::mutex calls_mutex_;  // abandoned_calls_ and service_clients_
  std::map<std::string, std::shared_ptr<std::atomic<int>>> abandoned_calls_;  // by service
  std::map<std::string, ros::ServiceClient> service_clients_;                 // by service
  static constexpr double kClockStall = 1.0;  // s of wall time without a /clock tick: reported
  ros::Time clock_seen_;                      // watchClock's last reading, and when it changed
  ros::WallTime clock_seen_wall_;
  bool clock_stalled_ = false;
  bool fingers_at_rest_ = false;
  uint64_t finger_messages_ = 0;
  static constexpr double kFingerRestSpeed = 0.002;  // m/s of gap change: the fingers are still
  bool last_close_stalled_ = false;
  double held_gap_ = 0;                           // m, where the fingers stalled on the object held
  std::optional<vpp_task::HeldObject> held_;      // what they close on or hold, as on ~held
  std::string put_down_;                          // ~put_down
  std::optional<Eigen::Vector3d> put_down_seen_;  // the object put down, as its final look saw it
  bool interrupted_ = false;                      // the last process died in a goal
  std::string orphan_running_;                    // the last process's goal running, and those waiting
  std::vector<std::string> orphan_waiting_;
  ros::Publisher orphan_pub_;                // their results
  vpp_task::GoalQueue<GoalHandle> waiting_;  // goals taken, not started
  std::mutex goals_mutex_;                   // active_, has_active_, the goal record
  GoalHandle active_;
  bool has_active_ = false;
  std::atomic<bool> cancel_requested_{false};  // the running goal's client canceled it
  std::atomic<bool> cancellable_{false};       // its sequence runs: the next step throws GoalCanceled
  std::thread worker_;
  std::mutex start_mutex_;
  std::condition_variable start_cv_;
  bool worker_holds_busy_ = false;
  double servo_horizon_ = 0.1, servo_acceleration_ = 4.0;
  vpp_task::SequenceConfig sequence_config_;
  double line_speed_scale_;
  ros::Publisher servo_status_pub_;
  ros::Subscriber camera_info_sub_;
  vpp_motion::ArmVector servo_velocity_{};  // rad/s, the last servo command
  std::mutex mutex_;
  vpp_motion::ArmVector joints_{}, q_observe_{};
  bool have_joints_ = false;
  vpp_msgs::CubeDetections::ConstPtr detections_;
  vpp_msgs::TagDetections::ConstPtr tag_detections_;
  int target_cube_ = kAnyCube;  // the goal's tagged cube (use_tag), or kAnyCube
  int servo_cube_ = -1;         // the tagged object of the face detect returned last; -1: a marked cube
  int servo_tag_ = -1;          // and the tag on that face
  Eigen::Isometry3d tool_to_camera_;
  vpp_world::PinholeIntrinsics intrinsics_;
  double pregrasp_distance_, servo_rms_px_, servo_timeout_, grip_force_, dependency_timeout_,
      service_timeout_, dark_frame_wait_;
  std::array<double, kPhases> phase_{};
  Phase current_phase_ = kExecution;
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
