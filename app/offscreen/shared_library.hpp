#pragma once
// The offscreen backends' private helpers: a library opened at run time, and loading the GL
// functions for the backend that is current.

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "offscreen/gl_context.hpp"
#include "render/gl_loader.hpp"

namespace posekit::offscreen::detail {

class SharedLibrary {
 public:
  // Opens `path` for the rest of the process; throws std::runtime_error naming `what` and dlerror's reason.
  SharedLibrary(const std::string& path, const std::string& what) : handle_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) {
      const char* reason = dlerror();
      throw std::runtime_error(what + ": cannot load " + path + (reason ? std::string(" (") + reason + ")" : ""));
    }
  }
  // Never closed: Mesa's drivers register exit handlers and threads that outlive a dlclose.
  ~SharedLibrary() = default;
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // The function `name`, or nullptr.
  template <typename Function>
  Function find(const char* name) const {
    return reinterpret_cast<Function>(dlsym(handle_, name));
  }

 private:
  void* handle_;
};

// The GL functions glad holds are one backend's: load them again when a context of the other
// backend becomes current. Returns initGl's error, empty on success.
inline std::string loadGlFor(GlBackend backend, render::GlProcLoader loader, bool force = false) {
  static int loaded = -1;
  if (!force && loaded == static_cast<int>(backend)) return {};
  std::string error = render::initGl(loader);
  loaded = error.empty() ? static_cast<int>(backend) : -1;
  return error;
}

}  // namespace posekit::offscreen::detail
