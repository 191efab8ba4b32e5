#pragma once
// Breakdowns (in-betweens, Tween Machine's and Blender's Breakdowner): a joint set to a blend of
// the keyed poses before and after the playhead.
//
// The keys are found per joint: a joint's previous key is the last frame before the playhead at
// which any of its DOFs has a key, its next key the first frame after it (strictly: a key at the
// playhead is the one a breakdown replaces). So with the arm keyed at 0 and 20 and the hips at
// 0, 10 and 20, a breakdown at 5 blends the arm between 0 and 20 and the hips between 0 and 10,
// each between its own neighbours. A keyed pose is the animation sampled at that key frame.

#include <optional>
#include <span>

#include "posekit/animation/animation.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// The two key frames a breakdown of one joint blends.
struct BreakdownKeys {
  double previous = 0.0;
  double next = 0.0;
  bool operator==(const BreakdownKeys&) const = default;
};

// `joint`'s previous and next key around `frame` (within kFrameTolerance a key is at `frame`
// and counts as neither), or nullopt when it lacks a key on either side (or has no DOFs).
std::optional<BreakdownKeys> breakdownKeys(const Skeleton& skeleton, const Animation& animation, JointIndex joint,
                                           double frame);

// `current` with each of `joints` (empty: every joint) that has breakdownKeys at `frame` set to
// the blend of its values in the keyed poses by `t` (slerpJointValues: 0 the previous key, 1
// the next, between them the slerp, outside [0, 1] extrapolated, typically t in [-0.5, 1.5]).
// A DOF no curve animates (and not a slerped angle of a quaternion joint) keeps its value in
// `current`, as the editor's sampling keeps it. Joints without keys on both sides keep theirs.
// With `applyLimits` the result goes through clampToLimits, else only the mimic joints follow
// (applyMimic). Throws std::invalid_argument when `current` or the animation does not fit the
// skeleton or a joint index is out of range.
Pose breakdownPose(const Skeleton& skeleton, const Animation& animation, const Pose& current, double frame, float t,
                   std::span<const JointIndex> joints, bool applyLimits = true);

}  // namespace posekit
