#pragma once
// A pose is just numbers: one value per skeleton parameter, radians and metres, in the order of
// JointDesc::firstParam.

#include <span>
#include <vector>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

struct Pose {
  std::vector<float> params;

  std::span<const float> jointParams(const JointDesc& joint) const {
    return std::span(params).subspan(joint.firstParam, joint.paramCount());
  }
  bool operator==(const Pose&) const = default;
};

// Every parameter at its default.
Pose defaultPose(const Skeleton& skeleton);

// Sets every mimic joint from its leader (multiplier * leader + offset), leaders first.
void applyMimic(const Skeleton& skeleton, std::span<float> params);
// Clamps every parameter into [min, max] (a NaN becomes the default), projects each joint with
// swing-twist limits onto them (clampSwingTwist), then sets each mimic joint from its clamped
// leader, leaders first, and clamps it too. What every edit, sampled frame, loaded pose, --set
// and IK result goes through. Throws std::invalid_argument on a size mismatch.
void clampToLimits(const Skeleton& skeleton, Pose& pose);

// clampToLimits for an edit from `before` to `next` (whole poses' values), in the same order, on
// what the edit changed only: a DOF whose value differs from `before` is clamped (a NaN becomes
// the default), a swing-twist joint with such a DOF is projected onto its limits, and a mimic
// joint whose leader or own value changed is set from its leader and clamped. A DOF the edit left
// alone keeps its value, even one outside its limits. With `ignoreLimits` nothing is clamped or
// projected, but NaNs still become defaults and mimics still follow. Allocates nothing; throws
// std::invalid_argument on a size mismatch.
void clampEdited(const Skeleton& skeleton, std::span<const float> before, std::span<float> next,
                 bool ignoreLimits = false);

// The one swing-twist clamp, for a spherical joint with swing-twist limits (any other joint is
// left alone): its rotation, from its three Euler angles in `params` (the whole pose's values), is
// split into swing and twist, each clamped to the nearest allowed (clampSwingTwistAngles), and
// the result written back as the Euler angles nearest the current ones (or, given a whole pose
// `reference`, nearest the joint's values there: the IK solver's pose before its step). A
// rotation already inside (within a 1e-5 rad slack) keeps its values bit for bit. Returns whether
// the values changed. Never allocates (the IK solver calls it every step).
bool clampSwingTwist(const JointDesc& joint, std::span<float> params, std::span<const float> reference = {});

// True when every parameter lies within its limits and every swing-twist joint inside its cone.
bool withinLimits(const Skeleton& skeleton, const Pose& pose);

}  // namespace posekit
