// Animations: time to frames, whole-pose sampling with defaults, Euler against quaternion
// rotation interpolation (hand-computed), determinism in any order, and caller errors.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/fk_targets.hpp"
#include "posekit/math/euler.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

float deg(double degrees) { return static_cast<float>(degrees * test::kPiD / 180.0); }

Key key(double frame, float value, Interpolation interp = Interpolation::Linear) {
  return Key{frame, value, interp, {}, {}};
}

// root (free, tx default 0.25 m), ball (spherical XYZ, rx default 5 degrees), knee (revolute),
// tip (fixed). Params: root 0..5, ball 6..8, knee 9.
Skeleton makeRig(EulerOrder ballOrder = EulerOrder::XYZ) {
  JointSpec ball = test::withLimit(test::spec("ball", "root", JointType::Spherical, {0, 1, 0}), 0, -3.0f, 3.0f, deg(5));
  ball.order = ballOrder;
  return test::build({test::withLimit(test::spec("root", std::nullopt, JointType::Free), 0, -1.0f, 1.0f, 0.25f),
                      ball,
                      test::withAxis(test::spec("knee", "ball", JointType::Revolute, {0, 1, 0}), {1, 0, 0}),
                      test::spec("tip", "knee", JointType::Fixed, {0, 1, 0})},
                     "rig");
}

constexpr int kBallRx = 6;

// Keys (0, 0, 0) at frame 0 and `end` at frame 10 on the ball's rx, ry, rz, all `interp`.
Animation ballTurn(const Skeleton& rig, const glm::vec3& end, RotationInterpolation mode,
                   Interpolation interp = Interpolation::Linear) {
  Animation animation(rig, 24, 0, 10);
  for (int a = 0; a < 3; ++a) animation.setCurve(kBallRx + a, Curve({key(0, 0, interp), key(10, end[a])}));
  animation.setRotationInterpolation(1, mode);
  return animation;
}

glm::vec3 ballAngles(const Skeleton& rig, const Animation& animation, double frame) {
  const Pose pose = samplePose(rig, animation, frame);
  return {pose.params[kBallRx], pose.params[kBallRx + 1], pose.params[kBallRx + 2]};
}

// The angle of the rotation taking a to b, in radians.
float angleBetween(const glm::mat3& a, const glm::mat3& b) {
  const glm::mat3 r = glm::transpose(a) * b;
  return std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0f) / 2.0f, -1.0f, 1.0f));
}

std::string invalidArgument(const auto& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST_CASE("clip: time in seconds is frame t * fps at the scene rate") {
  const Skeleton rig = makeRig();
  for (const double fps : {24.0, 25.0, 30.0, 60.0, 29.97, 7.5}) {
    const Animation animation(rig, fps, 0, 100);
    CAPTURE(fps);
    CHECK(animation.frameAtTime(0.0) == 0.0);
    CHECK(animation.frameAtTime(2.0) == doctest::Approx(2.0 * fps));
    CHECK(animation.timeAtFrame(fps * 3.0) == doctest::Approx(3.0));
  }
  const Animation film(rig, 24, 0, 48);
  CHECK(film.frameAtTime(0.5) == 12.0);
  CHECK(film.frameAtTime(1.0 / 48.0) == doctest::Approx(0.5));
  CHECK(film.timeAtFrame(48) == 2.0);
  const Animation video(rig, 30, 0, 48);
  CHECK(video.frameAtTime(1.5) == 45.0);
}

TEST_CASE("clip: sampling writes curves where animated and defaults everywhere else") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 30, 0, 20);
  animation.setCurve(9, Curve({key(0, 0), key(20, 1)}));        // knee
  animation.setCurve(2, Curve({key(5, -0.5f, Interpolation::Step), key(15, 0.5f)}));  // root tz
  std::vector<float> params(static_cast<std::size_t>(rig.paramCount()), 99.0f);
  sampleAnimation(rig, animation, 10, params);
  CHECK(params[0] == 0.25f);      // root tx default
  CHECK(params[1] == 0.0f);
  CHECK(params[2] == -0.5f);      // step holds
  CHECK(params[kBallRx] == deg(5));  // ball rx default
  CHECK(params[7] == 0.0f);
  CHECK(params[9] == 0.5f);
  sampleAnimation(rig, animation, 30, params);  // past the end: held
  CHECK(params[2] == 0.5f);
  CHECK(params[9] == 1.0f);

  const Pose pose = samplePose(rig, animation, 5);
  CHECK(pose.params.size() == 10);
  CHECK(pose.params[9] == 0.25f);
}

TEST_CASE("clip: the playhead's pose samples the curves over the current pose, clamping only what they change") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 30, 0, 20);
  animation.setCurve(2, Curve({key(0, 0), key(10, 0.5f)}));         // root tz, unlimited
  animation.setCurve(kBallRx, Curve({key(0, 0), key(10, 4.0f)}));    // ball rx, limits [-3, 3]
  std::vector<float> current = defaultPose(rig).params;
  current[0] = 5.0f;  // root tx, outside its [-1, 1]: left there while limits were ignored
  current[1] = 0.7f;  // root ty, no curve
  current[kBallRx + 1] = 0.3f;
  std::vector<float> into(current.size(), 99.0f);
  samplePlayheadPose(rig, animation, 10, current, into);
  CHECK(into[0] == 5.0f);  // no curve: the current value, even outside the limits
  CHECK(into[1] == 0.7f);
  CHECK(into[2] == 0.5f);
  CHECK(into[kBallRx] == 3.0f);  // the curve's 4 rad, clamped
  CHECK(into[kBallRx + 1] == 0.3f);
  CHECK(into[9] == current[9]);
  samplePlayheadPose(rig, animation, 10, current, into, true);  // limits ignored
  CHECK(into[kBallRx] == 4.0f);
  CHECK(into[0] == 5.0f);
  CHECK(invalidArgument([&] {
          samplePlayheadPose(rig, animation, 0, current, std::span<float>(into).first(3));
        }) == "samplePlayheadPose: current has 10 values, into 3");
}

TEST_CASE("clip: channels stay in param order as curves are set, replaced and removed") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 30, 0, 20);
  animation.setCurve(9, Curve({key(0, 1)}));
  animation.setCurve(3, Curve({key(0, 2)}));
  animation.setCurve(7, Curve({key(0, 3)}));
  REQUIRE(animation.channels().size() == 3);
  CHECK(animation.channels()[0].param == 3);
  CHECK(animation.channels()[1].param == 7);
  CHECK(animation.channels()[2].param == 9);
  CHECK(animation.channelOf(7) == 1);
  CHECK(animation.channelOf(8) == -1);
  animation.setCurve(7, Curve({key(0, 4)}));
  CHECK(animation.channels().size() == 3);
  CHECK(animation.curve(7)->keys()[0].value == 4.0f);
  CHECK(animation.removeCurve(3));
  CHECK_FALSE(animation.removeCurve(3));
  CHECK(animation.channelOf(9) == 1);
  CHECK(animation.curve(3) == nullptr);
  CHECK(animation.curve(-1) == nullptr);
  CHECK(animation.curve(10) == nullptr);
  CHECK(invalidArgument([&] { animation.setCurve(10, Curve({key(0, 0)})); }) ==
        "Animation::setCurve: param 10 is out of range; the skeleton has 10 parameters");
}

TEST_CASE("clip: fps, range, rotation modes and sample sizes are checked") {
  const Skeleton rig = makeRig();
  CHECK(invalidArgument([&] { Animation(rig, 0, 0, 10); }) == "Animation: fps must be finite and above 0, got 0");
  CHECK(invalidArgument([&] { Animation(rig, -24, 0, 10); }) == "Animation: fps must be finite and above 0, got -24");
  CHECK(invalidArgument([&] { Animation(rig, 24, 10, 5); }) ==
        "Animation: the range must be finite with start <= end, got start 10, end 5");
  Animation animation(rig, 24, 3, 3);  // a one-frame range is fine
  CHECK(invalidArgument([&] { animation.setRotationInterpolation(2, RotationInterpolation::Quaternion); }) ==
        "Animation::setRotationInterpolation: joint 2 has no Euler angles; only spherical and free joints "
        "interpolate by quaternion");
  animation.setRotationInterpolation(0, RotationInterpolation::Quaternion);  // free: fine
  CHECK(animation.rotationParam(0) == 3);
  CHECK(animation.rotationParam(1) == kBallRx);
  CHECK(animation.rotationParam(2) == -1);
  CHECK(animation.viaQuaternion(3));
  CHECK_FALSE(animation.viaQuaternion(2));

  std::vector<float> shortParams(9);
  CHECK(invalidArgument([&] { sampleAnimation(rig, animation, 0, shortParams); }) ==
        "sampleAnimation: params has 9 entries, skeleton has 10 parameters");
  const Skeleton other = test::makeChain(2, JointType::Revolute);
  std::vector<float> otherParams(2);
  CHECK(invalidArgument([&] { sampleAnimation(other, animation, 0, otherParams); }) ==
        "sampleAnimation: animation is for 4 joints and 10 parameters, skeleton has 2 joints and 2 parameters");
  AnimationCursor stale(animation);
  animation.setCurve(9, Curve({key(0, 1)}));
  std::vector<float> params(10);
  CHECK(invalidArgument([&] { sampleAnimation(rig, animation, 0, params, stale); }) ==
        "sampleAnimation: cursor has 0 entries, animation has 1 channels");
}

TEST_CASE("clip: a 90 degree turn on two axes: Euler blends angles, quaternion slerps, both agree at keys") {
  const Skeleton rig = makeRig();
  const glm::vec3 end(deg(90), deg(90), 0);
  const Animation euler = ballTurn(rig, end, RotationInterpolation::Euler);
  const Animation quaternion = ballTurn(rig, end, RotationInterpolation::Quaternion);

  // At the keys both give the keyed angles exactly.
  CHECK(ballAngles(rig, euler, 0) == glm::vec3(0));
  CHECK(ballAngles(rig, quaternion, 0) == glm::vec3(0));
  CHECK(ballAngles(rig, euler, 10) == end);
  CHECK(ballAngles(rig, quaternion, 10) == end);

  // Halfway, Euler mode is simply (45, 45, 0).
  const glm::vec3 eulerHalf = ballAngles(rig, euler, 5);
  CHECK(eulerHalf.x == doctest::Approx(deg(45)));
  CHECK(eulerHalf.y == doctest::Approx(deg(45)));
  CHECK(eulerHalf.z == 0.0f);

  // The end orientation Ry(90) Rx(90) is the quaternion (1/2; 1/2, 1/2, -1/2): 120 degrees about
  // (1, 1, -1)/sqrt(3). Halfway along the slerp is 60 degrees about the same axis.
  const glm::mat3 expectedHalf = glm::mat3_cast(glm::angleAxis(deg(60), glm::normalize(glm::vec3(1, 1, -1))));
  const glm::vec3 quaternionHalf = ballAngles(rig, quaternion, 5);
  const glm::mat3 quaternionRotation = glm::mat3(test::referenceEuler(EulerOrder::XYZ, quaternionHalf));
  CHECK(test::maxDifference(quaternionRotation, expectedHalf) < 1e-5f);
  // The Euler halfway orientation is a different one, and well away from it.
  const glm::mat3 eulerRotation = glm::mat3(test::referenceEuler(EulerOrder::XYZ, eulerHalf));
  CHECK(angleBetween(eulerRotation, expectedHalf) > deg(5));
  // Both stay rigid rotations the whole way (rotation matrices from angles always are), and the
  // quaternion path turns at a constant rate: a quarter of the way is 30 degrees from the start.
  const glm::mat3 quarter = glm::mat3(test::referenceEuler(EulerOrder::XYZ, ballAngles(rig, quaternion, 2.5)));
  CHECK(angleBetween(glm::mat3(1.0f), quarter) == doctest::Approx(deg(30)).epsilon(1e-4));
}

TEST_CASE("clip: quaternion mode takes the shortest way round") {
  const Skeleton rig = makeRig();
  // rz from 0 to 350 degrees: Euler turns the long way (175 halfway), slerp goes back 10 (-5 halfway).
  const glm::vec3 end(0, 0, deg(350));
  const glm::vec3 eulerHalf = ballAngles(rig, ballTurn(rig, end, RotationInterpolation::Euler), 5);
  CHECK(eulerHalf.z == doctest::Approx(deg(175)));
  const glm::vec3 quaternionHalf = ballAngles(rig, ballTurn(rig, end, RotationInterpolation::Quaternion), 5);
  const glm::mat3 rotation = glm::mat3(test::referenceEuler(EulerOrder::XYZ, quaternionHalf));
  CHECK(test::maxDifference(rotation, glm::mat3(test::rotation(deg(-5), {0, 0, 1}))) < 1e-5f);
}

TEST_CASE("clip: quaternion mode eases per the segment's interpolation: step holds, cubic smoothsteps") {
  const Skeleton rig = makeRig(EulerOrder::ZYX);
  // A turn about one axis: slerp is then linear in the angle, so u maps straight to rz.
  const glm::vec3 end(0, 0, deg(90));
  const auto rzAt = [&](Interpolation interp, double frame) {
    return ballAngles(rig, ballTurn(rig, end, RotationInterpolation::Quaternion, interp), frame).z;
  };
  CHECK(rzAt(Interpolation::Linear, 2.5) == doctest::Approx(deg(22.5)).epsilon(1e-5));
  CHECK(rzAt(Interpolation::Step, 2.5) == 0.0f);
  CHECK(rzAt(Interpolation::Step, 9.99) == 0.0f);
  CHECK(rzAt(Interpolation::Step, 10) == deg(90));
  // u = 1/4: 3/16 - 2/64 = 0.15625 of 90 degrees.
  CHECK(rzAt(Interpolation::Cubic, 2.5) == doctest::Approx(deg(14.0625)).epsilon(1e-5));
  CHECK(rzAt(Interpolation::Bezier, 5) == doctest::Approx(deg(45)).epsilon(1e-5));
}

TEST_CASE("clip: quaternion segments run between the union of the three curves' key frames") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 24, 0, 10);
  animation.setCurve(kBallRx, Curve({key(0, 0), key(10, deg(80))}));
  animation.setCurve(kBallRx + 1, Curve({key(0, 0), key(5, deg(30)), key(10, 0)}));
  // rz unanimated: its default 0.
  animation.setRotationInterpolation(1, RotationInterpolation::Quaternion);
  // Frame 5 is a key of ry only: the angles there are each curve's value.
  const glm::vec3 at5 = ballAngles(rig, animation, 5);
  CHECK(at5.x == deg(40));
  CHECK(at5.y == deg(30));
  CHECK(at5.z == 0.0f);
  // Frame 2.5 is halfway through [0, 5]: the slerp from identity to R(40, 30, 0), half the angle.
  const glm::quat q5 = glm::quat_cast(glm::mat3(test::referenceEuler(EulerOrder::XYZ, at5)));
  const glm::mat3 expected = glm::mat3_cast(glm::slerp(glm::quat(1, 0, 0, 0), q5, 0.5f));
  const glm::mat3 actual = glm::mat3(test::referenceEuler(EulerOrder::XYZ, ballAngles(rig, animation, 2.5)));
  CHECK(test::maxDifference(actual, expected) < 1e-5f);
  // Before the first and after the last key frame the curves hold.
  CHECK(ballAngles(rig, animation, -3) == glm::vec3(0));
  CHECK(ballAngles(rig, animation, 12) == glm::vec3(deg(80), 0, 0));
}

TEST_CASE("clip: quaternion sampling follows every change of the curves and modes (its key rotations are cached)") {
  const Skeleton rig = makeRig();
  Animation animation = ballTurn(rig, glm::vec3(0, 0, deg(90)), RotationInterpolation::Quaternion);
  CHECK(ballAngles(rig, animation, 5).z == doctest::Approx(deg(45)).epsilon(1e-5));
  // A new end key: the slerp now runs to 60 degrees.
  animation.setCurve(kBallRx + 2, Curve({key(0, 0), key(10, deg(60))}));
  CHECK(ballAngles(rig, animation, 5).z == doctest::Approx(deg(30)).epsilon(1e-5));
  // rz's curve gone: it takes its default (0) and there is no turn left.
  CHECK(animation.removeCurve(kBallRx + 2));
  CHECK(ballAngles(rig, animation, 5) == glm::vec3(0));
  // Back to Euler mode and a 350 degree curve: angles blend the long way again, not the slerp's.
  animation.setCurve(kBallRx + 2, Curve({key(0, 0), key(10, deg(350))}));
  animation.setRotationInterpolation(1, RotationInterpolation::Euler);
  CHECK(ballAngles(rig, animation, 5).z == doctest::Approx(deg(175)));
  animation.setRotationInterpolation(1, RotationInterpolation::Quaternion);
  const glm::mat3 half = glm::mat3(test::referenceEuler(EulerOrder::XYZ, ballAngles(rig, animation, 5)));
  CHECK(test::maxDifference(half, glm::mat3(test::rotation(deg(-5), {0, 0, 1}))) < 1e-5f);
  // Copies sample alike and compare equal.
  const Animation copy = animation;
  CHECK(copy == animation);
  CHECK(ballAngles(rig, copy, 2.5) == ballAngles(rig, animation, 2.5));
}

TEST_CASE("clip: quaternion sampling uses the skeleton's Euler order even when the animation was made for another") {
  // The same curves on the XYZ rig and on a ZYX one: each slerps between the orientations its own
  // order makes of the keyed angles, and an animation made on the XYZ rig sampled with the ZYX rig
  // gives the ZYX result.
  const Skeleton xyz = makeRig(EulerOrder::XYZ);
  const Skeleton zyx = makeRig(EulerOrder::ZYX);
  const glm::vec3 end(deg(70), deg(40), deg(-30));
  const Animation madeOnXyz = ballTurn(xyz, end, RotationInterpolation::Quaternion);
  const Animation madeOnZyx = ballTurn(zyx, end, RotationInterpolation::Quaternion);
  for (const double frame : {1.0, 2.5, 5.0, 7.25, 9.5}) {
    CAPTURE(frame);
    const glm::vec3 expected = ballAngles(zyx, madeOnZyx, frame);
    const glm::vec3 actual = ballAngles(zyx, madeOnXyz, frame);
    CHECK(test::maxDifference(glm::mat3(test::referenceEuler(EulerOrder::ZYX, actual)),
                              glm::mat3(test::referenceEuler(EulerOrder::ZYX, expected))) < 1e-5f);
    // And the orders really differ: the XYZ reading of the same curves is another orientation.
    const glm::vec3 onXyz = ballAngles(xyz, madeOnXyz, frame);
    CHECK(angleBetween(glm::mat3(test::referenceEuler(EulerOrder::XYZ, onXyz)),
                       glm::mat3(test::referenceEuler(EulerOrder::ZYX, expected))) > deg(1));
  }
}

TEST_CASE("clip: quaternion sampling with a cursor equals sampling without one, in playback and random order") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 24, 0, 40);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> angle(-3.0f, 3.0f);
  for (int a = 0; a < 3; ++a) {
    std::vector<Key> keys;
    for (int k = 0; k <= 8; ++k) keys.push_back(key(5.0 * k + (a == 1 && k % 2 ? 1.0 : 0.0), angle(random)));
    animation.setCurve(kBallRx + a, Curve(keys));
  }
  animation.setRotationInterpolation(1, RotationInterpolation::Quaternion);
  std::vector<double> frames;
  for (int i = -8; i <= 330; ++i) frames.push_back(i * 0.125);
  for (int pass = 0; pass < 2; ++pass) {
    AnimationCursor cursor(animation);
    std::vector<float> withCursor(10), without(10);
    for (const double frame : frames) {
      sampleAnimation(rig, animation, frame, withCursor, cursor);
      sampleAnimation(rig, animation, frame, without);
      REQUIRE(std::memcmp(withCursor.data(), without.data(), withCursor.size() * sizeof(float)) == 0);
    }
    std::shuffle(frames.begin(), frames.end(), random);
  }
}

TEST_CASE("clip: quaternion sampling agrees with glm's slerp and the scalar nearestEuler on every instruction set") {
  // Sampling computes its slerps' sines and its arc tangents in batches across joints, on the
  // widest instruction set the CPU has; each must match a plain per-joint computation.
  const Skeleton rig = makeRig(EulerOrder::YZX);
  Animation animation(rig, 24, 0, 40);
  std::mt19937 random(17);
  std::uniform_real_distribution<float> angle(-3.0f, 3.0f);
  for (int a = 0; a < 3; ++a) {
    std::vector<Key> keys;
    for (int k = 0; k <= 8; ++k) keys.push_back(key(5.0 * k, angle(random)));
    animation.setCurve(kBallRx + a, Curve(keys));
  }
  animation.setRotationInterpolation(1, RotationInterpolation::Quaternion);
  for (const FkTarget& target : supportedFkTargets()) {
    CAPTURE(target.name);
    forceFkTarget(target);
    for (double frame = 0.3; frame < 40; frame += 0.7) {
      CAPTURE(frame);
      const int segment = static_cast<int>(frame / 5);
      const double u = (frame - 5.0 * segment) / 5.0;
      glm::vec3 e0, e1;
      for (int a = 0; a < 3; ++a) {
        e0[a] = animation.curve(kBallRx + a)->keys()[segment].value;
        e1[a] = animation.curve(kBallRx + a)->keys()[segment + 1].value;
      }
      const float w = static_cast<float>(u);
      const glm::quat q0 = glm::quat_cast(glm::mat3(test::referenceEuler(EulerOrder::YZX, e0)));
      const glm::quat q1 = glm::quat_cast(glm::mat3(test::referenceEuler(EulerOrder::YZX, e1)));
      const glm::mat3 slerped = glm::mat3_cast(glm::slerp(q0, q1, w));
      const glm::vec3 expected = nearestEuler(EulerOrder::YZX, slerped, e0 + (e1 - e0) * w);
      const glm::vec3 actual = ballAngles(rig, animation, frame);
      CHECK(test::maxDifference(glm::mat3(test::referenceEuler(EulerOrder::YZX, actual)), slerped) < 2e-6f);
      for (int a = 0; a < 3; ++a) CHECK(std::abs(actual[a] - expected[a]) < 1e-5f);
    }
  }
  resetFkTarget();
}

TEST_CASE("clip: a free joint in quaternion mode keeps its translations on their own curves") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 24, 0, 10);
  animation.setCurve(0, Curve({key(0, 0), key(10, 2)}));  // root tx
  animation.setCurve(5, Curve({key(0, 0), key(10, deg(90))}, Extrapolation::Cycle));  // root rz
  animation.setRotationInterpolation(0, RotationInterpolation::Quaternion);
  const Pose pose = samplePose(rig, animation, 2.5);
  CHECK(pose.params[0] == 0.5f);
  CHECK(pose.params[1] == 0.0f);
  CHECK(pose.params[5] == doctest::Approx(deg(22.5)).epsilon(1e-5));
  // rz cycles, so the joint repeats: frame 12.5 reads as 2.5.
  const Pose cycled = samplePose(rig, animation, 12.5);
  CHECK(cycled.params[5] == doctest::Approx(deg(22.5)).epsilon(1e-5));
  CHECK(cycled.params[0] == 2.0f);  // tx holds (curves are not clamped to limits)
}

TEST_CASE("clip: sampling is deterministic: random order, with or without a cursor, gives the same values") {
  const Skeleton rig = makeRig(EulerOrder::YZX);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-1.5f, 1.5f);
  Animation animation(rig, 30, 0, 100);
  for (int p = 0; p < rig.paramCount(); ++p) {
    if (p == 8) continue;  // ball rz unanimated
    std::vector<Key> keys;
    double frame = 0;
    for (int k = 0; k < 30; ++k) {
      keys.push_back(Key{frame, value(rng), kAllInterpolations[(p + k) % 4], {-1, value(rng)}, {1.5, value(rng)}});
      frame += 0.5 + (p == kBallRx ? 3.0 : (k % 3) * 1.25);  // ball rx keys off the other curves' frames
    }
    animation.setCurve(p, Curve(std::move(keys), p % 3 == 0 ? Extrapolation::Cycle : Extrapolation::Hold));
  }
  animation.setRotationInterpolation(1, RotationInterpolation::Quaternion);

  std::vector<double> frames;
  for (int i = 0; i < 1500; ++i) frames.push_back(-10.0 + i * 0.1);
  const std::size_t n = static_cast<std::size_t>(rig.paramCount());
  std::vector<float> inOrder(frames.size() * n);
  AnimationCursor cursor(animation);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    sampleAnimation(rig, animation, frames[i], std::span<float>(inOrder).subspan(i * n, n), cursor);
  }
  std::vector<std::size_t> order(frames.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  AnimationCursor shuffledCursor(animation);
  std::vector<float> params(n);
  std::vector<float> cursorless(n);
  for (const std::size_t i : order) {
    CAPTURE(frames[i]);
    sampleAnimation(rig, animation, frames[i], params, shuffledCursor);
    sampleAnimation(rig, animation, frames[i], cursorless);
    REQUIRE(std::memcmp(params.data(), &inOrder[i * n], n * sizeof(float)) == 0);
    REQUIRE(std::memcmp(cursorless.data(), &inOrder[i * n], n * sizeof(float)) == 0);
  }
}

TEST_CASE("clip: rotation interpolation names read back") {
  CHECK(toString(RotationInterpolation::Euler) == "euler");
  CHECK(toString(RotationInterpolation::Quaternion) == "quaternion");
  CHECK((parseRotationInterpolation("quaternion") == RotationInterpolation::Quaternion));
  CHECK_FALSE(parseRotationInterpolation("slerp").has_value());
}
