// Breakdowns and push / relax to rest: the keys each joint blends between, 0 / 50 / 100 % as the
// previous key, the slerp midpoint and the next key (world transforms through FK against
// matrices and quaternions built here with glm), Euler continuity where re-solving naively
// would flip, overshoot, limits, and push / relax at 1 (identity) and 0 (rest).
#include <cmath>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include "posekit/animation/breakdown.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/pose/slerp_joint.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

float deg(double degrees) { return static_cast<float>(degrees * test::kPiD / 180.0); }

Key key(double frame, float value) { return Key{frame, value, Interpolation::Linear, {}, {}}; }

// root (free, params 0..5), ball (spherical XYZ at (0, 1, 0), params 6..8), knee (revolute
// about x at (0, 1, 0), param 9, limited to [0, 2] rad), tip (fixed).
Skeleton makeRig(EulerOrder ballOrder = EulerOrder::XYZ) {
  JointSpec ball = test::spec("ball", "root", JointType::Spherical, {0, 1, 0});
  ball.order = ballOrder;
  return test::build({test::spec("root", std::nullopt, JointType::Free), ball,
                      test::withLimit(test::withAxis(test::spec("knee", "ball", JointType::Revolute, {0, 1, 0}), {1, 0, 0}),
                                      0, 0.0f, 2.0f),
                      test::spec("tip", "knee", JointType::Fixed, {0, 1, 0})},
                     "rig");
}

constexpr JointIndex kRoot = 0, kBall = 1, kKnee = 2;
constexpr int kBallRx = 6, kKneeAngle = 9;

// Every DOF of root, ball and knee keyed at `f0` to `a` and at `f1` to `b` (10 values each).
Animation twoKeys(const Skeleton& rig, double f0, const std::vector<float>& a, double f1, const std::vector<float>& b) {
  Animation animation(rig, 24, 0, 40);
  for (int p = 0; p < 10; ++p) animation.setCurve(p, Curve({key(f0, a[p]), key(f1, b[p])}));
  return animation;
}

glm::quat quatOf(EulerOrder order, const glm::vec3& angles) { return glm::quat_cast(glm::mat3(test::referenceEuler(order, angles))); }

glm::mat4 fromQuat(const glm::quat& q) { return glm::mat4(glm::mat3_cast(glm::normalize(q))); }

// The slerp of q0 to q1 at t, any t, as q0 * (q0^-1 q1)^t through the relative rotation's axis and angle.
glm::quat referenceSlerp(glm::quat q0, glm::quat q1, float t) {
  glm::quat rel = glm::conjugate(q0) * q1;
  if (rel.w < 0) rel = -rel;  // the shorter way round
  const float angle = 2.0f * std::acos(std::min(1.0f, rel.w));
  const glm::vec3 axis = glm::normalize(glm::vec3(rel.x, rel.y, rel.z));
  return q0 * glm::angleAxis(angle * t, axis);
}

std::vector<glm::mat4> world(const Skeleton& rig, const Pose& pose) {
  FkBuffers buffers(rig);
  computeForwardKinematics(rig, pose, buffers);
  return buffers.world;
}

// World transforms of root, ball and knee from their parts, built with glm.
std::vector<glm::mat4> referenceWorld(const glm::vec3& rootT, const glm::quat& rootR, const glm::quat& ballR, float knee) {
  const glm::mat4 root = test::translation(rootT) * fromQuat(rootR);
  const glm::mat4 ball = root * test::translation({0, 1, 0}) * fromQuat(ballR);
  const glm::mat4 kneeWorld = ball * test::translation({0, 1, 0}) * test::rotation(knee, {1, 0, 0});
  return {root, ball, kneeWorld};
}

void checkWorld(const std::vector<glm::mat4>& actual, const std::vector<glm::mat4>& expected) {
  for (std::size_t j = 0; j < expected.size(); ++j) {
    CAPTURE(j);
    CHECK(test::maxDifference(actual[j], expected[j]) < 2e-5f);
  }
}

glm::vec3 ballAngles(const Pose& pose) {
  return {pose.params[kBallRx], pose.params[kBallRx + 1], pose.params[kBallRx + 2]};
}

const std::vector<float> kPoseA = {0.0f, 0.0f, 0.0f, deg(5), deg(-20), deg(0), deg(10), deg(20), deg(30), 0.2f};
const std::vector<float> kPoseB = {1.0f, 0.5f, -0.2f, deg(15), deg(70), deg(-10), deg(-40), deg(60), deg(10), 1.2f};

}  // namespace

TEST_CASE("breakdown: each joint blends between its own previous and next key") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 24, 0, 40);
  animation.setCurve(kBallRx, Curve({key(0, 0), key(20, 1)}));
  animation.setCurve(kBallRx + 2, Curve({key(4, 0), key(30, 1)}));  // the ball's keys: 0, 4, 20, 30
  animation.setCurve(0, Curve({key(0, 0), key(10, 1), key(20, 0)}));
  CHECK(breakdownKeys(rig, animation, kBall, 2) == BreakdownKeys{0, 4});
  CHECK(breakdownKeys(rig, animation, kBall, 5) == BreakdownKeys{4, 20});
  CHECK(breakdownKeys(rig, animation, kRoot, 5) == BreakdownKeys{0, 10});
  // A key at the playhead is the one a breakdown replaces: the neighbours are either side of it.
  CHECK(breakdownKeys(rig, animation, kRoot, 10) == BreakdownKeys{0, 20});
  CHECK(breakdownKeys(rig, animation, kRoot, 10.0000001) == BreakdownKeys{0, 20});
  CHECK_FALSE(breakdownKeys(rig, animation, kRoot, 0).has_value());   // on the first key
  CHECK_FALSE(breakdownKeys(rig, animation, kRoot, 25).has_value());  // after the last
  CHECK_FALSE(breakdownKeys(rig, animation, kBall, -1).has_value());  // before the first
  CHECK_FALSE(breakdownKeys(rig, animation, kKnee, 5).has_value());   // no keys at all
  CHECK_FALSE(breakdownKeys(rig, animation, 3, 5).has_value());       // a fixed joint
  CHECK_THROWS_AS(breakdownKeys(rig, animation, 7, 5), std::invalid_argument);
}

TEST_CASE("breakdown: a sampled curve (a BVH import's) has a key every frame") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 24, 0, 40);
  animation.setCurve(0, Curve::sampled(3.0, {0.0f, 0.1f, 0.2f, 0.3f, 0.4f}));  // frames 3..7
  CHECK(breakdownKeys(rig, animation, kRoot, 5) == BreakdownKeys{4, 6});
  CHECK(breakdownKeys(rig, animation, kRoot, 4.5) == BreakdownKeys{4, 5});
  CHECK_FALSE(breakdownKeys(rig, animation, kRoot, 3).has_value());  // on the first sample
  CHECK_FALSE(breakdownKeys(rig, animation, kRoot, 7).has_value());  // on the last
}

TEST_CASE("breakdown: 0 %, 50 % and 100 % give the previous key, the slerp midpoint and the next key") {
  for (const EulerOrder order : {EulerOrder::XYZ, EulerOrder::ZXY}) {
    CAPTURE(toString(order));
    const Skeleton rig = makeRig(order);
    const Animation animation = twoKeys(rig, 4, kPoseA, 24, kPoseB);
    const Pose current = defaultPose(rig);
    const glm::vec3 rootA(kPoseA[3], kPoseA[4], kPoseA[5]), rootB(kPoseB[3], kPoseB[4], kPoseB[5]);
    const glm::vec3 ballA(kPoseA[6], kPoseA[7], kPoseA[8]), ballB(kPoseB[6], kPoseB[7], kPoseB[8]);
    // The root is XYZ whatever the ball's order.
    const glm::quat rootQA = quatOf(EulerOrder::XYZ, rootA), rootQB = quatOf(EulerOrder::XYZ, rootB);
    const glm::quat ballQA = quatOf(order, ballA), ballQB = quatOf(order, ballB);

    // Frame 9 is a quarter of the way: the blend follows the slider, not the playhead's place.
    const Pose at0 = breakdownPose(rig, animation, current, 9, 0.0f, {});
    CHECK(std::vector<float>(at0.params.begin(), at0.params.begin() + 10) == kPoseA);
    checkWorld(world(rig, at0), referenceWorld({0, 0, 0}, rootQA, ballQA, kPoseA[9]));

    const Pose at100 = breakdownPose(rig, animation, current, 9, 1.0f, {});
    CHECK(std::vector<float>(at100.params.begin(), at100.params.begin() + 10) == kPoseB);
    checkWorld(world(rig, at100), referenceWorld({1.0f, 0.5f, -0.2f}, rootQB, ballQB, kPoseB[9]));

    // The midpoint of a slerp on the shorter arc: the normalized sum of the two quaternions.
    const auto midpoint = [](const glm::quat& a, glm::quat b) {
      if (glm::dot(a, b) < 0) b = -b;
      return glm::normalize(a + b);
    };
    const Pose at50 = breakdownPose(rig, animation, current, 9, 0.5f, {});
    checkWorld(world(rig, at50), referenceWorld({0.5f, 0.25f, -0.1f}, midpoint(rootQA, rootQB), midpoint(ballQA, ballQB),
                                                0.7f));
    // ... and its angles lie between the keys' (no whole turn, no flip).
    for (int a = 0; a < 3; ++a) {
      CAPTURE(a);
      CHECK(std::abs(ballAngles(at50)[a] - (ballA[a] + ballB[a]) / 2) < deg(30));
    }
  }
}

TEST_CASE("breakdown: angles come back continuous with the keys where the principal solution would flip") {
  const Skeleton rig = makeRig();
  const Pose current = defaultPose(rig);
  struct Row {
    const char* name;
    glm::vec3 a, b;
    float t;
    glm::vec3 expected;  // degrees
  };
  const Row rows[] = {
      // rx past 180: the principal solution of 195 degrees is -165, a jump of 345 from the keys.
      {"rx through 180", {150, 0, 0}, {210, 0, 0}, 0.75f, {195, 0, 0}},
      // The middle angle past 90: principal (180, 75, 180), the other solution.
      {"ry past 90", {0, 80, 0}, {0, 130, 0}, 0.5f, {0, 105, 0}},
      // Both keys a whole turn up: the result stays there.
      {"a turn up", {370, 10, -20}, {400, 10, -20}, 0.5f, {385, 10, -20}},
  };
  for (const Row& row : rows) {
    CAPTURE(row.name);
    std::vector<float> a(10, 0.0f), b(10, 0.0f);
    for (int i = 0; i < 3; ++i) {
      a[kBallRx + i] = deg(row.a[i]);
      b[kBallRx + i] = deg(row.b[i]);
    }
    const Animation animation = twoKeys(rig, 0, a, 10, b);
    const Pose pose = breakdownPose(rig, animation, current, 5, row.t, std::vector<JointIndex>{kBall});
    const glm::vec3 angles = ballAngles(pose);
    for (int i = 0; i < 3; ++i) {
      CAPTURE(i);
      CHECK(angles[i] == doctest::Approx(deg(row.expected[i])).epsilon(1e-4));
      CHECK(std::abs(angles[i] - a[kBallRx + i]) < deg(180));  // no jump over 180 from either key
      CHECK(std::abs(angles[i] - b[kBallRx + i]) < deg(180));
    }
    // The principal decomposition of the same rotation is the flip a naive re-solve would make.
    const glm::vec3 naive = matrixToEuler(EulerOrder::XYZ, eulerToMatrix(EulerOrder::XYZ, angles));
    CHECK(test::maxDifference(naive, angles) > deg(100));
  }
}

TEST_CASE("breakdown: overshoot extrapolates the slerp and the lines, within the limits") {
  const Skeleton rig = makeRig();
  const Pose current = defaultPose(rig);
  const Animation animation = twoKeys(rig, 0, kPoseA, 10, kPoseB);
  for (const float t : {1.5f, -0.5f, 1.2f}) {
    CAPTURE(t);
    const Pose pose = breakdownPose(rig, animation, current, 5, t, {}, false);
    const glm::vec3 rootT(t * 1.0f, t * 0.5f, t * -0.2f);
    const glm::quat rootQ = referenceSlerp(quatOf(EulerOrder::XYZ, {kPoseA[3], kPoseA[4], kPoseA[5]}),
                                           quatOf(EulerOrder::XYZ, {kPoseB[3], kPoseB[4], kPoseB[5]}), t);
    const glm::quat ballQ = referenceSlerp(quatOf(EulerOrder::XYZ, {kPoseA[6], kPoseA[7], kPoseA[8]}),
                                           quatOf(EulerOrder::XYZ, {kPoseB[6], kPoseB[7], kPoseB[8]}), t);
    const float knee = kPoseA[9] + (kPoseB[9] - kPoseA[9]) * t;
    CHECK(pose.params[kKneeAngle] == doctest::Approx(knee));
    checkWorld(world(rig, pose), referenceWorld(rootT, rootQ, ballQ, knee));
  }
  // Past the knee's limits [0, 2]: -0.5 reaches -0.3 and 1.5 reaches 1.7, 2.0 reaches 2.2; clamped.
  CHECK(breakdownPose(rig, animation, current, 5, -0.5f, {}).params[kKneeAngle] == 0.0f);
  CHECK(breakdownPose(rig, animation, current, 5, 2.0f, {}).params[kKneeAngle] == 2.0f);
  CHECK(breakdownPose(rig, animation, current, 5, 2.0f, {}, false).params[kKneeAngle] == doctest::Approx(2.2f));
  // A turn about one axis extrapolates exactly: 0 to 40 degrees at 150 % is 60.
  Animation turn(rig, 24, 0, 10);
  turn.setCurve(kBallRx + 2, Curve({key(0, 0), key(10, deg(40))}));
  const Pose turned = breakdownPose(rig, turn, current, 3, 1.5f, {});
  CHECK(turned.params[kBallRx + 2] == doctest::Approx(deg(60)).epsilon(1e-5));
  CHECK(std::abs(turned.params[kBallRx]) < 1e-5f);
  CHECK(std::abs(turned.params[kBallRx + 1]) < 1e-5f);
}

TEST_CASE("breakdown: only the given joints, unanimated DOFs keep the current values") {
  const Skeleton rig = makeRig();
  Animation animation(rig, 24, 0, 10);
  animation.setCurve(kKneeAngle, Curve({key(0, 0.2f), key(10, 1.2f)}));
  animation.setCurve(kBallRx, Curve({key(0, 0.0f), key(10, 1.0f)}));  // only rx of the ball
  Pose current = defaultPose(rig);
  current.params[kBallRx + 1] = 0.3f;  // ry: no curve
  current.params[kKneeAngle] = 1.9f;
  current.params[0] = 0.7f;
  const Pose knee = breakdownPose(rig, animation, current, 5, 0.5f, std::vector<JointIndex>{kKnee});
  CHECK(knee.params[kKneeAngle] == doctest::Approx(0.7f));
  CHECK(knee.params[kBallRx] == current.params[kBallRx]);
  CHECK(knee.params[0] == 0.7f);
  const Pose ball = breakdownPose(rig, animation, current, 5, 1.0f, std::vector<JointIndex>{kBall});
  CHECK(ball.params[kBallRx] == 1.0f);
  CHECK(ball.params[kBallRx + 1] == 0.3f);
  CHECK(ball.params[kKneeAngle] == 1.9f);
  CHECK_THROWS_AS(breakdownPose(rig, animation, Pose{{0.0f}}, 5, 0.5f, {}), std::invalid_argument);
}

TEST_CASE("push/relax: factor 1 is the pose, 0 the rest pose, between and beyond slerp from rest") {
  JointSpec ball = test::spec("ball", "root", JointType::Spherical, {0, 1, 0});
  ball = test::withLimit(ball, 0, -3.0f, 3.0f, deg(10));  // rest rx 10 degrees
  const Skeleton rig = test::build({test::spec("root", std::nullopt, JointType::Free), ball,
                                    test::withLimit(test::withAxis(test::spec("knee", "ball", JointType::Revolute, {0, 1, 0}),
                                                                   {1, 0, 0}),
                                                    0, 0.0f, 2.0f, 0.5f)},
                                   "rig");
  Pose pose = defaultPose(rig);
  const std::vector<float> values = {0.4f, -0.2f, 0.1f, deg(30), deg(-50), deg(20), deg(40), deg(-30), deg(60), 1.1f};
  std::copy(values.begin(), values.end(), pose.params.begin());
  CHECK(pushRelaxPose(rig, pose, 1.0f, {}) == pose);
  CHECK(pushRelaxPose(rig, pose, 0.0f, {}) == defaultPose(rig));
  const Pose relaxed = pushRelaxPose(rig, pose, 0.5f, {});
  CHECK(relaxed.params[kKneeAngle] == doctest::Approx(0.8f));  // halfway from 0.5
  CHECK(relaxed.params[0] == doctest::Approx(0.2f));
  const glm::quat rest = quatOf(EulerOrder::XYZ, {deg(10), 0, 0});
  const glm::quat posed = quatOf(EulerOrder::XYZ, {deg(40), deg(-30), deg(60)});
  CHECK(test::maxDifference(glm::mat3(test::referenceEuler(EulerOrder::XYZ, ballAngles(relaxed))),
                            glm::mat3_cast(referenceSlerp(rest, posed, 0.5f))) < 2e-5f);
  const Pose pushed = pushRelaxPose(rig, pose, 1.5f, {});
  CHECK(pushed.params[kKneeAngle] == doctest::Approx(1.4f));
  CHECK(test::maxDifference(glm::mat3(test::referenceEuler(EulerOrder::XYZ, ballAngles(pushed))),
                            glm::mat3_cast(referenceSlerp(rest, posed, 1.5f))) < 2e-5f);
  CHECK(pushRelaxPose(rig, pose, 3.0f, {}).params[kKneeAngle] == 2.0f);  // 0.5 + 3 * 0.6 clamped to 2
  // Only the given joints move.
  const Pose kneeOnly = pushRelaxPose(rig, pose, 0.0f, std::vector<JointIndex>{kKnee});
  CHECK(kneeOnly.params[kKneeAngle] == 0.5f);
  CHECK(std::equal(values.begin(), values.end() - 1, kneeOnly.params.begin()));
  CHECK_THROWS_AS(pushRelaxPose(rig, pose, 0.5f, std::vector<JointIndex>{9}), std::invalid_argument);
}

TEST_CASE("breakdown: a joint in quaternion mode blends the orientations its keys play") {
  const Skeleton rig = makeRig();
  Animation animation = twoKeys(rig, 0, kPoseA, 10, kPoseB);
  animation.setRotationInterpolation(kBall, RotationInterpolation::Quaternion);
  const Pose pose = breakdownPose(rig, animation, defaultPose(rig), 5, 0.25f, std::vector<JointIndex>{kBall});
  const glm::quat expected = referenceSlerp(quatOf(EulerOrder::XYZ, {kPoseA[6], kPoseA[7], kPoseA[8]}),
                                            quatOf(EulerOrder::XYZ, {kPoseB[6], kPoseB[7], kPoseB[8]}), 0.25f);
  CHECK(test::maxDifference(glm::mat3(test::referenceEuler(EulerOrder::XYZ, ballAngles(pose))), glm::mat3_cast(expected)) <
        2e-5f);
  // At 0 % it is the key, exactly as sampling gives it there.
  const Pose at0 = breakdownPose(rig, animation, defaultPose(rig), 5, 0.0f, std::vector<JointIndex>{kBall});
  CHECK(ballAngles(at0) == ballAngles(samplePose(rig, animation, 0)));
}
