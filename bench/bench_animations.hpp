#pragma once
// What the benchmarks share: the human rig, random DOF values and poses, and a clip with every DOF keyed.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/animation/animation.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/joint/swing_twist.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::bench {

[[noreturn]] inline void fail(std::string_view tool, const std::string& message) {
  std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(tool.size()), tool.data(), message.c_str());
  std::abort();
}

// assets/rigs/human.json, or the rig $POSEKIT_HUMAN_RIG names. `tool` names the benchmark in errors.
inline Skeleton loadHuman(std::string_view tool) {
  const char* env = std::getenv("POSEKIT_HUMAN_RIG");
  auto rig = io::loadRigFile(env != nullptr ? env : POSEKIT_HUMAN_RIG_PATH);
  if (!rig) fail(tool, "cannot load the human rig: " + rig.error().toString());
  return std::move(rig).value();
}

// Within the limits, or within +-pi (angles) / +-0.5 m (lengths) where a side is unlimited.
inline float randomParam(std::mt19937& rng, const ParamLimit& limit, ParamKind kind) {
  const float span = kind == ParamKind::Angle ? std::numbers::pi_v<float> : 0.5f;
  const float lo = std::isfinite(limit.min) ? limit.min : -span;
  const float hi = std::isfinite(limit.max) ? limit.max : span;
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// Every DOF of `skeleton` from randomParam, in pose order.
inline std::vector<float> randomPose(const Skeleton& skeleton, std::mt19937& rng) {
  std::vector<float> params(static_cast<std::size_t>(skeleton.paramCount()));
  for (const JointDesc& joint : skeleton.joints()) {
    for (int p = 0; p < joint.paramCount(); ++p) {
      params[static_cast<std::size_t>(joint.firstParam + p)] = randomParam(rng, joint.limits[p], joint.paramKind(p));
    }
  }
  return params;
}

// The Euler angles (the joint's order) of a random rotation well inside a swing-twist joint's
// limits: the swing up to half way to the cone's boundary in a uniform direction, the twist in the
// middle half of its range. Keys drawn this way stay inside the cone between keys too, so clips made
// of them measure the inside path of clampSwingTwist, as real motion mostly does.
inline glm::vec3 randomInsideSwingTwist(const JointDesc& joint, std::mt19937& rng) {
  const SwingTwistLimit& limit = *joint.swingTwist;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float theta = 2.0f * std::numbers::pi_v<float> * unit(rng), scale = 0.5f * unit(rng);
  const float c = std::cos(theta), s = std::sin(theta);
  const float a = scale * c * (c >= 0.0f ? limit.halfAngles[0] : limit.halfAngles[1]);
  const float b = scale * s * (s >= 0.0f ? limit.halfAngles[2] : limit.halfAngles[3]);
  const float mid = 0.5f * (limit.twistMin + limit.twistMax), half = 0.25f * (limit.twistMax - limit.twistMin);
  const float twist = mid + half * (2.0f * unit(rng) - 1.0f);
  return matrixToEuler(joint.order, composeSwingTwist(limit, {a, b, twist}));
}

// Frames 0 .. lastFrame at `fps`, every DOF keyed every `keyStep` frames from 0 (cubic keys,
// random values from `seed`: randomParam, or randomInsideSwingTwist for a swing-twist joint's angles).
inline Animation keyedAnimation(const Skeleton& skeleton, int lastFrame, int keyStep, unsigned seed, double fps = 30.0) {
  std::mt19937 rng(seed);
  Animation animation(skeleton, fps, 0.0, lastFrame);
  for (const JointDesc& joint : skeleton.joints()) {
    std::vector<std::vector<Key>> keys(static_cast<std::size_t>(joint.paramCount()));
    const int firstAngle = joint.type == JointType::Free ? 3 : 0;
    for (int frame = 0; frame <= lastFrame; frame += keyStep) {
      glm::vec3 cone(0.0f);
      if (joint.swingTwist) cone = randomInsideSwingTwist(joint, rng);
      for (int p = 0; p < joint.paramCount(); ++p) {
        const bool inCone = joint.swingTwist && p >= firstAngle && p < firstAngle + 3;
        const float value = inCone ? cone[p - firstAngle] : randomParam(rng, joint.limits[p], joint.paramKind(p));
        keys[static_cast<std::size_t>(p)].push_back(Key{static_cast<double>(frame), value, Interpolation::Cubic, {}, {}});
      }
    }
    for (int p = 0; p < joint.paramCount(); ++p) {
      animation.setCurve(joint.firstParam + p, Curve(std::move(keys[static_cast<std::size_t>(p)])));
    }
  }
  return animation;
}

}  // namespace posekit::bench
