#include "camera_info_file.h"

#include <camera_calibration_parsers/parse.h>
#include <sensor_msgs/CameraInfo.h>

#include <algorithm>

namespace vpp_sim {

bool readCalibratedLens(const std::string& url, const vpp_world::PinholeIntrinsics& render,
                        CalibratedLens* out, std::string* why) {
  CalibratedLens c;
  c.path = url.rfind("file://", 0) == 0 ? url.substr(7) : url;
  sensor_msgs::CameraInfo info;
  if (!camera_calibration_parsers::readCalibration(c.path, c.camera_name, info)) {
    *why = "cannot read a calibration from " + c.path;
    return false;
  }
  c.distorted = std::any_of(info.D.begin(), info.D.end(), [](double d) { return d != 0; });
  std::string wrong;
  if (static_cast<int>(info.width) != render.width || static_cast<int>(info.height) != render.height)
    wrong = "its size " + std::to_string(info.width) + "x" + std::to_string(info.height) +
            " is not the render's " + std::to_string(render.width) + "x" + std::to_string(render.height);
  else if (!(info.K[0] > 0 && info.K[4] > 0))
    wrong = "its focal lengths are not above 0";
  else if (c.distorted && (info.distortion_model != "plumb_bob" || info.D.size() > 5))
    wrong = "its distortion model is " + info.distortion_model + " with " + std::to_string(info.D.size()) +
            " coefficients (plumb_bob, at most 5, is supported)";
  if (!wrong.empty()) {
    *why = c.path + ": " + wrong;
    return false;
  }
  c.intrinsics = render;
  c.intrinsics.fx = info.K[0], c.intrinsics.fy = info.K[4], c.intrinsics.cx = info.K[2],
  c.intrinsics.cy = info.K[5];
  std::copy(info.D.begin(), info.D.end(), c.distortion.begin());
  *out = c;
  return true;
}

sensor_msgs::CameraInfoPtr cameraInfoMessage(const vpp_world::PinholeIntrinsics& k,
                                             const std::array<double, 5>& distortion,
                                             const ros::Time& stamp) {
  sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
  info->header.stamp = stamp;
  info->header.frame_id = "camera_optical";
  info->width = k.width;
  info->height = k.height;
  info->distortion_model = "plumb_bob";
  info->D.assign(distortion.begin(), distortion.end());
  info->K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info->P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace vpp_sim
