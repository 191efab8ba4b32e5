// `posekit reorder` and `posekit filter-euler`: Euler orders and rotation curves on the command line.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "posekit/animation/euler_tools.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"

namespace posekit::cli {
namespace {

constexpr std::string_view kReorderUsage =
    "usage: posekit reorder RIG --joint JOINT|all --order ORDER --rig-out RIG2.json\n"
    "                       [--pose POSE --pose-out POSE2.json] [--anim ANIM --anim-out ANIM2.json]\n";
constexpr std::string_view kReorderHelp =
    "\n"
    "Changes the Euler order of a spherical or free joint (or of every one, with --joint all) and\n"
    "keeps its orientation: the rig's default angles, the pose's values and every key of the\n"
    "animation's rotation curves are re-solved for the new order, each nearest the old values (keys:\n"
    "nearest the previous key, so the curves stay continuous). A joint's three curves get keys at\n"
    "every frame any of them had one, so the orientation is the same at every key; Bezier keys become\n"
    "cubic. Angle limits stay on rx, ry and rz as they are (a warning names such joints).\n"
    "  --order ORDER  XYZ, XZY, YXZ, YZX, ZXY or ZYX (\"XYZ\": x acts first, R = Rz Ry Rx)\n"
    "  --pose-out, --anim-out, --rig-out  where the results go; existing output files are replaced,\n"
    "                 but an output may not be one of the input files\n";

constexpr std::string_view kFilterUsage =
    "usage: posekit filter-euler RIG --anim ANIM --anim-out ANIM2.json [--joint JOINT|all]\n";
constexpr std::string_view kFilterHelp =
    "\n"
    "The Euler continuity filter: along each rotation curve, every key's angles become the equivalent\n"
    "angles nearest the previous key's (whole turns taken out, and the other solution of the order,\n"
    "first and last angle + 180 and middle 180 - middle, where it is nearer), so curves no longer flip;\n"
    "the orientation at every key is unchanged. Angles inside the limits are preferred, so a locked\n"
    "axis stays locked. Revolute joints lose whole turns. --joint picks one joint (default: all).\n"
    "Existing output files are replaced, but the output may not be one of the input files.\n";

std::string takeValue(std::span<const std::string_view> args, std::size_t& i, std::string_view usage) {
  if (i + 1 == args.size()) throw UsageError{std::string(args[i]) + " needs a value", usage};
  return std::string(args[++i]);
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  const std::filesystem::path ca = std::filesystem::weakly_canonical(a, ec);
  if (ec) return a == b;
  const std::filesystem::path cb = std::filesystem::weakly_canonical(b, ec);
  return ec ? a == b : ca == cb;
}

struct NamedPath {
  std::string_view option;  // "RIG", "--pose", ...
  const std::optional<std::string>* path;
};

// Refuses an output that names an input or another output: a command never overwrites what it reads.
void checkOutputs(std::initializer_list<NamedPath> inputs, std::initializer_list<NamedPath> outputs,
                  std::string_view usage) {
  for (auto o = outputs.begin(); o != outputs.end(); ++o) {
    if (!*o->path) continue;
    for (const NamedPath& in : inputs) {
      if (*in.path && sameFile(**o->path, **in.path)) {
        throw UsageError{std::string(o->option) + " " + **o->path + " is the input " + std::string(in.option) +
                             "; write to another file",
                         usage};
      }
    }
    for (auto p = outputs.begin(); p != o; ++p) {
      if (*p->path && sameFile(**o->path, **p->path)) {
        throw UsageError{std::string(p->option) + " and " + std::string(o->option) + " name the same file " + **o->path,
                         usage};
      }
    }
  }
}

// The joints --joint names: one, or every joint of `accepts` (all: at least one).
template <typename Accepts>
std::vector<JointIndex> pickJoints(const Skeleton& skeleton, const std::string& name, Accepts accepts,
                                   std::string_view what, std::string_view usage) {
  std::vector<JointIndex> joints;
  if (name == "all") {
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      if (accepts(skeleton.joint(j).type)) joints.push_back(j);
    }
    if (joints.empty()) throw UsageError{"--joint all: the rig has no " + std::string(what), usage};
    return joints;
  }
  const auto joint = skeleton.findJoint(name);
  if (!joint) throw UsageError{"--joint " + name + ": unknown joint \"" + name + "\"", usage};
  const JointType type = skeleton.joint(*joint).type;
  if (!accepts(type)) {
    throw UsageError{"--joint " + name + ": a " + std::string(toString(type)) + " joint; expected one of the " +
                         std::string(what),
                     usage};
  }
  return {*joint};
}

bool hasOrder(JointType type) { return traits(type).hasOrder; }
bool hasRotationCurves(JointType type) { return traits(type).hasOrder || type == JointType::Revolute; }

}  // namespace

int runReorder(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> rigPath, jointName, orderText, posePath, poseOut, animPath, animOut, rigOut;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kReorderUsage << kReorderHelp;
      return kExitOk;
    }
    if (arg == "--joint") jointName = takeValue(args, i, kReorderUsage);
    else if (arg == "--order") orderText = takeValue(args, i, kReorderUsage);
    else if (arg == "--pose") posePath = takeValue(args, i, kReorderUsage);
    else if (arg == "--pose-out") poseOut = takeValue(args, i, kReorderUsage);
    else if (arg == "--anim") animPath = takeValue(args, i, kReorderUsage);
    else if (arg == "--anim-out") animOut = takeValue(args, i, kReorderUsage);
    else if (arg == "--rig-out") rigOut = takeValue(args, i, kReorderUsage);
    else if (arg.starts_with("--")) throw UsageError{"unknown option " + std::string(arg), kReorderUsage};
    else if (rigPath) throw UsageError{"unexpected argument " + std::string(arg), kReorderUsage};
    else rigPath = std::string(arg);
  }
  if (!rigPath) throw UsageError{"missing RIG", kReorderUsage};
  if (!jointName) throw UsageError{"missing --joint JOINT|all", kReorderUsage};
  if (!orderText) throw UsageError{"missing --order ORDER", kReorderUsage};
  const auto order = parseEulerOrder(*orderText);
  if (!order) throw UsageError{"--order " + *orderText + ": expected XYZ, XZY, YXZ, YZX, ZXY or ZYX", kReorderUsage};
  if (!rigOut) throw UsageError{"missing --rig-out RIG2.json", kReorderUsage};
  if (posePath && !poseOut) throw UsageError{"--pose needs --pose-out POSE2.json", kReorderUsage};
  if (poseOut && !posePath) throw UsageError{"--pose-out needs --pose POSE", kReorderUsage};
  if (animPath && !animOut) throw UsageError{"--anim needs --anim-out ANIM2.json", kReorderUsage};
  if (animOut && !animPath) throw UsageError{"--anim-out needs --anim ANIM", kReorderUsage};
  checkOutputs({{"RIG", &rigPath}, {"--pose", &posePath}, {"--anim", &animPath}},
               {{"--rig-out", &rigOut}, {"--pose-out", &poseOut}, {"--anim-out", &animOut}}, kReorderUsage);

  auto rig = io::loadRigFile(*rigPath);
  if (!rig) {
    err << rig.error().toString() << '\n';
    return kExitBadFile;
  }
  printWarnings(rig.warnings(), err);
  const Skeleton before = std::move(rig).value();
  const std::vector<JointIndex> joints =
      pickJoints(before, *jointName, hasOrder, "spherical or free joints (they have an Euler order)", kReorderUsage);

  std::optional<Pose> pose;
  if (posePath) {
    auto loaded = io::loadPoseFile(*posePath, before);
    if (!loaded) {
      err << loaded.error().toString() << '\n';
      return kExitBadFile;
    }
    printWarnings(loaded.warnings(), err);
    pose = std::move(loaded).value();
  }
  std::optional<Animation> animation;
  if (animPath) {
    auto loaded = io::loadAnimationFile(*animPath, before);
    if (!loaded) {
      err << loaded.error().toString() << '\n';
      return kExitBadFile;
    }
    printWarnings(loaded.warnings(), err);
    animation = std::move(loaded).value();
  }

  Skeleton after = before;
  std::vector<std::string> changed, unchanged;
  try {
    for (JointIndex j : joints) {
      const JointDesc& desc = before.joint(j);
      if (desc.order == *order) {
        unchanged.push_back(desc.name);
        continue;
      }
      after = withEulerOrder(after, j, *order);
      changed.push_back(desc.name);
      const int e = desc.eulerParam();
      for (int a = 0; a < 3; ++a) {
        if (before.paramLimit(e + a).isLimited()) {
          err << "warning: joint '" << desc.name << "': its angle limits stay on rx, ry, rz, which now compose in "
              << toString(*order) << '\n';
          break;
        }
      }
    }
  } catch (const SkeletonError& e) {
    err << *rigPath << ": " << e.what() << " (re-solving the default angles for " << toString(*order) << ")\n";
    return kExitBadFile;
  }
  if (pose) reorderPose(before, after, pose->params);
  if (animation) reorderAnimation(before, after, *animation);

  // Every result is made before any file is written; each save is atomic.
  if (const auto error = io::saveRigFile(*rigOut, after)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  if (pose) {
    if (!withinLimits(after, *pose)) {
      err << "warning: " << *poseOut << ": some re-solved values lie outside their limits and are clamped when read\n";
    }
    if (const auto error = io::savePoseFile(*poseOut, after, *pose)) {
      err << *error << '\n';
      return kExitBadFile;
    }
  }
  if (animation) {
    if (const auto error = io::saveAnimationFile(*animOut, after, *animation)) {
      err << *error << '\n';
      return kExitBadFile;
    }
  }
  const auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
    return text;
  };
  out << "reordered " << changed.size() << (changed.size() == 1 ? " joint" : " joints") << " to " << toString(*order);
  if (!changed.empty()) out << ": " << list(changed);
  if (!unchanged.empty()) out << " (already " << toString(*order) << ": " << list(unchanged) << ")";
  out << '\n';
  return kExitOk;
}

int runFilterEuler(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  std::optional<std::string> rigPath, animPath, animOut;
  std::string jointName = "all";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kFilterUsage << kFilterHelp;
      return kExitOk;
    }
    if (arg == "--anim") animPath = takeValue(args, i, kFilterUsage);
    else if (arg == "--anim-out") animOut = takeValue(args, i, kFilterUsage);
    else if (arg == "--joint") jointName = takeValue(args, i, kFilterUsage);
    else if (arg.starts_with("--")) throw UsageError{"unknown option " + std::string(arg), kFilterUsage};
    else if (rigPath) throw UsageError{"unexpected argument " + std::string(arg), kFilterUsage};
    else rigPath = std::string(arg);
  }
  if (!rigPath) throw UsageError{"missing RIG", kFilterUsage};
  if (!animPath) throw UsageError{"missing --anim ANIM", kFilterUsage};
  if (!animOut) throw UsageError{"missing --anim-out ANIM2.json", kFilterUsage};
  checkOutputs({{"RIG", &rigPath}, {"--anim", &animPath}}, {{"--anim-out", &animOut}}, kFilterUsage);

  auto rig = io::loadRigFile(*rigPath);
  if (!rig) {
    err << rig.error().toString() << '\n';
    return kExitBadFile;
  }
  printWarnings(rig.warnings(), err);
  const Skeleton& skeleton = rig.value();
  const std::vector<JointIndex> joints = pickJoints(
      skeleton, jointName, hasRotationCurves, "spherical, free or revolute joints (they have rotation curves)", kFilterUsage);
  auto loaded = io::loadAnimationFile(*animPath, skeleton);
  if (!loaded) {
    err << loaded.error().toString() << '\n';
    return kExitBadFile;
  }
  printWarnings(loaded.warnings(), err);
  Animation animation = std::move(loaded).value();
  EulerFilterResult total;
  for (JointIndex j : joints) {
    const EulerFilterResult r = filterEuler(skeleton, animation, j);
    total.keysChanged += r.keysChanged;
    total.keysAdded += r.keysAdded;
    total.jointsChanged += r.jointsChanged;
  }
  if (const auto error = io::saveAnimationFile(*animOut, skeleton, animation)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  out << "filtered " << *animPath << ": " << total.keysChanged << (total.keysChanged == 1 ? " key" : " keys")
      << " changed on " << total.jointsChanged << (total.jointsChanged == 1 ? " joint" : " joints");
  if (total.keysAdded > 0) out << ", " << total.keysAdded << " keys added so each joint's curves share frames";
  out << '\n';
  return kExitOk;
}

}  // namespace posekit::cli
