#pragma once
// The frames every export writes, in one place: an animation's whole frames from start to end,
// each sampled and clamped to the limits as the app plays it, or a pose as its one frame.

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit::io::detail {

// start, start + 1, ... up to end: floor(end - start) + 1 frames; a pose is one.
inline long exportFrameCount(const Animation* animation) {
  return animation ? static_cast<long>(std::floor(animation->end() - animation->start())) + 1 : 1;
}

// clampToLimits for the sampled frames of one animation, bit for bit, minus the work that
// provably changes nothing (an export clamps every frame, and on a clip inside its limits the
// clamp was the largest cost after FK):
// - a DOF whose curve's values all lie within its limits (the curve's range: its keys' values for
//   Step, Linear and Cubic segments, which stay within their two keys, and the handles' values
//   too for Bezier ones; a sampled curve's samples; an unanimated DOF's default), with a margin
//   of 1e-5 of the values' size for rounding in the interpolation, is not clamped;
// - a swing-twist joint is not projected on a frame whose three angles' magnitudes add up to no
//   more than its smallest cone half-angle and twist bound: the joint's rotation angle is at
//   most that sum, and its swing and twist angles at most its rotation angle, so it is inside
//   (and clampSwingTwist, whose inside test has 1e-5 rad of slack, would keep it bit for bit);
//   past that, nor on a frame whose swing and twist bounds without arc tangents (2 atan(x) <= 2x)
//   put it inside with 1e-4 rad to spare; only the rest get clampSwingTwist's exact test.
// Quaternion-mode joints' DOFs are always clamped; a skeleton with mimic joints runs
// clampToLimits itself. The cones a frame tests get their quaternions from one batch of
// half-angle sines (apply() keeps that scratch, so one ExportClamp serves one thread).
class ExportClamp {
 public:
  ExportClamp(const Skeleton& skeleton, const Animation& animation);
  // `pose`: the animation sampled at a frame (sampleAnimation); clamped in place.
  void apply(Pose& pose) const;

 private:
  struct Cone {
    const JointDesc* joint;
    int firstAngle;
    float bound;  // sum of |angles| at or below which the joint is inside its limits
    std::array<glm::vec3, 2> axes;  // the swing axes A and B
  };
  const Skeleton& skeleton_;
  bool whole_ = false;       // mimic joints: clampToLimits as it is
  struct Clamped {
    int param;
    ParamLimit limit;
  };
  std::vector<Clamped> clamped_;  // the DOFs clamped every frame, with their limits
  std::vector<Cone> cones_;
  // apply()'s scratch: the cones it tests exactly on a frame, their half angles' sines and cosines.
  mutable std::vector<std::size_t> pendingCones_;
  mutable std::vector<float> coneHalves_;
};

// Calls visit(index, frame, pose) for every frame of `animation`, sampled and clamped to the
// limits as the app plays it; no FK (for exports that compute only what they write).
template <typename Visit>
void forEachExportPose(const Skeleton& skeleton, const Animation& animation, Visit&& visit) {
  Pose sampled = defaultPose(skeleton);
  AnimationCursor cursor(animation);
  const ExportClamp clamp(skeleton, animation);
  const long frames = exportFrameCount(&animation);
  for (long i = 0; i < frames; ++i) {
    const double frame = animation.start() + static_cast<double>(i);
    sampleAnimation(skeleton, animation, frame, sampled.params, cursor);
    clamp.apply(sampled);  // as the app plays it: clampToLimits
    visit(i, frame, static_cast<const Pose&>(sampled));
  }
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
  forEachExportPose(skeleton, *animation, [&](long i, double frame, const Pose& sampled) {
    computeForwardKinematics(skeleton, sampled, fk);
    visit(i, frame, sampled, static_cast<const FkBuffers&>(fk));
  });
}

}  // namespace posekit::io::detail
