#include "depth_stream.h"

#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "camera_info_file.h"

namespace vpp_sim_node {

DepthStream::DepthStream(image_transport::ImageTransport& it, ros::NodeHandle& nh,
                         const std::string& camera_ns, const std::string& encoding,
                         const vpp_sim::DepthSensor& sensor,
                         const std::function<void(const std::string&, bool)>& on_subscriber)
    : encoding_(encoding), sensor_(sensor) {
  image_pub_ = it.advertise(
      camera_ns + "/depth/image_rect_raw", 2,
      [on_subscriber](const image_transport::SingleSubscriberPublisher& p) {
        on_subscriber(p.getSubscriberName(), true);
      },
      [on_subscriber](const image_transport::SingleSubscriberPublisher& p) {
        on_subscriber(p.getSubscriberName(), false);
      });
  topic_ = image_pub_.getTopic();
  info_pub_ = nh.advertise<sensor_msgs::CameraInfo>(camera_ns + "/depth/camera_info", 2);
}

void DepthStream::add(const vpp_sim::DepthImage& ideal, const vpp_sim::RgbImage& colour, bool covered,
                      const ros::Time& stamp) {
  sensor_.apply(ideal, colour, &reading_);
  if (covered) std::fill(reading_.metres.begin(), reading_.metres.end(), 0.0f);
  sensor_msgs::ImagePtr img(new sensor_msgs::Image);
  img->header.stamp = stamp;
  img->header.frame_id = "camera_optical";
  img->width = reading_.width;
  img->height = reading_.height;
  img->encoding = encoding_;
  const size_t n = reading_.metres.size();
  if (encoding_ == sensor_msgs::image_encodings::TYPE_16UC1) {
    img->step = 2 * reading_.width;
    img->data.resize(2 * n);
    for (size_t i = 0; i < n; ++i) {
      const double mm = std::round(1000.0 * reading_.metres[i]);
      const uint16_t value = mm > 0 && mm < 65535 ? static_cast<uint16_t>(mm) : 0;
      std::memcpy(&img->data[2 * i], &value, 2);
    }
  } else {
    img->step = 4 * reading_.width;
    img->data.resize(4 * n);
    for (size_t i = 0; i < n; ++i) {
      const float m = reading_.metres[i] > 0 ? reading_.metres[i] : std::numeric_limits<float>::quiet_NaN();
      std::memcpy(&img->data[4 * i], &m, 4);
    }
  }
  img->is_bigendian = 0;
  pending_.push_back(img);
}

void DepthStream::publishDue(double t, double delay) {
  while (!pending_.empty() && pending_.front()->header.stamp.toSec() + delay <= t + 1e-9) {
    const sensor_msgs::ImagePtr img = pending_.front();
    pending_.pop_front();
    image_pub_.publish(img);
    info_pub_.publish(info(img->header.stamp));
  }
}

sensor_msgs::CameraInfoPtr DepthStream::info(const ros::Time& stamp) const {
  return vpp_sim::cameraInfoMessage(sensor_.intrinsics(), {}, stamp);
}

}  // namespace vpp_sim_node
