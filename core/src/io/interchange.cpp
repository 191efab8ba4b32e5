#include "posekit/io/interchange.hpp"

#include <algorithm>
#include <cctype>

#include "posekit/io/file.hpp"
#include "posekit/io/gltf_export.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/io/world_json.hpp"

namespace posekit::io {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::optional<ExportFormat> exportFormatOf(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".bvh") return ExportFormat::Bvh;
  if (ext == ".gltf") return ExportFormat::Gltf;
  if (ext == ".glb") return ExportFormat::Glb;
  if (ext == ".json") return ExportFormat::Json;
  if (ext == ".csv") return ExportFormat::Csv;
  return std::nullopt;
}

std::optional<std::string> exportFigure(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose, const Animation* animation) {
  const auto format = exportFormatOf(path);
  if (!format) return path.string() + ": cannot export to \"" + path.extension().string() + "\"; use " + std::string(kExportExtensions);
  switch (*format) {
    case ExportFormat::Bvh: return saveBvhFile(path, skeleton, pose, animation);
    case ExportFormat::Gltf:
    case ExportFormat::Glb: return saveGltfFile(path, skeleton, pose, animation);
    case ExportFormat::Json: return writeTextFileAtomic(path, writeWorldFramesJson(skeleton, pose, animation));
    case ExportFormat::Csv: return writeTextFileAtomic(path, writeWorldFramesCsv(skeleton, pose, animation));
  }
  return path.string() + ": unknown export format";
}

std::optional<ImportFormat> importFormatOf(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".bvh") return ImportFormat::Bvh;
  if (ext == ".urdf") return ImportFormat::Urdf;
  return std::nullopt;
}

LoadResult<ImportedFigure> importFigure(const std::filesystem::path& path, const ImportOptions& options) {
  const auto format = importFormatOf(path);
  if (!format) {
    return LoadError{path.string(), 0, 0, {}, "cannot import \"" + path.extension().string() + "\" files; use " + std::string(kImportExtensions)};
  }
  if (*format == ImportFormat::Urdf) {
    auto robot = loadUrdfFile(path, options.urdf);
    if (!robot) return robot.error();
    std::vector<std::string> warnings = robot.warnings();
    return LoadResult<ImportedFigure>(ImportedFigure{std::move(robot).value(), std::nullopt}, std::move(warnings));
  }
  auto animation = loadBvhFile(path, options.bvh);
  if (!animation) return animation.error();
  std::vector<std::string> warnings = animation.warnings();
  BvhFigure value = std::move(animation).value();
  return LoadResult<ImportedFigure>(ImportedFigure{std::move(value.skeleton), std::move(value.animation)}, std::move(warnings));
}

LoadResult<ImportedFigure> openFigureFile(const std::filesystem::path& path, const ImportOptions& options) {
  if (importFormatOf(path)) return importFigure(path, options);
  auto rig = loadRigFile(path);
  if (!rig) return rig.error();
  std::vector<std::string> warnings = rig.warnings();
  return LoadResult<ImportedFigure>(ImportedFigure{std::move(rig).value(), std::nullopt}, std::move(warnings));
}

}  // namespace posekit::io
