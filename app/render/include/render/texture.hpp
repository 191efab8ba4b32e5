#pragma once
// An RGBA8 texture made from an image (row 0 at the top, as ImGui::Image shows it with uv 0..1),
// for pictures drawn in the panels: the Poses panel's thumbnails. Needs a current GL context.

#include "scene/image.hpp"

namespace posekit::render {

class Texture {
 public:
  explicit Texture(const scene::Image& image);  // linear filtering, clamped edges
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  unsigned id() const { return id_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace posekit::render
