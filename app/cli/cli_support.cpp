#include "cli/cli_support.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>

#include "posekit/io/anim_json.hpp"
#include "posekit/io/parse_number.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"

namespace posekit::cli {
namespace {

// "JOINT.DOF=VALUE", split at the last dot before the '=' (joint names may contain dots).
struct SetArg {
  std::string joint;
  std::string dof;
  double value = 0.0;
};

std::optional<SetArg> parseSet(std::string_view text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) return std::nullopt;
  const std::string_view target = text.substr(0, equals);
  const std::string_view number = text.substr(equals + 1);
  const std::size_t dot = target.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == target.size()) return std::nullopt;
  const auto value = io::parseNumber(number);
  if (!value) return std::nullopt;
  return SetArg{std::string(target.substr(0, dot)), std::string(target.substr(dot + 1)), *value};
}

}  // namespace

bool isHelp(std::string_view arg) { return arg == "--help" || arg == "-h"; }

bool FigureArgs::take(std::span<const std::string_view> args, std::size_t& i, std::string_view usage) {
  const std::string_view arg = args[i];
  if (arg != "--pose" && arg != "--set" && arg != "--anim" && arg != "--frame" && arg != "--time") return false;
  if (i + 1 == args.size()) throw UsageError{std::string(arg) + " needs a value", usage};
  const std::string_view value = args[++i];
  if (arg == "--pose") posePath = std::string(value);
  else if (arg == "--anim") animationPath = std::string(value);
  else if (arg == "--set") sets.push_back(value);
  else {
    const auto number = io::parseNumber(value);
    if (!number) throw UsageError{std::string(arg) + " " + std::string(value) + ": expected a number", usage};
    (arg == "--frame" ? frame : time) = *number;
  }
  return true;
}

void Figure::sampleAt(double at) {
  if (animation) {
    sampleAnimation(skeleton, *animation, at, pose.params);
    clampToLimits(skeleton, pose);  // Bezier handles and slerps may leave the limits
  }
  for (const auto& [param, value] : overrides) pose.params[param] = value;
  clampToLimits(skeleton, pose);  // a --set leader moves its followers; a --set swing-twist joint stays in its cone
}

void printWarnings(const std::vector<std::string>& warnings, std::ostream& err) {
  for (const std::string& w : warnings) err << "warning: " << w << '\n';
}

std::optional<Figure> loadFigure(const FigureArgs& args, std::string_view usage, std::ostream& err, bool needFrame) {
  if (!args.rigPath) throw UsageError{"missing RIG", usage};
  if (args.posePath && args.animationPath) throw UsageError{"--pose and --anim cannot be combined", usage};
  if (args.frame && args.time) throw UsageError{"--frame and --time cannot be combined", usage};
  if ((args.frame || args.time) && !args.animationPath) throw UsageError{"--frame and --time need --anim", usage};
  if (args.animationPath && needFrame && !args.frame && !args.time) throw UsageError{"--anim needs --frame N or --time SECONDS", usage};
  auto rig = io::loadRigFile(*args.rigPath);
  if (!rig) {
    err << rig.error().toString() << '\n';
    return std::nullopt;
  }
  Figure figure{std::move(rig).value(), {}, std::nullopt, {}};
  const Skeleton& skeleton = figure.skeleton;
  figure.pose = defaultPose(skeleton);
  if (args.posePath) {
    auto loaded = io::loadPoseFile(*args.posePath, skeleton);
    if (!loaded) {
      err << loaded.error().toString() << '\n';
      return std::nullopt;
    }
    printWarnings(loaded.warnings(), err);
    figure.pose = std::move(loaded).value();
  }
  if (args.animationPath) {
    auto loaded = io::loadAnimationFile(*args.animationPath, skeleton);
    if (!loaded) {
      err << loaded.error().toString() << '\n';
      return std::nullopt;
    }
    printWarnings(loaded.warnings(), err);
    figure.animation = std::move(loaded).value();
  }
  for (std::string_view text : args.sets) {
    const std::string context = "--set " + std::string(text) + ": ";
    const auto set = parseSet(text);
    if (!set) throw UsageError{context + "expected JOINT.DOF=VALUE", usage};
    const auto joint = skeleton.findJoint(set->joint);
    if (!joint) throw UsageError{context + "unknown joint \"" + set->joint + "\"", usage};
    const auto param = skeleton.findParam(*joint, set->dof);
    if (!param) throw UsageError{context + "joint \"" + set->joint + "\" has no DOF \"" + set->dof + "\"", usage};
    const JointDesc& desc = skeleton.joint(*joint);
    const ParamKind kind = desc.paramKind(*param - desc.firstParam);
    const float value = io::paramFromFileUnits(kind, set->value);
    const ParamLimit& limit = skeleton.paramLimit(*param);
    const float clamped = std::clamp(value, limit.min, limit.max);
    if (clamped != value) {
      err << "warning: " << context << "outside the limits, clamped to " << io::paramToFileUnits(kind, clamped) << '\n';
    }
    figure.overrides.emplace_back(*param, clamped);
  }
  if (figure.animation && (args.frame || args.time)) {
    figure.sampleAt(args.frame ? *args.frame : figure.animation->frameAtTime(*args.time));
  } else {
    for (const auto& [param, value] : figure.overrides) figure.pose.params[param] = value;
    const Pose set = figure.pose;
    clampToLimits(figure.skeleton, figure.pose);
    // The loaded pose was inside already: a swing-twist joint that moved was taken out by --set.
    for (const JointDesc& desc : skeleton.joints()) {
      if (!desc.swingTwist) continue;
      const auto e = static_cast<std::ptrdiff_t>(desc.eulerParam());
      if (std::equal(set.params.begin() + e, set.params.begin() + e + 3, figure.pose.params.begin() + e)) continue;
      err << "warning: --set " << desc.name << ": outside the swing cone or twist range, clamped to";
      for (int k = 0; k < 3; ++k) {
        err << ' ' << desc.paramName(desc.eulerParam() - desc.firstParam + k) << '='
            << io::paramToFileUnits(ParamKind::Angle, figure.pose.params[static_cast<std::size_t>(e + k)]);
      }
      err << '\n';
    }
  }
  return figure;
}

std::optional<std::pair<int, int>> parseSize(std::string_view text) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  int width = 0, height = 0;
  const auto parse = [](std::string_view part, int& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty() && out >= 1 && out <= 16384;
  };
  if (!parse(text.substr(0, x), width) || !parse(text.substr(x + 1), height)) return std::nullopt;
  return std::pair(width, height);
}

}  // namespace posekit::cli
