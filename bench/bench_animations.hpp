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

// Frames 0 .. lastFrame at `fps`, every DOF keyed every `keyStep` frames from 0 (cubic keys,
// random values from `seed`).
inline Animation keyedAnimation(const Skeleton& skeleton, int lastFrame, int keyStep, unsigned seed, double fps = 30.0) {
  std::mt19937 rng(seed);
  Animation animation(skeleton, fps, 0.0, lastFrame);
  for (const JointDesc& joint : skeleton.joints()) {
    for (int p = 0; p < joint.paramCount(); ++p) {
      std::vector<Key> keys;
      for (int frame = 0; frame <= lastFrame; frame += keyStep) {
        keys.push_back(Key{static_cast<double>(frame), randomParam(rng, joint.limits[p], joint.paramKind(p)),
                           Interpolation::Cubic, {}, {}});
      }
      animation.setCurve(joint.firstParam + p, Curve(std::move(keys)));
    }
  }
  return animation;
}

}  // namespace posekit::bench
