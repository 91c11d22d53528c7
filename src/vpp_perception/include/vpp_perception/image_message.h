// sensor_msgs Image and CameraInfo to the perception core's types, for the nodes.
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>
#include <string>

#include "vpp_perception/types.h"

namespace vpp_perception {

// rgb8 or bgr8 of the size CameraInfo states, with a usable K; anything else refused.
inline bool rgbFromMessage(const sensor_msgs::Image& img, const sensor_msgs::CameraInfo& info, cv::Mat* rgb,
                           std::string* why) {
  if (img.width == 0 || img.height == 0 || img.data.empty()) {
    *why = "empty image";
    return false;
  }
  if (img.encoding != sensor_msgs::image_encodings::RGB8 &&
      img.encoding != sensor_msgs::image_encodings::BGR8) {
    *why = "encoding " + img.encoding + " is not supported (rgb8 or bgr8)";
    return false;
  }
  if (img.width != info.width || img.height != info.height) {
    *why = "image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
           " but camera_info says " + std::to_string(info.width) + "x" + std::to_string(info.height);
    return false;
  }
  if (img.step < 3 * img.width || img.data.size() < static_cast<size_t>(img.step) * img.height) {
    *why = "image data is shorter than step x height";
    return false;
  }
  if (!(info.K[0] > 0) || !(info.K[4] > 0)) {
    *why = "camera_info has no focal length";
    return false;
  }
  if (!info.D.empty() && info.distortion_model != "plumb_bob") {
    *why = "distortion model " + info.distortion_model + " is not supported (plumb_bob)";
    return false;
  }
  if (info.D.size() > 5) {
    *why = "camera_info D has more than 5 coefficients";
    return false;
  }
  const cv::Mat view(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()), img.step);
  if (img.encoding == sensor_msgs::image_encodings::BGR8) {
    cv::cvtColor(view, *rgb, cv::COLOR_BGR2RGB);
  } else {
    *rgb = view;  // no copy: the message outlives this callback
  }
  return true;
}

// K, size and plumb_bob D of a CameraInfo that rgbFromMessage accepted.
inline Intrinsics intrinsicsFromMessage(const sensor_msgs::CameraInfo& info) {
  Intrinsics k;
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  k.width = static_cast<int>(info.width);
  k.height = static_cast<int>(info.height);
  for (size_t i = 0; i < info.D.size() && i < 5; ++i) k.distortion[i] = info.D[i];
  return k;
}

}  // namespace vpp_perception
