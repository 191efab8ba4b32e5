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

namespace {

// clampToLimits and clampEdited in one: `edited(p)` says whether DOF p is to be clamped (and a
// swing-twist joint with such a DOF projected, a mimic joint with such a leader or value set).
// Per-DOF limits first, then the cones, then the mimics, leaders before their followers, so each
// follower is set from a leader already final (a follower of a follower from its final leader)
// and clamped itself. With `ignoreLimits` a NaN still becomes the default and mimics still follow,
// unclamped.
template <typename Edited>
void clampDofs(const Skeleton& skeleton, std::span<float> params, bool ignoreLimits, Edited edited) {
  const auto clampParam = [&](int p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    float& value = params[static_cast<std::size_t>(p)];
    if (std::isnan(value)) value = limit.defaultValue;
    else if (!ignoreLimits) value = std::clamp(value, limit.min, limit.max);
  };
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    if (!skeleton.joint(skeleton.jointOfParam(p)).mimic && edited(p)) clampParam(p);
  }
  if (!ignoreLimits) {
    for (const JointDesc& joint : skeleton.joints()) {
      if (!joint.swingTwist) continue;
      bool turned = false;
      for (int a = 0; a < joint.paramCount() && !turned; ++a) turned = edited(joint.firstParam + a);
      if (turned) clampSwingTwist(joint, params);
    }
  }
  for (const JointIndex follower : skeleton.mimicOrder()) {
    const JointDesc& joint = skeleton.joint(follower);
    if (!edited(skeleton.joint(joint.mimic->leader).firstParam) && !edited(joint.firstParam)) continue;
    params[static_cast<std::size_t>(joint.firstParam)] = mimicValue(skeleton, joint, params);
    clampParam(joint.firstParam);
  }
}

}  // namespace

void clampToLimits(const Skeleton& skeleton, Pose& pose) {
  checkSize("clampToLimits", skeleton, pose);
  clampDofs(skeleton, pose.params, false, [](int) { return true; });
}

void clampEdited(const Skeleton& skeleton, std::span<const float> before, std::span<float> next, bool ignoreLimits) {
  const auto size = static_cast<std::size_t>(skeleton.paramCount());
  if (before.size() != size || next.size() != size) {
    throw std::invalid_argument("clampEdited: " + std::to_string(before.size()) + " and " + std::to_string(next.size()) +
                                " values, skeleton has " + std::to_string(size) + " parameters");
  }
  // `edited` reads `next` as it is being clamped: a DOF clamped back onto the value it had before
  // the edit no longer counts as edited for the cones and mimics that follow, just as a DOF the
  // edit set to its old value never did.
  clampDofs(skeleton, next, ignoreLimits, [&](int p) {
    return !(next[static_cast<std::size_t>(p)] == before[static_cast<std::size_t>(p)]);
  });
}

bool clampSwingTwist(const JointDesc& joint, std::span<float> params, std::span<const float> reference) {
  if (!joint.swingTwist) return false;
  const SwingTwistLimit& limit = *joint.swingTwist;
  const std::size_t first = static_cast<std::size_t>(joint.eulerParam());
  const glm::vec3 current(params[first], params[first + 1], params[first + 2]);
  const SwingTwistAngles angles = decomposeSwingTwist(limit, eulerToQuat(joint.order, current));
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
    if (!insideSwingTwist(*joint.swingTwist, decomposeSwingTwist(*joint.swingTwist, eulerToQuat(joint.order, angles)))) {
      return false;
    }
  }
  return true;
}

}  // namespace posekit
