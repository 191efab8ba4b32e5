#pragma once
// A spherical joint's swing-twist limits (posekit/joint/swing_twist.hpp) drawn over the view, as
// 2D drawing into the overlay the gizmo uses: the window shows them for the selected joint (View >
// Joint limits), `posekit render --select JOINT --limits` likewise.
//   The cone: its boundary traced where the bone would point at each extreme (64 points), at the
//     bone's length from the joint, with spokes from the joint to the four half-angle extremes
//     (+a, -a, +b, -b) and a brighter one along the bone's current direction.
//   The twist arc: [twistMin, twistMax] on a circle round the current bone, half way along it,
//     measured from the swing's zero-twist direction (A carried by the swing), with a tick from
//     the circle's centre at the current twist.
// Nothing for a joint without swing-twist limits.

#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/overlay.hpp"

namespace posekit::scene {

inline constexpr glm::vec4 kLimitConeColor{1.0f, 0.62f, 0.18f, 0.95f};   // orange
inline constexpr glm::vec4 kLimitTwistColor{0.35f, 0.85f, 1.0f, 0.95f};  // cyan
inline constexpr glm::vec4 kLimitBoneColor{1.0f, 1.0f, 1.0f, 0.95f};

// `world` is FK of the pose shown; `size` the viewport in pixels.
void drawSwingTwistLimits(const Skeleton& skeleton, std::span<const glm::mat4> world, JointIndex joint,
                          const OrbitCamera& camera, glm::vec2 size, Overlay& out);

}  // namespace posekit::scene
