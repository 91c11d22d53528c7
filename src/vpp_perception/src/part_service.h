// perception_node's `perception/detect_parts`: the registered depth stream, subscribed only
// while a request waits (and 5 s after), paired by stamp with the colour frames the node
// receives, the camera's pose in world from tf at the frame's stamp, and PartDetector over
// them; with the tagged objects' configuration, an object carrying a decoded tag is reported
// unknown (carriesTag). A thin adapter: the detection is the core's.
#pragma once

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/DetectParts.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>

#include "vpp_perception/part_detector.h"
#include "vpp_perception/tags.h"

namespace vpp_perception_node {

class PartService {
 public:
  // `wait(not_before, on)`: the node's frame demand for a request waiting (on) or done;
  // `tags`: the tagged objects (null: none looked for).
  PartService(ros::NodeHandle& nh, image_transport::ImageTransport& it, vpp_world::PartCatalogue parts,
              const std::string& model_dir, const std::string& world_frame, const std::string& camera_frame,
              const vpp_world::TagSpec* tags, std::function<void(const ros::Time&, bool)> wait);
  // Every colour frame the node receives.
  void addColour(const sensor_msgs::ImageConstPtr& img);

 private:
  bool onDetect(vpp_msgs::DetectParts::Request& req, vpp_msgs::DetectParts::Response& res);
  void onDepth(const sensor_msgs::ImageConstPtr& img, const sensor_msgs::CameraInfoConstPtr& info);
  // The depth frame and its colour frame for `not_before`, if both have come.
  bool pairReady(const ros::Time& not_before, sensor_msgs::ImageConstPtr* depth,
                 sensor_msgs::CameraInfoConstPtr* info, sensor_msgs::ImageConstPtr* colour) const;
  void detect(const sensor_msgs::Image& depth, const sensor_msgs::CameraInfo& info,
              const sensor_msgs::Image& colour, const std::vector<std::string>& refine,
              vpp_msgs::PartDetections* out);

  ros::NodeHandle nh_;
  image_transport::ImageTransport& it_;
  image_transport::CameraSubscriber depth_sub_;
  ros::ServiceServer srv_;
  ros::WallTimer linger_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  vpp_perception::PartDetector detector_;
  std::unique_ptr<vpp_world::TagSpec> tags_;  // null: no tag looked for
  vpp_perception::TagDetector tag_detector_;  // its own: the node's runs on the colour frames' thread
  std::string world_frame_, camera_frame_;
  std::function<void(const ros::Time&, bool)> wait_;
  std::mutex mutex_, detect_mutex_;
  std::condition_variable cv_;
  std::deque<sensor_msgs::ImageConstPtr> colour_;
  std::deque<std::pair<sensor_msgs::ImageConstPtr, sensor_msgs::CameraInfoConstPtr>> depth_;
  int waiting_ = 0;
  ros::WallTime last_request_;
};

}  // namespace vpp_perception_node
