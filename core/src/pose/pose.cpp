#include "posekit/pose/pose.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace posekit {
namespace {

void checkSize(const char* function, const Skeleton& skeleton, const Pose& pose) {
  if (static_cast<int>(pose.params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument(std::string(function) + ": pose has " +
                                std::to_string(pose.params.size()) + " values, skeleton has " +
                                std::to_string(skeleton.paramCount()) + " parameters");
  }
}

// A mimic joint's value from its leader's current one.
float mimicValue(const Skeleton& skeleton, const JointDesc& follower, std::span<const float> params) {
  const Mimic& mimic = *follower.mimic;
  return mimic.multiplier * params[static_cast<std::size_t>(skeleton.joint(mimic.leader).firstParam)] + mimic.offset;
}

}  // namespace

Pose defaultPose(const Skeleton& skeleton) {
  Pose pose;
  pose.params.resize(skeleton.paramCount());
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    pose.params[p] = skeleton.paramLimit(p).defaultValue;
  }
  return pose;
}

void applyMimic(const Skeleton& skeleton, std::span<float> params) {
  for (const JointIndex follower : skeleton.mimicOrder()) {
    const JointDesc& joint = skeleton.joint(follower);
    params[static_cast<std::size_t>(joint.firstParam)] = mimicValue(skeleton, joint, params);
  }
}

void clampToLimits(const Skeleton& skeleton, Pose& pose) {
  checkSize("clampToLimits", skeleton, pose);
  const auto clampParam = [&](int p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    float& value = pose.params[static_cast<std::size_t>(p)];
    value = std::isnan(value) ? limit.defaultValue : std::clamp(value, limit.min, limit.max);
  };
  for (int p = 0; p < skeleton.paramCount(); ++p) clampParam(p);
  for (const JointDesc& joint : skeleton.joints()) clampSwingTwist(joint, pose.params);
  // Leaders come before their followers, so each follower is set from a leader already clamped
  // (a follower of a follower from its clamped leader), then clamped itself.
  for (const JointIndex follower : skeleton.mimicOrder()) {
    const JointDesc& joint = skeleton.joint(follower);
    pose.params[static_cast<std::size_t>(joint.firstParam)] = mimicValue(skeleton, joint, pose.params);
    clampParam(joint.firstParam);
  }
}

bool clampSwingTwist(const JointDesc& joint, std::span<float> params, std::span<const float> reference) {
  if (!joint.swingTwist) return false;
  const SwingTwistLimit& limit = *joint.swingTwist;
  const std::size_t first = static_cast<std::size_t>(joint.eulerParam());
  const glm::vec3 current(params[first], params[first + 1], params[first + 2]);
  const SwingTwistAngles angles = decomposeSwingTwist(limit, eulerToMatrix(joint.order, current));
  if (insideSwingTwist(limit, angles)) return false;
  const glm::mat3 clamped = composeSwingTwist(limit, clampSwingTwistAngles(limit, angles));
  const glm::vec3 near = reference.empty() ? current : glm::vec3(reference[first], reference[first + 1], reference[first + 2]);
  const glm::vec3 next = nearestEuler(joint.order, clamped, near);
  for (int k = 0; k < 3; ++k) params[first + k] = next[k];
  return true;
}

bool withinLimits(const Skeleton& skeleton, const Pose& pose) {
  checkSize("withinLimits", skeleton, pose);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    if (!(pose.params[p] >= limit.min && pose.params[p] <= limit.max)) return false;
  }
  for (const JointDesc& joint : skeleton.joints()) {
    if (!joint.swingTwist) continue;
    const std::size_t first = static_cast<std::size_t>(joint.eulerParam());
    const glm::vec3 angles(pose.params[first], pose.params[first + 1], pose.params[first + 2]);
    if (!insideSwingTwist(*joint.swingTwist, decomposeSwingTwist(*joint.swingTwist, eulerToMatrix(joint.order, angles)))) {
      return false;
    }
  }
  return true;
}

}  // namespace posekit
