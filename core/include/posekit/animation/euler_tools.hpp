#pragma once
// The Euler angles of spherical and free joints across orders and along keys: re-solving a pose
// or an animation for joints whose Euler order changed (the skeleton comes from withEulerOrder,
// skeleton_builder.hpp), and the continuity filter that takes flips and whole turns out of
// rotation curves. Both keep the orientation at every key frame; between keys, curves in another
// order (or with other values) interpolate differently, as any Euler curve edit does.

#include <optional>
#include <span>

#include "posekit/animation/animation.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// For every spherical or free joint whose order differs between `from` and `to` (the same rig
// but for orders: same joint types and parameter layout), re-solves its three angles in `params`
// so the joint's rotation is unchanged: nearestEuler in the new order, nearest the old values,
// preferring angles inside `to`'s limits. Throws std::invalid_argument when the skeletons differ
// in shape or `params` does not have one value per parameter.
void reorderPose(const Skeleton& from, const Skeleton& to, std::span<float> params);

// The same for every key of those joints' rotation curves. A joint's three curves get keys at the
// union of their key frames (an angle without a key there is sampled at that frame, an
// unanimated one is its default in `from`), each re-solved nearest the previous key's new angles
// (the first key nearest its old ones), so the orientation at every key frame is the same and the
// curves stay continuous. Keys keep their interpolation, except that Bezier keys become Cubic
// (their handles were slopes of the old angles); a key added to a curve takes the interpolation of
// the first of rx, ry, rz that has a key at that frame. The new curves cycle when any old one did.
// Throws std::invalid_argument when the skeletons differ in shape or the animation is not theirs.
void reorderAnimation(const Skeleton& from, const Skeleton& to, Animation& animation);

struct EulerFilterResult {
  int keysChanged = 0;    // keys given other values (keys added so curves share frames not counted)
  int keysAdded = 0;      // keys added so a joint's three curves share frames
  int jointsChanged = 0;  // joints with at least one changed key
};

// The continuity filter, on the rotation curves of `joint` (every joint when nullopt): along the
// key frames, each key's angles become the equivalent angles nearest the previous key's
// (nearestEquivalentEuler: whole turns taken out, and the alternate solution where it is nearer;
// angles inside the limits beat angles outside them, so a locked axis stays locked). Revolute
// joints lose whole turns only. The orientation at every key frame is unchanged: a curve that
// changes gets keys at every key frame of its joint's three curves (sampled where it had none,
// taking the interpolation of the first curve with a key there, Bezier as Cubic), and Bezier
// handles follow their key (a middle angle flipped to pi - b flips its handles). Curves that do
// not change are left as they are. Throws std::invalid_argument when the animation is not the
// skeleton's, or `joint` is out of range.
EulerFilterResult filterEuler(const Skeleton& skeleton, Animation& animation,
                              std::optional<JointIndex> joint = std::nullopt);

}  // namespace posekit
