#pragma once
// Draws a DrawList with OpenGL 3.3 core into the bound framebuffer: background gradient, ground
// grid, every proxy box in one instanced draw, the translucent ghost boxes (depth-tested, no depth
// writes), bone lines, joint dots, overlay boxes on top, and
// last the 2D overlay (the gizmo: triangles in viewport pixels, tessellated on the CPU).
// Needs a current context whose functions initGl() has loaded. Steady drawing never allocates:
// buffers grow when a frame needs more than any before it, and are rewritten in place.

#include <memory>
#include <span>

#include <glm/mat4x4.hpp>

#include "scene/box_instances.hpp"
#include "scene/camera.hpp"
#include "scene/scene_style.hpp"

namespace posekit::render {

struct FrameSettings {
  int width = 0;
  int height = 0;
  int x = 0;  // the viewport's lower-left corner in the framebuffer (GL convention)
  int y = 0;
  bool grid = true;
  scene::Palette palette = scene::darkPalette();
  scene::GridLayout gridLayout;  // the grid for the figure (scene::gridForFigure); a person's at the origin by default
};

class BoxRenderer {
 public:
  BoxRenderer();  // compiles the shaders (throws std::runtime_error naming the file and line)
  ~BoxRenderer();
  BoxRenderer(const BoxRenderer&) = delete;
  BoxRenderer& operator=(const BoxRenderer&) = delete;

  void draw(const scene::DrawList& list, const scene::OrbitCamera& camera, const FrameSettings& frame);

  // The ID pass: the list's boxes only, each in the colour of its pick id, on black (id 0), with
  // no lighting or blending. Draw into a single-sample target so edges stay exact.
  void drawIds(const scene::DrawList& list, const scene::OrbitCamera& camera, int width, int height);

 private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
};

// Binds the window's framebuffer, sets the viewport to all of it and clears it to `color`.
void clearWindow(int width, int height, glm::vec3 color);

// The pick id encoded in an ID-pass pixel.
inline unsigned decodePickId(unsigned char r, unsigned char g, unsigned char b) {
  return unsigned(r) | (unsigned(g) << 8) | (unsigned(b) << 16);
}

}  // namespace posekit::render
