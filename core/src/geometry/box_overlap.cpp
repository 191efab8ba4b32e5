#include "posekit/geometry/box_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace posekit {
namespace {

// The half-length of the box's shadow on unit axis `axis`.
float projectedRadius(const glm::mat4& worldFromBox, const glm::vec3& halfSize, const glm::vec3& axis) {
  float r = 0.0f;
  for (int k = 0; k < 3; ++k) r += halfSize[k] * std::abs(glm::dot(glm::vec3(worldFromBox[k]), axis));
  return r;
}

}  // namespace

float boxOverlapDepth(const OrientedBox& a, const OrientedBox& b) {
  const glm::vec3 between = glm::vec3(b.worldFromBox[3]) - glm::vec3(a.worldFromBox[3]);
  float least = std::numeric_limits<float>::infinity();
  const auto tryAxis = [&](const glm::vec3& axis) {
    const float overlap = projectedRadius(a.worldFromBox, a.halfSize, axis) +
                          projectedRadius(b.worldFromBox, b.halfSize, axis) - std::abs(glm::dot(between, axis));
    least = std::min(least, overlap);
  };
  for (int i = 0; i < 3; ++i) {
    tryAxis(glm::vec3(a.worldFromBox[i]));
    tryAxis(glm::vec3(b.worldFromBox[i]));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const glm::vec3 cross = glm::cross(glm::vec3(a.worldFromBox[i]), glm::vec3(b.worldFromBox[j]));
      const float length = glm::length(cross);
      // Parallel edges give no new axis (the face normals already cover that direction), and a
      // near-zero cross product normalised would only amplify rounding.
      if (length < 1e-6f) continue;
      tryAxis(cross / length);
    }
  }
  return least;
}

}  // namespace posekit
