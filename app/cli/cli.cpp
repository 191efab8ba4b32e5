#include "cli/cli.hpp"

#include "cli/cli_support.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "posekit/fk/fk_explain.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/file_format.hpp"
#include "posekit/io/interchange.hpp"
#include "posekit/io/lint.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/io/world_json.hpp"
#include "posekit/pose/randomize.hpp"
#include "posekit/text/number_text.hpp"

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
    "  fk RIG [--pose POSE | --anim ANIM (--frame N | --time S)] [--set JOINT.DOF=VALUE ...] [--explain JOINT]\n"
    "                                                    print world transforms as JSON, or one joint's FK chain\n"
    "  sample RIG --anim ANIM (--frame N | --time S) --out POSE.json\n"
    "                                                    write the pose an animation has at a frame\n"
    "  validate FILE [--rig RIG]                         check a rig, pose, animation, BVH or URDF file\n"
    "  lint RIG [--pose POSE | --anim ANIM]              list a pose's or animation's problems for the figure\n"
    "  render RIG [--pose POSE] [--set ...] --out OUT.png  draw the posed figure, no display needed\n"
    "  export RIG (--pose POSE | --anim ANIM) --out FILE.{bvh,gltf,glb,json,csv}\n"
    "                                                    write a pose or animation for other tools\n"
    "  import FILE.{bvh,urdf} --rig-out RIG.json [--anim-out ANIM.json] [--scale S]\n"
    "                                                    read another tool's file into a rig (and animation)\n"
    "  ik RIG [--pose POSE] --target JOINT=X,Y,Z [...] --out POSE.json\n"
    "                                                    solve a pose for world targets (inverse kinematics)\n"
    "  reorder RIG --joint JOINT|all --order ZXY --rig-out RIG2 [--pose P --pose-out P2] [--anim A --anim-out A2]\n"
    "                                                    change Euler orders, keeping the pose and every key\n"
    "  filter-euler RIG --anim ANIM --anim-out ANIM2 [--joint JOINT|all]\n"
    "                                                    take flips and whole turns out of rotation curves\n"
    "  randomize RIG --seed N [--joint JOINT [--subtree]] [--pose POSE] --pose-out POSE.json\n"
    "                                                    write a random pose within the limits, the same for a seed\n"
    "  thumbnails DIR --rig RIG [--size 256x256] [--out CACHE]\n"
    "                                                    draw every pose file's thumbnail (the Poses panel's cache)\n"
    "\n"
    "Run 'posekit <command> --help' for a command's options.\n";

constexpr std::string_view kFkUsage =
    "usage: posekit fk RIG [--pose POSE | --anim ANIM (--frame N | --time SECONDS)] [--set JOINT.DOF=VALUE ...]\n"
    "                  [--explain JOINT]\n";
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
    "  --explain JOINT        print JOINT's FK written out instead: T0, M(q), L = T0 * M(q), its world\n"
    "                         matrix, and world = L(root) * ... * L(parent) * T0 * M's factors with\n"
    "                         each factor's matrix, their product and its difference from world\n"
    "                         (the FK inspector panel's text)\n"
    "Values outside a DOF's limits are clamped, with a warning.\n";

constexpr std::string_view kValidateUsage = "usage: posekit validate FILE [--rig RIG]\n";
constexpr std::string_view kValidateHelp =
    "\n"
    "Checks a rig file, a pose or animation file against its rig, or a BVH or URDF file as posekit\n"
    "import reads it, and prints 'ok: ...' or the first error.\n"
    "  FILE       a posekit-rig, posekit-pose or posekit-anim file, or FILE.bvh or FILE.urdf\n"
    "  --rig RIG  the rig a pose or animation is checked against (default: the bundled rig the file\n"
    "             names). An animation with no rig to check against is checked on its own: its\n"
    "             joint and DOF names and key values are then not checked.\n";

int runFk(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::string> explain;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kFkUsage << kFkHelp;
      return kExitOk;
    }
    if (figureArgs.take(args, i, kFkUsage)) continue;
    if (arg == "--explain") {
      if (i + 1 == args.size()) throw UsageError{"--explain needs a value", kFkUsage};
      explain = std::string(args[++i]);
      continue;
    }
    if (arg.starts_with("--")) throw UsageError{"unknown option " + std::string(arg), kFkUsage};
    if (figureArgs.rigPath) throw UsageError{"unexpected argument " + std::string(arg), kFkUsage};
    figureArgs.rigPath = std::string(arg);
  }
  const auto figure = loadFigure(figureArgs, kFkUsage, err);
  if (!figure) return kExitBadFile;
  if (explain) {
    const auto joint = figure->skeleton.findJoint(*explain);
    if (!joint) {
      throw UsageError{"--explain " + *explain + ": unknown joint \"" + *explain + "\" in rig \"" +
                           figure->skeleton.name() + "\"",
                       kFkUsage};
    }
    const FkExplanation explanation = explainFk(figure->skeleton, figure->pose.params, *joint);
    out << formatFkExplanation(figure->skeleton, figure->pose.params, explanation);
    return kExitOk;
  }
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

// "1 key", "15 keys".
std::string countText(std::size_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

// "frames 0 to 48 at 24 fps": an animation's range, as validate prints it.
std::string rangeText(double start, double end, double fps) {
  return "frames " + formatForMessage(start) + " to " + formatForMessage(end) + " at " + formatForMessage(fps) + " fps";
}

// validate ANIM: against `rigPath` when there is one, otherwise on its own (exit 0 or 1).
int validateAnimation(const std::string& filePath, const std::string& text, const std::optional<std::string>& rigPath,
                      const std::string& noRigReason, std::ostream& out, std::ostream& err) {
  if (!rigPath) {
    const auto outline = io::readAnimationOutline(text, filePath);
    if (!outline) {
      err << outline.error().toString() << '\n';
      return kExitBadFile;
    }
    const io::AnimationOutline& o = outline.value();
    out << "ok: animation of " << countText(static_cast<std::size_t>(o.channelCount), "curve") << " ("
        << countText(static_cast<std::size_t>(o.keyCount), "key") << ") on " << countText(o.joints.size(), "joint")
        << ", " << rangeText(o.start, o.end, o.fps) << "; " << noRigReason
        << ", so joint and DOF names and key values are not checked (give --rig RIG)\n";
    return kExitOk;
  }
  const auto rig = io::loadRigFile(*rigPath);
  if (!rig) {
    err << rig.error().toString() << '\n';
    return kExitBadFile;
  }
  const Skeleton& skeleton = rig.value();
  const auto animation = io::readAnimation(text, filePath, skeleton);
  if (!animation) {
    err << animation.error().toString() << '\n';
    return kExitBadFile;
  }
  std::vector<std::string> warnings = animation.warnings();
  std::vector<bool> animatedJoint(static_cast<std::size_t>(skeleton.jointCount()), false);
  std::size_t keyCount = 0;
  for (const Channel& channel : animation.value().channels()) {
    const JointIndex joint = skeleton.jointOfParam(channel.param);
    animatedJoint[static_cast<std::size_t>(joint)] = true;
    keyCount += channel.curve.keyCount();
    // Animations are not clamped (the loader keeps every key); a key past a limit is worth a word.
    const JointDesc& desc = skeleton.joint(joint);
    const int dof = channel.param - desc.firstParam;
    const ParamKind kind = desc.paramKind(dof);
    const ParamLimit& limit = skeleton.paramLimit(channel.param);
    const std::string unit = kind == ParamKind::Angle ? " deg" : " m";
    for (std::size_t k = 0; k < channel.curve.keyCount(); ++k) {
      const Key key = channel.curve.key(k);
      if (key.value >= limit.min && key.value <= limit.max) continue;
      const bool below = key.value < limit.min;
      warnings.push_back(filePath + ": " + desc.name + "." + std::string(desc.paramName(dof)) + ": the key on frame " +
                         formatForMessage(key.frame) + " is " + formatForMessage(io::paramToFileUnits(kind, key.value)) +
                         unit + ", " + (below ? "below the minimum " : "above the maximum ") +
                         formatForMessage(io::paramToFileUnits(kind, below ? limit.min : limit.max)) + unit +
                         " (animations are not clamped)");
    }
  }
  printWarnings(warnings, err);
  const Animation& a = animation.value();
  out << "ok: animation of " << countText(a.channels().size(), "curve") << " (" << countText(keyCount, "key") << ") on "
      << countText(static_cast<std::size_t>(std::count(animatedJoint.begin(), animatedJoint.end(), true)), "joint") << ", "
      << rangeText(a.start(), a.end(), a.fps()) << ", for rig \"" << skeleton.name() << "\" (" << *rigPath << ")\n";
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
    if (rigPath) throw UsageError{"--rig applies to pose and animation files", kValidateUsage};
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
  // With --rig the file must be a pose or an animation: anything else is read as an animation,
  // whose reader says what the file is instead.
  if (tag.format == "posekit-anim" || (rigPath && tag.format != "posekit-pose")) {
    std::string noRigReason;
    if (!rigPath) {
      if (tag.rig.empty()) {
        noRigReason = "the animation names no rig";
      } else {
        const std::filesystem::path bundled = assetDirectory() / "rigs" / (tag.rig + ".json");
        std::error_code ec;
        if (std::filesystem::exists(bundled, ec)) {
          rigPath = bundled.string();
        } else {
          noRigReason = "no bundled rig \"" + tag.rig + "\"";
        }
      }
    }
    return validateAnimation(*filePath, text.value(), rigPath, noRigReason, out, err);
  }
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

constexpr std::string_view kLintUsage = "usage: posekit lint RIG [--pose POSE | --anim ANIM]\n";
constexpr std::string_view kLintHelp =
    "\n"
    "Lists what is wrong or risky in a pose or animation for the rig (the rig's default pose when\n"
    "neither is given), one line a problem: JOINT[.DOF] [frame N]: error|warning: what.\n"
    "Values are read as the file holds them, before any clamping.\n"
    "  errors    values that are not finite numbers; values outside a DOF's limits (for animations at\n"
    "            each key, and at sampled frames between keys)\n"
    "  warnings  Euler joints within 5 deg of gimbal lock; proxy boxes of joints more than two links\n"
    "            apart sunk into each other by more than half the thinner box's thinnest edge (and\n"
    "            2 mm); fps below 1 or above 1000, a frame range that is one frame or not whole\n"
    "            frames, keys outside it; what BVH export cannot express (rest rotations, revolute\n"
    "            axes off x, y and z, names with whitespace)\n"
    "Problems lasting several frames are one line, at the worst frame, naming the frames they span.\n"
    "Exit 0 without errors (warnings alone too), 1 with errors or a bad file, 2 a bad command line.\n";

int runLint(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> rigPath, posePath, animationPath;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kLintUsage << kLintHelp;
      return kExitOk;
    }
    if (arg == "--pose" || arg == "--anim") {
      if (i + 1 == args.size()) throw UsageError{std::string(arg) + " needs a value", kLintUsage};
      (arg == "--pose" ? posePath : animationPath) = std::string(args[++i]);
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kLintUsage};
    } else if (!rigPath) {
      rigPath = std::string(arg);
    } else {
      throw UsageError{"unexpected argument " + std::string(arg), kLintUsage};
    }
  }
  if (!rigPath) throw UsageError{"missing RIG", kLintUsage};
  if (posePath && animationPath) throw UsageError{"--pose and --anim cannot be combined", kLintUsage};
  const auto rig = io::loadRigFile(*rigPath);
  if (!rig) {
    err << rig.error().toString() << '\n';
    return kExitBadFile;
  }
  const Skeleton& skeleton = rig.value();
  std::vector<io::LintProblem> problems;
  if (posePath || animationPath) {
    const std::string& path = posePath ? *posePath : *animationPath;
    const auto text = io::readTextFile(path);
    if (!text) {
      err << text.error().toString() << '\n';
      return kExitBadFile;
    }
    auto linted = posePath ? io::lintPoseText(text.value(), path, skeleton) : io::lintAnimationText(text.value(), path, skeleton);
    if (!linted) {
      err << linted.error().toString() << '\n';
      return kExitBadFile;
    }
    printWarnings(linted.warnings(), err);
    problems = std::move(linted).value();
  } else {
    problems = io::lintPose(skeleton, defaultPose(skeleton));
  }
  std::size_t errors = 0;
  for (const io::LintProblem& p : problems) {
    out << p.toString() << '\n';
    if (p.severity == io::LintSeverity::Error) ++errors;
  }
  err << (problems.empty() ? std::string("no problems")
                           : countText(errors, "error") + ", " + countText(problems.size() - errors, "warning"))
      << '\n';
  return errors > 0 ? kExitBadFile : kExitOk;
}

constexpr std::string_view kRandomizeUsage =
    "usage: posekit randomize RIG --seed N [--joint JOINT [--subtree]] [--pose POSE] --pose-out POSE.json\n";
constexpr std::string_view kRandomizeHelp =
    "\n"
    "Writes a pose with random values within the DOFs' limits, the same for a seed on every machine\n"
    "(the window's Randomize with the same seed and scope gives the same values).\n"
    "  RIG              a posekit-rig file\n"
    "  --seed N         a whole number from 0 to 4294967295\n"
    "  --joint JOINT    randomize only JOINT's DOFs (default: every joint)\n"
    "  --subtree        with --joint: JOINT and every joint below it\n"
    "  --pose POSE      the values the other DOFs keep (default: every DOF at its default)\n"
    "  --pose-out FILE  the posekit-pose file to write\n"
    "Unlimited angles are drawn from -180 to 180 deg; translations without both limits keep their\n"
    "values; mimic joints follow their leaders. Spherical and free joints draw each Euler angle\n"
    "within its own limits.\n";

int runRandomize(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::uint32_t> seed;
  std::optional<std::string> jointName, outPath;
  bool subtree = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kRandomizeUsage << kRandomizeHelp;
      return kExitOk;
    }
    if (arg == "--seed" || arg == "--joint" || arg == "--pose" || arg == "--pose-out") {
      if (i + 1 == args.size()) throw UsageError{std::string(arg) + " needs a value", kRandomizeUsage};
      const std::string_view value = args[++i];
      if (arg == "--seed") {
        std::uint32_t n = 0;
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
        if (ec != std::errc() || end != value.data() + value.size()) {
          throw UsageError{"--seed " + std::string(value) + ": expected a whole number from 0 to 4294967295",
                           kRandomizeUsage};
        }
        seed = n;
      } else if (arg == "--joint") {
        jointName = std::string(value);
      } else if (arg == "--pose") {
        figureArgs.posePath = std::string(value);
      } else {
        outPath = std::string(value);
      }
    } else if (arg == "--subtree") {
      subtree = true;
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kRandomizeUsage};
    } else if (figureArgs.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kRandomizeUsage};
    } else {
      figureArgs.rigPath = std::string(arg);
    }
  }
  if (!figureArgs.rigPath) throw UsageError{"missing RIG", kRandomizeUsage};
  if (!seed) throw UsageError{"missing --seed N", kRandomizeUsage};
  if (!outPath) throw UsageError{"missing --pose-out POSE.json", kRandomizeUsage};
  if (subtree && !jointName) throw UsageError{"--subtree needs --joint JOINT", kRandomizeUsage};
  auto figure = loadFigure(figureArgs, kRandomizeUsage, err);
  if (!figure) return kExitBadFile;
  std::optional<JointIndex> joint;
  if (jointName) {
    joint = figure->skeleton.findJoint(*jointName);
    if (!joint) {
      throw UsageError{"--joint " + *jointName + ": unknown joint \"" + *jointName + "\" in rig \"" +
                           figure->skeleton.name() + "\"",
                       kRandomizeUsage};
    }
  }
  randomizePose(figure->skeleton, *seed, randomizeScope(figure->skeleton, joint, subtree), figure->pose);
  if (const auto error = io::savePoseFile(*outPath, figure->skeleton, figure->pose)) {
    err << *error << '\n';
    return kExitBadFile;
  }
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
    {"ik", runIk},         {"lint", runLint},         {"reorder", runReorder},
    {"filter-euler", runFilterEuler}, {"randomize", runRandomize},
    {"thumbnails", runThumbnails},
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
