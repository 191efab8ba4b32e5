#include "offscreen/offscreen_renderer.hpp"

#include "render/gl_loader.hpp"

namespace posekit::offscreen {

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : width_(width), height_(height), context_(makeGlContext()), color_(width, height, 4), ids_(width, height, 0) {}

// GL objects belong to our context: make it current before members release them.
OffscreenRenderer::~OffscreenRenderer() { context_->makeCurrent(); }

std::string OffscreenRenderer::description() {
  context_->makeCurrent();
  return std::string(toString(context_->backend())) + ": " + render::glDescription();
}

void OffscreenRenderer::render(const Skeleton& skeleton, std::span<const glm::mat4> world,
                               const scene::OrbitCamera& camera, const scene::SceneOptions& options,
                               scene::Image& out, const scene::Overlay* screen, const scene::BoxInstances* ghosts) {
  list_.clear();
  scene::addFigureToDrawList(skeleton, world, options, list_);
  if (screen) list_.screen = *screen;
  if (ghosts) {
    for (const scene::BoxInstance& box : ghosts->boxes()) list_.ghosts.add(box);
  }
  render(list_, camera, {width_, height_, 0, 0, options.grid, options.palette, options.gridLayout}, out);
}

void OffscreenRenderer::render(const scene::DrawList& list, const scene::OrbitCamera& camera,
                               const render::FrameSettings& frame, scene::Image& out) {
  context_->makeCurrent();
  color_.bind();
  renderer_.draw(list, camera, frame);
  color_.readPixels(out);
}

void OffscreenRenderer::renderIds(const Skeleton& skeleton, std::span<const glm::mat4> world,
                                  const scene::OrbitCamera& camera, scene::Image& out) {
  list_.clear();
  list_.boxes.addFigure(skeleton, world, scene::SceneOptions{});
  context_->makeCurrent();
  ids_.bind();
  renderer_.drawIds(list_, camera, width_, height_);
  ids_.readPixels(out);
}

}  // namespace posekit::offscreen
