// The exporters' clamp (io/export_frames.hpp, ExportClamp): clampToLimits bit for bit on every
// frame, while skipping the DOFs and cone tests it proves would change nothing. The clips mix
// curves inside, touching and beyond their limits, Bezier handles past them, sampled curves,
// quaternion-mode joints and swing-twist joints inside and outside their cones.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "io/export_frames.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/joint/swing_twist.hpp"
#include "posekit/math/euler.hpp"

using namespace posekit;

namespace {

Skeleton loadHuman() {
  auto rig = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json");
  REQUIRE(rig.ok());
  return std::move(rig).value();
}

// Every DOF keyed every 4 frames over 400 frames. `spread` scales the random values (radians or
// metres) around the middle of the limits; kinds rotate per DOF: cubic, linear past the limits,
// Bezier with handles past them, sampled, step on the limits.
Animation mixedClip(const Skeleton& skeleton, float spread, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  constexpr int kLast = 400;
  Animation animation(skeleton, 30.0, 0.0, kLast);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    const bool finite = std::isfinite(limit.min) && std::isfinite(limit.max);
    const float mid = finite ? 0.5f * (limit.min + limit.max) : 0.0f;
    const float half = finite ? 0.5f * (limit.max - limit.min) : std::numbers::pi_v<float>;
    const auto inside = [&](float scale) { return mid + scale * spread * half * unit(rng); };
    const int kind = p % 5;
    if (kind == 3) {
      std::vector<float> samples(kLast + 1);
      for (float& v : samples) v = inside(1.1f);
      animation.setCurve(p, Curve::sampled(0.0, std::move(samples)));
      continue;
    }
    std::vector<Key> keys;
    for (int f = 0; f <= kLast; f += 4) {
      Key key{static_cast<double>(f), inside(kind == 1 ? 1.2f : 1.0f), Interpolation::Cubic, {}, {}};
      if (kind == 1) key.interp = Interpolation::Linear;
      if (kind == 2) {
        key.interp = Interpolation::Bezier;
        key.in = {-1.0, 0.3f * unit(rng)};
        key.out = {1.0, 0.3f * unit(rng)};
      }
      if (kind == 4) {
        key.interp = Interpolation::Step;
        if (finite) key.value = (f / 4) % 2 ? limit.max : limit.min;
      }
      keys.push_back(key);
    }
    animation.setCurve(p, Curve(std::move(keys)));
  }
  return animation;
}

void checkSameAsClampToLimits(const Skeleton& skeleton, const Animation& animation) {
  const io::detail::ExportClamp clamp(skeleton, animation);
  Pose fast = defaultPose(skeleton);
  for (double frame = animation.start(); frame <= animation.end(); frame += 0.5) {
    sampleAnimation(skeleton, animation, frame, fast.params);
    Pose reference = fast;
    clampToLimits(skeleton, reference);
    clamp.apply(fast);
    REQUIRE(fast.params.size() == reference.params.size());
    if (std::memcmp(fast.params.data(), reference.params.data(), fast.params.size() * sizeof(float)) != 0) {
      for (std::size_t p = 0; p < fast.params.size(); ++p) {
        CAPTURE(p);
        CHECK(fast.params[p] == reference.params[p]);
      }
      FAIL("frame " << frame << " differs from clampToLimits");
    }
  }
}

}  // namespace

TEST_CASE("export clamp: equals clampToLimits bit for bit on clips inside, on and past their limits") {
  const Skeleton human = loadHuman();
  for (const float spread : {0.02f, 0.3f, 0.9f, 1.0f}) {
    CAPTURE(spread);
    checkSameAsClampToLimits(human, mixedClip(human, spread, 7u));
  }
}

TEST_CASE("export clamp: quaternion-mode joints and swing-twist joints far outside their cones") {
  const Skeleton human = loadHuman();
  Animation animation = mixedClip(human, 1.0f, 11u);
  int quaternionJoints = 0;
  for (JointIndex j = 0; j < human.jointCount(); ++j) {
    const JointType type = human.joint(j).type;
    if ((type == JointType::Spherical || type == JointType::Free) && j % 2 == 0) {
      animation.setRotationInterpolation(j, RotationInterpolation::Quaternion);
      ++quaternionJoints;
    }
  }
  REQUIRE(quaternionJoints > 0);
  checkSameAsClampToLimits(human, animation);

  // The cone joints' angles across a whole turn: most frames outside the cones.
  Animation wide = mixedClip(human, 0.3f, 13u);
  std::mt19937 rng(5u);
  std::uniform_real_distribution<float> angle(-3.0f, 3.0f);
  int cones = 0;
  for (const JointDesc& joint : human.joints()) {
    if (!joint.swingTwist) continue;
    ++cones;
    for (int k = 0; k < 3; ++k) {
      std::vector<Key> keys;
      for (int f = 0; f <= 400; f += 8) keys.push_back(Key{static_cast<double>(f), angle(rng), Interpolation::Cubic, {}, {}});
      wide.setCurve(joint.eulerParam() + k, Curve(std::move(keys)));
    }
  }
  REQUIRE(cones > 0);
  checkSameAsClampToLimits(human, wide);
}

TEST_CASE("export clamp: swing-twist joints keyed all over their cones, up to and just past the boundary") {
  const Skeleton human = loadHuman();
  Animation animation = mixedClip(human, 0.3f, 17u);
  std::mt19937 rng(23u);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (const JointDesc& joint : human.joints()) {
    if (!joint.swingTwist) continue;
    const SwingTwistLimit& limit = *joint.swingTwist;
    std::array<std::vector<Key>, 3> keys;
    for (int f = 0; f <= 400; f += 2) {
      // Every distance from the centre to 5% past the boundary, in a uniform direction.
      const float theta = 2.0f * std::numbers::pi_v<float> * unit(rng), scale = 1.05f * unit(rng);
      const float c = std::cos(theta), s = std::sin(theta);
      const float a = scale * c * (c >= 0.0f ? limit.halfAngles[0] : limit.halfAngles[1]);
      const float b = scale * s * (s >= 0.0f ? limit.halfAngles[2] : limit.halfAngles[3]);
      const float twist = limit.twistMin + (limit.twistMax - limit.twistMin) * (1.1f * unit(rng) - 0.05f);
      const glm::vec3 angles = matrixToEuler(joint.order, composeSwingTwist(limit, {a, b, twist}));
      for (int k = 0; k < 3; ++k) {
        keys[static_cast<std::size_t>(k)].push_back(Key{static_cast<double>(f), angles[k], Interpolation::Linear, {}, {}});
      }
    }
    for (int k = 0; k < 3; ++k) animation.setCurve(joint.eulerParam() + k, Curve(std::move(keys[static_cast<std::size_t>(k)])));
  }
  checkSameAsClampToLimits(human, animation);
}
