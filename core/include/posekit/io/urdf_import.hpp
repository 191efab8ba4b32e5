#pragma once
// URDF import (robot descriptions, as ROS writes them), read with urdfdom. Covers joint types
// revolute, continuous, prismatic, fixed and floating, `origin xyz rpy`, `axis`, `limit`, `mimic`
// (the joint follows its leader; one that cannot, being neither revolute nor prismatic, is imported
// as an independent joint with a warning) and link visuals (box, cylinder, sphere
// become proxy boxes; meshes a small default box, with a warning). Leaves out planar joints (an
// error), collision, inertial, transmission, gazebo and sensor elements (ignored) and xacro
// (expand it first). ROS is z up with x forward and y left; posekit is y up with figures facing +z
// and their left at +x. By default the root joint turns one into the other (a rest rotation taking
// URDF x to +z, y to +x, z to +y), so a robot stands in the viewport and exports upright to
// Y-up formats; every joint below the root keeps the file's numbers.
// Mapping: the root link becomes a fixed root joint named after the link; each URDF joint becomes
// a joint of the same name whose frame is its child link's frame. See docs/file-formats.md.

#include <filesystem>
#include <string_view>

#include "posekit/io/load_error.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

// The skeleton described by URDF `text` (named after the robot), or the first problem with its
// line. `displayName` names the text in errors and warnings. Never throws.
struct UrdfReadOptions {
  bool yUp = true;  // false: the root joint keeps URDF's axes (world = the root link's frame)
};

LoadResult<Skeleton> readUrdf(std::string_view text, std::string_view displayName,
                              const UrdfReadOptions& options = {});
// Reads the file and calls readUrdf.
LoadResult<Skeleton> loadUrdfFile(const std::filesystem::path& path, const UrdfReadOptions& options = {});

}  // namespace posekit::io
