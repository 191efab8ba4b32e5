#pragma once
// Lint: what is legal in a pose or animation file but wrong or risky for the figure, one line per
// problem. Errors: values that are not finite numbers, and values outside a DOF's limits (for
// animations at each key, and at the frames exports and playback sample between keys).
// Warnings: Euler joints near gimbal lock (the middle angle within kGimbalLintDegrees of +-90),
// proxy boxes of joints more than two links apart (not parent and child, grandparent and
// grandchild, or siblings) sunk into each other by more than half the thinner box's thinnest
// edge (and at least kBoxLintTolerance), by the separating-axis test; an odd frame rate
// or frame range, keys outside the range, and what BVH export cannot express (a rest rotation,
// which it bakes into the rotation channels; a revolute axis off the coordinate axes; names with
// whitespace). Values are read as the file holds them: nothing is clamped first.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/animation/animation.hpp"
#include "posekit/io/load_error.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

inline constexpr float kGimbalLintDegrees = 5.0f;
// Boxes overlapping by less than this (metres) only touch, however thin they are.
inline constexpr float kBoxLintTolerance = 0.002f;

enum class LintSeverity : unsigned char { Warning, Error };

struct LintProblem {
  std::string subject;           // JOINT, JOINT.DOF, or the animation's field ("fps", "range")
  JointIndex joint = kNoParent;  // the joint to select for it, when there is one
  std::optional<double> frame;   // the frame, for an animation's problem at one
  LintSeverity severity = LintSeverity::Warning;
  std::string message;

  // "elbow_l.angle frame 12: error: 170 deg is above the maximum 150 deg"
  std::string toString() const;
};

bool hasErrors(std::span<const LintProblem> problems);

// The rig's own problems (BVH export hazards), in skeleton order.
std::vector<LintProblem> lintRig(const Skeleton& skeleton);
// The rig's, then a pose's (params as they are: not clamped).
std::vector<LintProblem> lintPose(const Skeleton& skeleton, const Pose& pose);
// The rig's, then an animation's: its keys, and every frame it plays (start, start + 1, ... to
// end, and each key's frame in between). Problems lasting several sampled frames are one line,
// at the frame where they are worst, naming the frames they span.
std::vector<LintProblem> lintAnimation(const Skeleton& skeleton, const Animation& animation);

// The same on file text, read without clamping. Values a finite float cannot hold (null, as
// JavaScript writes NaN and infinities, or a number beyond float range) are reported and left
// out; anything else the readers refuse is the reader's error (then no problems are returned).
LoadResult<std::vector<LintProblem>> lintPoseText(std::string_view text, std::string_view displayName,
                                                  const Skeleton& skeleton);
LoadResult<std::vector<LintProblem>> lintAnimationText(std::string_view text, std::string_view displayName,
                                                       const Skeleton& skeleton);

}  // namespace posekit::io
