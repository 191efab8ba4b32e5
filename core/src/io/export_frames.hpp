#pragma once
// The frames every export writes, in one place: an animation's whole frames from start to end,
// each sampled and clamped to the limits as the app plays it, or a pose as its one frame.

#include <cmath>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit::io::detail {

// start, start + 1, ... up to end: floor(end - start) + 1 frames; a pose is one.
inline long exportFrameCount(const Animation* animation) {
  return animation ? static_cast<long>(std::floor(animation->end() - animation->start())) + 1 : 1;
}

// Calls visit(index, frame, pose, fk) for every frame, fk holding that pose's local and world
// transforms. Without an animation: `pose` itself (as given, not clamped) at frame 0.
template <typename Visit>
void forEachExportFrame(const Skeleton& skeleton, const Pose& pose, const Animation* animation, Visit&& visit) {
  FkBuffers fk(skeleton);
  if (!animation) {
    computeForwardKinematics(skeleton, pose, fk);
    visit(0L, 0.0, pose, static_cast<const FkBuffers&>(fk));
    return;
  }
  Pose sampled = defaultPose(skeleton);
  AnimationCursor cursor(*animation);
  const long frames = exportFrameCount(animation);
  for (long i = 0; i < frames; ++i) {
    const double frame = animation->start() + static_cast<double>(i);
    sampleAnimation(skeleton, *animation, frame, sampled.params, cursor);
    clampToLimits(skeleton, sampled);  // as the app plays it
    computeForwardKinematics(skeleton, sampled, fk);
    visit(i, frame, static_cast<const Pose&>(sampled), static_cast<const FkBuffers&>(fk));
  }
}

}  // namespace posekit::io::detail
