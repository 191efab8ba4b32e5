// Swing-twist limits (joint/swing_twist.hpp, clampSwingTwist in pose.hpp): the axes across the
// bone, the split R = swing * twist, and the clamp: never outside, the identity inside, and the
// nearest allowed swing and twist, checked against a brute-force search over the boundary.
#include <cmath>
#include <random>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/transform.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

float maxDifference(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

// A leg-like limit: bone down (-y), so A = x and B = +z; asymmetric like a hip.
SwingTwistLimit hipLike() {
  SwingTwistLimit limit;
  limit.twistAxis = {0.0f, -1.0f, 0.0f};
  limit.halfAngles = {degreesToRadians(20.0f), degreesToRadians(120.0f), degreesToRadians(45.0f), degreesToRadians(30.0f)};
  limit.twistMin = degreesToRadians(-45.0f);
  limit.twistMax = degreesToRadians(40.0f);
  return limit;
}

// The boundary point of the cone at parameter angle theta (each quadrant a quarter ellipse).
glm::vec2 boundaryPoint(const SwingTwistLimit& limit, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double ra = c >= 0 ? limit.halfAngles[0] : limit.halfAngles[1];
  const double rb = s >= 0 ? limit.halfAngles[2] : limit.halfAngles[3];
  return {static_cast<float>(ra * c), static_cast<float>(rb * s)};
}

// The least distance in the (a, b) plane from `p` to the cone's boundary, by 200000 samples.
float bruteForceDistance(const SwingTwistLimit& limit, glm::vec2 p) {
  double best = 1e30;
  constexpr int kSamples = 200000;
  for (int k = 0; k < kSamples; ++k) {
    const glm::vec2 q = boundaryPoint(limit, 2.0 * kPi * k / kSamples);
    best = std::min(best, static_cast<double>(glm::length(q - p)));
  }
  return static_cast<float>(best);
}

// (a/Ra)^2 + (b/Rb)^2 with the quadrant's radii: 1 on the boundary.
float coneValue(const SwingTwistLimit& limit, float a, float b) {
  const float ra = a >= 0 ? limit.halfAngles[0] : limit.halfAngles[1];
  const float rb = b >= 0 ? limit.halfAngles[2] : limit.halfAngles[3];
  return (a / ra) * (a / ra) + (b / rb) * (b / rb);
}

// One spherical joint "hip" in `order` with the hip-like limit, a child "knee" below it.
Skeleton hipRig(EulerOrder order) {
  JointSpec hip = spec("hip", "root", JointType::Spherical, {0.1f, -0.05f, 0.0f});
  hip.order = order;
  const SwingTwistLimit limit = hipLike();
  hip.swingTwist = SwingTwistSpec{std::nullopt, limit.halfAngles, limit.twistMin, limit.twistMax};
  return test::build({spec("root", std::nullopt, JointType::Free), hip, spec("knee", "hip", JointType::Fixed, {0, -0.42f, 0})});
}

}  // namespace

TEST_CASE("swing-twist: the axes across the bone follow the documented rule") {
  struct Row {
    glm::vec3 t, a, b;
  };
  const Row rows[] = {
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // a leg: A = x, B = -y x x = +z
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},    // a left arm: x is the bone, so A = y
      {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
  };
  for (const Row& row : rows) {
    const auto axes = swingAxes(row.t);
    CHECK(glm::length(axes[0] - row.a) < 1e-6f);
    CHECK(glm::length(axes[1] - row.b) < 1e-6f);
  }
  // Off-axis: A is x made perpendicular to t.
  const glm::vec3 t = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  const auto axes = swingAxes(t);
  CHECK(std::abs(glm::dot(axes[0], t)) < 1e-6f);
  CHECK(glm::dot(axes[0], glm::vec3(1, 0, 0)) > 0.9f);
  CHECK(glm::length(axes[1] - glm::cross(t, axes[0])) < 1e-6f);
}

TEST_CASE("swing-twist: decompose splits R = swing * twist") {
  const SwingTwistLimit limit = hipLike();
  // Pure twist about the bone (-y): twist 0.7, no swing.
  SwingTwistAngles pure = decomposeSwingTwist(limit, axisAngleRotation({0, -1, 0}, 0.7f));
  CHECK(pure.twist == doctest::Approx(0.7f).epsilon(1e-5));
  CHECK(std::abs(pure.a) < 1e-6f);
  CHECK(std::abs(pure.b) < 1e-6f);
  // Pure swing about x by -1.2 (flexion: the leg forward), then about z.
  pure = decomposeSwingTwist(limit, axisAngleRotation({1, 0, 0}, -1.2f));
  CHECK(pure.a == doctest::Approx(-1.2f).epsilon(1e-5));
  CHECK(std::abs(pure.b) < 1e-6f);
  CHECK(std::abs(pure.twist) < 1e-6f);
  pure = decomposeSwingTwist(limit, axisAngleRotation({0, 0, 1}, 0.4f));
  CHECK(pure.b == doctest::Approx(0.4f).epsilon(1e-5));
  // Swing then twist composes back for random rotations; the swing alone carries the bone.
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> angle(-3.1f, 3.1f);
  for (int k = 0; k < 500; ++k) {
    const glm::mat3 r = eulerToMatrix(EulerOrder::XYZ, {angle(rng), angle(rng), angle(rng)});
    const SwingTwistAngles split = decomposeSwingTwist(limit, r);
    CHECK(maxDifference(composeSwingTwist(limit, split), r) < 1e-4f);
    const glm::mat3 swingOnly = composeSwingTwist(limit, {split.a, split.b, 0.0f});
    CHECK(glm::length(swingOnly * limit.twistAxis - r * limit.twistAxis) < 1e-4f);
  }
}

TEST_CASE("swing-twist: decomposing a quaternion (either sign) agrees with decomposing its matrix") {
  const SwingTwistLimit limit = hipLike();
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> angle(-3.1f, 3.1f);
  for (int k = 0; k < 500; ++k) {
    const glm::vec3 euler(angle(rng), angle(rng), angle(rng));
    const glm::mat3 r = eulerToMatrix(EulerOrder::YZX, euler);
    const SwingTwistAngles fromMatrix = decomposeSwingTwist(limit, r);
    for (const float sign : {1.0f, -1.0f}) {
      const SwingTwistAngles fromQuat = decomposeSwingTwist(limit, sign * eulerToQuat(EulerOrder::YZX, euler));
      // Twist near +-pi may come out as either end; compare as rotations there.
      CHECK(std::abs(wrapAngle(fromQuat.twist - fromMatrix.twist)) < 1e-4f);
      CHECK(maxDifference(composeSwingTwist(limit, fromQuat), r) < 1e-4f);
      if (std::abs(std::abs(fromMatrix.twist) - static_cast<float>(kPi)) > 1e-2f) {
        CHECK(std::abs(fromQuat.a - fromMatrix.a) < 1e-4f);
        CHECK(std::abs(fromQuat.b - fromMatrix.b) < 1e-4f);
      }
    }
  }
}

TEST_CASE("swing-twist: the clamp is the identity inside, bit for bit") {
  const Skeleton skeleton = hipRig(EulerOrder::YZX);
  const JointDesc& hip = skeleton.joint(*skeleton.findJoint("hip"));
  REQUIRE(hip.swingTwist.has_value());
  const SwingTwistLimit& limit = *hip.swingTwist;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  int inside = 0;
  for (int k = 0; k < 2000 && inside < 300; ++k) {
    // Angles well inside: 0.9 of the boundary in a random direction, a twist inside the range.
    const float theta = static_cast<float>(kPi) * unit(rng);
    const glm::vec2 edge = boundaryPoint(limit, theta);
    const float scale = 0.9f * (0.5f + 0.5f * unit(rng));
    const float twist = limit.twistMin + (limit.twistMax - limit.twistMin) * (0.5f + 0.49f * unit(rng));
    const SwingTwistAngles angles{scale * edge.x, scale * edge.y, twist};
    CHECK(insideSwingTwist(limit, angles, 0.0f));
    const SwingTwistAngles same = clampSwingTwistAngles(limit, angles);
    CHECK(same.a == angles.a);
    CHECK(same.b == angles.b);
    CHECK(same.twist == angles.twist);
    // Through the joint: Euler values of that rotation stay exactly as they are.
    const glm::vec3 euler = matrixToEuler(hip.order, composeSwingTwist(limit, angles));
    std::vector<float> params = defaultPose(skeleton).params;
    for (int i = 0; i < 3; ++i) params[hip.firstParam + i] = euler[i];
    const std::vector<float> before = params;
    CHECK_FALSE(clampSwingTwist(hip, params));
    CHECK(params == before);
    ++inside;
  }
  CHECK(inside == 300);
}

TEST_CASE("swing-twist: the clamp never leaves the allowed set and finds the nearest boundary point") {
  const Skeleton skeleton = hipRig(EulerOrder::YZX);
  const JointDesc& hip = skeleton.joint(*skeleton.findJoint("hip"));
  const SwingTwistLimit& limit = *hip.swingTwist;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> angle(-3.1f, 3.1f);
  int outside = 0;
  for (int k = 0; k < 150; ++k) {
    CAPTURE(k);
    std::vector<float> params = defaultPose(skeleton).params;
    const glm::vec3 start(angle(rng), angle(rng) * 0.5f, angle(rng));
    for (int i = 0; i < 3; ++i) params[hip.firstParam + i] = start[i];
    const SwingTwistAngles before = decomposeSwingTwist(limit, eulerToMatrix(hip.order, start));
    const bool moved = clampSwingTwist(hip, params);
    CHECK(moved == !insideSwingTwist(limit, before));
    const glm::vec3 now(params[hip.firstParam], params[hip.firstParam + 1], params[hip.firstParam + 2]);
    const SwingTwistAngles after = decomposeSwingTwist(limit, eulerToMatrix(hip.order, now));
    CHECK(insideSwingTwist(limit, after, 1e-4f));
    if (!moved) continue;
    ++outside;
    // The swing: on the boundary when it was outside, at the brute-force least distance.
    const glm::vec2 p(before.a, before.b), q(after.a, after.b);
    if (coneValue(limit, before.a, before.b) > 1.0f) {
      CHECK(coneValue(limit, after.a, after.b) == doctest::Approx(1.0f).epsilon(1e-3));
      CHECK(glm::length(q - p) == doctest::Approx(bruteForceDistance(limit, p)).epsilon(1e-4).scale(1.0f));
    } else {
      CHECK(glm::length(q - p) < 1e-4f);  // the swing was inside: kept
    }
    // The twist: kept when inside, else the nearer end round the circle (brute force over the ends).
    if (before.twist >= limit.twistMin && before.twist <= limit.twistMax) {
      CHECK(after.twist == doctest::Approx(before.twist).epsilon(1e-4).scale(1.0f));
    } else {
      const float toMin = std::abs(wrapAngle(before.twist - limit.twistMin));
      const float toMax = std::abs(wrapAngle(before.twist - limit.twistMax));
      CHECK(after.twist == doctest::Approx(toMin <= toMax ? limit.twistMin : limit.twistMax).epsilon(1e-4).scale(1.0f));
    }
    // The Euler values re-solved nearest the old ones: within half a turn of them each.
    for (int i = 0; i < 3; ++i) CHECK(std::abs(now[i] - start[i]) <= static_cast<float>(kPi) + 1e-4f);
    // Clamping again changes nothing.
    const std::vector<float> once = params;
    CHECK_FALSE(clampSwingTwist(hip, params));
    CHECK(params == once);
  }
  CHECK(outside > 100);
}

TEST_CASE("swing-twist: hand-worked clamps of the hip-like cone") {
  const SwingTwistLimit limit = hipLike();
  // Flexion 150 deg along -a: onto the -a axis at 120.
  SwingTwistAngles c = clampSwingTwistAngles(limit, {degreesToRadians(-150.0f), 0.0f, 0.0f});
  CHECK(c.a == doctest::Approx(degreesToRadians(-120.0f)));
  CHECK(c.b == 0.0f);
  // Extension 30: to 20.
  c = clampSwingTwistAngles(limit, {degreesToRadians(30.0f), 0.0f, 0.0f});
  CHECK(c.a == doctest::Approx(degreesToRadians(20.0f)));
  // Abduction 60 (+b): to 45; adduction 40 (-b): to 30.
  CHECK(clampSwingTwistAngles(limit, {0.0f, degreesToRadians(60.0f), 0.0f}).b == doctest::Approx(degreesToRadians(45.0f)));
  CHECK(clampSwingTwistAngles(limit, {0.0f, degreesToRadians(-40.0f), 0.0f}).b == doctest::Approx(degreesToRadians(-30.0f)));
  // Twist 170 is nearer 40 than -45 going round (130 against 145); -170 is nearer -45 (125 against 150).
  CHECK(clampSwingTwistAngles(limit, {0.0f, 0.0f, degreesToRadians(170.0f)}).twist == limit.twistMax);
  CHECK(clampSwingTwistAngles(limit, {0.0f, 0.0f, degreesToRadians(-170.0f)}).twist == limit.twistMin);
  // A zero half-angle: that side allows no swing at all; the point drops onto the b axis.
  SwingTwistLimit flat = limit;
  flat.halfAngles[1] = 0.0f;
  c = clampSwingTwistAngles(flat, {-0.5f, 0.2f, 0.0f});
  CHECK(c.a == 0.0f);
  CHECK(c.b == doctest::Approx(0.2f));
}

TEST_CASE("swing-twist: the cone fraction is 0 at rest, 1 on the boundary, linear along a direction, per quadrant") {
  const SwingTwistLimit limit = hipLike();  // +a 20, -a 120, +b 45, -b 30 degrees
  CHECK(swingConeFraction(limit, {0.0f, 0.0f, 0.5f}) == 0.0f);  // twist does not count
  CHECK(swingConeFraction(limit, {degreesToRadians(10.0f), 0.0f, 0.0f}) == doctest::Approx(0.5f));
  CHECK(swingConeFraction(limit, {degreesToRadians(-60.0f), 0.0f, 0.0f}) == doctest::Approx(0.5f));
  CHECK(swingConeFraction(limit, {0.0f, degreesToRadians(45.0f), 0.0f}) == doctest::Approx(1.0f));
  CHECK(swingConeFraction(limit, {0.0f, degreesToRadians(-45.0f), 0.0f}) == doctest::Approx(1.5f));  // past -b's 30
  // Every boundary point is at 1 and a point half way to it at 0.5, all round the cone.
  for (int i = 0; i < 16; ++i) {
    const glm::vec2 p = boundaryPoint(limit, i * 2.0 * 3.14159265358979 / 16.0);
    CAPTURE(i);
    CHECK(swingConeFraction(limit, {p.x, p.y, 0.0f}) == doctest::Approx(1.0f).epsilon(1e-5));
    CHECK(swingConeFraction(limit, {p.x / 2, p.y / 2, 0.0f}) == doctest::Approx(0.5f).epsilon(1e-5));
    CHECK(insideSwingTwist(limit, {p.x * 0.99f, p.y * 0.99f, 0.0f}, 0.0f));
  }
  SwingTwistLimit flat = limit;
  flat.halfAngles[1] = 0.0f;  // no swing along -a at all
  CHECK(std::isinf(swingConeFraction(flat, {-0.1f, 0.0f, 0.0f})));
  CHECK(swingConeFraction(flat, {0.0f, degreesToRadians(45.0f), 0.0f}) == doctest::Approx(1.0f));
}

TEST_CASE("swing-twist: clampEdited projects a joint the edit turned, not one it left alone") {
  const Skeleton skeleton = hipRig(EulerOrder::YZX);
  const JointDesc& hip = skeleton.joint(*skeleton.findJoint("hip"));
  const int root = 0;
  std::vector<float> before = defaultPose(skeleton).params;
  // The hip far outside its cone (left there while limits were ignored).
  before[static_cast<std::size_t>(hip.firstParam + 2)] = 2.5f;
  std::vector<float> next = before;
  next[static_cast<std::size_t>(root)] = 0.3f;  // only the root moves
  clampEdited(skeleton, before, next);
  CHECK(next[static_cast<std::size_t>(hip.firstParam + 2)] == 2.5f);
  // Turning the hip a little brings it onto the cone, as clampSwingTwist would.
  next[static_cast<std::size_t>(hip.firstParam)] = 0.01f;
  std::vector<float> expected = next;
  clampEdited(skeleton, before, next);
  CHECK(clampSwingTwist(hip, expected));
  CHECK(next == expected);
  CHECK(withinLimits(skeleton, Pose{next}));
}
