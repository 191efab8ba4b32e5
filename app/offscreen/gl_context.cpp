#include "offscreen/gl_context.hpp"

#include <cstdlib>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "render/gl_loader.hpp"

namespace posekit::offscreen {
namespace {

std::string_view envOr(const char* name, std::string_view fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::string_view(value) : fallback;
}

}  // namespace

const char* toString(GlBackend backend) { return backend == GlBackend::Egl ? "EGL" : "OSMesa"; }

std::unique_ptr<GlContext> makeGlContext() {
  const std::string_view choice = envOr("POSEKIT_GL", "");
  if (choice == "egl") return makeEglContext();
  if (choice == "osmesa") return makeOsMesaContext();
  if (!choice.empty()) throw std::runtime_error("POSEKIT_GL=" + std::string(choice) + ": expected egl or osmesa");
  std::string eglError;
  try {
    return makeEglContext();
  } catch (const std::runtime_error& e) {
    eglError = e.what();
  }
  try {
    auto context = makeOsMesaContext();
    static std::once_flag noted;
    std::call_once(noted, [&] { std::cerr << "posekit: " << eglError << "; rendering through OSMesa\n"; });
    return context;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("no headless OpenGL: " + eglError + "; " + e.what());
  }
}

}  // namespace posekit::offscreen
