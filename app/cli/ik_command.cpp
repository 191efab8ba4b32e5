// `posekit ik`: solve a pose for world targets with the core solver (posekit/ik/ik_solver.hpp).

#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/ik/ik_solver.hpp"
#include "posekit/io/parse_number.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

namespace posekit::cli {
namespace {

constexpr int kExitNotReached = 3;

constexpr std::string_view kIkUsage =
    "usage: posekit ik RIG [--pose POSE] --target JOINT=X,Y,Z [--target-rotation JOINT=RX,RY,RZ] [--target ...]\n"
    "                  [--pin JOINT ...] [--chain-root JOINT] [--tolerance T] [--max-iterations N] --out POSE.json\n";
constexpr std::string_view kIkHelp =
    "\n"
    "Moves the joints so each target joint's origin reaches its world position, and with\n"
    "--target-rotation its world orientation, within the limits; writes the pose (posekit-pose).\n"
    "  --target JOINT=X,Y,Z            a world position in metres (repeatable, one per joint)\n"
    "  --target-rotation JOINT=RX,RY,RZ  a world orientation for a --target joint: XYZ Euler degrees,\n"
    "                                  R = Rz Ry Rx (the rig files' convention)\n"
    "  --pin JOINT                     keep a joint's world position as the pose has it (repeatable)\n"
    "  --chain-root JOINT              every joint below it may move; without it, each target moves\n"
    "                                  the joints below its nearest ancestor with more than one child\n"
    "                                  (Auto IK: the hand moves the arm from the shoulder; the hips,\n"
    "                                  with no such ancestor, move the whole figure), and a pin inside\n"
    "                                  such a chain may move that chain too\n"
    "  --tolerance T                   metres and radians (default 1e-4)\n"
    "  --max-iterations N              damped least-squares steps (default 200)\n"
    "Prints, per target and pin, the remaining distance and angle, then the iterations.\n"
    "Exit codes: 0 every target reached, 1 a bad file or joint name, 2 a bad command line,\n"
    "3 not reached (the closest pose found is still written).\n";

struct TargetArg {
  std::string joint;
  glm::vec3 position{0.0f};
  std::optional<glm::vec3> rotationDegrees;
};

// "JOINT=A,B,C" -> the name and three numbers.
std::pair<std::string, glm::vec3> parseJointTriple(std::string_view option, std::string_view text) {
  const auto equals = text.find('=');
  const std::string usageMessage = std::string(option) + " wants JOINT=X,Y,Z, not '" + std::string(text) + "'";
  if (equals == std::string_view::npos || equals == 0) throw UsageError{usageMessage, kIkUsage};
  double values[3];
  if (!io::parseNumbers(text.substr(equals + 1), values)) throw UsageError{usageMessage, kIkUsage};
  return {std::string(text.substr(0, equals)), glm::vec3(values[0], values[1], values[2])};
}

// The joint named `name`, or nullopt after printing the error (exit 1).
std::optional<JointIndex> findJoint(const Skeleton& skeleton, const std::string& name, std::ostream& err) {
  const auto joint = skeleton.findJoint(name);
  if (!joint) err << "posekit ik: no joint '" << name << "' in rig '" << skeleton.name() << "'\n";
  return joint;
}

bool isAncestorOrSelf(const Skeleton& skeleton, JointIndex ancestor, JointIndex joint) {
  return ancestor == joint || skeleton.isAncestor(ancestor, joint);
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

}  // namespace

int runIk(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::string> outPath, chainRootName;
  std::vector<TargetArg> targets;
  std::vector<std::pair<std::string, glm::vec3>> rotations;
  std::vector<std::string> pins;
  double tolerance = 1e-4;
  int maxIterations = 200;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kIkUsage << kIkHelp;
      return kExitOk;
    }
    if (figureArgs.take(args, i, kIkUsage)) continue;
    const bool takesValue = arg == "--out" || arg == "--target" || arg == "--target-rotation" || arg == "--pin" ||
                            arg == "--chain-root" || arg == "--tolerance" || arg == "--max-iterations";
    if (takesValue && i + 1 == args.size()) throw UsageError{std::string(arg) + " needs a value", kIkUsage};
    if (arg == "--out") {
      outPath = std::string(args[++i]);
    } else if (arg == "--target") {
      const auto [joint, position] = parseJointTriple(arg, args[++i]);
      for (const TargetArg& t : targets) {
        if (t.joint == joint) throw UsageError{"two --target for joint '" + joint + "'", kIkUsage};
      }
      targets.push_back(TargetArg{joint, position, std::nullopt});
    } else if (arg == "--target-rotation") {
      rotations.push_back(parseJointTriple(arg, args[++i]));
    } else if (arg == "--pin") {
      pins.emplace_back(args[++i]);
    } else if (arg == "--chain-root") {
      chainRootName = std::string(args[++i]);
    } else if (arg == "--tolerance") {
      const auto value = io::parseNumber(args[++i]);
      if (!value || !(*value > 0.0)) throw UsageError{"--tolerance wants a positive number", kIkUsage};
      tolerance = *value;
    } else if (arg == "--max-iterations") {
      const auto value = io::parseNumber(args[++i]);
      if (!value || *value < 1 || *value > 1e6 || std::floor(*value) != *value) {
        throw UsageError{"--max-iterations wants a whole number from 1 to 1000000", kIkUsage};
      }
      maxIterations = static_cast<int>(*value);
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kIkUsage};
    } else if (figureArgs.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kIkUsage};
    } else {
      figureArgs.rigPath = std::string(arg);
    }
  }
  if (!figureArgs.rigPath) throw UsageError{"missing RIG", kIkUsage};
  if (targets.empty()) throw UsageError{"missing --target JOINT=X,Y,Z", kIkUsage};
  if (!outPath) throw UsageError{"missing --out POSE.json", kIkUsage};
  for (const auto& [joint, degrees] : rotations) {
    TargetArg* target = nullptr;
    for (TargetArg& t : targets) target = t.joint == joint ? &t : target;
    if (target == nullptr) throw UsageError{"--target-rotation for '" + joint + "' without a --target for it", kIkUsage};
    target->rotationDegrees = degrees;
  }

  auto figure = loadFigure(figureArgs, kIkUsage, err);
  if (!figure) return kExitBadFile;
  const Skeleton& skeleton = figure->skeleton;
  std::optional<JointIndex> chainRoot;
  if (chainRootName) {
    chainRoot = findJoint(skeleton, *chainRootName, err);
    if (!chainRoot) return kExitBadFile;
  }

  IkWorkspace workspace(skeleton, static_cast<int>(targets.size() + pins.size()));
  computeForwardKinematics(skeleton, figure->pose.params, workspace.fk);
  std::vector<IkEffector> effectors;
  std::vector<std::string> labels;
  for (const TargetArg& target : targets) {
    const auto joint = findJoint(skeleton, target.joint, err);
    if (!joint) return kExitBadFile;
    IkEffector effector;
    effector.joint = *joint;
    effector.targetPosition = target.position;
    if (target.rotationDegrees) {
      const glm::vec3 radians(degreesToRadians(target.rotationDegrees->x), degreesToRadians(target.rotationDegrees->y),
                              degreesToRadians(target.rotationDegrees->z));
      effector.targetRotation = eulerToMatrix(EulerOrder::XYZ, radians);
    }
    effector.chainRoot = chainRoot ? *chainRoot : autoChainRoot(skeleton, *joint);
    if (!isAncestorOrSelf(skeleton, effector.chainRoot, *joint)) {
      throw UsageError{"--chain-root '" + *chainRootName + "' is not '" + target.joint + "' or one of its ancestors",
                       kIkUsage};
    }
    effectors.push_back(effector);
    labels.push_back("target " + target.joint);
  }
  const std::size_t targetCount = effectors.size();
  for (const std::string& name : pins) {
    const auto joint = findJoint(skeleton, name, err);
    if (!joint) return kExitBadFile;
    // A pin inside a target's chain may move that chain to stay put; outside every chain it
    // only holds still what would otherwise carry it.
    JointIndex pinRoot = *joint;
    for (std::size_t t = 0; t < targetCount; ++t) {
      if (isAncestorOrSelf(skeleton, effectors[t].chainRoot, *joint)) {
        pinRoot = effectors[t].chainRoot;
        break;
      }
    }
    effectors.push_back(pinEffector(workspace.fk.world, *joint, false, pinRoot));
    labels.push_back("pin " + name);
  }

  IkSettings settings;
  settings.positionTolerance = static_cast<float>(tolerance);
  settings.angleTolerance = static_cast<float>(tolerance);
  settings.maxIterations = maxIterations;
  const IkResult result = solveIk(skeleton, effectors, figure->pose.params, workspace, settings);
  for (std::size_t e = 0; e < effectors.size(); ++e) {
    out << labels[e] << ": distance " << fixed(result.residuals[e].distance, 6) << " m";
    if (effectors[e].targetRotation) out << ", angle " << fixed(radiansToDegrees(result.residuals[e].angle), 4) << " deg";
    out << '\n';
  }
  out << "iterations " << result.iterations << (result.converged ? ", reached" : ", not reached") << '\n';
  if (const auto error = io::savePoseFile(*outPath, skeleton, figure->pose)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  if (!result.converged) {
    err << "posekit ik: not every target is within " << tolerance << "; the closest pose found is in " << *outPath
        << '\n';
    return kExitNotReached;
  }
  return kExitOk;
}

}  // namespace posekit::cli
