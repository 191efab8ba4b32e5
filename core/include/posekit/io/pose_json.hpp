#pragma once
// Pose files, "posekit-pose" version 1: DOF values by joint and DOF name, degrees and metres.
// Unlisted DOFs take their default; unknown names are errors; values outside the limits are
// clamped with a warning.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/io/load_error.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit::io {

LoadResult<Pose> readPose(std::string_view text, std::string_view displayName, const Skeleton& skeleton);
LoadResult<Pose> loadPoseFile(const std::filesystem::path& path, const Skeleton& skeleton);

// Every DOF's value, joint by joint in skeleton order; reading it back gives an equal pose.
std::string writePose(const Skeleton& skeleton, const Pose& pose);
std::optional<std::string> savePoseFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose);

// A parameter value as written in files: degrees for angles, metres for lengths, and back.
double paramToFileUnits(ParamKind kind, float value);
float paramFromFileUnits(ParamKind kind, double value);

}  // namespace posekit::io
