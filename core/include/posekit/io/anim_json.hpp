#pragma once
// Animation files, "posekit-anim" version 1, read against a skeleton: the frame rate, start and
// end frames, per-joint rotation interpolation, and one channel of keys per animated DOF, named by
// joint and DOF. Values (and Bezier handle value offsets) in degrees and metres; frames may be
// fractional.
//
//   {"format": "posekit-anim", "version": 1, "rig": "human", "fps": 30, "start": 0, "end": 48,
//    "rotation_interpolation": {"upper_arm_l": "quaternion"},
//    "channels": [{"joint": "knee_l", "dof": "angle", "extrapolation": "hold", "keys": [
//      {"frame": 0, "value": 0, "interp": "linear"},
//      {"frame": 24, "value": 60, "interp": "bezier", "in": [-8, 0], "out": [8, 0]},
//      {"frame": 48, "value": 0}]}]}
//
// Defaults: "interp" linear, "in"/"out" [0, 0], "extrapolation" hold, "rotation_interpolation"
// euler for every joint. Keys may come in any order and are sorted; two on one frame are an
// error. Unknown joints and DOFs, a DOF animated twice, fps <= 0, end < start and quaternion mode
// on a joint without Euler angles are errors; a "rig" naming another rig, and a quaternion joint
// whose rx, ry and rz keys are on different frames, are warnings. Nothing is clamped to limits.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/animation/animation.hpp"
#include "posekit/io/load_error.hpp"

namespace posekit::io {

LoadResult<Animation> readAnimation(std::string_view text, std::string_view displayName, const Skeleton& skeleton);
LoadResult<Animation> loadAnimationFile(const std::filesystem::path& path, const Skeleton& skeleton);

// What an animation file says without its rig (posekit validate with no rig to check against).
struct AnimationOutline {
  std::string rig;                  // the "rig" field, empty when absent
  double fps = 0.0;
  double start = 0.0;
  double end = 0.0;
  int channelCount = 0;
  int keyCount = 0;
  std::vector<std::string> joints;  // the joints the channels name, each once, in file order
};

// Checks everything readAnimation checks that needs no rig: the header and fields, fps > 0,
// end >= start, every key (no two on one frame), interpolation and extrapolation names, and no
// joint.dof animated twice. Joint and DOF names and the joints of "rotation_interpolation" are
// not checked: that needs the rig.
LoadResult<AnimationOutline> readAnimationOutline(std::string_view text, std::string_view displayName);

// The animation as JSON text, channels in skeleton parameter order; reading it back gives an
// equal animation (every key bit for bit).
std::string writeAnimation(const Skeleton& skeleton, const Animation& animation);
std::optional<std::string> saveAnimationFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                             const Animation& animation);

}  // namespace posekit::io
