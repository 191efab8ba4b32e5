#include "scene/ground_grid.hpp"

#include <algorithm>
#include <cmath>

namespace posekit::scene {

GridLayout gridForFigure(float height, float centerX, float centerZ) {
  constexpr float kPerson = 1.7f;
  const float h = height > 0.0f && std::isfinite(height) ? height : kPerson;
  GridLayout layout;
  layout.major = std::pow(10.0f, std::round(std::log10(h / kPerson)));
  layout.centerX = std::isfinite(centerX) ? centerX : 0.0f;
  layout.centerZ = std::isfinite(centerZ) ? centerZ : 0.0f;
  return layout;
}

float gridFade(const GridLayout& layout, float distance) {
  const float t = std::clamp((distance / layout.major - kGridFadeStart) / (kGridFadeEnd - kGridFadeStart), 0.0f, 1.0f);
  return 1.0f - t * t * (3.0f - 2.0f * t);
}

void buildGridLines(const GridLayout& layout, const Palette& palette, std::vector<LineVertex>& out) {
  out.clear();
  const float major = layout.major;
  const float minor = 0.5f * major;
  const int half = static_cast<int>(kGridFadeEnd) * 2;  // minor steps from the centre line to the edge
  // Lines stay on world multiples of the minor spacing (they do not swim as the figure moves):
  // the centre snaps to the nearest major line.
  const float snapX = std::round(layout.centerX / major) * major;
  const float snapZ = std::round(layout.centerZ / major) * major;
  const auto vertex = [&](float x, float z, glm::vec4 color) {
    color.a *= gridFade(layout, std::hypot(x - layout.centerX, z - layout.centerZ));
    out.push_back({{x, 0.0f, z}, color});
  };
  for (int i = -half; i <= half; ++i) {
    const bool majorLine = i % 2 == 0;
    const glm::vec4 plain = majorLine ? palette.gridMajor : palette.gridMinor;
    const float z = snapZ + i * minor;  // a line along x
    const float x = snapX + i * minor;  // a line along z
    const glm::vec4 alongX = std::abs(z) < 0.25f * minor ? palette.axisX : plain;
    const glm::vec4 alongZ = std::abs(x) < 0.25f * minor ? palette.axisZ : plain;
    for (int s = -half; s < half; ++s) {
      vertex(snapX + s * minor, z, alongX);
      vertex(snapX + (s + 1) * minor, z, alongX);
      vertex(x, snapZ + s * minor, alongZ);
      vertex(x, snapZ + (s + 1) * minor, alongZ);
    }
  }
}

}  // namespace posekit::scene
