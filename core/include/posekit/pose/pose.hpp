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
// Clamps every parameter into [min, max] (a NaN becomes the default), then sets each mimic joint
// from its clamped leader, leaders first, and clamps it too. What every edit, sampled frame and
// loaded pose goes through. Throws std::invalid_argument on a size mismatch.
void clampToLimits(const Skeleton& skeleton, Pose& pose);

// True when every parameter lies within its limits.
bool withinLimits(const Skeleton& skeleton, const Pose& pose);

}  // namespace posekit
