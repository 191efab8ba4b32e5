#pragma once
// BVH, the motion-capture exchange format: a HIERARCHY of joints with OFFSETs and CHANNELS, then
// MOTION, one row of channel values per frame (degrees, file length units).
//
// Reading. Each joint's local transform is Translate(OFFSET + position channels) times its
// rotation channels multiplied in the order listed: "CHANNELS 3 Zrotation Xrotation Yrotation"
// means R = Rz·Rx·Ry, so y reaches the vector first, which is our order "YXZ" (the listing
// reversed). Joint types come from the channels:
//   no channels                      fixed
//   one rotation                     revolute about that axis
//   one position (not with rotation) prismatic along that axis
//   two or three rotations           spherical (an axis without a channel is locked at 0)
//   positions with rotations, or     free (channels it lacks are locked at 0)
//   two or three positions
// Position channels must come before rotation channels. An `End Site` becomes a fixed joint named
// `<parent>_end`, so the last bone keeps its length. The animation has one linear key per frame
// on every channel; frame i is at frame i, fps = 1 / Frame Time. Unless the options say not to, the
// rotation curves then go through the Euler continuity filter (the angles change, never the
// orientation at a frame).
//
// Writing. Every joint's local transform T0·M(q) is written as BVH reads it back: joints with
// position channels (the root; free and prismatic joints) get OFFSET 0 0 0 and their whole
// translation in the channels, so readers that add the channels to OFFSET and readers that replace
// OFFSET with them (Blender) agree. Every joint that rotates (revolute, spherical and free
// joints; any joint with a rest rotation) and every joint with position channels (Assimp reads
// positions only from six-channel joints) gets all three rotation channels, in the joint's
// Euler order for spherical and free joints and "XYZ" otherwise, with the rest rotation baked in.
// A leaf joint gets an End Site that continues its bone by a quarter of its length, except a fixed
// leaf named `<parent>_end` without rest rotation, which is written back as the End Site it was.
// Joint names have any whitespace replaced by '_'.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/animation/animation.hpp"
#include "posekit/io/load_error.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

struct BvhReadOptions {
  // Multiplies every OFFSET and position channel (a file in centimetres: 0.01). Finite, above 0.
  double scale = 1.0;
  // The file's position channels replace OFFSET rather than add to it, as Blender reads and
  // writes them: each offset component with a position channel is taken as 0.
  bool positionsReplaceOffset = false;
  // Runs the Euler continuity filter (filterEuler, animation/euler_tools.hpp) over the motion:
  // exporters write every frame's angles in (-180, 180], so a joint turning past 180 degrees jumps
  // by a turn, or flips to the order's other solution. The filter keeps every frame's orientation.
  bool eulerFilter = true;
};

struct BvhFigure {
  Skeleton skeleton;
  Animation animation;  // one key per frame; frames 0 .. Frames - 1
};

// Errors name the line and column: "walk.bvh:57:3: expected "OFFSET", found "CHANNELS"". Frame-row
// errors point at the offending value, or just past a row's last value when values are missing.
LoadResult<BvhFigure> readBvh(std::string_view text, std::string_view displayName,
                            const BvhReadOptions& options = {});
// Reads the file as readBvh reads its text, with the same errors and warnings, but never holds
// the whole text: the MOTION rows come in chunks of `chunkBytes` (tests pass tiny ones), each
// row parsed straight into the float columns.
inline constexpr std::size_t kBvhReadChunkBytes = std::size_t{2} << 20;
LoadResult<BvhFigure> loadBvhFile(const std::filesystem::path& path, const BvhReadOptions& options = {},
                                  std::size_t chunkBytes = kBvhReadChunkBytes);
// The figure's skeleton alone, as loadBvhFile would build it, from the HIERARCHY at the file's
// head (the MOTION rows are not read, nor checked): for sizing a figure before reading it whole.
LoadResult<Skeleton> loadBvhSkeleton(const std::filesystem::path& path, const BvhReadOptions& options = {});

// Every frame from the animation's start to its end, in whole frames (start, start + 1, ...), each
// clamped to the joint limits as the app plays it.
std::string writeBvh(const Skeleton& skeleton, const Animation& animation);
// One frame; Frame Time is 1 / fps.
std::string writeBvh(const Skeleton& skeleton, const Pose& pose, double fps = 30.0);

// The animation when there is one, else the pose. Returns an error naming the file, or nullopt.
std::optional<std::string> saveBvhFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                       const Pose& pose, const Animation* animation);

}  // namespace posekit::io
