#pragma once
// What a joint's parameters become when its frame is turned or moved in world space: the shared
// step of the gizmo's local, view and trackball rotations, its translation arrows, and the R and G
// keys. The motion is given in world space (as the cursor gives it); the result is an ordinary
// pose, re-solved into the joint's own parameters, within their limits, with no 360-degree jumps.

#include <span>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::editor {

// The joint's rest frame in world space, rotation only: its parent's world orientation, then the
// rest offset T0. The joint's own motion M(q) is applied in this frame.
glm::mat3 restFrameRotation(const Skeleton& skeleton, std::span<const glm::mat4> world, JointIndex joint);

// `pose` with `joint` turned by `worldRotation` about its origin, applied after its current
// orientation (new world orientation = worldRotation x current). Spherical and free joints take
// the Euler triple of the new orientation nearest their current values (nearestEuler, preferring
// triples within limits), then clamped to limits; revolute joints take the turn about their own
// axis (the swing about other axes is dropped), kept continuous with the current angle. Other
// joint types, and locks, are the caller's business: `world` is FK of `pose`. With `clamp`
// false (Ignore limits), the nearest triple overall, not clamped.
Pose rotateJoint(const Skeleton& skeleton, std::span<const glm::mat4> world, const Pose& pose, JointIndex joint,
                 const glm::mat3& worldRotation, bool clamp = true);

// `pose` with `joint`'s origin moved by `worldDelta` (metres): free joints add it to their
// translation (expressed in their rest frame), prismatic joints take its component along their
// axis. Clamped to limits (unless `clamp` is false). Other joint types are returned unchanged.
Pose translateJoint(const Skeleton& skeleton, std::span<const glm::mat4> world, const Pose& pose, JointIndex joint,
                    const glm::vec3& worldDelta, bool clamp = true);

// True when the joint has a rotation the rings or R can turn (revolute, spherical, free), or a
// translation arrows or G can move (prismatic, free).
bool canRotate(const JointDesc& joint);
bool canTranslate(const JointDesc& joint);

}  // namespace posekit::editor
