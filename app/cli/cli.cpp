#include "cli/cli.hpp"

#include "cli/cli_support.hpp"

#include <cstdlib>
#include <optional>
#include <ostream>
#include <string>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/file_format.hpp"
#include "posekit/io/interchange.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/io/world_json.hpp"

#ifndef POSEKIT_ASSET_DIR
#define POSEKIT_ASSET_DIR "assets"
#endif

namespace posekit::cli {
namespace {

constexpr std::string_view kMainUsage =
    "usage: posekit [RIG] [--pose POSE] [--script FILE]   open the posing window (default: the human)\n"
    "       posekit <command> [options]\n"
    "\n"
    "commands:\n"
    "  fk RIG [--pose POSE | --anim ANIM (--frame N | --time S)] [--set JOINT.DOF=VALUE ...]\n"
    "                                                    print world transforms as JSON\n"
    "  sample RIG --anim ANIM (--frame N | --time S) --out POSE.json\n"
    "                                                    write the pose an animation has at a frame\n"
    "  validate FILE [--rig RIG]                         check a rig, pose, BVH or URDF file\n"
    "  render RIG [--pose POSE] [--set ...] --out OUT.png  draw the posed figure, no display needed\n"
    "  export RIG (--pose POSE | --anim ANIM) --out FILE.{bvh,gltf,glb,json,csv}\n"
    "                                                    write a pose or animation for other tools\n"
    "  import FILE.{bvh,urdf} --rig-out RIG.json [--anim-out ANIM.json] [--scale S]\n"
    "                                                    read another tool's file into a rig (and animation)\n"
    "  ik RIG [--pose POSE] --target JOINT=X,Y,Z [...] --out POSE.json\n"
    "                                                    solve a pose for world targets (inverse kinematics)\n"
    "\n"
    "Run 'posekit <command> --help' for a command's options.\n";

constexpr std::string_view kFkUsage =
    "usage: posekit fk RIG [--pose POSE | --anim ANIM (--frame N | --time SECONDS)] [--set JOINT.DOF=VALUE ...]\n";
constexpr std::string_view kFkHelp =
    "\n"
    "Prints every joint's world transform, in skeleton order (parents before children), as\n"
    "{\"joints\": [{\"name\", \"parent\", \"position\": [x, y, z], \"world\": rows of the 4x4}, ...]}.\n"
    "\n"
    "  RIG                    a posekit-rig file\n"
    "  --pose POSE            a posekit-pose file (default: every DOF at its default)\n"
    "  --anim ANIM            a posekit-anim file, sampled at --frame N (fractional allowed) or\n"
    "                         --time SECONDS (frame = seconds x fps)\n"
    "  --set JOINT.DOF=VALUE  set one DOF, in degrees or metres; applied after --pose, may repeat.\n"
    "                         The joint name may contain dots: the DOF follows the last one.\n"
    "Values outside a DOF's limits are clamped, with a warning.\n";

constexpr std::string_view kValidateUsage = "usage: posekit validate FILE [--rig RIG]\n";
constexpr std::string_view kValidateHelp =
    "\n"
    "Checks a rig file, a pose file against its rig, or a BVH or URDF file as posekit import reads\n"
    "it, and prints 'ok: ...' or the first error.\n"
    "  FILE       a posekit-rig or posekit-pose file, or FILE.bvh or FILE.urdf\n"
    "  --rig RIG  the rig a pose is checked against (default: the bundled rig the pose names)\n";

int runFk(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kFkUsage << kFkHelp;
      return kExitOk;
    }
    if (figureArgs.take(args, i, kFkUsage)) continue;
    if (arg.starts_with("--")) throw UsageError{"unknown option " + std::string(arg), kFkUsage};
    if (figureArgs.rigPath) throw UsageError{"unexpected argument " + std::string(arg), kFkUsage};
    figureArgs.rigPath = std::string(arg);
  }
  const auto figure = loadFigure(figureArgs, kFkUsage, err);
  if (!figure) return kExitBadFile;
  FkBuffers buffers(figure->skeleton);
  computeForwardKinematics(figure->skeleton, figure->pose, buffers);
  out << io::writeWorldTransforms(figure->skeleton, buffers.world);
  return kExitOk;
}

constexpr std::string_view kSampleUsage =
    "usage: posekit sample RIG --anim ANIM (--frame N | --time SECONDS) --out POSE.json [--set JOINT.DOF=VALUE ...]\n";
constexpr std::string_view kSampleHelp =
    "\n"
    "Writes the pose a posekit-anim file has at one frame as a posekit-pose file (degrees, metres).\n";

int runSample(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::string> outPath;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kSampleUsage << kSampleHelp;
      return kExitOk;
    }
    if (figureArgs.take(args, i, kSampleUsage)) continue;
    if (arg == "--out") {
      if (i + 1 == args.size()) throw UsageError{"--out needs a value", kSampleUsage};
      outPath = std::string(args[++i]);
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kSampleUsage};
    } else if (figureArgs.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kSampleUsage};
    } else {
      figureArgs.rigPath = std::string(arg);
    }
  }
  if (!figureArgs.animationPath) throw UsageError{"missing --anim ANIM", kSampleUsage};
  if (!outPath) throw UsageError{"missing --out POSE.json", kSampleUsage};
  const auto figure = loadFigure(figureArgs, kSampleUsage, err);
  if (!figure) return kExitBadFile;
  if (const auto error = io::savePoseFile(*outPath, figure->skeleton, figure->pose)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  return kExitOk;
}

int runValidate(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> filePath, rigPath;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kValidateUsage << kValidateHelp;
      return kExitOk;
    }
    if (arg == "--rig") {
      if (i + 1 == args.size()) throw UsageError{"--rig needs a value", kValidateUsage};
      rigPath = std::string(args[++i]);
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kValidateUsage};
    } else if (!filePath) {
      filePath = std::string(arg);
    } else {
      throw UsageError{"unexpected argument " + std::string(arg), kValidateUsage};
    }
  }
  if (!filePath) throw UsageError{"missing FILE", kValidateUsage};

  if (io::importFormatOf(*filePath)) {  // BVH and URDF: what posekit import would make of it
    if (rigPath) throw UsageError{"--rig applies to pose files", kValidateUsage};
    const auto figure = io::importFigure(*filePath);
    if (!figure) {
      err << figure.error().toString() << '\n';
      return kExitBadFile;
    }
    printWarnings(figure.warnings(), err);
    const io::ImportedFigure& value = figure.value();
    out << "ok: " << value.skeleton.jointCount() << " joints, " << value.skeleton.paramCount() << " DOFs";
    if (value.animation) out << ", " << static_cast<long>(value.animation->end() - value.animation->start()) + 1 << " frames";
    out << '\n';
    return kExitOk;
  }
  const auto text = io::readTextFile(*filePath);
  if (!text) {
    err << text.error().toString() << '\n';
    return kExitBadFile;
  }
  const io::FormatTag tag = io::sniffFormat(text.value());
  if (tag.format != "posekit-pose") {  // rigs, and anything else: the rig reader says what is wrong
    const auto rig = io::readRig(text.value(), *filePath);
    if (!rig) {
      err << rig.error().toString() << '\n';
      return kExitBadFile;
    }
    printWarnings(rig.warnings(), err);
    out << "ok: " << rig.value().jointCount() << " joints, " << rig.value().paramCount() << " DOFs\n";
    return kExitOk;
  }

  if (!rigPath) {
    if (tag.rig.empty()) throw UsageError{*filePath + ": the pose names no rig; give --rig RIG", kValidateUsage};
    rigPath = (assetDirectory() / "rigs" / (tag.rig + ".json")).string();
    std::error_code ec;
    if (!std::filesystem::exists(*rigPath, ec)) {
      throw UsageError{*filePath + ": no bundled rig \"" + tag.rig + "\"; give --rig RIG", kValidateUsage};
    }
  }
  const auto rig = io::loadRigFile(*rigPath);
  if (!rig) {
    err << rig.error().toString() << '\n';
    return kExitBadFile;
  }
  const auto pose = io::readPose(text.value(), *filePath, rig.value());
  if (!pose) {
    err << pose.error().toString() << '\n';
    return kExitBadFile;
  }
  printWarnings(pose.warnings(), err);
  out << "ok: pose of " << rig.value().paramCount() << " DOFs for rig \"" << rig.value().name() << "\" ("
      << *rigPath << ")\n";
  return kExitOk;
}

using CommandFunction = int (*)(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

struct Command {
  std::string_view name;
  CommandFunction run;
};

constexpr Command kCommands[] = {
    {"fk", runFk},         {"validate", runValidate}, {"render", runRender},
    {"sample", runSample}, {"export", runExport},     {"import", runImport},
    {"ik", runIk},
};

}  // namespace

bool isCommand(std::string_view arg) {
  if (isHelp(arg) || arg == "help" || arg == "--version") return true;
  for (const Command& c : kCommands) {
    if (c.name == arg) return true;
  }
  return false;
}

std::filesystem::path assetDirectory() {
  if (const char* env = std::getenv("POSEKIT_ASSETS"); env && *env) return env;
  return POSEKIT_ASSET_DIR;
}

int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << kMainUsage;
    return kExitUsage;
  }
  const std::string_view command = args[0];
  const auto rest = args.subspan(1);
  try {
    if (isHelp(command) || command == "help") {
      out << kMainUsage;
      return kExitOk;
    }
    if (command == "--version") {
      out << "posekit " << POSEKIT_VERSION << '\n';
      return kExitOk;
    }
    for (const Command& c : kCommands) {
      if (c.name == command) return c.run(rest, out, err);
    }
    throw UsageError{"unknown command " + std::string(command), kMainUsage};
  } catch (const UsageError& e) {
    err << "posekit " << (e.usage == kMainUsage ? "" : std::string(command) + ": ") << e.message << '\n'
        << e.usage;
    return kExitUsage;
  }
}

}  // namespace posekit::cli
