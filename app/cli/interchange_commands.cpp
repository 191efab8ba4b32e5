// `posekit export` and `posekit import`: other tools' formats on the command line.

#include <optional>
#include <ostream>
#include <string>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "posekit/io/parse_number.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/import_scale.hpp"
#include "posekit/io/interchange.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/text/number_text.hpp"

namespace posekit::cli {
namespace {

constexpr std::string_view kExportUsage =
    "usage: posekit export RIG (--pose POSE | --anim ANIM [--frame N | --time SECONDS]) [--set JOINT.DOF=VALUE ...]\n"
    "                      --out FILE.{bvh,gltf,glb,json,csv}\n";
constexpr std::string_view kExportHelp =
    "\n"
    "Writes the figure in another tool's format, chosen by the extension of --out:\n"
    "  .bvh   BVH motion capture: the hierarchy, then every frame (rest rotations baked in)\n"
    "  .gltf  glTF 2.0: joints as nodes, the boxes as a skinned mesh, the animation sampled per frame;\n"
    "         the buffer goes to FILE's name with .bin beside it\n"
    "  .glb   the same glTF in one binary file\n"
    "  .json  world transforms per frame: {\"frames\": [{\"frame\", \"time\", \"joints\": [as posekit fk]}]}\n"
    "  .csv   one row per frame and joint: frame,time,joint,x,y,z,qw,qx,qy,qz\n"
    "With --anim, every frame from the animation's start to its end; with --frame or --time too, that\n"
    "one frame. A pose (or no --pose: the rest pose) is one frame. --set applies to one-frame exports.\n"
    "An existing FILE is replaced.\n";

constexpr std::string_view kImportUsage =
    "usage: posekit import FILE.{bvh,urdf} --rig-out RIG.json [--anim-out ANIM.json] [--scale S]\n"
    "                      [--positions-replace-offset] [--no-euler-filter] [--keep-z-up]\n";
constexpr std::string_view kImportHelp =
    "\n"
    "Reads another tool's file and writes a posekit rig (and animation):\n"
    "  .bvh   joints typed by their channels, End Sites as fixed joints named <parent>_end, and one\n"
    "         key per frame in the animation\n"
    "  .urdf  a ROS robot: each URDF joint a joint of the same name whose frame is its child link's,\n"
    "         the root link a fixed root joint, link visuals as boxes (meshes: a small box and a\n"
    "         warning), mimic joints following their leader (a rig's mimic field); turned from z up to\n"
    "         y up\n"
    "  --scale S                  BVH: multiplies lengths (a file in centimetres: 0.01)\n"
    "  --scale auto               BVH: measures the rest figure; outside 0.3-3 units, scales it to about\n"
    "                             1.7 m (0.01, 0.0254 or 0.001 when one is within 15%) and prints the factor\n"
    "  --positions-replace-offset BVH: position channels replace OFFSET instead of adding to it\n"
    "                             (as Blender reads and writes them)\n"
    "  --no-euler-filter          BVH: keep the file's angles as they are; by default the rotation curves\n"
    "                             go through posekit filter-euler's continuity filter (no flips or whole-turn\n"
    "                             jumps; the orientation at every frame is unchanged)\n"
    "  --keep-z-up                URDF: keep the file's axes (z up) at the root\n"
    "Existing output files are replaced.\n";

std::string takeValue(std::span<const std::string_view> args, std::size_t& i, std::string_view usage) {
  if (i + 1 == args.size()) throw UsageError{std::string(args[i]) + " needs a value", usage};
  return std::string(args[++i]);
}

}  // namespace

int runExport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::string> outPath;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kExportUsage << kExportHelp;
      return kExitOk;
    }
    if (figureArgs.take(args, i, kExportUsage)) continue;
    if (arg == "--out") {
      outPath = takeValue(args, i, kExportUsage);
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kExportUsage};
    } else if (figureArgs.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kExportUsage};
    } else {
      figureArgs.rigPath = std::string(arg);
    }
  }
  if (!outPath) throw UsageError{"missing --out FILE", kExportUsage};
  if (!io::exportFormatOf(*outPath)) {
    throw UsageError{*outPath + ": unknown extension; use " + std::string(io::kExportExtensions), kExportUsage};
  }
  const bool wholeAnimation = figureArgs.animationPath && !figureArgs.frame && !figureArgs.time;
  if (wholeAnimation && !figureArgs.sets.empty()) {
    throw UsageError{"--set applies to one frame: add --frame N, or leave --set out", kExportUsage};
  }
  const auto figure = loadFigure(figureArgs, kExportUsage, err, /*needFrame=*/false);
  if (!figure) return kExitBadFile;
  const Animation* animation = wholeAnimation ? &*figure->animation : nullptr;
  if (const auto error = io::exportFigure(*outPath, figure->skeleton, figure->pose, animation)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  return kExitOk;
}

int runImport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> inPath, rigOut, animationOut;
  io::ImportOptions options;
  bool bvhOption = false, urdfOption = false, autoScale = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kImportUsage << kImportHelp;
      return kExitOk;
    }
    if (arg == "--rig-out") {
      rigOut = takeValue(args, i, kImportUsage);
    } else if (arg == "--anim-out") {
      animationOut = takeValue(args, i, kImportUsage);
    } else if (arg == "--scale") {
      const std::string text = takeValue(args, i, kImportUsage);
      bvhOption = true;
      if (text == "auto") {
        autoScale = true;
        continue;
      }
      autoScale = false;
      const auto scale = io::parseNumber(text);
      if (!scale || !(*scale > 0.0)) {
        throw UsageError{"--scale needs a number above 0 or auto, got " + text, kImportUsage};
      }
      options.bvh.scale = *scale;
      bvhOption = true;
    } else if (arg == "--positions-replace-offset") {
      options.bvh.positionsReplaceOffset = true;
      bvhOption = true;
    } else if (arg == "--no-euler-filter") {
      options.bvh.eulerFilter = false;
      bvhOption = true;
    } else if (arg == "--keep-z-up") {
      options.urdf.yUp = false;
      urdfOption = true;
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kImportUsage};
    } else if (inPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kImportUsage};
    } else {
      inPath = std::string(arg);
    }
  }
  if (!inPath) throw UsageError{"missing FILE", kImportUsage};
  if (!rigOut) throw UsageError{"missing --rig-out RIG.json", kImportUsage};
  const auto format = io::importFormatOf(*inPath);
  if (!format) throw UsageError{*inPath + ": unknown extension; use " + std::string(io::kImportExtensions), kImportUsage};
  if (*format == io::ImportFormat::Urdf && bvhOption) {
    throw UsageError{"--scale, --positions-replace-offset and --no-euler-filter apply to BVH files", kImportUsage};
  }
  if (*format == io::ImportFormat::Bvh && urdfOption) throw UsageError{"--keep-z-up applies to URDF files", kImportUsage};

  if (autoScale && *format == io::ImportFormat::Bvh) {
    // Measured at scale 1 from the hierarchy alone, then the file is read once at the scale
    // chosen. A hierarchy that does not load gets its error from the import below.
    options.bvh.scale = 1.0;
    if (const auto rig = io::loadBvhSkeleton(*inPath, options.bvh)) {
      const double height = io::restHeight(rig.value());
      const double scale = io::chooseImportScale(height);
      out << "scale " << formatForMessage(scale) << ": rest height " << formatForMessage(height) << " in the file, "
          << formatForMessage(height * scale) << " m imported\n";
      options.bvh.scale = scale;
    }
  }
  const auto imported = io::importFigure(*inPath, options);
  if (!imported) {
    err << imported.error().toString() << '\n';
    return kExitBadFile;
  }
  printWarnings(imported.warnings(), err);
  const io::ImportedFigure& figure = imported.value();
  if (animationOut && !figure.animation) throw UsageError{*inPath + " has no animation for --anim-out", kImportUsage};
  // Both files are written in full before either replaces anything (each save is atomic).
  if (const auto error = io::saveRigFile(*rigOut, figure.skeleton)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  if (animationOut) {
    if (const auto error = io::saveAnimationFile(*animationOut, figure.skeleton, *figure.animation)) {
      err << *error << '\n';
      return kExitBadFile;
    }
  }
  out << "imported " << *inPath << ": " << figure.skeleton.jointCount() << " joints, "
      << figure.skeleton.paramCount() << " DOFs";
  if (figure.animation) {
    out << ", " << static_cast<long>(figure.animation->end() - figure.animation->start()) + 1 << " frames at "
        << figure.animation->fps() << " fps";
  }
  out << '\n';
  return kExitOk;
}

}  // namespace posekit::cli
