// Perception's `perception/detect` service and the camera's CameraInfo: a face of an
// object in world from a fresh frame, the frame's other objects, and which object the
// servo is to follow (a tagged one by its tag). The camera's pose at the frame's stamp
// comes from tf.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_ros/buffer.h>
#include <vpp_msgs/CubeDetections.h>

#include <mutex>
#include <string>
#include <vector>

#include "vpp_ros/bounded_calls.h"
#include "vpp_task/face_tracking.h"
#include "vpp_task/grasp.h"
#include "vpp_task/node/arm_client.h"
#include "vpp_task/node/phases.h"
#include "vpp_world/camera_model.h"
#include "vpp_world/part_model.h"
#include "vpp_world/tag_model.h"
#include "vpp_world/task_config.h"

namespace vpp_task_node {

class PerceptionClient {
 public:
  static constexpr int kAnyObject = -1, kMarkedOnly = -2;

  PerceptionClient(ros::NodeHandle& nh, const vpp_world::TaskConfig& config, const vpp_world::TagSpec& tags,
                   const vpp_world::PartCatalogue& parts, double dark_frame_wait,
                   vpp_ros::BoundedCalls& calls, PhaseTimes& phases, const ArmClient& arm,
                   tf2_ros::Buffer& tf);

  // The goal's tagged object (use_tag), or kAnyObject: the only one detect sees.
  void setTarget(int tagged_object) { target_ = tagged_object; }
  // The goal's part (PickPlace's `object`), or null: detect then asks perception/detect_parts
  // and returns that part's grasp as a box (vpp_task::partGraspBox); every object seen in
  // depth, parts and unknown ones, is in facesSeen as its box.
  // `yaw`: the goal's, which a part with every yaw (a standing cylinder) is seen at.
  void setPart(const vpp_world::PartSpec* part, double yaw = 0) { part_ = part, part_yaw_ = yaw; }
  const vpp_world::PartSpec* part() const { return part_; }
  // The chosen face in world from a fresh frame (rendered after the call: an image
  // already on its way may predate the last change); up to detection_attempts frames
  // before giving up (dark frames waited out up to dark_frame_wait). Objects within 3 cm
  // of a point of `placed` are passed over (perception's choice is the largest face, which
  // may be a cube already put down in view); with `near`, the face seen from the front
  // nearest that point (world) is taken instead. Throws NoObjectSeen when perception
  // answered and saw none, TaskFailure when it did not answer or its frames stayed dark.
  vpp_task::ObjectFace detect(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                              const Eigen::Vector3d* near);
  // Every object of the last detect's frame, one face each (world), the largest first.
  std::vector<vpp_task::ObjectFace> facesSeen() const;
  // The object of the face detect returned last (-1: a marked cube) and the tag on that face.
  int servoObject() const { return servo_object_; }
  int servoTag() const { return servo_tag_; }
  // The frame of the last detect when the arm has not moved since, else null.
  vpp_msgs::CubeDetections::ConstPtr currentLook() const;

  // The faces of a frame as sightings; with `only` >= 0 only that tagged object's count
  // (the others are not ok), with kMarkedOnly only the marked cubes'.
  std::vector<vpp_task::FaceSighting> sightings(const vpp_msgs::CubeDetections& d, int only) const;
  // The tagged object carrying tag `id`; -1 for none.
  int tagObject(int id) const;
  // The camera's intrinsics, from whatever CameraInfo the camera driver publishes; throws
  // TaskFailure (kNotReady) before the first.
  vpp_world::PinholeIntrinsics intrinsics();

 private:
  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& m);
  vpp_task::ObjectFace detectPart(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                                  const Eigen::Vector3d* near);
  void rememberFaces(const vpp_msgs::CubeDetections& d, const Eigen::Isometry3d& camera);
  Eigen::Isometry3d cameraInWorld(const std_msgs::Header& h);

  const vpp_world::TaskConfig& config_;
  const vpp_world::TagSpec& tags_;
  const vpp_world::PartCatalogue& parts_;
  const double dark_frame_wait_;
  vpp_ros::BoundedCalls& calls_;
  PhaseTimes& phases_;
  const ArmClient& arm_;
  tf2_ros::Buffer& tf_;
  ros::Subscriber camera_info_sub_;
  std::mutex mutex_;  // intrinsics_
  vpp_world::PinholeIntrinsics intrinsics_;
  int target_ = kAnyObject;
  const vpp_world::PartSpec* part_ = nullptr;
  double part_yaw_ = 0;
  int servo_object_ = -1, servo_tag_ = -1;
  std::vector<vpp_task::ObjectFace> faces_seen_;
  vpp_msgs::CubeDetections::ConstPtr last_look_;  // the last detect's frame that gave a face
  uint64_t last_look_arm_goals_ = 0;
};

// A face message in world, with the object's extents.
vpp_task::ObjectFace objectFace(const vpp_msgs::CubeFace& f, const Eigen::Isometry3d& camera);
Eigen::Isometry3d toEigen(const geometry_msgs::Pose& p);

}  // namespace vpp_task_node
