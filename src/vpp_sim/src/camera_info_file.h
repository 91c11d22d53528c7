// A calibration file in ROS's CameraInfo format (file:// URL or path), as camera_info_manager
// reads it, checked against the simulator's render: the lens the camera's stream then has.
#pragma once

#include <sensor_msgs/CameraInfo.h>

#include <array>
#include <string>

#include "vpp_world/camera_model.h"

namespace vpp_sim {

struct CalibratedLens {
  vpp_world::PinholeIntrinsics intrinsics;
  std::array<double, 5> distortion{};  // plumb_bob k1 k2 p1 p2 k3
  bool distorted = false;
  std::string path, camera_name;
};

// False, saying why (in words that name the file), when the file cannot be read, its size
// is not `render`'s, its focal lengths are not above 0, or its distortion model is other than
// plumb_bob with at most 5 coefficients.
bool readCalibratedLens(const std::string& url, const vpp_world::PinholeIntrinsics& render,
                        CalibratedLens* out, std::string* why);

// A rectified camera's CameraInfo (R identity, P = [K | 0]) in frame camera_optical.
sensor_msgs::CameraInfoPtr cameraInfoMessage(const vpp_world::PinholeIntrinsics& k,
                                             const std::array<double, 5>& distortion, const ros::Time& stamp);

}  // namespace vpp_sim
