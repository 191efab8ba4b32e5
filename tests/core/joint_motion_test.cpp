#include <array>
#include <cmath>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/joint/joint_motion.hpp"
#include "posekit/math/transform.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

// Row-major literal to glm's column-major mat3: rows as printed in the chapter.
glm::mat3 fromRows(const std::array<std::array<float, 3>, 3>& rows) {
  glm::mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
  return m;
}

// A one-joint skeleton holding `spec`.
Skeleton single(const JointSpec& spec) { return test::build({spec}); }

// Parameter values to try for each joint type (paramCount of them), all non-zero.
std::vector<float> sampleParams(JointType type) {
  const std::array<float, 6> values = {0.3f, -0.45f, 0.6f, 0.7f, -1.1f, 0.25f};
  return std::vector<float>(values.begin(), values.begin() + paramCount(type));
}

}  // namespace

TEST_CASE("joint motion: revolute about x has rows (1, 0, 0), (0, c, -s), (0, s, c)") {
  const Skeleton skeleton = single(test::withAxis(test::spec("knee", std::nullopt, JointType::Revolute), {1, 0, 0}));
  for (float theta : {0.0f, 0.4f, -1.3f, 2.5f, test::kPiF}) {
    CAPTURE(theta);
    const float c = std::cos(theta), s = std::sin(theta);
    const glm::mat3 rx = fromRows({{{1, 0, 0}, {0, c, -s}, {0, s, c}}});
    const std::array<float, 1> q = {theta};
    const Transform m = jointMotion(skeleton.joint(0), q);
    CHECK(test::maxDifference(m.rotation, rx) < 1e-6f);
    CHECK(m.translation == glm::vec3(0.0f));
  }
}

TEST_CASE("joint motion: revolute about a skew axis turns about that axis, right-handed") {
  // Axis (1, 1, 1) / sqrt 3 and a third of a turn: the cyclic permutation x -> y -> z -> x.
  const Skeleton skeleton = single(test::withAxis(test::spec("j", std::nullopt, JointType::Revolute), {1, 1, 1}));
  const std::array<float, 1> q = {2.0f * test::kPiF / 3.0f};
  const Transform m = jointMotion(skeleton.joint(0), q);
  CHECK(test::maxDifference(m.rotation * glm::vec3(1, 0, 0), {0, 1, 0}) < 1e-6f);
  CHECK(test::maxDifference(m.rotation * glm::vec3(0, 1, 0), {0, 0, 1}) < 1e-6f);
  CHECK(test::maxDifference(m.rotation * glm::vec3(0, 0, 1), {1, 0, 0}) < 1e-6f);
}

TEST_CASE("joint motion: spherical XYZ is R = Rz(z) Ry(y) Rx(x)") {
  JointSpec spec = test::spec("hip", std::nullopt, JointType::Spherical);
  spec.order = EulerOrder::XYZ;
  const Skeleton skeleton = single(spec);
  const float tx = 0.3f, ty = -0.7f, tz = 1.1f;
  const float cx = std::cos(tx), sx = std::sin(tx), cy = std::cos(ty), sy = std::sin(ty),
              cz = std::cos(tz), sz = std::sin(tz);
  const glm::mat3 rz = fromRows({{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}});
  const glm::mat3 ry = fromRows({{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}});
  const glm::mat3 rx = fromRows({{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}});
  // The product multiplied out by hand.
  const glm::mat3 expanded = fromRows({{{cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx},
                                        {sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx},
                                        {-sy, cy * sx, cy * cx}}});
  REQUIRE(test::maxDifference(rz * ry * rx, expanded) < 1e-6f);
  const std::array<float, 3> q = {tx, ty, tz};
  const Transform m = jointMotion(skeleton.joint(0), q);
  CHECK(test::maxDifference(m.rotation, expanded) < 1e-6f);
  CHECK(m.translation == glm::vec3(0.0f));
  // Parameters are (rx, ry, rz) whatever the order: ZYX turns z first, R = Rx Ry Rz.
  spec.order = EulerOrder::ZYX;
  const Transform zyx = jointMotion(single(spec).joint(0), q);
  CHECK(test::maxDifference(zyx.rotation, rx * ry * rz) < 1e-6f);
}

TEST_CASE("joint motion: prismatic slides along its unit axis, even a non-coordinate one") {
  // Given unnormalized as (2, 4, 4); the unit axis is (1, 2, 2) / 3.
  const Skeleton skeleton = single(test::withAxis(test::spec("slider", std::nullopt, JointType::Prismatic), {2, 4, 4}));
  const std::array<float, 1> q = {1.5f};
  const Transform m = jointMotion(skeleton.joint(0), q);
  CHECK(test::maxDifference(m.translation, {0.5f, 1.0f, 1.0f}) < 1e-6f);
  CHECK(m.rotation == glm::mat3(1.0f));
  const std::array<float, 1> back = {-0.3f};
  CHECK(test::maxDifference(jointMotion(skeleton.joint(0), back).translation, {-0.1f, -0.2f, -0.2f}) < 1e-6f);
}

TEST_CASE("joint motion: free is Translate(tx, ty, tz) then the Euler rotation") {
  JointSpec spec = test::spec("root", std::nullopt, JointType::Free);
  spec.order = EulerOrder::YXZ;
  const Skeleton skeleton = single(spec);
  const std::array<float, 6> q = {1.0f, 2.0f, 3.0f, 0.4f, -0.9f, 1.6f};
  const Transform m = jointMotion(skeleton.joint(0), q);
  // The translation is not rotated: M = T(t) * R, so M's translation is t itself.
  CHECK(m.translation == glm::vec3(1, 2, 3));
  const glm::mat4 expected = test::translation({1, 2, 3}) * test::referenceEuler(EulerOrder::YXZ, {0.4f, -0.9f, 1.6f});
  CHECK(test::maxDifference(toMat4(m), expected) < 1e-6f);
  // A point at the joint's own origin lands at t; (1, 0, 0) lands at t + R x.
  CHECK(test::maxDifference(transformPoint(m, {0, 0, 0}), {1, 2, 3}) == 0.0f);
  CHECK(test::maxDifference(transformPoint(m, {1, 0, 0}), glm::vec3(expected * glm::vec4(1, 0, 0, 1))) < 1e-6f);
}

TEST_CASE("joint motion: fixed is the identity") {
  JointSpec spec = test::spec("weld", std::nullopt, JointType::Fixed, {1, 2, 3});
  spec.offset.rotation = {0.1f, 0.2f, 0.3f};
  const Skeleton skeleton = single(spec);
  const Transform m = jointMotion(skeleton.joint(0), {});
  CHECK(m.rotation == glm::mat3(1.0f));
  CHECK(m.translation == glm::vec3(0.0f));
}

TEST_CASE("joint motion: localTransform is T0 * M, not M * T0") {
  // T0 = a shift of (1, 0, 0); M = a quarter turn about z. T0 * M keeps the joint at (1, 0, 0);
  // M * T0 would put it at (0, 1, 0).
  const Skeleton skeleton = single(test::spec("j", std::nullopt, JointType::Revolute, {1, 0, 0}));
  const std::array<float, 1> q = {test::kPiF / 2};
  const Transform local = localTransform(skeleton.joint(0), q);
  CHECK(test::maxDifference(local.translation, {1, 0, 0}) < 1e-6f);
  CHECK(test::maxDifference(local.rotation, glm::mat3(test::rotation(test::kPiF / 2, {0, 0, 1}))) < 1e-6f);
  // Likewise a prismatic joint whose rest offset rotates: the slide happens in the rotated frame.
  JointSpec slider = test::spec("s", std::nullopt, JointType::Prismatic, {0, 0, 5});
  slider.axis = {1, 0, 0};
  slider.offset.rotation = {0, 0, test::kPiF / 2};  // T0 turns x onto y
  const std::array<float, 1> d = {2.0f};
  const Transform slid = localTransform(single(slider).joint(0), d);
  CHECK(test::maxDifference(slid.translation, {0, 2, 5}) < 1e-6f);  // T0 * M; M * T0 gives (2, 0, 5)
}

TEST_CASE("joint motion: every type at zero parameters gives the rest offset") {
  RestOffset offset;
  offset.translation = {0.1f, -0.2f, 0.3f};
  offset.rotation = {0.4f, -0.5f, 0.6f};
  offset.order = EulerOrder::ZXY;
  const glm::mat4 expected = test::referenceRest(offset);
  for (JointType type : kAllJointTypes) {
    CAPTURE(toString(type));
    JointSpec spec = test::withAxis(test::spec("root", std::nullopt, type), {0.3f, -1.0f, 0.5f});
    spec.offset = offset;
    spec.order = EulerOrder::YZX;
    const Skeleton skeleton = single(spec);
    const std::vector<float> zeros(paramCount(type), 0.0f);
    CHECK(test::maxDifference(toMat4(jointMotion(skeleton.joint(0), zeros)), glm::mat4(1.0f)) < 1e-7f);
    CHECK(test::maxDifference(toMat4(localTransform(skeleton.joint(0), zeros)), expected) < 1e-6f);
    FkBuffers buffers(skeleton);
    computeForwardKinematics(skeleton, zeros, buffers);
    CHECK(test::maxDifference(buffers.world[0], expected) < 1e-6f);
  }
}

TEST_CASE("joint motion: every type in a two-joint chain gives the hand-multiplied product") {
  for (JointType type : kAllJointTypes) {
    CAPTURE(toString(type));
    const glm::vec3 axisA(0.3f, -1.0f, 0.5f), axisB(-0.2f, 0.1f, 1.0f);
    JointSpec a = test::withAxis(test::spec("a", std::nullopt, type, {0.5f, 1.0f, -0.25f}), axisA);
    a.offset.rotation = {0.2f, 0.0f, -0.3f};
    a.order = EulerOrder::ZYX;
    JointSpec b = test::withAxis(test::spec("b", "a", type, {0.0f, 0.8f, 0.1f}), axisB);
    b.offset.rotation = {-0.6f, 0.35f, 0.1f};
    b.offset.order = EulerOrder::YZX;
    b.order = EulerOrder::XZY;
    const Skeleton skeleton = test::build({a, b});
    REQUIRE(skeleton.joint(1).name == "b");

    const std::vector<float> qa = sampleParams(type);
    std::vector<float> qb = sampleParams(type);
    for (float& v : qb) v = -2.0f * v;
    std::vector<float> params = qa;
    params.insert(params.end(), qb.begin(), qb.end());

    // world(b) = T0a * Ma * T0b * Mb, every factor from glm.
    const glm::mat4 worldA = test::referenceRest(a.offset) * test::referenceMotion(type, axisA, a.order, qa);
    const glm::mat4 worldB = worldA * test::referenceRest(b.offset) * test::referenceMotion(type, axisB, b.order, qb);

    FkBuffers buffers(skeleton);
    computeForwardKinematics(skeleton, params, buffers);
    CHECK(test::maxDifference(buffers.world[0], worldA) < 1e-6f);
    CHECK(test::maxDifference(buffers.world[1], worldB) < 1e-5f);
    // localTransform agrees with the same factors.
    const std::span<const float> all(params);
    const glm::mat4 localB = toMat4(localTransform(skeleton.joint(1), all.subspan(skeleton.joint(1).firstParam, qb.size())));
    CHECK(test::maxDifference(localB, test::referenceRest(b.offset) * test::referenceMotion(type, axisB, b.order, qb)) < 1e-6f);
  }
}
