// EGL, loaded at run time: a GPU's device where one is present, else Mesa's surfaceless platform
// (software, llvmpipe). The context has no surface: drawing goes into framebuffer objects.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "shared_library.hpp"

namespace posekit::offscreen {
namespace {

bool hasExtension(const char* extensions, std::string_view name) {
  if (!extensions) return false;
  for (std::string_view rest = extensions; !rest.empty();) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == name) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext() : library_(std::getenv("POSEKIT_EGL_LIBRARY") ? std::getenv("POSEKIT_EGL_LIBRARY") : "libEGL.so.1", "EGL") {
    procAddress_ = library_.find<ProcAddress>("eglGetProcAddress");
    queryString_ = library_.find<PFNEGLQUERYSTRINGPROC>("eglQueryString");
    initialize_ = library_.find<PFNEGLINITIALIZEPROC>("eglInitialize");
    terminate_ = library_.find<PFNEGLTERMINATEPROC>("eglTerminate");
    bindApi_ = library_.find<PFNEGLBINDAPIPROC>("eglBindAPI");
    chooseConfig_ = library_.find<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig");
    createContext_ = library_.find<PFNEGLCREATECONTEXTPROC>("eglCreateContext");
    destroyContext_ = library_.find<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext");
    makeCurrent_ = library_.find<PFNEGLMAKECURRENTPROC>("eglMakeCurrent");
    currentContext_ = library_.find<PFNEGLGETCURRENTCONTEXTPROC>("eglGetCurrentContext");
    if (!procAddress_ || !queryString_ || !initialize_ || !terminate_ || !bindApi_ || !chooseConfig_ || !createContext_ ||
        !destroyContext_ || !makeCurrent_ || !currentContext_) {
      throw std::runtime_error("EGL: the library lacks the EGL 1.4 functions");
    }
    display_ = openDisplay();
    EGLint major = 0, minor = 0;
    if (!initialize_(display_, &major, &minor)) throw std::runtime_error("EGL: cannot initialize the display");
    try {
      createContext();
    } catch (...) {
      terminate_(display_);
      throw;
    }
  }

  ~EglContext() override {
    if (currentContext_() == context_) makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    destroyContext_(display_, context_);
  }

  void makeCurrent() override {
    if (currentContext_() != context_) makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
    detail::loadGlFor(GlBackend::Egl, procAddress_);
  }
  GlBackend backend() const override { return GlBackend::Egl; }

 private:
  using ProcAddress = render::GlProcLoader;

  // A hardware device unless POSEKIT_GL_DEVICE=software, else the surfaceless platform.
  EGLDisplay openDisplay() {
    const char* clientExtensions = queryString_(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const auto platformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(procAddress_("eglGetPlatformDisplayEXT"));
    if (!platformDisplay || !hasExtension(clientExtensions, "EGL_EXT_platform_base")) {
      throw std::runtime_error("EGL: no EGL_EXT_platform_base (eglGetPlatformDisplayEXT)");
    }
    const char* device = std::getenv("POSEKIT_GL_DEVICE");
    const bool softwareOnly = device && std::string_view(device) == "software";
    const auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(procAddress_("eglQueryDevicesEXT"));
    const auto deviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(procAddress_("eglQueryDeviceStringEXT"));
    if (!softwareOnly && queryDevices && deviceString && hasExtension(clientExtensions, "EGL_EXT_device_enumeration") &&
        hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
      EGLint count = 0;
      std::vector<EGLDeviceEXT> devices(16);
      if (queryDevices(static_cast<EGLint>(devices.size()), devices.data(), &count)) {
        for (EGLint i = 0; i < count; ++i) {
          // Mesa lists its software rasterizer as a device too; a GPU is any other.
          if (hasExtension(deviceString(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
          if (EGLDisplay display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr); display != EGL_NO_DISPLAY) {
            return display;
          }
        }
      }
    }
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
      throw std::runtime_error("EGL: no GPU device and no EGL_MESA_platform_surfaceless");
    }
    EGLDisplay display = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) throw std::runtime_error("EGL: cannot open the surfaceless display");
    return display;
  }

  void createContext() {
    if (!hasExtension(queryString_(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      throw std::runtime_error("EGL: the display lacks EGL_KHR_surfaceless_context");
    }
    if (!bindApi_(EGL_OPENGL_API)) throw std::runtime_error("EGL: cannot bind the OpenGL API");
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!chooseConfig_(display_, configAttributes, &config, 1, &configs) || configs == 0) {
      throw std::runtime_error("EGL: no OpenGL config");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = createContext_(display_, config, EGL_NO_CONTEXT, contextAttributes);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL: cannot create an OpenGL 3.3 core context");
    if (!makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      destroyContext_(display_, context_);
      throw std::runtime_error("EGL: cannot make the context current");
    }
    if (const std::string error = detail::loadGlFor(GlBackend::Egl, procAddress_, true); !error.empty()) {
      makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      destroyContext_(display_, context_);
      throw std::runtime_error("EGL: " + error);
    }
  }

  detail::SharedLibrary library_;
  ProcAddress procAddress_ = nullptr;
  PFNEGLQUERYSTRINGPROC queryString_ = nullptr;
  PFNEGLINITIALIZEPROC initialize_ = nullptr;
  PFNEGLTERMINATEPROC terminate_ = nullptr;
  PFNEGLBINDAPIPROC bindApi_ = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig_ = nullptr;
  PFNEGLCREATECONTEXTPROC createContext_ = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext_ = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent_ = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC currentContext_ = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> makeEglContext() { return std::make_unique<EglContext>(); }

}  // namespace posekit::offscreen
