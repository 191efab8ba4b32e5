#include "posekit/pose/slerp_joint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "posekit/math/euler.hpp"

namespace posekit {
namespace {

// The slerp of unit quaternions q0 and q1 along the shorter arc at weight t; the same formula
// continues the great circle for t outside [0, 1] (extrapolation). Nearly parallel ends blend
// linearly and renormalize, where the sine's division would lose its precision.
glm::quat slerpExtrapolated(const glm::quat& q0, glm::quat q1, float t) {
  float cosine = glm::dot(q0, q1);
  if (cosine < 0.0f) {  // the same rotation on q0's side of the sphere: the shorter arc
    q1 = -q1;
    cosine = -cosine;
  }
  const float angle = std::acos(std::min(cosine, 1.0f));
  const float sine = std::sin(angle);
  if (sine < 1e-5f) return glm::normalize(q0 * (1.0f - t) + q1 * t);
  return glm::normalize(q0 * (std::sin((1.0f - t) * angle) / sine) + q1 * (std::sin(t * angle) / sine));
}

}  // namespace

void slerpJointValues(const JointDesc& joint, std::span<const float> from, std::span<const float> to, float t,
                      std::span<float> out, EulerNearest nearest) {
  const auto count = static_cast<std::size_t>(joint.paramCount());
  if (from.size() != count || to.size() != count || out.size() != count) {
    throw std::invalid_argument("slerpJointValues: joint '" + joint.name + "' has " + std::to_string(count) +
                                " values, given " + std::to_string(from.size()) + ", " + std::to_string(to.size()) +
                                " and " + std::to_string(out.size()));
  }
  // The ends exactly: a breakdown at 0 % or 100 % is the key, not a float's rounding of it.
  if (t == 0.0f || (t == 1.0f && nearest == EulerNearest::Blend)) {
    const std::span<const float> end = t == 0.0f ? from : to;
    if (end.data() != out.data()) std::copy(end.begin(), end.end(), out.begin());
    return;
  }
  const int euler = traits(joint.type).eulerStart;
  // Read both ends' angles before writing: out may alias from or to.
  glm::vec3 e0{0.0f}, e1{0.0f};
  if (euler >= 0) {
    for (int a = 0; a < 3; ++a) {
      e0[a] = from[static_cast<std::size_t>(euler + a)];
      e1[a] = to[static_cast<std::size_t>(euler + a)];
    }
  }
  for (std::size_t p = 0; p < count; ++p) out[p] = from[p] + (to[p] - from[p]) * t;
  if (euler < 0) return;
  glm::vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = joint.limits[static_cast<std::size_t>(euler + a)].min;
    hi[a] = joint.limits[static_cast<std::size_t>(euler + a)].max;
  }
  glm::vec3 angles;
  if (t == 1.0f) {  // EulerNearest::From: `to`'s own orientation, on `from`'s branch
    angles = nearestEquivalentEuler(joint.order, e1, e0, lo, hi);
  } else {
    const glm::quat q0 = glm::normalize(glm::quat_cast(eulerToMatrix(joint.order, e0)));
    const glm::quat q1 = glm::normalize(glm::quat_cast(eulerToMatrix(joint.order, e1)));
    const glm::quat q = slerpExtrapolated(q0, q1, t);
    // Blend: nearest the linear blend (what out holds now), continuous with both ends, as
    // sampling a quaternion joint resolves its slerp. From: nearest where the joint starts.
    const glm::vec3 blend(out[static_cast<std::size_t>(euler)], out[static_cast<std::size_t>(euler + 1)],
                          out[static_cast<std::size_t>(euler + 2)]);
    angles = nearestEuler(joint.order, glm::mat3_cast(q), nearest == EulerNearest::Blend ? blend : e0, lo, hi);
  }
  for (int a = 0; a < 3; ++a) out[static_cast<std::size_t>(euler + a)] = angles[a];
}

Pose pushRelaxPose(const Skeleton& skeleton, const Pose& pose, float factor, std::span<const JointIndex> joints,
                   bool applyLimits) {
  if (static_cast<int>(pose.params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument("pushRelaxPose: the pose has " + std::to_string(pose.params.size()) +
                                " values, the skeleton has " + std::to_string(skeleton.paramCount()) + " parameters");
  }
  for (const JointIndex j : joints) {
    if (j < 0 || j >= skeleton.jointCount()) {
      throw std::invalid_argument("pushRelaxPose: joint " + std::to_string(j) + " out of range (" +
                                  std::to_string(skeleton.jointCount()) + " joints)");
    }
  }
  const Pose rest = defaultPose(skeleton);
  Pose result = pose;
  const auto blend = [&](JointIndex j) {
    const JointDesc& joint = skeleton.joint(j);
    const auto first = static_cast<std::size_t>(joint.firstParam);
    const auto n = static_cast<std::size_t>(joint.paramCount());
    slerpJointValues(joint, std::span(rest.params).subspan(first, n), std::span(pose.params).subspan(first, n), factor,
                     std::span(result.params).subspan(first, n));
  };
  if (joints.empty()) {
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) blend(j);
  } else {
    for (const JointIndex j : joints) blend(j);
  }
  if (applyLimits) clampToLimits(skeleton, result);
  else applyMimic(skeleton, result.params);
  return result;
}

}  // namespace posekit
