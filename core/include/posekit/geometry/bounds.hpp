#pragma once
// Axis-aligned bounds of the posed proxy boxes, for framing a camera.

#include <optional>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};

  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const;  // half the diagonal
};

// The bounds of every proxy box (or just joint `only`'s) and every joint origin, in world space.
Bounds proxyBounds(const Skeleton& skeleton, std::span<const glm::mat4> world,
                   std::optional<JointIndex> only = std::nullopt);

}  // namespace posekit
