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
    // Binary searches in the sorted key frames (a sampled curve has one every frame): the UI asks
    // every frame, of long imported clips too.
    const std::size_t count = curve->keyCount();
    std::size_t lo = 0, hi = count;  // the first key at or after frame - tolerance
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (curve->keyFrame(mid) < frame - kFrameTolerance) lo = mid + 1;
      else hi = mid;
    }
    if (lo > 0 && (!previous || curve->keyFrame(lo - 1) > *previous)) previous = curve->keyFrame(lo - 1);
    hi = count;  // the first key after frame + tolerance
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (!(frame + kFrameTolerance < curve->keyFrame(mid))) lo = mid + 1;
      else hi = mid;
    }
    if (lo < count && (!next || curve->keyFrame(lo) < *next)) next = curve->keyFrame(lo);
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
