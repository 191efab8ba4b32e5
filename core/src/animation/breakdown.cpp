#include "posekit/animation/breakdown.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "posekit/pose/slerp_joint.hpp"

namespace posekit {

std::optional<BreakdownKeys> breakdownKeys(const Skeleton& skeleton, const Animation& animation, JointIndex joint,
                                           double frame) {
  if (joint < 0 || joint >= skeleton.jointCount()) {
    throw std::invalid_argument("breakdownKeys: joint " + std::to_string(joint) + " out of range (" +
                                std::to_string(skeleton.jointCount()) + " joints)");
  }
  if (animation.paramCount() != skeleton.paramCount()) {
    throw std::invalid_argument("breakdownKeys: the animation was made for another skeleton");
  }
  const JointDesc& desc = skeleton.joint(joint);
  std::optional<double> previous, next;
  for (int p = desc.firstParam; p < desc.firstParam + desc.paramCount(); ++p) {
    const Curve* curve = animation.curve(p);
    if (!curve) continue;
    // Binary searches (a sampled curve has a key every frame): the UI asks every frame.
    const std::size_t before = curve->keysBefore(frame), through = curve->keysThrough(frame);
    if (before > 0 && (!previous || curve->keyFrame(before - 1) > *previous)) previous = curve->keyFrame(before - 1);
    if (through < curve->keyCount() && (!next || curve->keyFrame(through) < *next)) next = curve->keyFrame(through);
  }
  if (!previous || !next) return std::nullopt;
  return BreakdownKeys{*previous, *next};
}

Pose breakdownPose(const Skeleton& skeleton, const Animation& animation, const Pose& current, double frame, float t,
                   std::span<const JointIndex> joints, bool applyLimits) {
  if (static_cast<int>(current.params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument("breakdownPose: the pose has " + std::to_string(current.params.size()) +
                                " values, the skeleton has " + std::to_string(skeleton.paramCount()) + " parameters");
  }
  std::vector<JointIndex> all;
  if (joints.empty()) {
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) all.push_back(j);
    joints = all;
  }
  // The keyed poses, sampled once per key frame (most joints share theirs).
  std::vector<std::pair<double, Pose>> sampled;
  const auto keyedPose = [&](double keyFrame) -> const Pose& {
    for (const auto& [f, pose] : sampled) {
      if (f == keyFrame) return pose;
    }
    sampled.emplace_back(keyFrame, samplePose(skeleton, animation, keyFrame));
    return sampled.back().second;
  };
  Pose result = current;
  std::vector<float> from, to;
  for (const JointIndex j : joints) {
    const std::optional<BreakdownKeys> keys = breakdownKeys(skeleton, animation, j, frame);
    if (!keys) continue;
    const JointDesc& joint = skeleton.joint(j);
    const auto first = static_cast<std::size_t>(joint.firstParam);
    const auto n = static_cast<std::size_t>(joint.paramCount());
    const Pose& previous = keyedPose(keys->previous);
    from.assign(previous.params.begin() + static_cast<std::ptrdiff_t>(first),
                previous.params.begin() + static_cast<std::ptrdiff_t>(first + n));
    const Pose& next = keyedPose(keys->next);  // may move `previous` (the vector grows): read it first
    to.assign(next.params.begin() + static_cast<std::ptrdiff_t>(first), next.params.begin() + static_cast<std::ptrdiff_t>(first + n));
    for (std::size_t p = 0; p < n; ++p) {
      const int param = joint.firstParam + static_cast<int>(p);
      if (animation.channelOf(param) < 0 && !animation.viaQuaternion(param)) from[p] = to[p] = current.params[first + p];
    }
    slerpJointValues(joint, from, to, t, std::span(result.params).subspan(first, n));
  }
  if (applyLimits) clampToLimits(skeleton, result);
  else applyMimic(skeleton, result.params);
  return result;
}

}  // namespace posekit
