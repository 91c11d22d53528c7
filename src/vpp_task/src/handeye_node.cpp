// handeye_node: eye-in-hand calibration of the wrist camera on the running robot. From
// q_observe it finds the tag board (config/tags.yaml), visits `poses` views of it planned
// by vpp_motion, takes the board's pose from its tags at each and the hand's from the
// joints, calibrates (vpp_perception::calibrateEyeInHand), writes the mount file and goes
// back to q_observe. Exits 0 when the file is written, 1 when the calibration could not be
// made (the log says why). It reads no ground truth: the same node runs on a real robot.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <vpp_msgs/PlanToJoints.h>
#include <vpp_msgs/PlanToPose.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "vpp_motion/kinematics.h"
#include "vpp_perception/handeye.h"
#include "vpp_perception/image_message.h"
#include "vpp_perception/tags.h"
#include "vpp_ros/node_main.h"
#include "vpp_task/handeye_node_params.h"
#include "vpp_world/camera_mount.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/task_config.h"

namespace {

using ArmClient = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;

class HandEyeNode {
 public:
  HandEyeNode(ros::NodeHandle& nh, vpp_ros::ParamReader& params)
      : urdf_(vpp_world::urdfWithCameraMount(params.required("urdf"), params.text("camera_mount"))),
        hand_kin_(urdf_, vpp_world::nominalCameraMount(urdf_).hand),
        tool_kin_(urdf_, "tool"),
        camera_kin_(urdf_, vpp_world::kOpticalFrame),
        tags_(vpp_world::loadTagSpec(params.required("config_dir") + "/tags.yaml")),
        q_observe_(vpp_world::loadTaskConfig(params.required("config_dir") + "/task.yaml").q_observe),
        arm_(nh, params.text("arm_action"), true),
        it_(nh) {
    poses_ = params.integer("poses");
    out_file_ = params.required("out_file");
    summary_file_ = params.text("summary_file");
    settle_ = params.number("settle");
    min_tags_ = params.integer("min_tags");
    service_timeout_ = params.number("service_timeout");
    arm_timeout_ = params.number("arm_timeout");
    camera_sub_ = it_.subscribeCamera("camera/image_raw", 2, &HandEyeNode::onFrame, this);
    joints_sub_ = nh.subscribe("joint_states", 10, &HandEyeNode::onJoints, this);
  }

  // The whole calibration; ros::shutdown() at the end either way.
  void run() {
    const bool ok = calibrate();
    exit_code_ = ok ? 0 : 1;
    ros::shutdown();
  }
  int exitCode() const { return exit_code_; }

 private:
  bool calibrate() {
    if (!waitFor([this] { return have_joints_ && frame_; }, 60, "joint_states and camera frames") ||
        !arm_.waitForServer(ros::Duration(60)))
      return fail("the arm's action server, the joints or the camera did not come up");
    if (!moveToJoints(q_observe_, "to q_observe")) return false;
    Eigen::Isometry3d camera_T_board;
    Look first;
    if (!look(&first, &camera_T_board)) return fail("the tag board is not in view from q_observe");
    const Eigen::Isometry3d base_T_camera = camera_kin_.tipPose(first.q);
    const Eigen::Vector3d board = (base_T_camera * camera_T_board).translation();
    ROS_INFO("handeye: the board at (%.3f, %.3f, %.3f); %d views", board.x(), board.y(), board.z(), poses_);
    const Eigen::Isometry3d tool_T_camera = tool_kin_.tipPose(first.q).inverse() * base_T_camera;
    std::vector<vpp_perception::HandEyeSample> samples;
    std::vector<int> views;
    for (int i = 0; i < poses_; ++i) {
      const int view = i + 1;
      if (!ros::ok()) return fail("shut down");
      // A view out of reach is tried again without its roll, then less tilted.
      bool there = false;
      for (double softer : vpp_perception::kHandEyeFallbacks) {
        const Eigen::Isometry3d want =
            vpp_perception::handEyeView(board, i, poses_, base_T_camera.linear(), softer);
        there = moveToTool(want * tool_T_camera.inverse(), view);
        if (there || !ros::ok()) break;
      }
      if (!there) continue;
      Look seen;
      if (!look(&seen, &camera_T_board)) {
        ROS_WARN("handeye: view %d: fewer than %d board tags with a pose; skipped", view, min_tags_);
        continue;
      }
      samples.push_back({hand_kin_.tipPose(seen.q), camera_T_board});
      views.push_back(view);
      ROS_INFO("handeye: view %d of %d taken (%zu samples, %d board tags)", view, poses_, samples.size(),
               seen.tags);
    }
    moveToJoints(q_observe_, "back to q_observe");
    const vpp_perception::HandEyeResult r = vpp_perception::calibrateEyeInHand(samples);
    if (!r.ok) return fail(r.why);
    // Each view's board through the calibrated mount, against their mean: an outlier shows.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& h : samples) mean += (h.base_T_hand * r.hand_T_camera * h.camera_T_target).translation();
    mean /= samples.size();
    for (size_t i = 0; i < samples.size(); ++i) {
      const auto& h = samples[i];
      ROS_INFO("handeye: view %d: the board %.3f mm from the views' mean", views[i],
               1e3 * ((h.base_T_hand * r.hand_T_camera * h.camera_T_target).translation() - mean).norm());
    }
    vpp_world::CameraMount mount;
    mount.hand = vpp_world::nominalCameraMount(urdf_).hand;
    mount.hand_T_optical = r.hand_T_camera;
    mount.poses = r.poses;
    mount.residual_mm = r.residual_mm;
    mount.residual_deg = r.residual_deg;
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    mount.stamp = stamp;
    try {
      const std::filesystem::path dir = std::filesystem::path(out_file_).parent_path();
      if (!dir.empty()) std::filesystem::create_directories(dir);
      vpp_world::writeCameraMount(out_file_, mount);
    } catch (const std::exception& e) {
      return fail(std::string("cannot write the calibration: ") + e.what());
    }
    const vpp_world::CameraMount before = vpp_world::nominalCameraMount(urdf_);
    const double moved_mm = vpp_perception::translationErrorMm(before.hand_T_optical, r.hand_T_camera);
    const double moved_deg = vpp_perception::rotationErrorDeg(before.hand_T_optical, r.hand_T_camera);
    ROS_INFO(
        "handeye: %d poses, residual %.3f mm, %.4f deg; the mount is %.2f mm, %.3f deg from the one moved "
        "by; "
        "wrote %s",
        r.poses, r.residual_mm, r.residual_deg, moved_mm, moved_deg, out_file_.c_str());
    if (!summary_file_.empty()) {
      std::ofstream(summary_file_) << "{\"poses\": " << r.poses << ", \"views\": " << poses_
                                   << ", \"residual_mm\": " << r.residual_mm
                                   << ", \"residual_deg\": " << r.residual_deg
                                   << ", \"moved_from_nominal_mm\": " << moved_mm
                                   << ", \"moved_from_nominal_deg\": " << moved_deg << ", \"file\": \""
                                   << out_file_ << "\"}\n";
    }
    return true;
  }

  struct Look {
    vpp_motion::ArmVector q{};
    int tags = 0;
  };

  bool fail(const std::string& why) {
    ROS_ERROR("handeye: %s", why.c_str());
    return false;
  }

  template <class Pred>
  bool waitFor(Pred done, double wall_s, const char* what) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_s);
    while (ros::ok() && ros::WallTime::now() < end) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (done()) return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    ROS_ERROR("handeye: no %s within %.0f s", what, wall_s);
    return false;
  }

  // After `settle` s of simulated (or real) time at rest, a frame newer than that: the board
  // pose from its tags and the joints then.
  bool look(Look* at, Eigen::Isometry3d* camera_T_board) {
    const ros::Time wanted = ros::Time::now() + ros::Duration(settle_);
    if (!waitFor([&] { return frame_ && frame_->header.stamp >= wanted; }, 30, "fresh camera frame"))
      return false;
    sensor_msgs::ImageConstPtr img;
    sensor_msgs::CameraInfoConstPtr info;
    {
      std::lock_guard<std::mutex> l(mutex_);
      img = frame_;
      info = info_;
      at->q = joints_;
    }
    cv::Mat rgb;
    std::string why;
    if (!vpp_perception::rgbFromMessage(*img, *info, &rgb, &why)) return fail("frame refused: " + why);
    const vpp_perception::Intrinsics k = vpp_perception::intrinsicsFromMessage(*info);
    const auto found =
        detector_.detect(rgb, k, vpp_perception::tagSizes(tags_), vpp_perception::TagOptions{});
    const vpp_perception::BoardPose b = vpp_perception::estimateBoardPose(found, tags_.board, k, min_tags_);
    if (!b.ok) return false;
    *camera_T_board = b.camera_T_board;
    at->tags = b.tags;
    return true;
  }

  template <class Service>
  bool plan(const char* name, Service& s, const std::string& what) {
    if (!ros::service::waitForService(name, ros::Duration(service_timeout_)))
      return fail(what + ": no " + name + " service");
    if (!ros::service::call(name, s)) return fail(what + ": the call to " + std::string(name) + " failed");
    if (s.response.plan.error_code != 0) {
      ROS_WARN("handeye: %s: no plan (%d): %s", what.c_str(), s.response.plan.error_code,
               s.response.plan.message.c_str());
      return false;
    }
    return execute(s.response.plan.trajectory, what);
  }

  bool execute(const trajectory_msgs::JointTrajectory& t, const std::string& what) {
    control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory = t;
    arm_.sendGoal(g);
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(arm_timeout_);
    while (!arm_.waitForResult(ros::Duration(0.02))) {
      if (!ros::ok() || ros::WallTime::now() > end) {
        arm_.cancelGoal();
        return fail(what + ": the arm did not finish");
      }
    }
    if (arm_.getState() != actionlib::SimpleClientGoalState::SUCCEEDED || arm_.getResult()->error_code != 0)
      return fail(what + ": the arm failed: " + arm_.getResult()->error_string);
    return true;
  }

  bool moveToJoints(const vpp_motion::ArmVector& q, const std::string& what) {
    vpp_msgs::PlanToJoints s;
    s.request.goal.assign(q.begin(), q.end());
    return plan("vpp_motion/plan_to_joints", s, what);
  }

  bool moveToTool(const Eigen::Isometry3d& base_T_tool, int view) {
    vpp_msgs::PlanToPose s;
    s.request.goal.header.frame_id = "world";
    const Eigen::Quaterniond q(base_T_tool.linear());
    auto& p = s.request.goal.pose;
    p.position.x = base_T_tool.translation().x();
    p.position.y = base_T_tool.translation().y();
    p.position.z = base_T_tool.translation().z();
    p.orientation.w = q.w();
    p.orientation.x = q.x();
    p.orientation.y = q.y();
    p.orientation.z = q.z();
    return plan("vpp_motion/plan_to_pose", s, "view " + std::to_string(view));
  }

  void onFrame(const sensor_msgs::ImageConstPtr& img, const sensor_msgs::CameraInfoConstPtr& info) {
    std::lock_guard<std::mutex> l(mutex_);
    frame_ = img;
    info_ = info;
  }

  void onJoints(const sensor_msgs::JointState::ConstPtr& m) {
    if (m->name.size() != m->position.size()) return;
    std::lock_guard<std::mutex> l(mutex_);
    int found = 0;
    for (size_t k = 0; k < m->name.size(); ++k) {
      for (int j = 0; j < 7; ++j) {
        if (m->name[k] == vpp_world::armJointNames()[j] && std::isfinite(m->position[k])) {
          joints_[j] = m->position[k];
          ++found;
        }
      }
    }
    have_joints_ = have_joints_ || found == 7;
  }

  const std::string urdf_;
  const vpp_motion::Kinematics hand_kin_, tool_kin_, camera_kin_;
  const vpp_world::TagSpec tags_;
  const vpp_motion::ArmVector q_observe_;
  ArmClient arm_;
  image_transport::ImageTransport it_;
  image_transport::CameraSubscriber camera_sub_;
  ros::Subscriber joints_sub_;
  vpp_perception::TagDetector detector_;
  int poses_ = 12, min_tags_ = 4, exit_code_ = 1;
  std::string out_file_, summary_file_;
  double settle_ = 0.5, service_timeout_ = 30, arm_timeout_ = 120;
  std::mutex mutex_;
  sensor_msgs::ImageConstPtr frame_;
  sensor_msgs::CameraInfoConstPtr info_;
  vpp_motion::ArmVector joints_{};
  bool have_joints_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  std::shared_ptr<HandEyeNode> node;
  const int status =
      vpp_ros::runNode(argc, argv, {"vpp_handeye", vpp_task::handeyeNodeParams(), 2, true},
                       [&node](ros::NodeHandle& nh, ros::NodeHandle&, vpp_ros::ParamReader& params) {
                         node = std::make_shared<HandEyeNode>(nh, params);
                         HandEyeNode* n = node.get();
                         return vpp_ros::StartedNode{node, [n] { n->run(); }};
                       });
  return status != 0 ? status : (node ? node->exitCode() : 1);
}
