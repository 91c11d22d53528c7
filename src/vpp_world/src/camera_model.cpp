#include "vpp_world/camera_model.h"

#include <cmath>

#include "vpp_world/yaml_reader.h"

namespace vpp_world {

CameraSpec loadCameraSpec(const std::string& yaml_path) {
  const YamlReader y(yaml_path);
  CameraSpec c;
  c.fovy_deg = y.positive("fovy_deg");
  if (c.fovy_deg >= 170) y.fail("fovy_deg", "must be below 170 degrees");
  c.width = y.integer("width", 16, 8192);
  c.height = y.integer("height", 16, 8192);
  c.rate_hz = y.positive("rate_hz");
  return c;
}

PinholeIntrinsics intrinsicsFromFovy(double fovy_deg, int width, int height) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Eigen::Vector2d project(const PinholeIntrinsics& k, const Eigen::Vector3d& p) {
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

}  // namespace vpp_world
