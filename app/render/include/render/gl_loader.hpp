#pragma once
// Loading OpenGL 3.3 core entry points. Whoever makes the context (a GLFW window, EGL, OSMesa)
// passes its get-proc-address function; the renderer itself never calls either.

#include <string>

namespace posekit::render {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

// Loads the GL functions for the current context. Returns an error message, or empty on success.
std::string initGl(GlProcLoader loader);

// "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits) (Mesa)": version, renderer
// and vendor of the current context.
std::string glDescription();

}  // namespace posekit::render
