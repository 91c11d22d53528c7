// A headless OpenGL context for MuJoCo's offscreen rendering.
//
// Backends: EGL (a GPU through the default or a device display, or Mesa's surfaceless
// platform on the CPU) and OSMesa (CPU). `kAuto` tries EGL first, then OSMesa.
#pragma once

#include <memory>
#include <string>

namespace vpp_sim {

enum class GlBackend { kAuto, kEgl, kOsmesa };

// "auto", "egl" or "osmesa"; throws std::invalid_argument on anything else.
GlBackend parseGlBackend(const std::string& name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
  // "egl (device)", "egl (surfaceless)", "osmesa", ... and the GL renderer string.
  virtual std::string description() const = 0;
  virtual bool isEgl() const = 0;
};

// Creates and makes current a context able to render `width` x `height`; throws
// std::runtime_error saying what each tried backend answered.
std::unique_ptr<GlContext> makeGlContext(GlBackend backend, int width, int height);

}  // namespace vpp_sim
