#pragma once
// Pose files, "posekit-pose" version 1: DOF values by joint and DOF name, degrees and metres.
// Unlisted DOFs take their default; unknown names are errors; values outside the limits are
// clamped with a warning.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/io/load_error.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit::io {

// A partial pose ("partial": true; the pose library's save of a selection) applies to the joints
// it lists only. `listed`, when given, receives those joints in skeleton order for a partial
// pose, and is left empty for a whole pose (which applies to every joint, unlisted DOFs at their
// defaults).
LoadResult<Pose> readPose(std::string_view text, std::string_view displayName, const Skeleton& skeleton,
                          std::vector<JointIndex>* listed = nullptr);
LoadResult<Pose> loadPoseFile(const std::filesystem::path& path, const Skeleton& skeleton,
                              std::vector<JointIndex>* listed = nullptr);

// Every DOF's value, joint by joint in skeleton order; reading it back gives an equal pose. Given
// `joints`, a partial pose of only theirs (the others read back as their defaults).
std::string writePose(const Skeleton& skeleton, const Pose& pose, std::span<const JointIndex> joints = {});
std::optional<std::string> savePoseFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose, std::span<const JointIndex> joints = {});

// A parameter value as written in files: degrees for angles, metres for lengths, and back.
double paramToFileUnits(ParamKind kind, float value);
float paramFromFileUnits(ParamKind kind, double value);

}  // namespace posekit::io
