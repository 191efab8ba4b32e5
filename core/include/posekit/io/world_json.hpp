#pragma once
// World transforms as JSON, the output of `posekit fk`:
// {"joints": [{"name": "hips", "parent": null, "position": [x, y, z],
//              "world": [[r00, r01, r02, tx], [r10, r11, r12, ty], [r20, r21, r22, tz], [0, 0, 0, 1]]}, ...]}
// Rows of the 4x4 (column-vector convention), each float in its shortest exact decimal form.

#include <span>
#include <string>

#include <glm/mat4x4.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

std::string writeWorldTransforms(const Skeleton& skeleton, std::span<const glm::mat4> world);

// The shortest decimal text that reads back as exactly `value`.
std::string formatFloat(float value);

}  // namespace posekit::io
