#pragma once
// World transforms as JSON and CSV.
//
// `posekit fk` prints one pose:
// {"joints": [{"name": "hips", "parent": null, "position": [x, y, z],
//              "world": [[r00, r01, r02, tx], [r10, r11, r12, ty], [r20, r21, r22, tz], [0, 0, 0, 1]]}, ...]}
// Rows of the 4x4 (column-vector convention), each float in its shortest exact decimal form.
//
// `posekit export --out X.json` prints every frame of an animation (or a pose as frame 0), each
// frame's joints exactly as above:
// {"frames": [{"frame": 0, "time": 0, "joints": [...]}, ...]}
// and `--out X.csv` one row per frame and joint, the rotation as a unit quaternion with qw >= 0:
// frame,time,joint,x,y,z,qw,qx,qy,qz

#include <span>
#include <string>

#include <glm/mat4x4.hpp>

#include "posekit/animation/animation.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

std::string writeWorldTransforms(const Skeleton& skeleton, std::span<const glm::mat4> world);

// Frames start, start + 1, ... up to end of `animation`, at time frame / fps; without an
// animation, `pose` as frame 0 at time 0.
std::string writeWorldFramesJson(const Skeleton& skeleton, const Pose& pose, const Animation* animation);
std::string writeWorldFramesCsv(const Skeleton& skeleton, const Pose& pose, const Animation* animation);

}  // namespace posekit::io
