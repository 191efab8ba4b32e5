#include "posekit/geometry/bounds.hpp"

#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace posekit {

float Bounds::radius() const { return 0.5f * glm::length(max - min); }

Bounds proxyBounds(const Skeleton& skeleton, std::span<const glm::mat4> world, std::optional<JointIndex> only) {
  glm::vec3 lo(std::numeric_limits<float>::infinity());
  glm::vec3 hi(-std::numeric_limits<float>::infinity());
  const auto add = [&](const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    if (only && *only != i) continue;
    add(glm::vec3(world[i][3]));
    const ProxyBox& box = skeleton.joint(i).proxy;
    const glm::mat4 worldFromBox = world[i] * toMat4(box.jointFromBox());
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 local((corner & 1 ? 0.5f : -0.5f) * box.size.x, (corner & 2 ? 0.5f : -0.5f) * box.size.y,
                            (corner & 4 ? 0.5f : -0.5f) * box.size.z);
      add(glm::vec3(worldFromBox * glm::vec4(local, 1.0f)));
    }
  }
  return {lo, hi};
}

}  // namespace posekit
