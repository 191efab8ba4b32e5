#pragma once
// The pose and animation readers on JSON already parsed, for callers that look at the document
// first (lint, which takes out the non-finite values it reports before reading the rest).

#include <string_view>

#include "json_support.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit::io::detail {

// readPose on `json`, parsed from `text` (where errors are located). With `clamp` false the values
// stay as the file holds them, outside the limits too, with no clamping warnings (mimic joints
// still follow their leaders).
LoadResult<Pose> readPoseJson(const Json& json, std::string_view text, std::string_view displayName,
                              const Skeleton& skeleton, bool clamp, std::vector<JointIndex>* listed = nullptr);
// readAnimation on `json`, parsed from `text`.
LoadResult<Animation> readAnimationJson(const Json& json, std::string_view text, std::string_view displayName,
                                        const Skeleton& skeleton);

}  // namespace posekit::io::detail
