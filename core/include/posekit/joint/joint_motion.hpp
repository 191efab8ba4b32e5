#pragma once
// The joint's own motion M(q), the parameterized part of its local transform L = T0 * M(q).

#include <span>

#include "posekit/math/transform.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// M(q) for `joint` given its parameters (radians, metres; size joint.paramCount()):
// fixed: identity; revolute: rotation about axis; prismatic: translation along axis;
// spherical: R(order, rx, ry, rz); free: Translate(tx, ty, tz) * R(order, rx, ry, rz).
Transform jointMotion(const JointDesc& joint, std::span<const float> params);

// L = T0 * M(q): the joint frame in its parent's frame.
Transform localTransform(const JointDesc& joint, std::span<const float> params);

}  // namespace posekit
