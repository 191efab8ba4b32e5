#pragma once
// Headless rendering of a posed figure to an image: a headless GL context (EGL or OSMesa, see
// gl_context.hpp), the renderer, and framebuffers of one size, kept together so many frames
// reuse them. Each call makes its own context current first, so several renderers may live side
// by side.

#include <memory>
#include <span>
#include <string>

#include <glm/mat4x4.hpp>

#include "offscreen/gl_context.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "render/box_renderer.hpp"
#include "render/offscreen_target.hpp"
#include "scene/image.hpp"

namespace posekit::offscreen {

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);  // throws std::runtime_error when GL is unavailable
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The shaded frame (4x multisampled) and the ID pass (exact, pick id per pixel). `screen`, when
  // given, is drawn over the figure (the gizmo), in pixels of this renderer's size; `ghosts`, when
  // given, are the onion skin's translucent boxes (scene/onion_skin.hpp).
  void render(const Skeleton& skeleton, std::span<const glm::mat4> world, const scene::OrbitCamera& camera,
              const scene::SceneOptions& options, scene::Image& out, const scene::Overlay* screen = nullptr,
              const scene::BoxInstances* ghosts = nullptr);
  void renderIds(const Skeleton& skeleton, std::span<const glm::mat4> world, const scene::OrbitCamera& camera,
                 scene::Image& out);

  // For callers that build their own draw lists (crowds, benchmarks).
  void render(const scene::DrawList& list, const scene::OrbitCamera& camera, const render::FrameSettings& frame,
              scene::Image& out);

  GlBackend backend() const { return context_->backend(); }
  // The backend, GL version and renderer: "EGL: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)".
  std::string description();

 private:
  int width_, height_;
  std::unique_ptr<GlContext> context_;  // first: everything below needs it current
  render::BoxRenderer renderer_;
  render::OffscreenTarget color_;
  render::OffscreenTarget ids_;
  scene::DrawList list_;
};

}  // namespace posekit::offscreen
