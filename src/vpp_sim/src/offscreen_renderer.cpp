#include "vpp_sim/offscreen_renderer.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace vpp_sim {

struct OffscreenRenderer::Impl {
  std::unique_ptr<GlContext> gl;
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvPerturb perturb;
  std::vector<uint8_t> flipped;
  std::vector<float> flipped_depth;
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model, GlBackend backend) : impl_(new Impl) {
  Impl& s = *impl_;
  s.gl = makeGlContext(backend, model->vis.global.offwidth, model->vis.global.offheight);
  mjv_defaultScene(&s.scene);
  mjv_makeScene(model, &s.scene, 4000);
  mjr_defaultContext(&s.context);
  mjr_makeContext(model, &s.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &s.context);
  if (s.context.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&s.context);
    mjv_freeScene(&s.scene);
    throw std::runtime_error("MuJoCo's offscreen framebuffer is not available in " + s.gl->description());
  }
  mjv_defaultOption(&s.option);
  mjv_defaultPerturb(&s.perturb);
}

OffscreenRenderer::~OffscreenRenderer() {
  Impl& s = *impl_;
  s.gl->makeCurrent();
  mjr_freeContext(&s.context);
  mjv_freeScene(&s.scene);
}

std::string OffscreenRenderer::backend() const { return impl_->gl->description(); }

void OffscreenRenderer::render(const mjModel* model, mjData* data, int camera_id, int width, int height,
                               RgbImage* out, DepthImage* depth) {
  Impl& s = *impl_;
  if (camera_id < 0 || camera_id >= model->ncam) {
    throw std::invalid_argument("render: camera id " + std::to_string(camera_id) + " is not in the model");
  }
  if (width <= 0 || height <= 0 || width > s.context.offWidth || height > s.context.offHeight) {
    throw std::invalid_argument("render: " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds the offscreen buffer " + std::to_string(s.context.offWidth) + "x" +
                                std::to_string(s.context.offHeight));
  }
  s.gl->makeCurrent();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = camera_id;
  mjv_updateScene(model, data, &s.option, &s.perturb, &cam, mjCAT_ALL, &s.scene);
  const mjrRect viewport = {0, 0, width, height};
  mjr_render(viewport, &s.scene, &s.context);
  s.flipped.resize(static_cast<size_t>(3) * width * height);
  if (depth) s.flipped_depth.resize(static_cast<size_t>(width) * height);
  mjr_readPixels(s.flipped.data(), depth ? s.flipped_depth.data() : nullptr, viewport, &s.context);
  // OpenGL rows run bottom-up; images run top-down.
  out->width = width;
  out->height = height;
  out->data.resize(s.flipped.size());
  const size_t row = static_cast<size_t>(3) * width;
  for (int v = 0; v < height; ++v) {
    std::memcpy(&out->data[v * row], &s.flipped[(height - 1 - v) * row], row);
  }
  if (!depth) return;
  // The depth buffer's value b in [0, 1] is the perspective projection's; the planes are
  // relative to the model's extent (MuJoCo's <visual><map znear zfar>).
  const double near = model->vis.map.znear * model->stat.extent;
  const double far = model->vis.map.zfar * model->stat.extent;
  depth->width = width;
  depth->height = height;
  depth->metres.resize(s.flipped_depth.size());
  for (int v = 0; v < height; ++v) {
    const float* src = &s.flipped_depth[static_cast<size_t>(height - 1 - v) * width];
    float* dst = &depth->metres[static_cast<size_t>(v) * width];
    for (int u = 0; u < width; ++u) {
      const double b = src[u];
      dst[u] = b >= 1.0 ? 0.0f : static_cast<float>(near / (1.0 - b * (1.0 - near / far)));
    }
  }
}

}  // namespace vpp_sim
