#include "posekit/geometry/ray_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace posekit {

std::optional<float> intersectOrientedBox(const Ray& ray, const glm::mat4& worldFromBox,
                                          const glm::vec3& halfSize) {
  // Into the box's frame (rigid, so the inverse is the transpose), then the slab test.
  const glm::mat3 boxFromWorld = glm::transpose(glm::mat3(worldFromBox));
  const glm::vec3 origin = boxFromWorld * (ray.origin - glm::vec3(worldFromBox[3]));
  const glm::vec3 direction = boxFromWorld * ray.direction;
  float tNear = 0.0f;
  float tFar = std::numeric_limits<float>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-12f) {
      if (std::abs(origin[axis]) > halfSize[axis]) return std::nullopt;  // parallel, outside
      continue;
    }
    float t0 = (-halfSize[axis] - origin[axis]) / direction[axis];
    float t1 = (halfSize[axis] - origin[axis]) / direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
    if (tNear > tFar) return std::nullopt;
  }
  return tNear;
}

std::optional<JointHit> pickJoint(const Skeleton& skeleton, std::span<const glm::mat4> world,
                                  const Ray& ray) {
  if (static_cast<int>(world.size()) != skeleton.jointCount()) {
    throw std::invalid_argument("pickJoint: world has " + std::to_string(world.size()) + " entries, skeleton has " +
                                std::to_string(skeleton.jointCount()) + " joints");
  }
  std::optional<JointHit> best;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const ProxyBox& box = skeleton.joint(i).proxy;
    if (box.size.x <= 0 || box.size.y <= 0 || box.size.z <= 0) continue;
    const glm::mat4 worldFromBox = world[i] * toMat4(box.jointFromBox());
    const auto t = intersectOrientedBox(ray, worldFromBox, 0.5f * box.size);
    if (t && (!best || *t < best->t)) best = JointHit{i, *t};
  }
  return best;
}

}  // namespace posekit
