// sensor_msgs Image and CameraInfo to the perception core's types, for the nodes.
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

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

// Metres from a registered depth image: 16UC1 (mm, 0: no reading) or 32FC1 (m, NaN: none), of
// CameraInfo's size, with a focal length; no reading becomes NaN. Anything else refused.
inline bool depthFromMessage(const sensor_msgs::Image& img, const sensor_msgs::CameraInfo& info,
                             std::vector<float>* metres, std::string* why) {
  const bool mm = img.encoding == sensor_msgs::image_encodings::TYPE_16UC1 ||
                  img.encoding == sensor_msgs::image_encodings::MONO16;
  if (!mm && img.encoding != sensor_msgs::image_encodings::TYPE_32FC1) {
    *why = "depth encoding " + img.encoding + " is not supported (16UC1 in mm or 32FC1 in m)";
    return false;
  }
  if (img.width == 0 || img.height == 0 || img.width != info.width || img.height != info.height) {
    *why = "depth image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
           " but its camera_info says " + std::to_string(info.width) + "x" + std::to_string(info.height);
    return false;
  }
  const size_t bytes = mm ? 2 : 4;
  if (img.step < bytes * img.width || img.data.size() < static_cast<size_t>(img.step) * img.height) {
    *why = "depth data is shorter than step x height";
    return false;
  }
  if (!(info.K[0] > 0) || !(info.K[4] > 0)) {
    *why = "depth camera_info has no focal length";
    return false;
  }
  if (img.is_bigendian) {
    *why = "big-endian depth is not supported";
    return false;
  }
  metres->assign(static_cast<size_t>(img.width) * img.height, std::numeric_limits<float>::quiet_NaN());
  for (uint32_t v = 0; v < img.height; ++v) {
    const uint8_t* row = img.data.data() + static_cast<size_t>(v) * img.step;
    for (uint32_t u = 0; u < img.width; ++u) {
      float m;
      if (mm) {
        uint16_t d;
        std::memcpy(&d, row + 2 * u, 2);
        m = d == 0 ? std::numeric_limits<float>::quiet_NaN() : 0.001f * d;
      } else {
        std::memcpy(&m, row + 4 * u, 4);
      }
      (*metres)[static_cast<size_t>(v) * img.width + u] = m;
    }
  }
  return true;
}

}  // namespace vpp_perception
