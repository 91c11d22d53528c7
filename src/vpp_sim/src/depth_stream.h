// sim_node's depth stream, as a ROS RGB-D driver publishes it beside its colour stream:
// <camera>/depth/image_rect_raw (16UC1 in mm, 0 for no reading, or 32FC1 in m, NaN for none)
// and <camera>/depth/camera_info, frame camera_optical, each frame stamped as the colour frame
// it was rendered with. Registered to the colour camera's ideal pinhole (the model's: a
// calibration file's distortion goes into the colour frames only, so its camera_info has
// D = 0). Rendered only while someone subscribes.
#pragma once

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <deque>
#include <functional>
#include <string>

#include "vpp_sim/depth_sensor.h"

namespace vpp_sim_node {

class DepthStream {
 public:
  // `on_subscriber(node, connected)`: as the colour stream's, for the frame schedule.
  DepthStream(image_transport::ImageTransport& it, ros::NodeHandle& nh, const std::string& camera_ns,
              const std::string& encoding, const vpp_sim::DepthSensor& sensor,
              const std::function<void(const std::string&, bool)>& on_subscriber);
  bool wanted() const { return image_pub_.getNumSubscribers() > 0; }
  // The sensor's reading of one frame's ideal depth (`covered`: a covered lens reads nothing),
  // queued to go out with its colour frame.
  void add(const vpp_sim::DepthImage& ideal, const vpp_sim::RgbImage& colour, bool covered,
           const ros::Time& stamp);
  // Publishes the frames stamped `delay` or more before `t` (s, simulated).
  void publishDue(double t, double delay);
  const std::string& topic() const { return topic_; }

 private:
  sensor_msgs::CameraInfoPtr info(const ros::Time& stamp) const;

  image_transport::Publisher image_pub_;
  ros::Publisher info_pub_;
  std::string encoding_, topic_;
  vpp_sim::DepthSensor sensor_;
  vpp_sim::DepthImage reading_;
  std::deque<sensor_msgs::ImagePtr> pending_;
};

}  // namespace vpp_sim_node
