#pragma once
// Headless rendering of a posed figure to an image: an OSMesa context, the renderer, and
// framebuffers of one size, kept together so many frames reuse them. Each call makes its own
// context current first, so several renderers may live side by side.

#include <span>

#include <glm/mat4x4.hpp>

#include "offscreen/osmesa_context.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "render/box_renderer.hpp"
#include "scene/image.hpp"
#include "render/offscreen_target.hpp"

namespace posekit::offscreen {

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);  // throws std::runtime_error when GL is unavailable
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The shaded frame (4x multisampled) and the ID pass (exact, pick id per pixel).
  void render(const Skeleton& skeleton, std::span<const glm::mat4> world, const scene::OrbitCamera& camera,
              const scene::SceneOptions& options, scene::Image& out);
  void renderIds(const Skeleton& skeleton, std::span<const glm::mat4> world, const scene::OrbitCamera& camera,
                 scene::Image& out);

  // For callers that build their own draw lists (crowds, benchmarks).
  void render(const scene::DrawList& list, const scene::OrbitCamera& camera, const render::FrameSettings& frame,
              scene::Image& out);

  int width() const { return width_; }
  int height() const { return height_; }
  render::BoxRenderer& renderer() { return renderer_; }
  render::OffscreenTarget& colorTarget() { return color_; }

 private:
  int width_, height_;
  OsMesaContext context_;  // first: everything below needs it current
  render::BoxRenderer renderer_;
  render::OffscreenTarget color_;
  render::OffscreenTarget ids_;
  scene::DrawList list_;
};

}  // namespace posekit::offscreen
