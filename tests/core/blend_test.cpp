// blendPose: at 0, 0.5 and 1 against FK of the expected poses. The midpoint rotation is computed
// here without slerp (the normalized sum of the two unit quaternions, from glm::rotate matrices),
// so the expected value does not come from the code under test.

#include <cmath>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/pose/blend.hpp"
#include "posekit/pose/pose.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

// A free root, a spherical "arm" (ZXY, x limited to +-100 deg), a revolute "elbow" in [0, 2] rad
// and a prismatic "slide" in [0, 0.5] m.
Skeleton makeRig() {
  JointSpec arm = spec("arm", "root", JointType::Spherical, {0.2f, 1.0f, 0.0f});
  arm.order = EulerOrder::ZXY;
  arm = test::withLimit(arm, 0, -1.745f, 1.745f);
  return test::build({spec("root", std::nullopt, JointType::Free),
                      arm,
                      test::withLimit(test::withAxis(spec("elbow", "arm", JointType::Revolute, {0.3f, 0, 0}), {0, 0, 1}), 0, 0.0f, 2.0f),
                      test::withLimit(test::withAxis(spec("slide", "elbow", JointType::Prismatic, {0.25f, 0, 0}), {1, 0, 0}), 0, 0.0f, 0.5f)},
                     "blend rig");
}

std::vector<glm::mat4> world(const Skeleton& skeleton, const Pose& pose) {
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, pose, fk);
  return fk.world;
}

float worldDifference(const Skeleton& skeleton, const Pose& a, const Pose& b) {
  const auto wa = world(skeleton, a), wb = world(skeleton, b);
  float worst = 0.0f;
  for (std::size_t i = 0; i < wa.size(); ++i) worst = std::max(worst, test::maxDifference(wa[i], wb[i]));
  return worst;
}

glm::quat referenceQuat(EulerOrder order, const glm::vec3& angles) {
  return glm::normalize(glm::quat_cast(glm::mat3(test::referenceEuler(order, angles))));
}

// The slerp midpoint of two unit quaternions, the shorter way: the normalized sum.
glm::quat midpoint(glm::quat a, glm::quat b) {
  if (glm::dot(a, b) < 0.0f) b = -b;
  return glm::normalize(a + b);
}

struct Poses {
  Pose from, to;
};

Poses samplePoses(const Skeleton& skeleton) {
  Poses p{defaultPose(skeleton), defaultPose(skeleton)};
  // root: tx ty tz rx ry rz; arm: rx ry rz; elbow; slide
  p.from.params = {0.1f, 0.9f, -0.2f, 0.3f, -0.4f, 0.2f, 0.5f, 0.2f, -0.6f, 0.4f, 0.1f};
  p.to.params = {-0.3f, 1.1f, 0.4f, -0.2f, 0.9f, -0.5f, -0.7f, 1.1f, 0.8f, 1.6f, 0.4f};
  return p;
}

}  // namespace

TEST_CASE("blendPose at 0 is the current pose, at 1 the target's world transforms") {
  const Skeleton skeleton = makeRig();
  const auto [from, to] = samplePoses(skeleton);
  CHECK(blendPose(skeleton, from, to, 0.0f) == from);
  const Pose full = blendPose(skeleton, from, to, 1.0f);
  CHECK(worldDifference(skeleton, full, to) < 1e-5f);
}

TEST_CASE("blendPose at 0.5: the slerp midpoint of each rotation, translations and other DOFs halfway") {
  const Skeleton skeleton = makeRig();
  const auto [from, to] = samplePoses(skeleton);
  const Pose half = blendPose(skeleton, from, to, 0.5f);

  Pose expected = from;
  for (int p : {0, 1, 2, 9, 10}) expected.params[p] = 0.5f * (from.params[p] + to.params[p]);
  for (const auto& [first, order] : {std::pair{3, EulerOrder::XYZ}, std::pair{6, EulerOrder::ZXY}}) {
    const glm::vec3 a(from.params[first], from.params[first + 1], from.params[first + 2]);
    const glm::vec3 b(to.params[first], to.params[first + 1], to.params[first + 2]);
    const glm::quat mid = midpoint(referenceQuat(order, a), referenceQuat(order, b));
    const glm::vec3 angles = matrixToEuler(order, glm::mat3_cast(mid));
    for (int k = 0; k < 3; ++k) expected.params[first + k] = angles[k];
  }
  CHECK(worldDifference(skeleton, half, expected) < 1e-5f);
  // Each joint's local rotation is the midpoint: its angle to either end is half the whole angle.
  const glm::quat qa = referenceQuat(EulerOrder::ZXY, {from.params[6], from.params[7], from.params[8]});
  const glm::quat qb = referenceQuat(EulerOrder::ZXY, {to.params[6], to.params[7], to.params[8]});
  const glm::quat qh = referenceQuat(EulerOrder::ZXY, {half.params[6], half.params[7], half.params[8]});
  CHECK(std::abs(std::abs(glm::dot(qa, qh)) - std::abs(glm::dot(qh, qb))) < 1e-5f);
}

TEST_CASE("blendPose re-solves Euler angles nearest the current ones: no jump across +-180 deg") {
  const Skeleton skeleton = makeRig();
  Pose from = defaultPose(skeleton), to = defaultPose(skeleton);
  from.params[5] = 3.0f;   // root rz: 172 deg
  to.params[5] = -3.0f;    // -172 deg, i.e. 188: the short way passes 180
  float previous = from.params[5];
  for (int step = 1; step <= 20; ++step) {
    const float t = static_cast<float>(step) / 20.0f;
    const Pose blended = blendPose(skeleton, from, to, t);
    CAPTURE(t);
    CHECK(std::abs(blended.params[5] - previous) < 0.05f);  // 16 deg over 20 steps: under 1 deg a step
    CHECK(std::abs(blended.params[3]) < 1e-5f);              // no flip to the other solution
    previous = blended.params[5];
  }
  CHECK(previous == doctest::Approx(3.0f + (2.0f * test::kPiF - 6.0f)).epsilon(1e-5));  // 188 deg, not -172
}

TEST_CASE("blendPose applies limits and blends only the given joints") {
  const Skeleton skeleton = makeRig();
  auto [from, to] = samplePoses(skeleton);
  to.params[9] = 3.0f;    // elbow past its maximum of 2
  to.params[10] = -1.0f;  // slide below 0
  const Pose full = blendPose(skeleton, from, to, 1.0f);
  CHECK(full.params[9] == 2.0f);
  CHECK(full.params[10] == 0.0f);
  CHECK(blendPose(skeleton, from, to, 1.5f).params[9] == 2.0f);  // overshoot clamps too

  const std::vector<JointIndex> elbowOnly = {*skeleton.findJoint("elbow")};
  const Pose partial = blendPose(skeleton, from, to, 0.5f, elbowOnly);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    CAPTURE(p);
    if (p == 9) CHECK(partial.params[p] == doctest::Approx(0.5f * (0.4f + 3.0f)));  // halfway to 3, inside the limit
    else CHECK(partial.params[p] == from.params[p]);
  }
  CHECK_THROWS_AS(blendPose(skeleton, from, Pose{}, 0.5f), std::invalid_argument);
  const std::vector<JointIndex> bad = {7};
  CHECK_THROWS_AS(blendPose(skeleton, from, to, 0.5f, bad), std::invalid_argument);
}

TEST_CASE("blendPose on the human: swing-twist joints stay on their cones") {
  auto rig = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(rig.ok());
  const Skeleton& skeleton = rig.value();
  const Pose rest = defaultPose(skeleton);
  Pose bent = rest;
  const JointDesc& hip = skeleton.joint(*skeleton.findJoint("thigh_l"));
  REQUIRE(hip.swingTwist);
  bent.params[hip.eulerParam()] = -0.8f;  // flexion, inside the cone
  clampToLimits(skeleton, bent);
  for (float t : {0.25f, 0.5f, 0.75f, 1.0f}) CHECK(withinLimits(skeleton, blendPose(skeleton, rest, bent, t)));
  CHECK(worldDifference(skeleton, blendPose(skeleton, rest, bent, 1.0f), bent) < 1e-5f);
}
