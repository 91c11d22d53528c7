// Offscreen rendering of a MuJoCo model's cameras without a display: a headless GL
// context (EGL or OSMesa, see gl_context.h) owned by the renderer, MuJoCo's offscreen
// framebuffer inside it. One renderer per thread; it makes its context current before
// each frame.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vpp_sim/gl_context.h"

namespace vpp_sim {

// An 8-bit RGB image, rows from the top, 3 bytes per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> data;
  const uint8_t* pixel(int u, int v) const { return &data[3 * (static_cast<size_t>(v) * width + u)]; }
};

// A depth image registered to an RgbImage of the same camera: each pixel's distance along
// the optical axis (z of the REP-103 optical frame, m), rows from the top; 0 where there is
// no reading (nothing within the clipping planes, or a hole a sensor model made).
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> metres;
  float at(int u, int v) const { return metres[static_cast<size_t>(v) * width + u]; }
};

class OffscreenRenderer {
 public:
  // The model's <visual><global offwidth/offheight> bound the largest frame. Throws
  // std::runtime_error if no GL context can be made with `backend`.
  explicit OffscreenRenderer(const mjModel* model, GlBackend backend = GlBackend::kAuto);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders MuJoCo camera `camera_id` at width x height (at most offwidth x offheight)
  // from the state in `data` (positions must be current: mj_kinematics or mj_forward).
  // With `depth`, also the frame's depth, exact to the depth buffer's resolution.
  void render(const mjModel* model, mjData* data, int camera_id, int width, int height, RgbImage* out,
              DepthImage* depth = nullptr);

  // Which context it got, e.g. "egl (surfaceless) (llvmpipe ...)".
  std::string backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vpp_sim
