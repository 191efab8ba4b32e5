#include "editor/box_select.hpp"

#include <algorithm>

#include "editor/gizmo.hpp"

namespace posekit::editor {

std::vector<JointIndex> jointsInViewportBox(std::span<const glm::mat4> world, const scene::OrbitCamera& camera,
                                            const ViewportRect& viewport, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 lo = glm::min(a, b), hi = glm::max(a, b);
  const glm::mat4 clipFromWorld = camera.clipFromWorld(viewport.aspect());
  std::vector<JointIndex> joints;
  for (std::size_t j = 0; j < world.size(); ++j) {
    const glm::vec3 origin(world[j][3]);
    if ((clipFromWorld * glm::vec4(origin, 1.0f)).w <= 0.0f) continue;  // behind the camera
    const glm::vec2 p = projectToViewport(camera, viewport, origin);
    if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) joints.push_back(static_cast<JointIndex>(j));
  }
  return joints;
}

}  // namespace posekit::editor
