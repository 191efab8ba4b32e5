#pragma once
// Other tools' formats, chosen by file extension: what `posekit export` / `posekit import` and the
// app's File > Export / Import menus call.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/animation/animation.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/load_error.hpp"
#include "posekit/io/urdf_import.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

enum class ExportFormat : std::uint8_t { Bvh, Gltf, Glb, Json, Csv };

// By extension, case-insensitive: .bvh, .gltf (+ .bin beside it), .glb, .json (world transforms
// per frame), .csv.
std::optional<ExportFormat> exportFormatOf(const std::filesystem::path& path);
inline constexpr std::string_view kExportExtensions = ".bvh, .gltf, .glb, .json or .csv";

// Writes the animation (every frame, start to end) when there is one, else the pose, in the
// format the extension names. Returns an error naming the file, or nullopt.
std::optional<std::string> exportFigure(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose, const Animation* animation);

enum class ImportFormat : std::uint8_t { Bvh, Urdf };

std::optional<ImportFormat> importFormatOf(const std::filesystem::path& path);
inline constexpr std::string_view kImportExtensions = ".bvh or .urdf";

struct ImportOptions {
  BvhReadOptions bvh;
  UrdfReadOptions urdf;
};

struct ImportedFigure {
  Skeleton skeleton;
  std::optional<Animation> animation;  // BVH: the motion; robots come without one
};

LoadResult<ImportedFigure> importFigure(const std::filesystem::path& path, const ImportOptions& options = {});

// A posekit rig (.json), or any file importFigure reads: what the app opens as a figure.
LoadResult<ImportedFigure> openFigureFile(const std::filesystem::path& path, const ImportOptions& options = {});

}  // namespace posekit::io
