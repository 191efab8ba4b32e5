#pragma once
// glTF 2.0 export, as `.gltf` + `.bin` or one `.glb`: the skeleton as a node hierarchy (one node
// per joint, named after it, translation + rotation from its local transform T0 * M(q), no
// scale), a skin over every joint with inverse bind matrices of the default pose, the proxy boxes
// as one mesh rigidly skinned to it (24 vertices and 12 triangles per box, each vertex weighted 1
// to its joint, positions in bind-pose world space), and optionally an animation.
//
// Without an animation the nodes hold `pose`. With one they hold the animation's start frame,
// and one LINEAR animation samples every frame from start to end inclusive at time
// (frame - start) / fps, each sampled pose clamped to the limits as the editor shows it: a `rotation` channel for each animated revolute, spherical or free joint
// and a `translation` channel for each animated prismatic or free joint (the other part of such a
// joint's local transform never moves). Between frames a reader slerps, which is close to but not
// the curves' own interpolation. Left out: scale, morph targets, cameras, textures.
//
// Units are metres; glTF is Y up and right-handed like posekit, so nothing is converted.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/animation/animation.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

// A `.gltf` document in memory: the JSON text, and the bytes of the one buffer it refers to by
// the URI given to writeGltf.
struct GltfDocument {
  std::string json;
  std::string bin;
};

// The export as JSON + binary buffer, the buffer referred to as `binUri` (a relative URI, already
// percent-encoded). `animation` may be null. Throws std::invalid_argument when `pose` or
// `animation` was made for a different skeleton shape.
GltfDocument writeGltf(const Skeleton& skeleton, const Pose& pose, const Animation* animation,
                       std::string_view binUri);

// The export as the bytes of one `.glb` file (JSON and BIN chunks). Same checks as writeGltf;
// throws std::length_error when the result would exceed the 4 GiB a GLB can hold.
std::string writeGlb(const Skeleton& skeleton, const Pose& pose, const Animation* animation);

// Writes `path`: a `.glb` (extension in any case) as one binary file; anything else as the JSON
// plus `<stem>.bin` beside it. Each file is written atomically. Returns an error message naming
// the file, or nullopt. Throws std::invalid_argument as writeGltf does.
std::optional<std::string> saveGltfFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose, const Animation* animation);

// `text` with every byte outside RFC 3986's unreserved characters percent-encoded, for a file
// name used as a relative URI ("walk 1.bin" -> "walk%201.bin").
std::string percentEncodeUri(std::string_view text);

}  // namespace posekit::io
