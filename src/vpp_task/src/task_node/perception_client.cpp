#include "vpp_task/node/perception_client.h"

#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/DetectCubes.h>
#include <vpp_msgs/DetectParts.h>

#include <algorithm>
#include <cmath>

#include "vpp_motion/fcl_world.h"
#include "vpp_task/node/service_call.h"
#include "vpp_task/part_grasp.h"
#include "vpp_task/sequence.h"

namespace vpp_task_node {

using vpp_task::Outcome;
using vpp_task::TaskFailure;

namespace {

// s of wall time a look waits for the camera's transform at the frame's stamp: after the
// node was stopped a while (SIGSTOP) its listener works through seconds of queued tf first,
// and a wait in simulated time would be a fraction of that.
const ros::WallDuration kTfWait{5.0};

}  // namespace

Eigen::Isometry3d toEigen(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d t;
  tf2::fromMsg(p, t);
  return t;
}

vpp_task::ObjectFace objectFace(const vpp_msgs::CubeFace& f, const Eigen::Isometry3d& camera) {
  return {camera * toEigen(f.face_pose), Eigen::Vector3d(f.size.x, f.size.y, f.size.z)};
}

PerceptionClient::PerceptionClient(ros::NodeHandle& nh, const vpp_world::TaskConfig& config,
                                   const vpp_world::TagSpec& tags, const vpp_world::PartCatalogue& parts,
                                   double dark_frame_wait, vpp_ros::BoundedCalls& calls, PhaseTimes& phases,
                                   const ArmClient& arm, tf2_ros::Buffer& tf)
    : config_(config),
      tags_(tags),
      parts_(parts),
      dark_frame_wait_(dark_frame_wait),
      calls_(calls),
      phases_(phases),
      arm_(arm),
      tf_(tf) {
  camera_info_sub_ = nh.subscribe("camera/camera_info", 1, &PerceptionClient::onCameraInfo, this);
}

vpp_task::ObjectFace PerceptionClient::detect(const std::string& what,
                                              const std::vector<Eigen::Vector3d>& placed,
                                              const Eigen::Vector3d* near) {
  if (part_) return detectPart(what, placed, near);
  const ros::Time asked = ros::Time::now();
  std::string why;
  bool answered = false, dark = false;
  ros::WallTime dark_since;
  for (int attempt = 0; attempt < config_.detection_attempts; ++attempt) {
    const double t0 = now();
    vpp_msgs::DetectCubes s;
    s.request.timeout = std::min(config_.detection_timeout, 0.5 * calls_.timeout());
    s.request.not_before = asked;  // s, wall, within the call's
    callService(calls_, "perception/detect", s, what);
    phases_.s[kPerception] += now() - t0;
    const auto& d = s.response.detections;
    if (d.header.stamp < asked) {
      why = "only frames from before the request";
      continue;
    }
    // Dark frames (a covered lens) are waited out, up to dark_frame_wait, not counted.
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
    const std::vector<vpp_task::FaceSighting> seen = sightings(d, target_);
    const int k = near ? vpp_task::trackFace(seen, camera.inverse() * *near, 1.0)
                       : vpp_task::firstFaceAwayFrom(seen, camera, placed, 0.03);
    if (k < 0) {
      why = target_ >= 0 && std::none_of(seen.begin(), seen.end(), [](const auto& f) { return f.ok; })
                ? "no tag of " + tags_.objectName(target_) + " in view"
            : near ? "no face seen from the front"
                   : "only cubes already placed";
      answered = true;
      continue;
    }
    // The servo follows the kind of object this face is on: a tagged one by its tag.
    servo_object_ = d.faces[k].tag_id < 0 ? -1 : tagObject(d.faces[k].tag_id);
    servo_tag_ = d.faces[k].tag_id;
    last_look_ = boost::make_shared<const vpp_msgs::CubeDetections>(d);
    last_look_arm_goals_ = arm_.goalsSent();
    return objectFace(d.faces[k], camera);
  }
  // Still dark: not "no cube", which would end an all_cubes goal as done.
  if (dark)
    throw TaskFailure(Outcome::kPerceptionFailed, what + ": no cube seen: the frames stayed dark for " +
                                                      std::to_string(int(std::round(dark_frame_wait_))) +
                                                      " s (" + why + ")");
  const std::string message =
      what + ": no cube seen in " + std::to_string(config_.detection_attempts) + " frames (" + why + ")";
  if (answered) throw vpp_task::NoObjectSeen(message);
  throw TaskFailure(Outcome::kPerceptionFailed, message);
}

vpp_task::ObjectFace PerceptionClient::detectPart(const std::string& what,
                                                  const std::vector<Eigen::Vector3d>& placed,
                                                  const Eigen::Vector3d* near) {
  const ros::Time asked = ros::Time::now();
  std::string why;
  bool answered = false;
  for (int attempt = 0; attempt < config_.detection_attempts; ++attempt) {
    const double t0 = now();
    vpp_msgs::DetectParts s;
    s.request.timeout = std::min(config_.detection_timeout, 0.5 * calls_.timeout());
    s.request.not_before = asked;
    s.request.refine = {part_->name};
    callService(calls_, "perception/detect_parts", s, what);
    phases_.s[kPerception] += now() - t0;
    const auto& d = s.response.detections;
    if (!s.response.success) {
      why = s.response.message;
      answered = answered || d.status == vpp_msgs::PartDetections::NO_OBJECT;
      continue;
    }
    if (d.header.stamp < asked) {
      why = "only frames from before the request";
      continue;
    }
    // Where each object stands: on the support plane found, under its footprint's centre.
    const auto surfaceAt = [&](double x, double y) {
      return (d.plane[3] - d.plane[0] * x - d.plane[1] * y) / d.plane[2];
    };
    // A part not picked: its box, checked against its solids where near.
    const auto bounds = [&](const vpp_world::PartSpec& kind, const Eigen::Isometry3d& pose, double surface) {
      vpp_task::ObjectFace f = vpp_task::partBounds(kind, pose, surface);
      f.exact = vpp_motion::partShape(kind, pose, parts_.pose_allowance);
      return f;
    };
    faces_seen_.clear();
    int chosen = -1;
    double chosen_d = 1e9;
    std::string not_taken =
        "no " + part_->name + " among the " + std::to_string(d.objects.size()) + " objects seen";
    for (const auto& o : d.objects) {
      const double surface = surfaceAt(o.footprint_centre.x, o.footprint_centre.y);
      const vpp_world::PartSpec* kind = o.kind.empty() ? nullptr : parts_.find(o.kind);
      if (!kind) {
        vpp_task::ObjectFace f =
            vpp_task::footprintBox({o.footprint_centre.x, o.footprint_centre.y, surface}, o.footprint_yaw,
                                   o.footprint.x, o.footprint.y, o.footprint.z);
        f.exact = vpp_motion::columnsShape(vpp_motion::makeBox(vpp_task::levelCentreFrame(f), f.size),
                                           o.cell_size, static_cast<int>(o.cells_x),
                                           static_cast<int>(o.cells_y), o.heights, parts_.pose_allowance);
        if (f.exact) {
          f.height_cell = o.cell_size;
          f.height_cells_x = static_cast<int>(o.cells_x);
          f.heights = o.heights;
        }
        faces_seen_.push_back(f);
        continue;
      }
      const Eigen::Isometry3d pose = toEigen(o.world_pose);
      if (o.kind != part_->name || !o.refined) {
        faces_seen_.push_back(bounds(*kind, pose, surface));
        continue;
      }
      const vpp_task::PartGraspBox g = vpp_task::partGraspBox(*kind, pose, surface, part_yaw_);
      if (!g.ok) {
        faces_seen_.push_back(bounds(*kind, pose, surface));
        not_taken = part_->name + " seen, but " + g.why;
        continue;
      }
      faces_seen_.push_back(g.face);
      const Eigen::Vector3d c = g.face.centre();
      if (std::any_of(placed.begin(), placed.end(),
                      [&](const Eigen::Vector3d& p) { return (p - c).norm() < 0.03; })) {
        not_taken = "only " + part_->name + "s already placed";
        continue;
      }
      const double dist = near ? (c - *near).norm() : 0;
      if (chosen < 0 || dist < chosen_d) chosen = static_cast<int>(faces_seen_.size()) - 1, chosen_d = dist;
    }
    if (chosen < 0) {
      why = not_taken;
      answered = true;
      continue;
    }
    servo_object_ = servo_tag_ = -1;
    last_look_.reset();  // no cube faces to servo on
    ROS_INFO("task: %s: %s at %.3f %.3f %.3f (%zu objects in view, tracker %.2f s)", what.c_str(),
             part_->name.c_str(), faces_seen_[chosen].centre().x(), faces_seen_[chosen].centre().y(),
             faces_seen_[chosen].centre().z(), d.objects.size(), d.refine_time);
    return faces_seen_[chosen];
  }
  const std::string message = what + ": no " + part_->name + " seen in " +
                              std::to_string(config_.detection_attempts) + " frames (" + why + ")";
  if (answered) throw vpp_task::NoObjectSeen(message);
  throw TaskFailure(Outcome::kPerceptionFailed, message);
}

std::vector<vpp_task::ObjectFace> PerceptionClient::facesSeen() const { return faces_seen_; }

vpp_msgs::CubeDetections::ConstPtr PerceptionClient::currentLook() const {
  return last_look_ && last_look_arm_goals_ == arm_.goalsSent() ? last_look_ : nullptr;
}

void PerceptionClient::rememberFaces(const vpp_msgs::CubeDetections& d, const Eigen::Isometry3d& camera) {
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

Eigen::Isometry3d PerceptionClient::cameraInWorld(const std_msgs::Header& h) {
  const ros::WallTime give_up = ros::WallTime::now() + kTfWait;
  while (ros::ok() && ros::WallTime::now() < give_up && !tf_.canTransform("world", h.frame_id, h.stamp))
    ros::WallDuration(0.01).sleep();
  try {
    return tf2::transformToEigen(tf_.lookupTransform("world", h.frame_id, h.stamp));
  } catch (const tf2::TransformException& e) {
    throw TaskFailure(Outcome::kNotReady,
                      std::string("no transform world <- ") + h.frame_id + ": " + e.what());
  }
}

int PerceptionClient::tagObject(int id) const {
  int object = -1;
  return tags_.findTag(id, &object, nullptr) ? object : -1;
}

std::vector<vpp_task::FaceSighting> PerceptionClient::sightings(const vpp_msgs::CubeDetections& d,
                                                                int only) const {
  std::vector<vpp_task::FaceSighting> out;
  for (const auto& f : d.faces) {
    vpp_task::FaceSighting s;
    const bool counts = only == kAnyObject || (only == kMarkedOnly && f.tag_id < 0) ||
                        (only >= 0 && f.tag_id >= 0 && tagObject(f.tag_id) == only);
    s.ok = f.status == vpp_msgs::CubeFace::OK && counts;
    tf2::fromMsg(f.cube_pose.position, s.cube_centre);
    s.face_z = toEigen(f.face_pose).linear().col(2);
    out.push_back(s);
  }
  return out;
}

void PerceptionClient::onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& m) {
  if (m->K[0] <= 0 || m->K[4] <= 0 || m->width == 0 || m->height == 0) {
    ROS_WARN_THROTTLE(10, "task: camera_info without a focal length or size; ignored");
    return;
  }
  std::lock_guard<std::mutex> l(mutex_);
  intrinsics_.fx = m->K[0], intrinsics_.fy = m->K[4], intrinsics_.cx = m->K[2], intrinsics_.cy = m->K[5];
  intrinsics_.width = static_cast<int>(m->width), intrinsics_.height = static_cast<int>(m->height);
}

vpp_world::PinholeIntrinsics PerceptionClient::intrinsics() {
  std::lock_guard<std::mutex> l(mutex_);
  if (intrinsics_.fx <= 0) throw TaskFailure(Outcome::kNotReady, "no camera_info has arrived");
  return intrinsics_;
}

}  // namespace vpp_task_node
