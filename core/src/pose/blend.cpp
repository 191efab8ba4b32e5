#include "posekit/pose/blend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "posekit/math/euler.hpp"

namespace posekit {
namespace {

glm::vec3 angles(std::span<const float> params, int first) {
  return {params[first], params[first + 1], params[first + 2]};
}

// q slerped a fraction t toward r the short way; t outside [0, 1] continues on the same arc.
glm::quat slerpShortest(glm::quat q, glm::quat r, float t) {
  float cosine = glm::dot(q, r);
  if (cosine < 0.0f) {
    r = -r;
    cosine = -cosine;
  }
  if (cosine > 1.0f - 1e-6f) return glm::normalize(q + t * (r - q));  // nearly equal: linear is exact enough
  const float angle = std::acos(std::min(cosine, 1.0f));
  const float s = std::sin(angle);
  return glm::normalize((std::sin((1.0f - t) * angle) / s) * q + (std::sin(t * angle) / s) * r);
}

void blendJoint(const Skeleton& skeleton, const JointDesc& joint, std::span<const float> from, std::span<const float> to,
                float t, bool applyLimits, std::span<float> out) {
  const int euler = joint.eulerParam();
  for (int p = joint.firstParam; p < joint.firstParam + joint.paramCount(); ++p) {
    if (euler >= 0 && p >= euler && p < euler + 3) continue;
    out[p] = from[p] + t * (to[p] - from[p]);
  }
  if (euler >= 0) {
    const glm::vec3 a = angles(from, euler);
    const glm::vec3 b = angles(to, euler);
    glm::vec3 lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = skeleton.paramLimit(euler + k).min;
      hi[k] = skeleton.paramLimit(euler + k).max;
    }
    glm::vec3 result;
    if (t == 1.0f) {
      result = nearestEquivalentEuler(joint.order, b, a, lo, hi);
    } else {
      const glm::quat qa = glm::quat_cast(eulerToMatrix(joint.order, a));
      const glm::quat qb = glm::quat_cast(eulerToMatrix(joint.order, b));
      result = nearestEuler(joint.order, glm::mat3_cast(slerpShortest(qa, qb, t)), a, lo, hi);
    }
    for (int k = 0; k < 3; ++k) out[euler + k] = result[k];
  }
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
