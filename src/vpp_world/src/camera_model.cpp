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
  if (y.has("depth")) {
    const YamlReader d = y.child("depth");
    DepthSensorSpec& s = c.depth;
    s.min_range = d.positive("min_range");
    s.max_range = d.positive("max_range");
    if (s.max_range <= s.min_range) d.fail("max_range", "must be beyond min_range");
    s.baseline = d.positive("baseline");
    s.focal_px = d.positive("focal_px");
    s.subpixel_rms = d.number("subpixel_rms");
    if (!(s.subpixel_rms >= 0)) d.fail("subpixel_rms", "must be 0 or more");
    s.grazing_deg = d.positive("grazing_deg");
    if (s.grazing_deg > 90) d.fail("grazing_deg", "must be at most 90");
    s.dark_luminance = d.number("dark_luminance");
    s.dark_hole_fraction = d.number("dark_hole_fraction");
    for (const char* k : {"dark_luminance", "dark_hole_fraction"})
      if (!(d.number(k) >= 0 && d.number(k) <= 1)) d.fail(k, "must be within 0..1");
  }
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
