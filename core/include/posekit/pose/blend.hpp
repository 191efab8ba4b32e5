#pragma once
// Blending two poses joint by joint: what the pose library's blend slider and the breakdown tool
// run on.

#include <span>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// The pose a fraction `t` of the way from `from` to `to`, for the joints in `joints` (empty: every
// joint); the other joints keep their values in `from`. Per joint (slerpJointValues with
// EulerNearest::From, then the limits):
// - a spherical or free joint's rotation goes by quaternion slerp (the shorter way round) from
//   its orientation in `from` to the one in `to`, and comes back as the Euler angles nearest its
//   values in `from` (within its angle limits where a solution fits, nearestEuler), so nothing
//   jumps by a turn or flips to the other solution; at t = 1 the angles are `to`'s own triple or
//   its equivalent nearest `from` (nearestEquivalentEuler), so the orientation is exact;
// - every other DOF (revolute angles, prismatic slides, a free joint's translation) linearly;
// - the blended DOFs are then clamped to their limits, a blended swing-twist joint brought onto
//   its cone (clampSwingTwist), and mimic joints set from their leaders.
// t = 0 gives `from` unchanged. t outside [0, 1] extrapolates (the breakdown tool's overshoot):
// linearly, and for rotations along the same great circle. Throws std::invalid_argument when a
// pose does not fit the skeleton or a joint index is out of range.
// Without `applyLimits` the blended DOFs are not clamped or projected (NaNs still become defaults,
// mimics still follow): for a caller that applies limits itself, as the editor's edits do.
Pose blendPose(const Skeleton& skeleton, const Pose& from, const Pose& to, float t, std::span<const JointIndex> joints = {},
               bool applyLimits = true);

}  // namespace posekit
