#include "posekit/pose/randomize.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace posekit {

std::optional<std::pair<float, float>> randomRange(const Skeleton& skeleton, int param) {
  const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(param));
  if (joint.mimic) return std::nullopt;  // follows its leader
  const ParamLimit& limit = skeleton.paramLimit(param);
  const bool hasMin = std::isfinite(limit.min), hasMax = std::isfinite(limit.max);
  if (joint.paramKind(param - joint.firstParam) == ParamKind::Length) {
    if (!hasMin || !hasMax) return std::nullopt;  // no sensible range for an unlimited slide
    return std::pair(limit.min, limit.max);
  }
  constexpr float kTurn = 2.0f * kRandomAngleRange;
  float lo = limit.min, hi = limit.max;
  if (!hasMin) lo = hasMax && limit.max < -kRandomAngleRange ? limit.max - kTurn : -kRandomAngleRange;
  if (!hasMax) hi = hasMin && limit.min > kRandomAngleRange ? limit.min + kTurn : kRandomAngleRange;
  return std::pair(lo, hi);
}

std::vector<int> randomizeScope(const Skeleton& skeleton, std::optional<JointIndex> joint, bool subtree) {
  std::vector<int> params;
  if (!joint) {
    params.resize(static_cast<std::size_t>(skeleton.paramCount()));
    for (int p = 0; p < skeleton.paramCount(); ++p) params[static_cast<std::size_t>(p)] = p;
    return params;
  }
  if (*joint < 0 || *joint >= skeleton.jointCount()) {
    throw std::invalid_argument("randomizeScope: joint " + std::to_string(*joint) + " is out of range (" +
                                std::to_string(skeleton.jointCount()) + " joints)");
  }
  // Parents come before children, so one forward pass marks the subtree.
  std::vector<char> inScope(static_cast<std::size_t>(skeleton.jointCount()), 0);
  inScope[static_cast<std::size_t>(*joint)] = 1;
  if (subtree) {
    for (JointIndex i = *joint + 1; i < skeleton.jointCount(); ++i) {
      const JointIndex parent = skeleton.joint(i).parent;
      if (parent != kNoParent && inScope[static_cast<std::size_t>(parent)]) inScope[static_cast<std::size_t>(i)] = 1;
    }
  }
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    if (!inScope[static_cast<std::size_t>(i)]) continue;
    const JointDesc& desc = skeleton.joint(i);
    for (int p = 0; p < desc.paramCount(); ++p) params.push_back(desc.firstParam + p);
  }
  std::sort(params.begin(), params.end());
  return params;
}

void randomizePose(const Skeleton& skeleton, std::uint32_t seed, std::span<const int> params, Pose& pose) {
  if (static_cast<int>(pose.params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument("randomizePose: pose has " + std::to_string(pose.params.size()) + " values, skeleton has " +
                                std::to_string(skeleton.paramCount()) + " parameters");
  }
  std::mt19937 generator(seed);
  std::vector<char> touched(static_cast<std::size_t>(skeleton.paramCount()), 0);
  for (const int p : params) {
    if (p < 0 || p >= skeleton.paramCount()) {
      throw std::invalid_argument("randomizePose: parameter " + std::to_string(p) + " is out of range (" +
                                  std::to_string(skeleton.paramCount()) + " parameters)");
    }
    touched[static_cast<std::size_t>(p)] = 1;
    const auto range = randomRange(skeleton, p);
    if (!range) continue;
    // 24 bits: every u is a float, and (draw >> 8) / 2^24 is exact in double.
    const double u = static_cast<double>(generator() >> 8) / 16777216.0;
    const double lo = range->first, hi = range->second;
    const float value = static_cast<float>(lo + u * (hi - lo));
    pose.params[static_cast<std::size_t>(p)] = std::clamp(value, range->first, range->second);
  }
  // A joint with a swing cone and twist range whose angles were drawn goes onto them (its angles
  // are drawn without per-angle limits, so most draws land outside).
  for (const JointDesc& joint : skeleton.joints()) {
    if (joint.swingTwist && touched[static_cast<std::size_t>(joint.firstParam)]) clampSwingTwist(joint, pose.params);
  }
  // Only followers of a leader in scope (or of such a follower) move: nothing outside the scope does.
  for (const JointIndex follower : skeleton.mimicOrder()) {
    const JointDesc& joint = skeleton.joint(follower);
    const Mimic& mimic = *joint.mimic;
    const auto leader = static_cast<std::size_t>(skeleton.joint(mimic.leader).firstParam);
    if (!touched[leader]) continue;
    touched[static_cast<std::size_t>(joint.firstParam)] = 1;
    float& value = pose.params[static_cast<std::size_t>(joint.firstParam)];
    value = mimic.multiplier * pose.params[leader] + mimic.offset;
    const ParamLimit& limit = skeleton.paramLimit(joint.firstParam);
    value = std::clamp(value, limit.min, limit.max);
  }
}

}  // namespace posekit
