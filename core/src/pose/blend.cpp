#include "posekit/pose/blend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "posekit/math/euler.hpp"
#include "posekit/pose/slerp_joint.hpp"

namespace posekit {
namespace {

// One joint of `from` blended toward `to` into `out` (whole-pose arrays), then tidied: NaNs to
// defaults and, with `applyLimits`, clamped and brought onto its cone.
void blendJoint(const Skeleton& skeleton, const JointDesc& joint, std::span<const float> from, std::span<const float> to,
                float t, bool applyLimits, std::span<float> out) {
  const auto first = static_cast<std::size_t>(joint.firstParam);
  const auto n = static_cast<std::size_t>(joint.paramCount());
  slerpJointValues(joint, from.subspan(first, n), to.subspan(first, n), t, out.subspan(first, n), EulerNearest::From);
  for (int p = joint.firstParam; p < joint.firstParam + joint.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    if (std::isnan(out[p])) out[p] = limit.defaultValue;
    else if (applyLimits) out[p] = std::clamp(out[p], limit.min, limit.max);
  }
  if (applyLimits && joint.swingTwist) clampSwingTwist(joint, out, from);
}

}  // namespace

Pose blendPose(const Skeleton& skeleton, const Pose& from, const Pose& to, float t, std::span<const JointIndex> joints,
               bool applyLimits) {
  const auto count = static_cast<std::size_t>(skeleton.paramCount());
  if (from.params.size() != count || to.params.size() != count) {
    throw std::invalid_argument("blendPose: poses have " + std::to_string(from.params.size()) + " and " +
                                std::to_string(to.params.size()) + " values, skeleton has " + std::to_string(count));
  }
  for (const JointIndex j : joints) {
    if (j < 0 || j >= skeleton.jointCount()) {
      throw std::invalid_argument("blendPose: joint " + std::to_string(j) + " out of range (" +
                                  std::to_string(skeleton.jointCount()) + " joints)");
    }
  }
  Pose result = from;
  if (t == 0.0f) return result;
  if (joints.empty()) {
    for (const JointDesc& joint : skeleton.joints()) blendJoint(skeleton, joint, from.params, to.params, t, applyLimits, result.params);
  } else {
    for (const JointIndex j : joints) blendJoint(skeleton, skeleton.joint(j), from.params, to.params, t, applyLimits, result.params);
  }
  applyMimic(skeleton, result.params);
  return result;
}

}  // namespace posekit
