// A stereo depth camera's errors put into an ideal registered depth image (config/camera.yaml's
// depth: vpp_world::DepthSensorSpec): Gaussian range noise of a disparity error (growing with
// the square of the range), no depth out of range, none where the right imager cannot see
// (the stereo shadow beside a nearer object's left edge), none on grazing surfaces (object
// outlines included: their normal, taken across the jump, grazes) and, with a probability,
// none on dark pixels. The noise is drawn per pixel (a real matcher's is correlated over its
// window): a floor on what averaging over a region can do, said where it is used.
#pragma once

#include <cstdint>
#include <random>

#include "vpp_sim/offscreen_renderer.h"
#include "vpp_world/camera_model.h"

namespace vpp_sim {

class DepthSensor {
 public:
  // `k`: the registered colour camera's intrinsics (the stereo shadow's width is in its pixels).
  DepthSensor(const vpp_world::DepthSensorSpec& spec, const vpp_world::PinholeIntrinsics& k, uint32_t seed);

  // Pixels without a reading, by cause, in the last apply().
  struct Holes {
    int64_t range = 0, shadow = 0, grazing = 0, dark = 0;
  };

  // `ideal` and `colour` of one frame, the same size as `k`; `out` may not be `ideal`.
  void apply(const DepthImage& ideal, const RgbImage& colour, DepthImage* out);
  const Holes& lastHoles() const { return holes_; }
  const vpp_world::DepthSensorSpec& spec() const { return spec_; }
  const vpp_world::PinholeIntrinsics& intrinsics() const { return k_; }

 private:
  vpp_world::DepthSensorSpec spec_;
  vpp_world::PinholeIntrinsics k_;
  double cos_grazing_;
  std::mt19937 rng_;
  Holes holes_;
};

}  // namespace vpp_sim
