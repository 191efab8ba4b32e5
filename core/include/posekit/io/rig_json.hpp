#pragma once
// Rig files, "posekit-rig" version 1: the skeleton's joints (any order in the file), their rest
// offsets in metres and degrees, DOF limits and proxy boxes. See docs/file-formats.md.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/io/load_error.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

LoadResult<Skeleton> readRig(std::string_view text, std::string_view displayName);
LoadResult<Skeleton> loadRigFile(const std::filesystem::path& path);

// The rig as JSON text; reading it back gives an equal skeleton.
std::string writeRig(const Skeleton& skeleton);
std::optional<std::string> saveRigFile(const std::filesystem::path& path, const Skeleton& skeleton);

}  // namespace posekit::io
