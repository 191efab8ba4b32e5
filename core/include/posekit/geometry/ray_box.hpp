#pragma once
// Ray casts against the joints' proxy boxes, for picking in the viewport.

#include <optional>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // need not be unit length
};

// The ray parameter t >= 0 where the ray first meets the box of half-extents `halfSize` centred
// at the origin of `worldFromBox` (a rigid transform), or nullopt when it misses. A ray starting
// inside the box hits at t = 0.
std::optional<float> intersectOrientedBox(const Ray& ray, const glm::mat4& worldFromBox,
                                          const glm::vec3& halfSize);

struct JointHit {
  JointIndex joint;
  float t;  // distance along the ray, in units of |direction|
};

// The joint whose proxy box the ray meets first, given world transforms from FK.
std::optional<JointHit> pickJoint(const Skeleton& skeleton, std::span<const glm::mat4> world,
                                  const Ray& ray);

}  // namespace posekit
