#pragma once
// Blending one joint's values between two sets by a factor, rotations by quaternion slerp: what
// breakdowns (animation/breakdown.hpp) and push / relax to rest are made of.

#include <span>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// Which Euler triple a blended rotation comes back as (the orientation is the same either way).
enum class EulerNearest {
  // Nearest the per-angle linear blend of `from` and `to`: continuous with both ends, as a
  // breakdown between two keys wants; t = 1 gives `to` exactly.
  Blend,
  // Nearest `from`'s angles: the current pose a blend is applied to keeps its branch, as the pose
  // library's blend wants; t = 1 gives `to`'s orientation as the triple nearest `from`
  // (nearestEquivalentEuler), exactly.
  From,
};

// Writes into `out` the blend of `joint`'s values `from` and `to` (each joint.paramCount()
// values, radians and metres) by `t`: 0 gives `from` exactly (bit for bit), values in between
// blend and values outside [0, 1] extrapolate. The three Euler angles of a spherical or free
// joint blend as rotations: the shortest-arc slerp of the two orientations (beyond [0, 1] the
// same great circle, continued), turned back into the Euler triple nearest `nearest`'s reference
// (nearestEuler, preferring triples within the angles' limits), so the angles never jump by a
// turn or flip to the other solution. Every other DOF (revolute, prismatic, translations) blends
// linearly. No limits are applied. `out` may alias `from` or `to`. Throws std::invalid_argument
// on a size mismatch.
void slerpJointValues(const JointDesc& joint, std::span<const float> from, std::span<const float> to, float t,
                      std::span<float> out, EulerNearest nearest = EulerNearest::Blend);

// Push / relax to rest (Blender's): each of `joints` (empty: every joint) moved from the rest
// pose (defaultPose) toward its values in `pose` by `factor` with slerpJointValues: 1 keeps the
// pose, 0 gives the rest pose, between relaxes toward it and above 1 pushes away from it. With
// `applyLimits` the result goes through clampToLimits, else only the mimic joints follow their
// leaders (applyMimic). Other joints keep their values. Throws std::invalid_argument when the
// pose does not fit the skeleton or a joint index is out of range.
Pose pushRelaxPose(const Skeleton& skeleton, const Pose& pose, float factor, std::span<const JointIndex> joints,
                   bool applyLimits = true);

}  // namespace posekit
