#pragma once
// Random poses from a seed, the same on every platform: std::mt19937 (its output is fixed by the
// C++ standard) with our own mapping to a range, not std::uniform_real_distribution (whose output
// differs between standard libraries).
//
// Each sampled DOF takes one draw, in ascending parameter order: u = (draw >> 8) / 2^24, a float
// in [0, 1) with 24 random bits, and value = lo + u * (hi - lo) in double, rounded to float and
// kept inside [lo, hi]. The range is the DOF's limits; an unlimited end of an angle is -180 or
// +180 degrees (or 360 degrees beyond the finite end when that end lies past 180). A translation
// with an unlimited end is kept as it is and takes no draw; so is a mimic joint, which follows
// its leader. Spherical and free joints are sampled per Euler angle within each angle's limits
// (not uniformly over orientations).

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "posekit/math/conventions.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// An unlimited angle is sampled in [-kRandomAngleRange, kRandomAngleRange] (radians).
inline constexpr float kRandomAngleRange = kPiF;

// The range [lo, hi] parameter `param` is sampled from, or nullopt when randomizing keeps it.
std::optional<std::pair<float, float>> randomRange(const Skeleton& skeleton, int param);

// The parameters of `joint` (with `subtree`, also of every joint below it), or of every joint
// when `joint` is nullopt, ascending. Throws std::invalid_argument on a joint out of range.
std::vector<int> randomizeScope(const Skeleton& skeleton, std::optional<JointIndex> joint, bool subtree);

// Writes a random value into each of `params` (ascending, as randomizeScope gives them) from
// `seed`, projects each joint with a swing cone and twist range among them onto those
// (clampSwingTwist), then sets the mimic joints whose leader is among `params` from it (clamped to their
// limits). Other parameters keep their values. Throws std::invalid_argument on a size mismatch or a bad parameter.
void randomizePose(const Skeleton& skeleton, std::uint32_t seed, std::span<const int> params, Pose& pose);

}  // namespace posekit
