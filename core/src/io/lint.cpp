#include "posekit/io/lint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include <glm/trigonometric.hpp>

#include "json_support.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/box_overlap.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/text/number_text.hpp"
#include "read_json.hpp"

namespace posekit::io {
namespace {

using detail::Json;

// Frames an animation is checked at, at most: beyond this the rest is left out, with a warning.
constexpr long kMaxLintFrames = 100000;

std::string unitText(ParamKind kind) { return kind == ParamKind::Angle ? " deg" : " m"; }

std::string valueText(ParamKind kind, float value) {
  return formatForMessage(paramToFileUnits(kind, value)) + unitText(kind);
}

std::string paramSubject(const Skeleton& skeleton, int param) {
  const JointDesc& desc = skeleton.joint(skeleton.jointOfParam(param));
  return desc.name + "." + std::string(desc.paramName(param - desc.firstParam));
}

ParamKind kindOf(const Skeleton& skeleton, int param) {
  const JointDesc& desc = skeleton.joint(skeleton.jointOfParam(param));
  return desc.paramKind(param - desc.firstParam);
}

LintProblem paramProblem(const Skeleton& skeleton, int param, std::optional<double> frame, LintSeverity severity,
                         std::string message) {
  return {paramSubject(skeleton, param), skeleton.jointOfParam(param), frame, severity, std::move(message)};
}

// "170 deg is above the maximum 150 deg", or nullopt within the limits.
std::optional<std::string> limitMessage(ParamKind kind, float value, const ParamLimit& limit) {
  if (value >= limit.min && value <= limit.max) return std::nullopt;
  const bool below = value < limit.min;
  return valueText(kind, value) + " is " + (below ? "below the minimum " : "above the maximum ") +
         valueText(kind, below ? limit.min : limit.max);
}

std::string degreesText(double degrees) { return formatForMessage(std::round(degrees * 100.0) / 100.0) + " deg"; }

// An Euler joint's middle angle: its pose index, and how far it is from gimbal lock.
struct GimbalState {
  int param = -1;
  float distance = 0.0f;  // radians
};

std::optional<GimbalState> nearGimbalLock(const JointDesc& desc, std::span<const float> params) {
  if (!traits(desc.type).hasOrder) return std::nullopt;
  const int first = desc.eulerParam();
  const glm::vec3 angles(params[static_cast<std::size_t>(first)], params[static_cast<std::size_t>(first + 1)],
                         params[static_cast<std::size_t>(first + 2)]);
  const float distance = gimbalLockDistance(desc.order, angles);
  if (!(distance < degreesToRadians(kGimbalLintDegrees))) return std::nullopt;
  return GimbalState{first + eulerAxis(desc.order, 1), distance};
}

std::string gimbalMessage(const JointDesc& desc, std::span<const float> params, const GimbalState& state) {
  const std::string first(desc.paramName(desc.eulerParam() - desc.firstParam + eulerAxis(desc.order, 0)));
  const std::string last(desc.paramName(desc.eulerParam() - desc.firstParam + eulerAxis(desc.order, 2)));
  return valueText(ParamKind::Angle, params[static_cast<std::size_t>(state.param)]) + " is " +
         degreesText(radiansToDegrees(static_cast<double>(state.distance))) + " from gimbal lock at +-90 deg (order " +
         std::string(toString(desc.order)) + ": " + first + " and " + last + " turn about nearly one axis)";
}

// The joints with a box, and the pairs that may not run into each other: any two more than two
// links apart in the tree. Parent and child, grandparent and grandchild, and siblings meet at a
// joint they share or at the ends of one short bone (the chest's box and the upper arm's at the
// shoulder, past the clavicle): their boxes overlap there by design.
struct BoxPairs {
  std::vector<JointIndex> joints;
  std::vector<std::pair<JointIndex, JointIndex>> pairs;
};

bool withinTwoLinks(const Skeleton& skeleton, JointIndex i, JointIndex j) {
  const JointIndex pi = skeleton.joint(i).parent, pj = skeleton.joint(j).parent;
  if (pi == j || pj == i || (pi != kNoParent && pi == pj)) return true;
  return (pi != kNoParent && skeleton.joint(pi).parent == j) || (pj != kNoParent && skeleton.joint(pj).parent == i);
}

// How deep one box must sink into another to count: half the thinnest edge of the two, at least
// kBoxLintTolerance. Less is a box resting against another (an arm hanging against the torso,
// whose coarse boxes meet along the side); more is one passing into the other.
float boxLintDepth(const Skeleton& skeleton, JointIndex i, JointIndex j) {
  const glm::vec3& a = skeleton.joint(i).proxy.size;
  const glm::vec3& b = skeleton.joint(j).proxy.size;
  const float thinnest = std::min({a.x, a.y, a.z, b.x, b.y, b.z});
  return std::max(kBoxLintTolerance, 0.5f * thinnest);
}

BoxPairs boxPairs(const Skeleton& skeleton) {
  BoxPairs out;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    if (skeleton.joint(i).proxy.size != glm::vec3(0.0f)) out.joints.push_back(i);
  }
  for (std::size_t a = 0; a < out.joints.size(); ++a) {
    for (std::size_t b = a + 1; b < out.joints.size(); ++b) {
      const JointIndex i = out.joints[a], j = out.joints[b];
      if (withinTwoLinks(skeleton, i, j)) continue;
      out.pairs.emplace_back(i, j);
    }
  }
  return out;
}

OrientedBox worldBox(const Skeleton& skeleton, std::span<const glm::mat4> world, JointIndex i) {
  const ProxyBox& proxy = skeleton.joint(i).proxy;
  return {world[static_cast<std::size_t>(i)] * toMat4(proxy.jointFromBox()), proxy.size * 0.5f};
}

std::string overlapMessage(const Skeleton& skeleton, JointIndex other, float depth) {
  return "its box runs " + formatForMessage(std::round(static_cast<double>(depth) * 10000.0) / 10.0) +
         " mm into the box of " + skeleton.joint(other).name;
}

// The params with problems of their own (non-finite) take their defaults for the checks that
// need a whole pose (FK).
void appendPoseChecks(std::vector<LintProblem>& problems, const Skeleton& skeleton, std::span<const float> raw) {
  std::vector<float> params(raw.begin(), raw.end());
  const Pose defaults = defaultPose(skeleton);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const float value = raw[static_cast<std::size_t>(p)];
    if (!std::isfinite(value)) {
      problems.push_back(paramProblem(skeleton, p, std::nullopt, LintSeverity::Error,
                                      formatFloat(value) + " is not a finite number"));
      params[static_cast<std::size_t>(p)] = defaults.params[static_cast<std::size_t>(p)];
    } else if (skeleton.joint(skeleton.jointOfParam(p)).mimic) {
      continue;  // set from its leader, not from the file
    } else if (const auto message = limitMessage(kindOf(skeleton, p), value, skeleton.paramLimit(p))) {
      problems.push_back(paramProblem(skeleton, p, std::nullopt, LintSeverity::Error, *message));
    }
  }
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& desc = skeleton.joint(j);
    if (desc.swingTwist) {
      std::vector<float> clamped = params;
      if (clampSwingTwist(desc, clamped)) {
        problems.push_back({desc.name, j, std::nullopt, LintSeverity::Error, "outside its swing cone or twist range"});
      }
    }
    if (const auto state = nearGimbalLock(desc, params)) {
      problems.push_back(paramProblem(skeleton, state->param, std::nullopt, LintSeverity::Warning,
                                      gimbalMessage(desc, params, *state)));
    }
  }
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, params, fk);
  for (const auto& [a, b] : boxPairs(skeleton).pairs) {
    const float depth = boxOverlapDepth(worldBox(skeleton, fk.world, a), worldBox(skeleton, fk.world, b));
    if (depth > boxLintDepth(skeleton, a, b)) {
      problems.push_back({skeleton.joint(a).name, a, std::nullopt, LintSeverity::Warning, overlapMessage(skeleton, b, depth)});
    }
  }
}

// A problem lasting several sampled frames: where it started and ended, and its worst frame.
struct Run {
  bool open = false;
  double first = 0.0;
  double last = 0.0;
  double worstFrame = 0.0;
  float worst = 0.0f;  // larger is worse
  int frames = 0;
  std::vector<float> worstParams;  // the pose at the worst frame, for the message
};

void extend(Run& run, double frame, float badness, std::span<const float> params, bool keepParams) {
  if (!run.open) {
    run = Run{true, frame, frame, frame, badness, 0, {}};
    if (keepParams) run.worstParams.assign(params.begin(), params.end());
  } else if (badness > run.worst) {
    run.worst = badness;
    run.worstFrame = frame;
    if (keepParams) run.worstParams.assign(params.begin(), params.end());
  }
  run.last = frame;
  ++run.frames;
}

std::string spanText(const Run& run) {
  if (run.frames < 2) return "";
  return " (frames " + formatForMessage(run.first) + " to " + formatForMessage(run.last) + ")";
}

bool keyViolates(const Skeleton& skeleton, int param, const Key& key) {
  const ParamLimit& limit = skeleton.paramLimit(param);
  return !(key.value >= limit.min && key.value <= limit.max);
}

void appendAnimationChecks(std::vector<LintProblem>& problems, const Skeleton& skeleton, const Animation& animation) {
  const double fps = animation.fps();
  const double start = animation.start();
  const double end = animation.end();
  if (fps < 1.0) {
    problems.push_back({"fps", kNoParent, std::nullopt, LintSeverity::Warning,
                        formatForMessage(fps) + " fps is below 1 frame a second"});
  } else if (fps > 1000.0) {
    problems.push_back({"fps", kNoParent, std::nullopt, LintSeverity::Warning,
                        formatForMessage(fps) + " fps is above 1000 frames a second"});
  }
  if (start != std::floor(start)) {
    problems.push_back({"range", kNoParent, std::nullopt, LintSeverity::Warning,
                        "start " + formatForMessage(start) + " is not a whole frame: exports write frames " +
                            formatForMessage(start) + ", " + formatForMessage(start + 1.0) + ", ..."});
  }
  if (end - start != std::floor(end - start)) {
    problems.push_back({"range", kNoParent, std::nullopt, LintSeverity::Warning,
                        "frames " + formatForMessage(start) + " to " + formatForMessage(end) +
                            " are not a whole number of frames apart: exports stop at frame " +
                            formatForMessage(start + std::floor(end - start))});
  }
  if (end == start) {
    problems.push_back({"range", kNoParent, std::nullopt, LintSeverity::Warning,
                        "start and end are both frame " + formatForMessage(start) + ": the animation is one frame"});
  }
  const double wholeFrames = std::floor(end - start) + 1.0;
  const long frameCount = wholeFrames > static_cast<double>(kMaxLintFrames) ? kMaxLintFrames : static_cast<long>(wholeFrames);
  if (wholeFrames > static_cast<double>(kMaxLintFrames)) {
    problems.push_back({"range", kNoParent, std::nullopt, LintSeverity::Warning,
                        formatForMessage(wholeFrames) + " frames; lint checked the first " + std::to_string(kMaxLintFrames)});
  }
  const double checkedEnd = start + static_cast<double>(frameCount - 1);

  // The channels in parameter order, so the lines come out in skeleton order.
  std::vector<const Channel*> channels;
  for (const Channel& c : animation.channels()) channels.push_back(&c);
  std::sort(channels.begin(), channels.end(), [](const Channel* a, const Channel* b) { return a->param < b->param; });

  std::vector<double> frames;
  for (long i = 0; i < frameCount; ++i) frames.push_back(start + static_cast<double>(i));
  for (const Channel* c : channels) {
    const ParamKind kind = kindOf(skeleton, c->param);
    for (const Key& key : c->curve.keys()) {
      if (const auto message = limitMessage(kind, key.value, skeleton.paramLimit(c->param))) {
        problems.push_back(paramProblem(skeleton, c->param, key.frame, LintSeverity::Error, "key value " + *message));
      }
      if (key.frame < start || key.frame > end) {
        problems.push_back(paramProblem(skeleton, c->param, key.frame, LintSeverity::Warning,
                                        "key outside the range " + formatForMessage(start) + " to " +
                                            formatForMessage(end) + " (only the range plays and exports)"));
      } else if (key.frame <= checkedEnd) {
        frames.push_back(key.frame);
      }
    }
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());

  // Runs over the sampled frames, each closing into a line kept with its sort key.
  std::vector<std::pair<std::pair<int, long>, LintProblem>> runProblems;  // by (what and whose, when found)
  std::vector<Run> limitRuns(channels.size());
  std::vector<Run> gimbalRuns(static_cast<std::size_t>(skeleton.jointCount()));
  std::vector<Run> coneRuns(static_cast<std::size_t>(skeleton.jointCount()));
  const BoxPairs boxes = boxPairs(skeleton);
  std::vector<Run> boxRuns(boxes.pairs.size());
  std::vector<float> boxDepth(boxes.pairs.size(), 0.0f);
  long order = 0;

  const auto closeLimit = [&](std::size_t c) {
    Run& run = limitRuns[c];
    if (!run.open) return;
    run.open = false;
    const Channel& channel = *channels[c];
    const auto keys = channel.curve.keys();
    // A run next to a key past the limits is that key's doing, already reported.
    const auto after = std::upper_bound(keys.begin(), keys.end(), run.last, [](double f, const Key& k) { return f < k.frame; });
    if (after != keys.end() && keyViolates(skeleton, channel.param, *after)) return;
    const auto before = std::lower_bound(keys.begin(), keys.end(), run.first, [](const Key& k, double f) { return k.frame < f; });
    if (before != keys.begin() && keyViolates(skeleton, channel.param, *std::prev(before))) return;
    const float value = run.worstParams[0];
    const auto message = limitMessage(kindOf(skeleton, channel.param), value, skeleton.paramLimit(channel.param));
    // A sampled curve (BVH import) has no keys: its samples are what it holds, reported as runs
    // rather than a line per frame.
    const std::string text = channel.curve.isSampled() ? "sample " + *message : "sampled value " + *message + " between keys";
    runProblems.push_back({{channel.param, order++},
                           paramProblem(skeleton, channel.param, run.worstFrame, LintSeverity::Error, text + spanText(run))});
  };
  const auto closeGimbal = [&](JointIndex j) {
    Run& run = gimbalRuns[static_cast<std::size_t>(j)];
    if (!run.open) return;
    run.open = false;
    const JointDesc& desc = skeleton.joint(j);
    const auto state = nearGimbalLock(desc, run.worstParams);
    runProblems.push_back({{skeleton.paramCount() + j, order++},
                           paramProblem(skeleton, state->param, run.worstFrame, LintSeverity::Warning,
                                        gimbalMessage(desc, run.worstParams, *state) + spanText(run))});
  };
  const auto closeCone = [&](JointIndex j) {
    Run& run = coneRuns[static_cast<std::size_t>(j)];
    if (!run.open) return;
    run.open = false;
    runProblems.push_back({{skeleton.paramCount() + j, order++},
                           {skeleton.joint(j).name, j, run.worstFrame, LintSeverity::Error,
                            "outside its swing cone or twist range" + spanText(run)}});
  };
  const auto closeBox = [&](std::size_t p) {
    Run& run = boxRuns[p];
    if (!run.open) return;
    run.open = false;
    const auto [a, b] = boxes.pairs[p];
    runProblems.push_back({{skeleton.paramCount() + skeleton.jointCount() + static_cast<int>(p), order++},
                           {skeleton.joint(a).name, a, run.worstFrame, LintSeverity::Warning,
                            overlapMessage(skeleton, b, run.worst) + spanText(run)}});
  };

  Pose pose = defaultPose(skeleton);
  AnimationCursor cursor(animation);
  FkBuffers fk(skeleton);
  for (const double frame : frames) {
    sampleAnimation(skeleton, animation, frame, pose.params, cursor);
    applyMimic(skeleton, pose.params);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const Channel& channel = *channels[c];
      const auto keys = channel.curve.keys();
      const auto at = std::lower_bound(keys.begin(), keys.end(), frame, [](const Key& k, double f) { return k.frame < f; });
      const bool atKey = at != keys.end() && at->frame == frame;
      const float value = pose.params[static_cast<std::size_t>(channel.param)];
      const ParamLimit& limit = skeleton.paramLimit(channel.param);
      if (!atKey && !(value >= limit.min && value <= limit.max)) {
        const float excess = value < limit.min ? limit.min - value : value - limit.max;
        const float one[] = {value};
        extend(limitRuns[c], frame, excess, one, true);
      } else {
        closeLimit(c);
      }
    }
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      const JointDesc& desc = skeleton.joint(j);
      if (desc.swingTwist) {  // as pose lint checks it, every frame: worst where the cone moves the angles most
        // Clamped in place and put back: the joint's three angles are all the clamp writes.
        float* angles = pose.params.data() + desc.firstParam;
        const std::array<float, 3> sampled = {angles[0], angles[1], angles[2]};
        if (clampSwingTwist(desc, pose.params)) {
          float moved = 0.0f;
          for (int a = 0; a < 3; ++a) moved = std::max(moved, std::abs(angles[a] - sampled[a]));
          std::copy(sampled.begin(), sampled.end(), angles);
          extend(coneRuns[static_cast<std::size_t>(j)], frame, moved, {}, false);
        } else {
          closeCone(j);
        }
      }
      if (const auto state = nearGimbalLock(desc, pose.params)) {
        extend(gimbalRuns[static_cast<std::size_t>(j)], frame, -state->distance, pose.params, true);
      } else {
        closeGimbal(j);
      }
    }
    computeForwardKinematics(skeleton, pose, fk);
    for (std::size_t p = 0; p < boxes.pairs.size(); ++p) {
      const auto [a, b] = boxes.pairs[p];
      const float depth = boxOverlapDepth(worldBox(skeleton, fk.world, a), worldBox(skeleton, fk.world, b));
      if (depth > boxLintDepth(skeleton, a, b)) extend(boxRuns[p], frame, depth, {}, false);
      else closeBox(p);
    }
  }
  for (std::size_t c = 0; c < channels.size(); ++c) closeLimit(c);
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    closeCone(j);
    closeGimbal(j);
  }
  for (std::size_t p = 0; p < boxes.pairs.size(); ++p) closeBox(p);
  std::stable_sort(runProblems.begin(), runProblems.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (auto& [key, problem] : runProblems) problems.push_back(std::move(problem));
}

// Why a JSON value cannot be a finite float in file units `kind`, or nullopt when it can (or is
// no number at all: the reader says what is wrong then).
std::optional<std::string> nonFiniteReason(const Json& value, std::optional<ParamKind> kind) {
  if (value.is_null()) return "null is not a number (JSON writers put null for NaN and infinities)";
  if (!value.is_number()) return std::nullopt;
  const double v = value.get<double>();
  // 3e38: the readers' bound (json_support's Cursor::number), just under the largest float.
  if (std::isfinite(v) && std::abs(v) <= 3.0e38 && (!kind || std::isfinite(paramFromFileUnits(*kind, v)))) return std::nullopt;
  return formatForMessage(v) + (kind ? unitText(*kind) : "") + " is beyond the range of a float";
}

std::optional<JointIndex> jointNamed(const Skeleton& skeleton, const Json& name) {
  if (!name.is_string()) return std::nullopt;
  return skeleton.findJoint(name.get<std::string>());
}

}  // namespace

std::string LintProblem::toString() const {
  std::string out = subject;
  if (frame) out += " frame " + formatForMessage(*frame);
  out += severity == LintSeverity::Error ? ": error: " : ": warning: ";
  return out + message;
}

bool hasErrors(std::span<const LintProblem> problems) {
  return std::any_of(problems.begin(), problems.end(), [](const LintProblem& p) { return p.severity == LintSeverity::Error; });
}

std::vector<LintProblem> lintRig(const Skeleton& skeleton) {
  std::vector<LintProblem> problems;
  std::map<std::string, JointIndex> bvhNames;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    const auto warn = [&](std::string message) {
      problems.push_back({joint.name, i, std::nullopt, LintSeverity::Warning, "BVH export: " + std::move(message)});
    };
    std::string bvhName = joint.name;
    for (char& c : bvhName) {
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') c = '_';
    }
    if (bvhName.empty()) bvhName = "_";
    if (bvhName != joint.name) warn("no whitespace in BVH names; written as \"" + bvhName + "\"");
    if (const auto [it, inserted] = bvhNames.emplace(bvhName, i); !inserted) {
      warn("written as \"" + bvhName + "\", the name of joint " + skeleton.joint(it->second).name + " too");
    }
    const glm::vec3& r = joint.offset.rotation;
    if (r != glm::vec3(0.0f)) {
      warn("no rest rotations in BVH; the rest rotation (" + formatForMessage(radiansToDegrees(static_cast<double>(r.x))) +
           ", " + formatForMessage(radiansToDegrees(static_cast<double>(r.y))) + ", " +
           formatForMessage(radiansToDegrees(static_cast<double>(r.z))) + " deg, " + std::string(toString(joint.offset.order)) +
           ") is baked into its rotation channels, which then are not its DOF values");
    } else if (joint.type == JointType::Revolute) {
      int nonZero = 0;
      bool unit = true;
      for (int k = 0; k < 3; ++k) {
        if (joint.axis[k] == 0.0f) continue;
        ++nonZero;
        unit = unit && std::abs(joint.axis[k]) == 1.0f;
      }
      if (nonZero != 1 || !unit) {
        warn("BVH turns about x, y and z only; the angle about the axis (" + formatForMessage(joint.axis.x) + ", " +
             formatForMessage(joint.axis.y) + ", " + formatForMessage(joint.axis.z) +
             ") is written as three rotation channels");
      }
    }
  }
  return problems;
}

std::vector<LintProblem> lintPose(const Skeleton& skeleton, const Pose& pose) {
  if (pose.params.size() != static_cast<std::size_t>(skeleton.paramCount())) {
    throw std::invalid_argument("lintPose: pose has " + std::to_string(pose.params.size()) + " values, skeleton has " +
                                std::to_string(skeleton.paramCount()) + " parameters");
  }
  std::vector<LintProblem> problems = lintRig(skeleton);
  appendPoseChecks(problems, skeleton, pose.params);
  return problems;
}

std::vector<LintProblem> lintAnimation(const Skeleton& skeleton, const Animation& animation) {
  std::vector<LintProblem> problems = lintRig(skeleton);
  appendAnimationChecks(problems, skeleton, animation);
  return problems;
}

LoadResult<std::vector<LintProblem>> lintPoseText(std::string_view text, std::string_view displayName,
                                                  const Skeleton& skeleton) {
  auto parsed = detail::parseJson(text, displayName);
  if (!parsed) return parsed.error();
  Json json = parsed.value();
  std::vector<LintProblem> nonFinite;
  if (json.is_object() && json.contains("values") && json["values"].is_object()) {
    for (auto& [jointName, dofs] : json["values"].items()) {
      const auto joint = skeleton.findJoint(jointName);
      if (!joint || !dofs.is_object()) continue;
      std::vector<std::string> erase;
      for (auto& [dofName, value] : dofs.items()) {
        const auto param = skeleton.findParam(*joint, dofName);
        if (!param) continue;
        if (const auto reason = nonFiniteReason(value, kindOf(skeleton, *param))) {
          nonFinite.push_back(paramProblem(skeleton, *param, std::nullopt, LintSeverity::Error, *reason));
          erase.push_back(dofName);
        }
      }
      for (const std::string& name : erase) dofs.erase(name);
    }
  }
  auto pose = detail::readPoseJson(json, text, displayName, skeleton, false);
  if (!pose) return pose.error();
  std::vector<LintProblem> problems = lintRig(skeleton);
  problems.insert(problems.end(), nonFinite.begin(), nonFinite.end());
  appendPoseChecks(problems, skeleton, pose.value().params);
  return LoadResult<std::vector<LintProblem>>(std::move(problems), pose.warnings());
}

LoadResult<std::vector<LintProblem>> lintAnimationText(std::string_view text, std::string_view displayName,
                                                       const Skeleton& skeleton) {
  auto parsed = detail::parseJson(text, displayName);
  if (!parsed) return parsed.error();
  Json json = parsed.value();
  std::vector<LintProblem> nonFinite;
  if (json.is_object() && json.contains("channels") && json["channels"].is_array()) {
    Json& channels = json["channels"];
    std::vector<std::size_t> emptied;
    for (std::size_t c = 0; c < channels.size(); ++c) {
      Json& channel = channels[c];
      if (!channel.is_object() || !channel.contains("joint") || !channel.contains("dof") || !channel["dof"].is_string() ||
          !channel.contains("keys") || !channel["keys"].is_array() || channel["keys"].empty()) {
        continue;
      }
      const auto joint = jointNamed(skeleton, channel["joint"]);
      if (!joint) continue;
      const auto param = skeleton.findParam(*joint, channel["dof"].get<std::string>());
      if (!param) continue;
      const ParamKind kind = kindOf(skeleton, *param);
      Json& keys = channel["keys"];
      std::vector<std::size_t> erase;
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const Json& key = keys[k];
        if (!key.is_object()) continue;
        const std::string where = "keys[" + std::to_string(k) + "]";
        if (key.contains("frame")) {
          if (const auto reason = nonFiniteReason(key["frame"], std::nullopt)) {
            nonFinite.push_back(paramProblem(skeleton, *param, std::nullopt, LintSeverity::Error, where + ".frame: " + *reason));
            erase.push_back(k);
            continue;
          }
        }
        std::optional<double> frame;
        if (key.contains("frame") && key["frame"].is_number()) frame = key["frame"].get<double>();
        std::optional<std::string> reason;
        std::string what;
        if (key.contains("value") && (reason = nonFiniteReason(key["value"], kind))) what = "key value ";
        for (const char* handle : {"in", "out"}) {
          if (reason || !key.contains(handle) || !key[handle].is_array() || key[handle].size() != 2) continue;
          if ((reason = nonFiniteReason(key[handle][0], std::nullopt))) what = std::string("the ") + handle + " handle's frame offset ";
          else if ((reason = nonFiniteReason(key[handle][1], kind))) what = std::string("the ") + handle + " handle's value offset ";
        }
        if (!reason) continue;
        nonFinite.push_back(paramProblem(skeleton, *param, frame, LintSeverity::Error, what + *reason));
        erase.push_back(k);
      }
      for (auto it = erase.rbegin(); it != erase.rend(); ++it) keys.erase(*it);
      if (keys.empty()) emptied.push_back(c);
    }
    for (auto it = emptied.rbegin(); it != emptied.rend(); ++it) channels.erase(*it);
  }
  auto animation = detail::readAnimationJson(json, text, displayName, skeleton);
  if (!animation) return animation.error();
  std::vector<LintProblem> problems = lintRig(skeleton);
  problems.insert(problems.end(), nonFinite.begin(), nonFinite.end());
  appendAnimationChecks(problems, skeleton, animation.value());
  return LoadResult<std::vector<LintProblem>>(std::move(problems), animation.warnings());
}

}  // namespace posekit::io
