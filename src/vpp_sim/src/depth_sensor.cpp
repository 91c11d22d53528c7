#include "vpp_sim/depth_sensor.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vpp_sim {

namespace {

// A pixel shadowed by less than this (px) is taken as seen: a plane's own slope.
constexpr double kShadowSlack = 0.25;

}  // namespace

DepthSensor::DepthSensor(const vpp_world::DepthSensorSpec& spec, const vpp_world::PinholeIntrinsics& k,
                         uint32_t seed)
    : spec_(spec), k_(k), cos_grazing_(std::cos(spec.grazing_deg * M_PI / 180.0)), rng_(seed) {}

void DepthSensor::apply(const DepthImage& ideal, const RgbImage& colour, DepthImage* out) {
  const int w = ideal.width, h = ideal.height;
  if (w != k_.width || h != k_.height || colour.width != w || colour.height != h)
    throw std::invalid_argument("DepthSensor: a " + std::to_string(w) + "x" + std::to_string(h) +
                                " depth image and a " + std::to_string(colour.width) + "x" +
                                std::to_string(colour.height) + " colour one for a " +
                                std::to_string(k_.width) + "x" + std::to_string(k_.height) + " camera");
  holes_ = Holes();
  out->width = w;
  out->height = h;
  out->metres.assign(ideal.metres.size(), 0.0f);
  auto point = [&](int u, int v) {
    const double z = ideal.at(u, v);
    return Eigen::Vector3d(z * (u - k_.cx) / k_.fx, z * (v - k_.cy) / k_.fy, z);
  };
  const double disparity_scale = k_.fx * spec_.baseline;  // px m
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int v = 0; v < h; ++v) {
    // Right to left: the least right-image column of the pixels to the right so far.
    double right_min = std::numeric_limits<double>::infinity();
    for (int u = w - 1; u >= 0; --u) {
      const double z = ideal.at(u, v);
      if (!(z > 0)) continue;
      const double right_u = u - disparity_scale / z;
      const bool shadowed = right_min < right_u - kShadowSlack;
      right_min = std::min(right_min, right_u);
      if (z < spec_.min_range || z > spec_.max_range) {
        ++holes_.range;
        continue;
      }
      if (shadowed) {
        ++holes_.shadow;
        continue;
      }
      if (u > 0 && v > 0 && u + 1 < w && v + 1 < h && ideal.at(u - 1, v) > 0 && ideal.at(u + 1, v) > 0 &&
          ideal.at(u, v - 1) > 0 && ideal.at(u, v + 1) > 0) {
        const Eigen::Vector3d p = point(u, v);
        const Eigen::Vector3d n =
            (point(u + 1, v) - point(u - 1, v)).cross(point(u, v + 1) - point(u, v - 1));
        if (std::abs(n.dot(p)) <= cos_grazing_ * n.norm() * p.norm()) {
          ++holes_.grazing;
          continue;
        }
      }
      const uint8_t* c = colour.pixel(u, v);
      const double luminance = (0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255.0;
      if (luminance < spec_.dark_luminance && unit(rng_) < spec_.dark_hole_fraction) {
        ++holes_.dark;
        continue;
      }
      out->metres[static_cast<size_t>(v) * w + u] = static_cast<float>(z + spec_.sigma(z) * gauss(rng_));
    }
  }
}

}  // namespace vpp_sim
