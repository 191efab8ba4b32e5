#pragma once
// Pose thumbnails: how one is framed and drawn (shared by `posekit thumbnails` and the window's
// Poses panel, so both make the same picture), and where it is cached.
//
// A thumbnail is cached as CACHE/STEM.KEY.png, KEY the 16 hex digits of thumbnailKey: a hash of
// the pose file's bytes, the rig (its posekit-rig text) and the size. A changed pose or rig gives
// another key, so a stale picture is never shown; writing the new one removes the old ones of that
// pose (removeStaleThumbnails).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <span>
#include <string_view>

#include <glm/mat4x4.hpp>

#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/image.hpp"
#include "scene/scene_style.hpp"

namespace posekit::scene {

inline constexpr int kThumbnailSize = 256;  // pixels each way, the default

// FNV-1a (64 bit) over the pose file, the rig text and the size, with a format version mixed in.
std::uint64_t thumbnailKey(std::string_view poseFileText, std::string_view rigText, int width, int height);

// CACHE/STEM.KEY.png for the pose file `pose`.
std::filesystem::path thumbnailPath(const std::filesystem::path& cache, const std::filesystem::path& pose, std::uint64_t key);

// scene::writePng at zlib level 2 instead of stb's 8: a thumbnail writes in about a third of the
// time, the file a few percent larger.
std::optional<std::string> writeThumbnail(const std::filesystem::path& png, const Image& image);

// Removes every CACHE/STEM.KEY.png of `pose` but the one for `key` (errors are ignored).
void removeStaleThumbnails(const std::filesystem::path& cache, const std::filesystem::path& pose, std::uint64_t key);
// Removes every one of them (a pose renamed or deleted).
void removeThumbnails(const std::filesystem::path& cache, const std::filesystem::path& pose);

// The three-quarter view framed on the posed figure's boxes, for an image of this size.
OrbitCamera thumbnailCamera(const Skeleton& skeleton, std::span<const glm::mat4> world, int width, int height);

// No grid, no selection, the dark palette.
SceneOptions thumbnailOptions();

}  // namespace posekit::scene
