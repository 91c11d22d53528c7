#include "vpp_sim/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace vpp_sim {
namespace {

// MuJoCo's GL loader takes its function pointers from whichever of eglGetProcAddress and
// OSMesaGetProcAddress it finds in the process, so only the chosen library may be loaded:
// each is opened at run time, globally, and never both in one process.
std::mutex g_library_mutex;
std::string g_loaded_library;

void* openGlLibrary(const char* soname) {
  std::lock_guard<std::mutex> lock(g_library_mutex);
  if (!g_loaded_library.empty() && g_loaded_library != soname) {
    throw std::runtime_error(std::string("cannot load ") + soname + ": this process already uses " +
                             g_loaded_library + " (one GL backend per process)");
  }
  void* h = dlopen(soname, RTLD_NOW | RTLD_GLOBAL);
  if (!h) throw std::runtime_error(std::string("cannot load ") + soname + ": " + dlerror());
  g_loaded_library = soname;
  return h;
}

template <typename Fn>
Fn symbol(void* lib, const char* name) {
  void* p = dlsym(lib, name);
  if (!p) throw std::runtime_error(std::string("missing GL symbol ") + name);
  return reinterpret_cast<Fn>(p);
}

// glGetString through the backend's own loader: with both libraries in the process a
// plain call could reach the other one's implementation.
using GetStringFn = const GLubyte* (*)(GLenum);
std::string glRendererName(GetStringFn get_string) {
  const auto* s = get_string ? reinterpret_cast<const char*>(get_string(GL_RENDERER)) : nullptr;
  return s ? s : "unknown GL renderer";
}

class OsmesaContext : public GlContext {
 public:
  OsmesaContext(int width, int height) : width_(width), height_(height) {
    void* lib = openGlLibrary("libOSMesa.so.8");
    create_ = symbol<decltype(&OSMesaCreateContextExt)>(lib, "OSMesaCreateContextExt");
    make_current_ = symbol<decltype(&OSMesaMakeCurrent)>(lib, "OSMesaMakeCurrent");
    destroy_ = symbol<decltype(&OSMesaDestroyContext)>(lib, "OSMesaDestroyContext");
    auto get_proc = symbol<decltype(&OSMesaGetProcAddress)>(lib, "OSMesaGetProcAddress");
    ctx_ = create_(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa could not create a context");
    // OSMesa's own framebuffer; MuJoCo draws into its offscreen FBO inside the context.
    buffer_.resize(static_cast<size_t>(4) * width * height);
    makeCurrent();
    renderer_ = glRendererName(reinterpret_cast<GetStringFn>(get_proc("glGetString")));
  }
  ~OsmesaContext() override { destroy_(ctx_); }
  void makeCurrent() override {
    if (!make_current_(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
  std::string description() const override { return "osmesa (" + renderer_ + ")"; }
  bool isEgl() const override { return false; }

 private:
  decltype(&OSMesaCreateContextExt) create_;
  decltype(&OSMesaMakeCurrent) make_current_;
  decltype(&OSMesaDestroyContext) destroy_;
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<uint8_t> buffer_;
  std::string renderer_;
};

class EglContext : public GlContext {
 public:
  // Tries the default display (a GPU driver), then each EGL device, then Mesa's
  // surfaceless platform; `why` collects what failed.
  explicit EglContext(std::string* why) {
    void* lib = openGlLibrary("libEGL.so.1");
    get_proc_ = symbol<decltype(&eglGetProcAddress)>(lib, "eglGetProcAddress");
    get_display_ = symbol<decltype(&eglGetDisplay)>(lib, "eglGetDisplay");
    initialize_ = symbol<decltype(&eglInitialize)>(lib, "eglInitialize");
    terminate_ = symbol<decltype(&eglTerminate)>(lib, "eglTerminate");
    choose_config_ = symbol<decltype(&eglChooseConfig)>(lib, "eglChooseConfig");
    bind_api_ = symbol<decltype(&eglBindAPI)>(lib, "eglBindAPI");
    create_context_ = symbol<decltype(&eglCreateContext)>(lib, "eglCreateContext");
    destroy_context_ = symbol<decltype(&eglDestroyContext)>(lib, "eglDestroyContext");
    make_current_ = symbol<decltype(&eglMakeCurrent)>(lib, "eglMakeCurrent");
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc_("eglGetPlatformDisplayEXT"));
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(get_proc_("eglQueryDevicesEXT"));
    if (tryDisplay(get_display_(EGL_DEFAULT_DISPLAY), "egl (default display)", why)) return;
    if (get_platform_display && query_devices) {
      EGLDeviceEXT devices[8];
      EGLint n = 0;
      if (query_devices(8, devices, &n)) {
        for (EGLint i = 0; i < n; ++i) {
          EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (tryDisplay(d, "egl (device " + std::to_string(i) + ")", why)) return;
        }
      }
    }
    if (get_platform_display &&
        tryDisplay(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                   "egl (surfaceless)", why)) {
      return;
    }
    throw std::runtime_error("EGL: " + *why);
  }
  ~EglContext() override {
    make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    destroy_context_(display_, ctx_);
    terminate_(display_);
  }
  void makeCurrent() override {
    if (!make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) {
      throw std::runtime_error("eglMakeCurrent failed");
    }
  }
  std::string description() const override { return name_ + " (" + renderer_ + ")"; }
  bool isEgl() const override { return true; }

 private:
  bool tryDisplay(EGLDisplay d, const std::string& name, std::string* why) {
    auto fail = [&](const char* what) {
      *why += name + ": " + what + "; ";
      return false;
    };
    if (d == EGL_NO_DISPLAY) return fail("no display");
    EGLint major = 0, minor = 0;
    if (!initialize_(d, &major, &minor)) return fail("eglInitialize failed");
    const EGLint attrs[] = {EGL_RED_SIZE,
                            8,
                            EGL_GREEN_SIZE,
                            8,
                            EGL_BLUE_SIZE,
                            8,
                            EGL_ALPHA_SIZE,
                            8,
                            EGL_DEPTH_SIZE,
                            24,
                            EGL_STENCIL_SIZE,
                            8,
                            EGL_SURFACE_TYPE,
                            EGL_PBUFFER_BIT,
                            EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_BIT,
                            EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!choose_config_(d, attrs, &config, 1, &n) || n < 1) {
      terminate_(d);
      return fail("no RGBA/depth OpenGL config");
    }
    if (!bind_api_(EGL_OPENGL_API)) {
      terminate_(d);
      return fail("no desktop OpenGL API");
    }
    EGLContext c = create_context_(d, config, EGL_NO_CONTEXT, nullptr);
    if (c == EGL_NO_CONTEXT) {
      terminate_(d);
      return fail("eglCreateContext failed");
    }
    if (!make_current_(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
      destroy_context_(d, c);
      terminate_(d);
      return fail("cannot make a surfaceless context current");
    }
    display_ = d;
    ctx_ = c;
    name_ = name;
    renderer_ = glRendererName(reinterpret_cast<GetStringFn>(get_proc_("glGetString")));
    return true;
  }

  decltype(&eglGetProcAddress) get_proc_;
  decltype(&eglGetDisplay) get_display_;
  decltype(&eglInitialize) initialize_;
  decltype(&eglTerminate) terminate_;
  decltype(&eglChooseConfig) choose_config_;
  decltype(&eglBindAPI) bind_api_;
  decltype(&eglCreateContext) create_context_;
  decltype(&eglDestroyContext) destroy_context_;
  decltype(&eglMakeCurrent) make_current_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  std::string name_, renderer_;
};

}  // namespace

GlBackend parseGlBackend(const std::string& name) {
  if (name == "auto") return GlBackend::kAuto;
  if (name == "egl") return GlBackend::kEgl;
  if (name == "osmesa") return GlBackend::kOsmesa;
  throw std::invalid_argument("unknown GL backend '" + name + "' (use auto, egl or osmesa)");
}

std::unique_ptr<GlContext> makeGlContext(GlBackend backend, int width, int height) {
  std::string why;
  if (backend != GlBackend::kOsmesa) {
    try {
      return std::make_unique<EglContext>(&why);
    } catch (const std::runtime_error& e) {
      if (backend == GlBackend::kEgl) throw;
      why = e.what();
    }
  }
  try {
    return std::make_unique<OsmesaContext>(width, height);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(why + (why.empty() ? "" : "; ") + e.what());
  }
}

}  // namespace vpp_sim
