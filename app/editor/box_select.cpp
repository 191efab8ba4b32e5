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

void applyBoxSelect(Editor& editor, std::span<const JointIndex> inside, bool adding) {
  std::vector<JointIndex> joints;
  // The click order carried over, so taking the active joint out later hands over to the one
  // selected before it, not to the highest index.
  if (adding) joints.assign(editor.clickOrder().begin(), editor.clickOrder().end());
  joints.insert(joints.end(), inside.begin(), inside.end());
  const auto selected = [&](JointIndex joint) { return std::find(joints.begin(), joints.end(), joint) != joints.end(); };
  const auto poseable = [&](JointIndex joint) { return editor.skeleton().joint(joint).paramCount() > 0; };
  std::optional<JointIndex> active = editor.selected();
  if (!active || !selected(*active) || !poseable(*active)) {
    const auto last = std::find_if(inside.rbegin(), inside.rend(), poseable);
    if (last != inside.rend()) active = *last;
    else if (active && !selected(*active)) active.reset();
  }
  editor.setSelection(joints, active);
}

}  // namespace posekit::editor
