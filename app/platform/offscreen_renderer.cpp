#include "platform/offscreen_renderer.hpp"

namespace posekit::platform {

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : width_(width), height_(height), color_(width, height, 4), ids_(width, height, 0) {}

// GL objects belong to our context: make it current before members release them.
OffscreenRenderer::~OffscreenRenderer() { context_.makeCurrent(); }

void OffscreenRenderer::render(const Skeleton& skeleton, std::span<const glm::mat4> world,
                               const render::OrbitCamera& camera, const render::SceneOptions& options,
                               render::Image& out) {
  list_.clear();
  render::addFigureToDrawList(skeleton, world, options, list_);
  render(list_, camera, {width_, height_, 0, 0, options.grid, options.palette}, out);
}

void OffscreenRenderer::render(const render::DrawList& list, const render::OrbitCamera& camera,
                               const render::FrameSettings& frame, render::Image& out) {
  context_.makeCurrent();
  color_.bind();
  renderer_.draw(list, camera, frame);
  color_.readPixels(out);
}

void OffscreenRenderer::renderIds(const Skeleton& skeleton, std::span<const glm::mat4> world,
                                  const render::OrbitCamera& camera, render::Image& out) {
  list_.clear();
  list_.boxes.addFigure(skeleton, world, render::SceneOptions{});
  context_.makeCurrent();
  ids_.bind();
  renderer_.drawIds(list_, camera, width_, height_);
  ids_.readPixels(out);
}

}  // namespace posekit::platform
