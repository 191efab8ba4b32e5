#pragma once
// A headless OpenGL 3.3 core context through OSMesa (Mesa's software renderer, llvmpipe):
// no display, no window system. Used by `posekit render`, the image tests and the benchmarks.

#include <memory>
#include <string>

namespace posekit::offscreen {

class OsMesaContext {
 public:
  // Creates the context and makes it current, with GL functions loaded. Throws
  // std::runtime_error saying what failed.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes this context current again (after another context was used on this thread).
  void makeCurrent();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace posekit::offscreen
