#pragma once
// The GLSL sources from shaders/, embedded at build time (see cmake/embed_shaders.cmake).

#include <span>
#include <string_view>

namespace posekit::render::shaders {

struct ShaderSource {
  std::string_view name;  // the file name in shaders/, e.g. "box.vert"
  std::string_view text;
};

std::span<const ShaderSource> all();

}  // namespace posekit::render::shaders
