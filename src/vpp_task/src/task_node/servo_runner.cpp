#include "vpp_task/node/servo_runner.h"

#include <vpp_msgs/MovingGraspStatus.h>
#include <vpp_msgs/ServoStatus.h>
#include <vpp_msgs/TagDetections.h>

#include <mutex>

#include "vpp_task/ibvs.h"
#include "vpp_task/servo_loop.h"

namespace vpp_task_node {

namespace {

vpp_task::Corners corners(const boost::array<double, 8>& uv) {
  vpp_task::Corners c;
  for (int i = 0; i < 4; ++i) c[i] = Eigen::Vector2d(uv[2 * i], uv[2 * i + 1]);
  return c;
}

// The servo loop's ports: frames from a subscription of its own, the arm's action. `Ports`:
// ServoPorts, or MovingGraspPorts (whose own calls MovingAdapter adds).
template <class Ports>
class ServoAdapter : public Ports {
 public:
  // `tag_object` >= 0: the faces are that tagged object's, from its tags.
  ServoAdapter(ros::NodeHandle& nh, int tag_object, double frame_timeout, const vpp_world::TagSpec& tags,
               PerceptionClient& perception, JointMonitor& joints, ArmClient& arm, ros::Publisher& status_pub)
      : tag_object_(tag_object),
        frame_timeout_(frame_timeout),
        tags_(tags),
        perception_(perception),
        joints_(joints),
        arm_(arm),
        status_pub_(status_pub) {
    if (tag_object_ >= 0)
      sub_ = nh.subscribe<vpp_msgs::TagDetections>("perception/tags", 2,
                                                   [this](const vpp_msgs::TagDetections::ConstPtr& m) {
                                                     std::lock_guard<std::mutex> l(mutex_);
                                                     tags_in_ = m;
                                                   });
    else
      sub_ = nh.subscribe<vpp_msgs::CubeDetections>("perception/detections", 2,
                                                    [this](const vpp_msgs::CubeDetections::ConstPtr& m) {
                                                      std::lock_guard<std::mutex> l(mutex_);
                                                      detections_in_ = m;
                                                    });
  }
  ~ServoAdapter() override { sub_.shutdown(); }
  double now() override { return vpp_task_node::now(); }
  // Also ends after frame_timeout of wall time without a frame: a stalled clock.
  bool nextFrame(double deadline, vpp_task::ServoFrame* frame) override {
    while (ros::ok() && now() < deadline &&
           (ros::WallTime::now() - last_frame_wall_).toSec() < frame_timeout_) {
      if (tag_object_ >= 0 ? tagFrame(frame) : cubeFrame(frame)) {
        last_frame_wall_ = ros::WallTime::now();
        return true;
      }
      ros::WallDuration(0.002).sleep();
    }
    return false;
  }
  vpp_motion::ArmVector joints() override { return joints_.joints(); }
  void commandVelocity(const vpp_motion::ArmVector& qd) override { arm_.commandVelocity(qd); }
  void stop() override { arm_.stop(); }
  void report(const vpp_task::ServoReport& step) override {
    vpp_msgs::ServoStatus status;
    status.header = last_;
    status.iteration = step.iteration;
    status.rms_px = step.rms_px;
    status.camera_twist.linear.x = step.twist[0], status.camera_twist.linear.y = step.twist[1],
    status.camera_twist.linear.z = step.twist[2];
    status.camera_twist.angular.x = step.twist[3], status.camera_twist.angular.y = step.twist[4],
    status.camera_twist.angular.z = step.twist[5];
    status_pub_.publish(status);
  }

 private:
  // The message in `slot` when it is newer than the last frame taken, else null.
  template <class Message>
  boost::shared_ptr<const Message> takeNewer(const boost::shared_ptr<const Message>& slot) {
    boost::shared_ptr<const Message> d;
    {
      std::lock_guard<std::mutex> l(mutex_);
      d = slot;
    }
    if (!d || d->header.stamp <= last_.stamp) return nullptr;
    last_ = d->header;
    return d;
  }
  bool cubeFrame(vpp_task::ServoFrame* frame) {
    vpp_msgs::CubeDetections::ConstPtr d;
    // The first frame is the look's that chose the face when the arm has not moved since.
    if (!first_taken_ && reuse_look_ && (d = perception_.currentLook()))
      last_ = d->header;
    else
      d = takeNewer(detections_in_);
    first_taken_ = true;
    if (!d) return false;
    frame->faces = perception_.sightings(*d, PerceptionClient::kMarkedOnly);
    frame->corners.clear();
    frame->poses.clear();
    for (const auto& f : d->faces) {
      frame->corners.push_back(corners(f.corners));
      frame->poses.push_back(toEigen(f.face_pose));
    }
    frame->status = d->message;
    frame->stamp = d->header.stamp.toSec();
    return true;
  }
  // The tagged object's faces, each from its tag (vpp_world::faceInTagFrame).
  bool tagFrame(vpp_task::ServoFrame* frame) {
    const vpp_msgs::TagDetections::ConstPtr d = takeNewer(tags_in_);
    if (!d) return false;
    *frame = vpp_task::ServoFrame{};
    for (const auto& t : d->tags) {
      if (perception_.tagObject(t.id) != tag_object_) continue;
      const Eigen::Vector3d size = tags_.faceSizeOfTag(t.id);
      const Eigen::Isometry3d face = toEigen(t.pose) * vpp_world::faceInTagFrame(size);
      vpp_task::FaceSighting s;
      s.ok = t.status == vpp_msgs::TagDetection::OK;
      s.cube_centre = face * (0.5 * size);
      s.face_z = face.linear().col(2);
      frame->faces.push_back(s);
      frame->corners.push_back(corners(t.corners));
      frame->poses.push_back(face);
    }
    frame->status = frame->faces.empty() ? "no tag of " + tags_.objectName(tag_object_) +
                                               (d->message.empty() ? "" : " (" + d->message + ")")
                                         : d->message;
    frame->stamp = d->header.stamp.toSec();
    return true;
  }

  const int tag_object_;
  const double frame_timeout_;
  const vpp_world::TagSpec& tags_;
  PerceptionClient& perception_;
  JointMonitor& joints_;
  ArmClient& arm_;
  ros::Publisher& status_pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;  // detections_in_, tags_in_
  vpp_msgs::CubeDetections::ConstPtr detections_in_;
  vpp_msgs::TagDetections::ConstPtr tags_in_;
  std_msgs::Header last_;
  bool first_taken_ = false;
  ros::WallTime last_frame_wall_ = ros::WallTime::now();

 protected:
  bool reuse_look_ = true;  // the last look's frame first (the arm has not moved since)
};

// The moving grasp's ports: the servo's, with the arm's past (the frames' stamps), the belt's
// encoder and a close that is polled for.
class MovingAdapter : public ServoAdapter<vpp_task::MovingGraspPorts> {
 public:
  MovingAdapter(ros::NodeHandle& nh, double frame_timeout, const vpp_world::TagSpec& tags,
                PerceptionClient& perception, JointMonitor& joints, ArmClient& arm, GripperClient& gripper,
                BeltMonitor& belt, ros::Publisher& status_pub)
      : ServoAdapter(nh, -1, frame_timeout, tags, perception, joints, arm, status_pub),
        joints_(joints),
        gripper_(gripper),
        belt_(belt) {
    reuse_look_ = false;  // the look that chose the object was taken before the arm moved to meet it
  }
  vpp_motion::ArmVector jointsAt(double stamp) override { return joints_.jointsAt(ros::Time(stamp)); }
  std::optional<vpp_task::BeltReading> belt() override { return belt_.latest(); }
  void startClose(double opening) override { gripper_.startClose(opening, "close on the move"); }
  bool closeDone(bool* holding) override { return gripper_.closeDone(holding); }

 private:
  JointMonitor& joints_;
  GripperClient& gripper_;
  BeltMonitor& belt_;
};

geometry_msgs::Point point(const Eigen::Vector3d& p) {
  geometry_msgs::Point m;
  m.x = p.x(), m.y = p.y(), m.z = p.z();
  return m;
}

}  // namespace

ServoRunner::ServoRunner(ros::NodeHandle& nh, const ServoRunnerConfig& config,
                         const vpp_motion::Kinematics& camera_kin, const vpp_motion::Kinematics& tool_kin,
                         const Eigen::Isometry3d& tool_to_camera, const vpp_world::CubeSpec& cube,
                         const vpp_world::TagSpec& tags, PerceptionClient& perception, JointMonitor& joints,
                         ArmClient& arm, PhaseTimes& phases)
    : nh_(nh),
      config_(config),
      camera_kin_(camera_kin),
      tool_kin_(tool_kin),
      tool_to_camera_(tool_to_camera),
      cube_(cube),
      tags_(tags),
      perception_(perception),
      joints_(joints),
      arm_(arm),
      phases_(phases) {
  status_pub_ = nh_.advertise<vpp_msgs::ServoStatus>("vpp_task/servo_status", 20);
  moving_pub_ = nh_.advertise<vpp_msgs::MovingGraspStatus>("vpp_task/moving_grasp", 20);
}

ServoRun ServoRunner::run(const vpp_task::ObjectFace& face_world, const Eigen::Isometry3d& pregrasp) {
  const double t0 = now();
  const Eigen::Isometry3d desired = (pregrasp * tool_to_camera_).inverse() * face_world.pose;
  const int tag_object = perception_.servoObject();
  vpp_task::IbvsController ibvs(perception_.intrinsics(),
                                tag_object >= 0
                                    ? vpp_world::tagCornersInFaceFrame(tags_, perception_.servoTag())
                                    : vpp_world::blueCornersInFaceFrame(cube_),
                                desired);
  vpp_task::ServoLoopConfig c;
  c.rms_goal_px = config_.rms_goal_px;
  c.timeout_s = config_.timeout_s;
  c.max_lost_frames = config_.max_lost_frames;
  ServoAdapter<vpp_task::ServoPorts> ports(nh_, tag_object, config_.timeout_s, tags_, perception_, joints_,
                                           arm_, status_pub_);
  const vpp_task::ServoLoopResult r =
      vpp_task::runServoLoop(ports, camera_kin_, ibvs, face_world.centre(), c);
  phases_.s[kServoing] += now() - t0;
  ServoRun out;
  out.iterations = r.iterations;
  out.first_rms_px = r.first_rms_px;
  out.moved = r.moved;
  out.final_rms_px = r.iterations > 0 ? r.final_rms_px : 1e9;
  return out;
}

}  // namespace vpp_task_node

namespace vpp_task_node {

vpp_task::MovingGraspResult ServoRunner::runMoving(const vpp_task::ObjectFace& face_world, double seen_at,
                                                   const Eigen::Vector3d& velocity,
                                                   const Eigen::Isometry3d& tool_in_face,
                                                   const vpp_task::MovingGraspConfig& config,
                                                   GripperClient& gripper, BeltMonitor& belt) {
  const double t0 = now();
  MovingAdapter ports(nh_, config_.timeout_s, tags_, perception_, joints_, arm_, gripper, belt, status_pub_);
  vpp_task::MovingGraspConfig c = config;
  c.max_lost_frames = config_.max_lost_frames;
  const vpp_task::MovingGraspResult r = vpp_task::runMovingGrasp(
      ports, camera_kin_, tool_kin_, perception_.intrinsics(), vpp_world::blueCornersInFaceFrame(cube_),
      face_world.pose, face_world.centre(), seen_at, velocity, tool_in_face, tool_to_camera_, c);
  phases_.s[kServoing] += now() - t0;
  vpp_msgs::MovingGraspStatus m;
  m.header.stamp = r.closed_at > 0 ? ros::Time(r.closed_at) : ros::Time();
  m.header.frame_id = "world";
  m.status = vpp_task::movingGraspStatusName(r.status);
  m.message = r.message;
  m.encoder = c.use_encoder;
  m.frames = r.frames;
  m.sightings = r.sightings;
  m.align_rms_px = r.align_rms_px;
  m.estimate = point(r.estimate_at_close);
  m.tool = point(r.tool_at_close);
  m.velocity.x = r.velocity_at_close.x(), m.velocity.y = r.velocity_at_close.y(),
  m.velocity.z = r.velocity_at_close.z();
  m.descent_at = r.descent_at;
  m.frame_age = r.frame_age;
  m.frame_period = r.frame_period;
  moving_pub_.publish(m);
  ROS_INFO(
      "task: grasp on the move: %s (%s), %d frames (%.0f ms apart, %.0f ms old), %d sightings, IBVS %.1f px "
      "before the blind descent",
      m.status.c_str(), r.message.c_str(), r.frames, r.frame_period * 1e3, r.frame_age * 1e3, r.sightings,
      r.align_rms_px);
  return r;
}

}  // namespace vpp_task_node
