#pragma once
// Mirroring a pose across the figure's plane of symmetry, x = 0 (left is +X).
//
// The mirror image of a posed figure conjugates every local transform by the reflection
// S = diag(-1, 1, 1): L' = S L S. A joint's counterpart (skeleton.mirror()) receives the
// parameters that make its local transform equal S L S of the source joint; for symmetric rest
// frames this is the familiar rule (rx kept, ry and rz negated, tx negated), and it stays exact
// when the rig's frames are not set up symmetrically, as long as the joint can express it.

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

enum class MirrorMode {
  LeftToRight,  // right-side joints take the mirrored values of their left counterparts
  RightToLeft,  // and the other way round
  Flip,         // swap the sides and mirror the centre joints: the whole pose seen in a mirror
};

// The mirrored pose, clamped to limits. Joints without a counterpart are left as they are,
// except in Flip mode, where centre joints (their own counterpart) are mirrored onto themselves.
Pose mirrorPose(const Skeleton& skeleton, const Pose& pose, MirrorMode mode);

}  // namespace posekit
