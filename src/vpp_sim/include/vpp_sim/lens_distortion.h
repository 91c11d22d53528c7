// A plumb_bob (Brown-Conrady) lens applied to frames rendered through an ideal pinhole, so
// that the simulated camera looks as a real camera with that calibration would: the stream
// then carries the distortion its CameraInfo states, for image_proc or perception to undo.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vpp_sim/offscreen_renderer.h"
#include "vpp_world/camera_model.h"

namespace vpp_sim {

class LensDistortion {
 public:
  // render: the ideal camera the frames come from; lens: the intrinsics of the camera to
  // imitate, of the same size, with distortion d = (k1, k2, p1, p2, k3) as in CameraInfo.D.
  // Throws std::invalid_argument on sizes that differ or a focal length not above 0.
  LensDistortion(const vpp_world::PinholeIntrinsics& render, const vpp_world::PinholeIntrinsics& lens,
                 const std::array<double, 5>& d);

  // The frame the lens sees; pixels that look outside the render come out black.
  void apply(const RgbImage& ideal, RgbImage* out) const;

  // Where pixel (u, v) of the distorted frame samples the render (render pixels).
  std::array<float, 2> source(int u, int v) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> map_u_, map_v_;  // per distorted pixel: its render pixel
  // The same in OpenCV's fixed-point form (CV_16SC2 + CV_16UC1), which remaps twice as fast.
  std::vector<int16_t> fixed_xy_;
  std::vector<uint16_t> fixed_frac_;
};

}  // namespace vpp_sim
