// vpp_sim node: the MuJoCo cell on ROS. A thin adapter over vpp_sim::Simulator; the
// interface (topics, actions, services, parameters) is documented in vpp_sim/README.md.
#include <actionlib/server/action_server.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <vpp_msgs/FrameDemand.h>
#include <vpp_msgs/GripperState.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/SceneContacts.h>
#include <vpp_msgs/SetCameraFaults.h>
#include <vpp_msgs/SpawnCubes.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "camera_info_file.h"
#include "conveyor_adapter.h"
#include "depth_stream.h"
#include "simulator_from_params.h"
#include "vpp_ros/node_main.h"
#include "vpp_sim/camera_schedule.h"
#include "vpp_sim/lens_distortion.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/sim_node_params.h"
#include "vpp_sim/simulator.h"
#include "vpp_sim/tag_textures.h"

namespace {

using TrajectoryServer = actionlib::ActionServer<control_msgs::FollowJointTrajectoryAction>;
using GripperServer = actionlib::ActionServer<control_msgs::GripperCommandAction>;
using TrajectoryResult = control_msgs::FollowJointTrajectoryResult;
using vpp_sim::TrajectoryError;
using vpp_sim::TrajectoryStatus;

// A result in control_msgs' terms: the standard code, the finer reason first in the text.
TrajectoryResult trajectoryResult(TrajectoryError code, const std::string& message) {
  TrajectoryResult r;
  r.error_code = vpp_sim::controlMsgsErrorCode(code);
  const std::string reason = vpp_sim::finerReason(code);
  r.error_string = reason.empty() ? message : reason + ": " + message;
  return r;
}

std::vector<vpp_sim::JointToleranceSpec> toSpecs(const std::vector<control_msgs::JointTolerance>& in) {
  std::vector<vpp_sim::JointToleranceSpec> out;
  for (const auto& t : in)
    out.push_back(vpp_sim::JointToleranceSpec{t.name, t.position, t.velocity, t.acceleration});
  return out;
}

geometry_msgs::Pose toPose(const vpp_sim::CubePose& c) {
  geometry_msgs::Pose p;
  p.position.x = c.position.x();
  p.position.y = c.position.y();
  p.position.z = c.position.z();
  p.orientation.w = c.orientation.w();
  p.orientation.x = c.orientation.x();
  p.orientation.y = c.orientation.y();
  p.orientation.z = c.orientation.z();
  return p;
}

// Fixed-rate publishing on simulated time.
struct Ticker {
  double period = 0, next = 0;
  bool due(double t) {
    if (t + 1e-9 < next) return false;
    next = std::max(next + period, t);
    return true;
  }
};

class SimNode {
 public:
  // Action names are parameters (an action's namespace cannot be remapped): the defaults
  // are ros_control's, ~arm_action and ~gripper_action give a real driver's.
  SimNode(ros::NodeHandle& nh, vpp_ros::ParamReader& params, vpp_sim::Simulator* sim)
      : nh_(nh),
        sim_(*sim),
        it_(nh),
        trajectory_server_(nh, params.text("arm_action"), false),
        gripper_server_(nh, params.text("gripper_action"), false) {
    // Rates in Hz of simulated time; the step (1 ms) bounds them from above.
    const std::string camera_info_url = params.text("camera_info_url");
    realtime_factor_ = params.number("realtime_factor");
    idle_realtime_factor_ = params.number("idle_realtime_factor");
    camera_on_demand_ = params.flag("camera_on_demand");
    clock_.period = 1.0 / params.number("clock_rate");
    joints_.period = 1.0 / params.number("joint_state_rate");
    gripper_tick_.period = 1.0 / params.number("gripper_state_rate");
    truth_.period = 1.0 / params.number("ground_truth_rate");
    const double camera_rate = params.number("camera_rate");
    camera_.period = 1.0 / (camera_rate > 0 ? camera_rate : sim_.scene().camera.rate_hz);
    feedback_.period = 0.05;

    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 100);
    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    gripper_pub_ = nh.advertise<vpp_msgs::GripperState>("gripper/state", 10);
    truth_pub_ = nh.advertise<vpp_msgs::ObjectPoses>("ground_truth/cubes", 10);
    contacts_pub_ = nh.advertise<vpp_msgs::SceneContacts>("ground_truth/scene_contacts", 10);
    image_pub_ = it_.advertise(
        "camera/image_raw", 2,
        [this](const image_transport::SingleSubscriberPublisher& p) {
          onImageSubscriber(p.getSubscriberName(), true);
        },
        [this](const image_transport::SingleSubscriberPublisher& p) {
          onImageSubscriber(p.getSubscriberName(), false);
        });
    // Beside the images, wherever they are remapped to (as a camera driver's camera_info).
    const std::string camera_ns = ros::names::parentNamespace(image_pub_.getTopic());
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>(camera_ns + "/camera_info", 2);
    demand_sub_ = nh.subscribe(camera_ns + "/frame_demand", 10, &SimNode::onFrameDemand, this);
    depth_.emplace(it_, nh, camera_ns, params.choice("depth_encoding"),
                   vpp_sim::DepthSensor(sim_.scene().camera.depth, sim_.wristIntrinsics(),
                                        static_cast<uint32_t>(params.integer("depth_seed"))),
                   [this](const std::string& node, bool connected) { onImageSubscriber(node, connected); });
    if (sim_.hasConveyor())
      conveyor_.emplace(nh, &sim_, &mutex_, params.flag("conveyor_running"),
                        params.number("ground_truth_rate"));
    velocity_sub_ = nh.subscribe("joint_velocity_command", 10, &SimNode::onVelocity, this);
    reset_srv_ = nh.advertiseService("sim/reset", &SimNode::onReset, this);
    spawn_srv_ = nh.advertiseService("sim/spawn_cubes", &SimNode::onSpawn, this);
    cover_srv_ = nh.advertiseService("sim/cover_camera", &SimNode::onCoverCamera, this);
    camera_faults_srv_ = nh.advertiseService("sim/set_camera_faults", &SimNode::onCameraFaults, this);
    drop_srv_ = nh.advertiseService("sim/drop_held_cube", &SimNode::onDropHeldCube, this);
    pause_srv_ = nh.advertiseService("sim/pause", &SimNode::onPause, this);
    trajectory_server_.registerGoalCallback(
        [this](TrajectoryServer::GoalHandle gh) { onTrajectoryGoal(gh); });
    trajectory_server_.registerCancelCallback(
        [this](TrajectoryServer::GoalHandle gh) { onTrajectoryCancel(gh); });
    gripper_server_.registerGoalCallback([this](GripperServer::GoalHandle gh) { onGripperGoal(gh); });
    gripper_server_.registerCancelCallback([this](GripperServer::GoalHandle gh) { onGripperCancel(gh); });
    trajectory_server_.start();
    gripper_server_.start();

    for (const auto& n : vpp_world::armJointNames()) joint_names_.push_back(n);
    joint_names_.push_back(vpp_sim::kFingerJoint);
    joint_names_.push_back(vpp_sim::kFingerMimicJoint);
    intrinsics_ = sim_.wristIntrinsics();
    if (!camera_info_url.empty()) loadCameraInfo(camera_info_url);
    ROS_INFO(
        "vpp_sim: %d marked cubes, %d tagged cubes, %d tagged boxes and %d parts in the pool, step %.4f s, "
        "%s, "
        "camera %dx%d at %.1f Hz (%s)",
        sim_.scene().scene.cube_pool, sim_.scene().tags.cube_count, sim_.scene().tags.box_count,
        sim_.scene().poolSize() - sim_.scene().firstPartSlot(), sim_.timestep(),
        realtime_factor_ > 0 ? ("real-time factor " + std::to_string(realtime_factor_)).c_str()
                             : "as fast as possible",
        intrinsics_.width, intrinsics_.height, 1.0 / camera_.period,
        camera_on_demand_ ? "frames rendered for streaming subscribers and camera/frame_demand"
                          : "every frame rendered while subscribed");
  }

  // CameraInfo from a calibration file in ROS's format (file:// URL or path), as
  // camera_info_manager would publish it. Its distortion (plumb_bob) is put into the
  // frames, so the stream is what a camera with that calibration would send. Refused (the
  // model's is kept) when its size is not the render's or its model is another.
  void loadCameraInfo(const std::string& url) {
    vpp_sim::CalibratedLens c;
    std::string why;
    if (!vpp_sim::readCalibratedLens(url, intrinsics_, &c, &why)) {
      ROS_ERROR("vpp_sim: ~camera_info_url: %s; using the model's", why.c_str());
      return;
    }
    if (c.distorted) lens_.emplace(intrinsics_, c.intrinsics, c.distortion);
    intrinsics_ = c.intrinsics;
    distortion_ = c.distortion;
    const auto& k = c.intrinsics;
    const auto& d = c.distortion;
    ROS_INFO("vpp_sim: camera_info from %s (%s): fx %.3f fy %.3f cx %.3f cy %.3f, D [%g %g %g %g %g]",
             c.path.c_str(), c.camera_name.c_str(), k.fx, k.fy, k.cx, k.cy, d[0], d[1], d[2], d[3], d[4]);
  }

  void run() {
    publishClock(sim_.time());
    while (ros::ok()) {
      if (paused_) {  // a stalled simulator: no step, no /clock, no messages
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        pace_factor_ = -1;  // the pace starts afresh on resuming
        continue;
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        sim_.step();
        if (sim_.safetyStops() != safety_stops_seen_) {
          safety_stops_seen_ = sim_.safetyStops();
          ROS_WARN("vpp_sim: %s; the arm holds there", sim_.lastSafetyStop().c_str());
        }
        const double t = sim_.time();
        if (clock_.due(t)) publishClock(t);
        if (joints_.due(t)) publishJoints(t);
        if (gripper_tick_.due(t)) publishGripper(t);
        if (truth_.due(t)) publishTruth(t);
        if (conveyor_) conveyor_->tick(t);
        if (camera_.due(t)) cameraTick(t);
        publishDueImages(t);
        updateTrajectoryGoal(t);
        updateGripperGoal();
      }
      pace();
    }
  }

 private:
  static ros::Time stamp(double t) { return ros::Time(t); }

  void publishClock(double t) {
    rosgraph_msgs::Clock c;
    c.clock = stamp(t);
    clock_pub_.publish(c);
  }

  void publishJoints(double t) {
    const vpp_sim::ArmState a = sim_.arm();
    sensor_msgs::JointState js;
    js.header.stamp = stamp(t);
    js.name = joint_names_;
    js.position.assign(a.q.begin(), a.q.end());
    js.velocity.assign(a.qd.begin(), a.qd.end());
    js.effort.assign(a.effort.begin(), a.effort.end());
    const vpp_sim::GripperStatus g = sim_.gripper();
    for (int k = 0; k < 2; ++k) {
      js.position.push_back(g.width / 2);
      js.velocity.push_back(g.speed / 2);
      js.effort.push_back(g.effort);
    }
    joint_pub_.publish(js);
  }

  void publishGripper(double t) {
    const vpp_sim::GripperStatus g = sim_.gripper();
    vpp_msgs::GripperState s;
    s.header.stamp = stamp(t);
    s.width = g.width;
    s.target_width = g.target_width;
    s.max_effort = g.max_effort;
    s.effort = g.effort;
    s.moving = g.moving;
    s.holding = g.holding;
    gripper_pub_.publish(s);
  }

  void publishTruth(double t) {
    vpp_msgs::ObjectPoses msg;
    msg.header.stamp = stamp(t);
    msg.header.frame_id = "world";
    for (const vpp_sim::CubePose& c : sim_.cubePoses()) {
      msg.names.push_back(c.name);
      msg.poses.push_back(toPose(c));
    }
    truth_pub_.publish(msg);
    vpp_msgs::SceneContacts contacts;
    contacts.header = msg.header;
    contacts.count = sim_.sceneContacts().count();
    contacts.last = sim_.sceneContacts().last();
    contacts_pub_.publish(contacts);
  }

  // Renders a frame showing time t and queues it; sim/set_camera_faults may drop it or
  // hold it back (the stamp stays t).
  void renderImage(double t) {
    bool with_depth = false;
    try {
      with_depth = depth_->wanted();
      sim_.renderWrist(lens_ ? &ideal_frame_ : &frame_, with_depth ? &ideal_depth_ : nullptr);
      if (lens_) lens_->apply(ideal_frame_, &frame_);
      // Fault injection (sim/cover_camera): a covered lens sees black.
      if (camera_covered_) std::fill(frame_.data.begin(), frame_.data.end(), 0);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(5, "vpp_sim: cannot render the wrist camera: %s", e.what());
      return;
    }
    if (frame_drop_fraction_ > 0 &&
        std::uniform_real_distribution<double>(0, 1)(fault_rng_) < frame_drop_fraction_)
      return;
    if (with_depth) depth_->add(ideal_depth_, lens_ ? ideal_frame_ : frame_, camera_covered_, stamp(t));
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = stamp(t);
    img->header.frame_id = "camera_optical";
    img->width = frame_.width;
    img->height = frame_.height;
    img->encoding = "rgb8";
    img->step = 3 * frame_.width;
    img->data = frame_.data;
    pending_frames_.push_back(img);
  }

  // At a due frame time: a frame (and its camera_info) when someone needs it.
  void cameraTick(double t) {
    const bool render =
        camera_on_demand_ ? schedule_.wants(t) : image_pub_.getNumSubscribers() > 0 || depth_->wanted();
    if (render) renderImage(t);
  }

  void onImageSubscriber(const std::string& node, bool connected) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (connected) {
      schedule_.subscriberConnected(node);
    } else {
      schedule_.subscriberDisconnected(node);
    }
  }

  void onFrameDemand(const ros::MessageEvent<const vpp_msgs::FrameDemand>& e) {
    const vpp_msgs::FrameDemand& m = *e.getConstMessage();
    if (!std::isfinite(m.not_before.toSec())) return;
    std::lock_guard<std::mutex> lock(mutex_);
    schedule_.demand(e.getPublisherName(), m.active, m.not_before.toSec());
  }

  // Simulated time against the wall: realtime_factor when set; else as fast as possible while
  // the arm or the fingers move and nobody needs camera frames, and idle_realtime_factor
  // otherwise: the nodes think or react to what they see then, and that must take the
  // simulated time it takes in wall time. A pace that falls behind by more than kMaxLag is
  // not made up.
  void pace() {
    double factor = realtime_factor_;
    if (factor <= 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      // A camera loop (frames wanted) reacts to what it sees: real time for it too.
      const bool free = (sim_.armCommanded() || sim_.gripper().moving) && !schedule_.wants(sim_.time());
      factor = free ? 0 : idle_realtime_factor_;
    }
    const auto now = std::chrono::steady_clock::now();
    const double t = sim_.time();
    if (factor != pace_factor_) {
      pace_factor_ = factor;
      pace_wall_ = now;
      pace_sim_ = t;
    }
    if (factor <= 0) return;
    const auto due = pace_wall_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>((t - pace_sim_) / factor));
    if (now - due > kMaxLag) {
      pace_wall_ = now;
      pace_sim_ = t;
      return;
    }
    std::this_thread::sleep_until(due);
  }

  sensor_msgs::CameraInfoPtr cameraInfo(const ros::Time& stamp) const {
    return vpp_sim::cameraInfoMessage(intrinsics_, distortion_, stamp);
  }

  void publishDueImages(double t) {
    while (!pending_frames_.empty() &&
           pending_frames_.front()->header.stamp.toSec() + frame_delay_ <= t + 1e-9) {
      const sensor_msgs::ImagePtr img = pending_frames_.front();
      pending_frames_.pop_front();
      image_pub_.publish(img);
      info_pub_.publish(cameraInfo(img->header.stamp));
    }
    depth_->publishDue(t, frame_delay_);
  }

  // --- trajectory action: joint_trajectory_controller's semantics ---
  void onTrajectoryGoal(TrajectoryServer::GoalHandle gh) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto goal = gh.getGoal();
    vpp_sim::JointTrajectory tr;
    tr.joint_names = goal->trajectory.joint_names;
    for (const auto& p : goal->trajectory.points) {
      tr.points.push_back(vpp_sim::TrajectoryPoint{p.positions, p.velocities, p.time_from_start.toSec()});
    }
    vpp_sim::TrackingTolerances tolerances;
    double delay = 0;
    vpp_sim::Verdict v = vpp_sim::resolveTolerances(
        toSpecs(goal->path_tolerance), toSpecs(goal->goal_tolerance), goal->goal_time_tolerance.toSec(),
        sim_.armLimits(), sim_.defaultTolerances(), &tolerances);
    if (v.ok())
      v = vpp_sim::scheduleTrajectory(goal->trajectory.header.stamp.toSec(), sim_.time(), &tr, &delay);
    uint64_t id = 0;
    if (v.ok()) v = sim_.followTrajectory(tr, tolerances, delay, &id);
    if (v.ok()) {
      cancelActiveTrajectory("replaced by a new trajectory");
      trajectory_accepted_at_ = ros::Time::now();
      gh.setAccepted();
      active_trajectory_ = gh;
      active_trajectory_id_ = id;
      if (delay > 0) {
        ROS_INFO("vpp_sim: following a trajectory of %zu points from %.3f s on", tr.points.size(),
                 sim_.time() + delay);
      } else {
        ROS_DEBUG("vpp_sim: following a trajectory of %zu points", tr.points.size());
      }
      return;
    }
    const TrajectoryResult result = trajectoryResult(v.code, v.message);
    ROS_WARN("vpp_sim: trajectory rejected (%d): %s", result.error_code, result.error_string.c_str());
    gh.setRejected(result, result.error_string);
  }

  // The running goal (if any) ends canceled, saying why (joint_trajectory_controller's
  // preemption); the simulator already stopped it.
  void cancelActiveTrajectory(const std::string& why) {
    if (!active_trajectory_) return;
    active_trajectory_->setCanceled(trajectoryResult(TrajectoryError::kPreempted, why), why);
    active_trajectory_.reset();
  }

  void onTrajectoryCancel(TrajectoryServer::GoalHandle gh) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_trajectory_ && *active_trajectory_ == gh) {
      sim_.cancelTrajectory("canceled by the client");
      cancelActiveTrajectory("canceled by the client; the arm holds where it is");
    }
  }

  void updateTrajectoryGoal(double t) {
    if (!active_trajectory_) return;
    const TrajectoryStatus& s = sim_.trajectoryStatus();
    if (s.id != active_trajectory_id_) return;
    if (s.state == TrajectoryStatus::State::kActive) {
      if (feedback_.due(t)) {
        control_msgs::FollowJointTrajectoryFeedback fb;
        fb.header.stamp = stamp(t);
        fb.joint_names = vpp_world::armJointNames();
        const vpp_sim::ArmState a = sim_.arm();
        fb.desired.positions.assign(a.q_desired.begin(), a.q_desired.end());
        fb.desired.velocities.assign(a.qd_desired.begin(), a.qd_desired.end());
        fb.actual.positions.assign(a.q.begin(), a.q.end());
        fb.actual.velocities.assign(a.qd.begin(), a.qd.end());
        for (int i = 0; i < vpp_world::kArmJoints; ++i) {
          fb.error.positions.push_back(a.q_desired[i] - a.q[i]);
          fb.error.velocities.push_back(a.qd_desired[i] - a.qd[i]);
        }
        active_trajectory_->publishFeedback(fb);
      }
      return;
    }
    const TrajectoryResult r = trajectoryResult(s.code, s.message);
    if (s.state == TrajectoryStatus::State::kSucceeded) {
      active_trajectory_->setSucceeded(r);
    } else if (s.state == TrajectoryStatus::State::kPreempted) {
      ROS_DEBUG("vpp_sim: trajectory preempted: %s", r.error_string.c_str());
      active_trajectory_->setCanceled(r, r.error_string);
    } else {
      ROS_WARN("vpp_sim: trajectory ended (%d): %s", r.error_code, r.error_string.c_str());
      active_trajectory_->setAborted(r, r.error_string);
    }
    active_trajectory_.reset();
  }

  // --- gripper action: the Robotiq 2F-85 action server's meaning ---
  void onGripperGoal(GripperServer::GoalHandle gh) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto goal = gh.getGoal();
    const vpp_sim::Verdict v = sim_.commandGripper(goal->command.position, goal->command.max_effort);
    if (!v.ok()) {
      ROS_WARN("vpp_sim: gripper command rejected: %s", v.message.c_str());
      gh.setRejected(gripperResult(), v.message);
      return;
    }
    if (active_gripper_) active_gripper_->setCanceled(gripperResult(), "replaced by a new gripper command");
    gh.setAccepted();
    active_gripper_ = gh;
    gripper_goal_start_ = sim_.steps();
  }

  control_msgs::GripperCommandResult gripperResult() const {
    const vpp_sim::GripperStatus g = sim_.gripper();
    control_msgs::GripperCommandResult r;
    r.position = g.width;
    r.effort = g.effort;
    r.reached_goal = std::abs(g.width - g.target_width) < 0.002;
    r.stalled = !r.reached_goal;
    return r;
  }

  void onGripperCancel(GripperServer::GoalHandle gh) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_gripper_ && *active_gripper_ == gh) {
      const vpp_sim::GripperStatus g = sim_.gripper();
      sim_.commandGripper(g.width, g.max_effort);  // stop where it is
      gh.setCanceled(gripperResult(), "canceled");
      active_gripper_.reset();
    }
  }

  // The goal ends when the fingers stop: at the gap (reached_goal) or blocked short of it
  // (stalled: an object between them when closing).
  void updateGripperGoal() {
    if (!active_gripper_ || sim_.steps() - gripper_goal_start_ < 2) return;
    if (!sim_.gripper().settled) return;
    const control_msgs::GripperCommandResult r = gripperResult();
    active_gripper_->setSucceeded(r, r.reached_goal ? "reached" : "stalled: an object stopped the fingers");
    active_gripper_.reset();
  }

  // --- velocity commands and services ---
  void onVelocity(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& names = vpp_world::armJointNames();
    if (msg->name.size() != names.size() || msg->velocity.size() != names.size()) {
      ROS_WARN_THROTTLE(
          1, "vpp_sim: joint_velocity_command needs name and velocity for the 7 arm joints; ignored");
      return;
    }
    // A command stamped before the running trajectory was accepted was sent before it
    // (a servo loop's last word, delivered late): it must not cut the trajectory short.
    if (!msg->header.stamp.isZero() && msg->header.stamp < trajectory_accepted_at_) {
      ROS_INFO_THROTTLE(1, "vpp_sim: joint_velocity_command stamped before the current trajectory; ignored");
      return;
    }
    vpp_sim::ArmVector qd{};
    std::vector<bool> seen(names.size(), false);
    for (size_t k = 0; k < msg->name.size(); ++k) {
      const auto it = std::find(names.begin(), names.end(), msg->name[k]);
      if (it == names.end() || seen[it - names.begin()]) {
        ROS_WARN_THROTTLE(1, "vpp_sim: joint_velocity_command: unknown or repeated joint '%s'; ignored",
                          msg->name[k].c_str());
        return;
      }
      seen[it - names.begin()] = true;
      qd[it - names.begin()] = msg->velocity[k];
    }
    const vpp_sim::Verdict v = sim_.commandJointVelocities(qd);
    if (!v.ok()) {
      ROS_WARN_THROTTLE(1, "vpp_sim: joint_velocity_command refused: %s", v.message.c_str());
      return;
    }
    cancelActiveTrajectory("replaced by a joint velocity command");
  }

  bool onPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);  // between steps
    paused_ = req.data;
    res.success = true;
    res.message = req.data ? "paused: no steps, /clock stopped" : "running";
    ROS_WARN("vpp_sim: %s at %.3f s simulated", res.message.c_str(), sim_.time());
    return true;
  }

  bool onCoverCamera(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    camera_covered_ = req.data;
    res.success = true;
    res.message = req.data ? "wrist camera covered: frames are black" : "wrist camera uncovered";
    ROS_WARN("vpp_sim: %s", res.message.c_str());
    return true;
  }

  bool onCameraFaults(vpp_msgs::SetCameraFaults::Request& req, vpp_msgs::SetCameraFaults::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!(req.drop_fraction >= 0 && req.drop_fraction <= 1) || !(req.delay >= 0 && req.delay <= 2)) {
      res.success = false;
      res.message = "refused: drop_fraction must be in [0, 1] and delay in [0, 2] s";
      ROS_ERROR("vpp_sim: sim/set_camera_faults %s (got %g, %g)", res.message.c_str(), req.drop_fraction,
                req.delay);
      return true;
    }
    frame_drop_fraction_ = req.drop_fraction;
    frame_delay_ = req.delay;
    fault_rng_.seed(req.rng_seed);
    res.success = true;
    char buf[160];
    std::snprintf(buf, sizeof buf, "wrist camera faults: %.0f%% of frames dropped, the rest %.3f s late",
                  100 * frame_drop_fraction_, frame_delay_);
    res.message = buf;
    ROS_WARN("vpp_sim: %s", buf);
    return true;
  }

  bool onDropHeldCube(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const vpp_sim::Verdict v = sim_.dropHeldCube();
    res.success = v.ok();
    res.message = v.ok() ? "the held cube slipped out of the fingers, " + v.message : "refused: " + v.message;
    ROS_WARN("vpp_sim: sim/drop_held_cube: %s", res.message.c_str());
    return true;
  }

  bool onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    sim_.reset();
    if (conveyor_) conveyor_->afterReset();
    cancelActiveTrajectory("the simulator was reset");
    if (active_gripper_) {
      active_gripper_->setAborted(gripperResult(), "the simulator was reset");
      active_gripper_.reset();
    }
    res.success = true;
    res.message = "reset to the initial state";
    ROS_INFO("vpp_sim: reset");
    return true;
  }

  bool onSpawn(vpp_msgs::SpawnCubes::Request& req, vpp_msgs::SpawnCubes::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    vpp_sim::Verdict v;
    if (!req.poses.empty()) {
      std::vector<vpp_sim::CubePose> poses;
      for (const auto& p : req.poses) {
        poses.push_back(vpp_sim::CubePose{
            "", Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
            Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)});
      }
      v = sim_.spawnCubes(poses, req.tagged, req.boxes, req.parts);
    } else {
      v = sim_.spawnRandomCubes(req.region, req.count, req.rng_seed, req.random_face, req.min_separation,
                                nullptr, req.tagged, req.boxes, req.parts);
    }
    res.success = v.ok();
    res.message = v.ok() ? "spawned" : v.message;
    if (!v.ok()) ROS_WARN("vpp_sim: spawn_cubes refused: %s", v.message.c_str());
    for (const vpp_sim::CubePose& c : sim_.cubePoses()) {
      res.names.push_back(c.name);
      res.poses.push_back(toPose(c));
    }
    return true;
  }

  ros::NodeHandle nh_;
  vpp_sim::Simulator& sim_;
  std::mutex mutex_;
  int64_t safety_stops_seen_ = 0;
  image_transport::ImageTransport it_;
  TrajectoryServer trajectory_server_;
  GripperServer gripper_server_;
  ros::Publisher clock_pub_, joint_pub_, gripper_pub_, truth_pub_, contacts_pub_;
  image_transport::Publisher image_pub_;
  ros::Publisher info_pub_;
  ros::Subscriber demand_sub_;
  vpp_sim::CameraSchedule schedule_;
  bool camera_on_demand_ = true;
  ros::Subscriber velocity_sub_;
  ros::Time trajectory_accepted_at_;
  ros::ServiceServer cover_srv_, camera_faults_srv_, drop_srv_, pause_srv_;
  bool camera_covered_ = false;
  double frame_drop_fraction_ = 0, frame_delay_ = 0;  // sim/set_camera_faults
  std::mt19937 fault_rng_;
  std::deque<sensor_msgs::ImagePtr> pending_frames_;  // rendered, not yet published
  ros::ServiceServer reset_srv_, spawn_srv_;
  std::optional<TrajectoryServer::GoalHandle> active_trajectory_;
  uint64_t active_trajectory_id_ = 0;
  std::optional<GripperServer::GoalHandle> active_gripper_;
  int64_t gripper_goal_start_ = 0;
  double realtime_factor_ = 0, idle_realtime_factor_ = 1;
  std::atomic<bool> paused_{false};  // sim/pause
  static constexpr std::chrono::milliseconds kMaxLag{20};
  double pace_factor_ = -1, pace_sim_ = 0;  // the pace's anchor: factor, simulated and wall time
  std::chrono::steady_clock::time_point pace_wall_;
  Ticker clock_, joints_, gripper_tick_, truth_, camera_, feedback_;
  std::vector<std::string> joint_names_;
  vpp_world::PinholeIntrinsics intrinsics_;
  std::array<double, 5> distortion_{};           // published in CameraInfo.D
  std::optional<vpp_sim::LensDistortion> lens_;  // set when that distortion is not zero
  vpp_sim::RgbImage frame_, ideal_frame_;
  vpp_sim::DepthImage ideal_depth_;
  std::optional<vpp_sim_node::DepthStream> depth_;
  std::optional<vpp_sim_node::ConveyorAdapter> conveyor_;  // with ~conveyor
};

// The simulator and its node, the node destroyed first.
struct SimAndNode {
  std::unique_ptr<vpp_sim::Simulator> sim;
  std::unique_ptr<SimNode> node;
};

}  // namespace

int main(int argc, char** argv) {
  return vpp_ros::runNode(argc, argv, {"vpp_sim", vpp_sim::simNodeParams(), 2},
                          [](ros::NodeHandle& nh, ros::NodeHandle&, vpp_ros::ParamReader& params) {
                            auto both = std::make_shared<SimAndNode>();
                            both->sim = vpp_sim::makeSimulator(params);
                            both->node = std::make_unique<SimNode>(nh, params, both->sim.get());
                            SimNode* node = both->node.get();
                            return vpp_ros::StartedNode{both, [node] { node->run(); }};
                          });
}
