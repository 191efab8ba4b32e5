#pragma once
// Headless OpenGL 3.3 core contexts: no display, no window system. Used by `posekit render`, the
// image tests and the benchmarks; drawing goes into framebuffer objects.
//
// Two backends, both loaded at run time (dlopen), so no binary links either library:
// - EGL (the default): a GPU's device where one is present (EGL_EXT_device_enumeration),
//   else Mesa's surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe);
// - OSMesa, Mesa's old off-screen library, which newer Mesa releases no longer ship.
// POSEKIT_GL=egl|osmesa picks one; by default EGL, falling back to OSMesa with a one-line note.
// POSEKIT_GL_DEVICE=software keeps EGL off GPUs. POSEKIT_EGL_LIBRARY and POSEKIT_OSMESA_LIBRARY
// name the libraries to load (tests make one unavailable with a path that does not exist).

#include <memory>
#include <string>

namespace posekit::offscreen {

enum class GlBackend { Egl, OsMesa };

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current again (after another was used on this thread), with the GL
  // functions loaded for it.
  virtual void makeCurrent() = 0;
  virtual GlBackend backend() const = 0;
};

// Each throws std::runtime_error saying what failed; the context is current on return.
std::unique_ptr<GlContext> makeEglContext();
std::unique_ptr<GlContext> makeOsMesaContext();
// The backend POSEKIT_GL asks for, or EGL then OSMesa (the note goes to stderr, once a
// process). When none can make a context, the error names what each said.
std::unique_ptr<GlContext> makeGlContext();

// "EGL" or "OSMesa".
const char* toString(GlBackend backend);

}  // namespace posekit::offscreen
