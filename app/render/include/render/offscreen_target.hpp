#pragma once
// Framebuffers to draw into and read back: a multisampled colour + depth target resolved into a
// single-sample one, or (samples = 0) a single-sample target for exact ID passes.

#include "scene/image.hpp"

namespace posekit::render {

class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  void bind();                  // draw into it
  void readPixels(scene::Image& out);  // resolves if multisampled, reads back top row first
  // Copies (resolving) the target into the window's framebuffer with its lower-left corner at (x, y).
  void blitToWindow(int x, int y);

 private:
  int width_, height_, samples_;
  unsigned drawFbo_ = 0, colorRb_ = 0, depthRb_ = 0;
  unsigned resolveFbo_ = 0, resolveRb_ = 0;
};

}  // namespace posekit::render
