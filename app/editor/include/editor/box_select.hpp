#pragma once
// Box select in the viewport, with no UI in it: the joints whose origins fall inside a rectangle
// dragged on the viewport (B, then a left drag; see README).

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "editor/editor.hpp"
#include "editor/view.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"

namespace posekit::editor {

// The joints (ascending) whose origins (`world[j]`'s translation) project inside the rectangle
// with corners `a` and `b` (viewport pixels from its top-left corner, either order, edges
// included), in front of the camera. `world` holds one transform per joint.
std::vector<JointIndex> jointsInViewportBox(std::span<const glm::mat4> world, const scene::OrbitCamera& camera,
                                            const ViewportRect& viewport, glm::vec2 a, glm::vec2 b);

// Selects the joints `inside` a box, in place of the selection or `adding` to it. The active joint
// stays when it is still selected and has DOFs to pose; else it becomes the last joint inside with
// DOFs (a fixed joint, the box's usual catch at hands and feet, has no gizmo or sliders to show).
void applyBoxSelect(Editor& editor, std::span<const JointIndex> inside, bool adding);

}  // namespace posekit::editor
