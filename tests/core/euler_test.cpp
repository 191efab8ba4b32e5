#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/math/transform.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

float maxDifference(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

}  // namespace

TEST_CASE("euler: order XYZ is R = Rz(z) Ry(y) Rx(x)") {
  const glm::vec3 angles(0.3f, -0.7f, 1.1f);
  const glm::mat3 expected = glm::mat3(glm::rotate(glm::mat4(1), angles.z, glm::vec3(0, 0, 1))) *
                             glm::mat3(glm::rotate(glm::mat4(1), angles.y, glm::vec3(0, 1, 0))) *
                             glm::mat3(glm::rotate(glm::mat4(1), angles.x, glm::vec3(1, 0, 0)));
  CHECK(maxDifference(eulerToMatrix(EulerOrder::XYZ, angles), expected) < 1e-6f);
}

TEST_CASE("euler: the first letter of the order acts on the vector first") {
  const float quarter = static_cast<float>(kPi / 2);
  // XYZ with x = z = 90 deg: Rx takes +y to +z, then Rz leaves +z alone.
  const glm::vec3 xyz = eulerToMatrix(EulerOrder::XYZ, {quarter, 0, quarter}) * glm::vec3(0, 1, 0);
  CHECK(glm::length(xyz - glm::vec3(0, 0, 1)) < 1e-6f);
  // ZYX with the same angles: Rz takes +y to -x, then Rx leaves -x alone.
  const glm::vec3 zyx = eulerToMatrix(EulerOrder::ZYX, {quarter, 0, quarter}) * glm::vec3(0, 1, 0);
  CHECK(glm::length(zyx - glm::vec3(-1, 0, 0)) < 1e-6f);
}

TEST_CASE("euler: eulerToQuat is the rotation eulerToMatrix builds, in all six orders") {
  std::mt19937 rng(31);
  std::uniform_real_distribution<float> angle(-3.1f, 3.1f);
  for (const EulerOrder order : kAllEulerOrders) {
    for (int k = 0; k < 200; ++k) {
      const glm::vec3 angles(angle(rng), angle(rng), angle(rng));
      const glm::quat q = eulerToQuat(order, angles);
      CHECK(std::abs(glm::length(q) - 1.0f) < 1e-6f);
      CHECK(maxDifference(glm::mat3_cast(q), eulerToMatrix(order, angles)) < 2e-6f);
    }
  }
  // One by hand: 90 degrees about y alone is (cos 45, 0, sin 45, 0) in any order.
  const glm::quat y = eulerToQuat(EulerOrder::ZXY, {0.0f, static_cast<float>(kPi / 2), 0.0f});
  CHECK(y.w == doctest::Approx(std::sqrt(0.5)).epsilon(1e-6));
  CHECK(y.y == doctest::Approx(std::sqrt(0.5)).epsilon(1e-6));
  CHECK(std::abs(y.x) + std::abs(y.z) < 1e-7f);
}

TEST_CASE("euler: matrix to angles round-trips in all six orders, near gimbal lock too") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> any(-3.1f, 3.1f);
  std::uniform_real_distribution<float> middle(-1.5f, 1.5f);
  std::uniform_real_distribution<float> nearLock(-0.01f, 0.01f);
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(toString(order));
    const int mid = eulerAxis(order, 1);
    for (int trial = 0; trial < 500; ++trial) {
      glm::vec3 angles(any(rng), any(rng), any(rng));
      angles[mid] = trial % 5 == 0 ? static_cast<float>(kPi / 2) * (trial % 2 ? 1.0f : -1.0f) + nearLock(rng)
                                   : middle(rng);
      const glm::mat3 r = eulerToMatrix(order, angles);
      const auto both = matrixToEulerBoth(order, r);
      CAPTURE(angles.x); CAPTURE(angles.y); CAPTURE(angles.z);
      CHECK(maxDifference(eulerToMatrix(order, both[0]), r) < 2e-5f);
      CHECK(maxDifference(eulerToMatrix(order, both[1]), r) < 2e-5f);
      CHECK(std::abs(both[0][mid]) <= static_cast<float>(kPi / 2) + 1e-6f);
    }
  }
}

namespace {

constexpr double kTurn = 2.0 * test::kPiD;

// The second solution written out by hand: first and last angles + pi, middle pi - middle (no wrapping).
glm::vec3 handAlternate(EulerOrder order, const glm::vec3& angles) {
  const auto axes = test::orderAxes(order);
  glm::vec3 alt = angles;
  alt[axes[0]] += test::kPiF;
  alt[axes[1]] = test::kPiF - angles[axes[1]];
  alt[axes[2]] += test::kPiF;
  return alt;
}

// Brute force: every whole-turn shift (-3 .. 3 turns per angle) of both solutions, checked to
// give `rotation` with glm's own rotate; the one with fewest angles outside [lo, hi], then the
// nearest `reference`.
glm::vec3 bruteNearest(EulerOrder order, const glm::vec3& angles, const glm::vec3& reference,
                       const glm::vec3& lo = glm::vec3(-INFINITY), const glm::vec3& hi = glm::vec3(INFINITY)) {
  const glm::mat3 rotation(test::referenceEuler(order, angles));
  glm::vec3 best(NAN);
  int bestOutside = 4;
  double bestDistance = INFINITY;
  for (const glm::vec3& solution : {angles, handAlternate(order, angles)}) {
    REQUIRE(test::maxDifference(glm::mat3(test::referenceEuler(order, solution)), rotation) < 1e-5f);
    for (int kx = -3; kx <= 3; ++kx)
      for (int ky = -3; ky <= 3; ++ky)
        for (int kz = -3; kz <= 3; ++kz) {
          const glm::vec3 c(static_cast<float>(solution.x + kx * kTurn), static_cast<float>(solution.y + ky * kTurn),
                            static_cast<float>(solution.z + kz * kTurn));
          int outside = 0;
          double distance = 0.0;
          for (int a = 0; a < 3; ++a) {
            outside += c[a] >= lo[a] && c[a] <= hi[a] ? 0 : 1;
            distance += (c[a] - reference[a]) * (c[a] - reference[a]);
          }
          if (outside < bestOutside || (outside == bestOutside && distance < bestDistance)) {
            best = c;
            bestOutside = outside;
            bestDistance = distance;
          }
        }
  }
  return best;
}

}  // namespace

TEST_CASE("euler: wrapAngle maps into the turn above -pi up to pi; pi itself and -pi give pi") {
  const float pi = test::kPiF;
  const struct { float in, out; } kRows[] = {
      {0.0f, 0.0f}, {1.0f, 1.0f}, {-1.0f, -1.0f}, {pi, pi}, {-pi, pi},
      {7.0f, 7.0f - 2 * pi},                // 0.7168
      {-7.0f, -7.0f + 2 * pi},              // -0.7168
      {2 * pi + 0.5f, 0.5f}, {-2 * pi - 0.5f, -0.5f},
      {3 * pi + 0.25f, -pi + 0.25f},        // three half-turns and a bit: just past -pi
      {20.0f, 20.0f - 6 * pi},              // 1.1504
  };
  for (const auto& row : kRows) {
    CAPTURE(row.in);
    CHECK(wrapAngle(row.in) == doctest::Approx(row.out).epsilon(1e-5));
    CHECK(wrapAngle(row.in) > -pi);
    CHECK(wrapAngle(row.in) <= pi);
  }
}

TEST_CASE("euler: alternateEuler gives the other triple of the same rotation, middle beyond 90 degrees") {
  const float pi = test::kPiF;
  // XYZ (0.1, 0.2, 0.3): x + pi = 3.2416 wraps to 0.1 - pi, y -> pi - 0.2, z + pi wraps to 0.3 - pi.
  const glm::vec3 xyz = alternateEuler(EulerOrder::XYZ, {0.1f, 0.2f, 0.3f});
  CHECK(xyz.x == doctest::Approx(0.1f - pi));
  CHECK(xyz.y == doctest::Approx(pi - 0.2f));
  CHECK(xyz.z == doctest::Approx(0.3f - pi));
  // ZXY (x middle) (-0.5, 1.0, -2.0): z first: -2 + pi = 1.1416; x -> pi + 0.5 wraps to 0.5 - pi; y + pi wraps to 1 - pi.
  const glm::vec3 zxy = alternateEuler(EulerOrder::ZXY, {-0.5f, 1.0f, -2.0f});
  CHECK(zxy.x == doctest::Approx(-pi + 0.5f));
  CHECK(zxy.y == doctest::Approx(1.0f - pi));
  CHECK(zxy.z == doctest::Approx(-2.0f + pi));

  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-3.1f, 3.1f);
  std::uniform_real_distribution<float> middle(-1.5f, 1.5f);
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(toString(order));
    const int mid = test::orderAxes(order)[1];
    for (int trial = 0; trial < 50; ++trial) {
      glm::vec3 angles(any(rng), any(rng), any(rng));
      angles[mid] = middle(rng);
      const glm::vec3 alt = alternateEuler(order, angles);
      CHECK(test::maxDifference(glm::mat3(test::referenceEuler(order, alt)),
                                glm::mat3(test::referenceEuler(order, angles))) < 1e-5f);
      CHECK(std::abs(alt[mid]) > test::kPiF / 2);
      for (int a = 0; a < 3; ++a) CHECK(std::abs(alt[a]) <= test::kPiF + 1e-6f);
    }
  }
}

TEST_CASE("euler: gimbalLockDistance is the middle angle's distance to +-90 degrees") {
  const float half = test::kPiF / 2;
  const struct { EulerOrder order; glm::vec3 angles; float distance; } kRows[] = {
      {EulerOrder::XYZ, {2.0f, 0.0f, -1.0f}, half},                // y middle, furthest
      {EulerOrder::XYZ, {0.0f, 1.2f, 0.0f}, half - 1.2f},          // 0.3708 to +90
      {EulerOrder::XYZ, {0.0f, -1.5f, 0.0f}, half - 1.5f},         // 0.0708 to -90
      {EulerOrder::ZYX, {0.0f, half, 0.0f}, 0.0f},                 // at lock
      {EulerOrder::XYZ, {0.0f, 3.0f, 0.0f}, 3.0f - half},          // past +90: 1.4292
      {EulerOrder::XYZ, {0.0f, 1.2f + 2 * test::kPiF, 0.0f}, half - 1.2f},  // a turn more: the same
      {EulerOrder::XZY, {1.4f, 0.3f, 0.2f}, half - 0.2f},          // z middle
      {EulerOrder::YXZ, {-1.4f, 0.3f, 0.2f}, half - 1.4f},         // x middle
  };
  for (const auto& row : kRows) {
    CAPTURE(toString(row.order));
    CAPTURE(row.angles.y);
    CHECK(gimbalLockDistance(row.order, row.angles) == doctest::Approx(row.distance).epsilon(1e-5));
  }
}

TEST_CASE("euler: nearestTurn shifts by whole turns, into a range when one fits") {
  const float turn = 2 * test::kPiF;
  CHECK(nearestTurn(0.5f, 0.0f) == doctest::Approx(0.5f));
  CHECK(nearestTurn(0.5f, 6.0f) == doctest::Approx(0.5f + turn));           // 6.78 is 0.78 from 6, 0.5 is 5.5
  CHECK(nearestTurn(0.5f, -9.0f) == doctest::Approx(0.5f - 2 * turn));      // -12.07 (3.07 off) beats -5.78 (3.22 off)
  CHECK(nearestTurn(3.0f, -3.0f) == doctest::Approx(3.0f - turn));          // -3.28
  // In [1, 10] nearest 0: 0.5 is outside, 6.78 is the nearest inside.
  bool fits = false;
  CHECK(nearestTurn(0.5f, 0.0f, 1.0f, 10.0f, &fits) == doctest::Approx(0.5f + turn));
  CHECK(fits);
  CHECK(nearestTurn(-0.5f, 0.0f, -20.0f, -1.0f, &fits) == doctest::Approx(-0.5f - turn));
  CHECK(fits);
  // No shift of 0.5 lies in [1, 2]: the nearest overall, and it says so.
  CHECK(nearestTurn(0.5f, 0.0f, 1.0f, 2.0f, &fits) == doctest::Approx(0.5f));
  CHECK_FALSE(fits);
}

TEST_CASE("euler: nearestEuler picks the solution and whole turns nearest the reference (hand-worked)") {
  const float pi = test::kPiF;
  const float turn = 2 * pi;
  const glm::vec3 angles(0.1f, 0.2f, 0.3f);
  const glm::mat3 r(test::referenceEuler(EulerOrder::XYZ, angles));
  // Near the angles themselves.
  glm::vec3 got = nearestEuler(EulerOrder::XYZ, r, {0.0f, 0.0f, 0.0f});
  CHECK(test::maxDifference(got, angles) < 1e-5f);
  // A turn up in x and down in z.
  got = nearestEuler(EulerOrder::XYZ, r, {0.1f + turn, 0.2f, 0.3f - turn});
  CHECK(test::maxDifference(got, glm::vec3(0.1f + turn, 0.2f, 0.3f - turn)) < 1e-5f);
  // Near the other solution (0.1 - pi, pi - 0.2, 0.3 - pi) = (-3.0416, 2.9416, -2.8416).
  got = nearestEuler(EulerOrder::XYZ, r, {-3.0f, 2.9f, -2.8f});
  CHECK(test::maxDifference(got, glm::vec3(0.1f - pi, pi - 0.2f, 0.3f - pi)) < 1e-5f);
  // Limits keep y in [1, 4]: only the other solution fits, though the angles are nearer 0.
  got = nearestEuler(EulerOrder::XYZ, r, {0.0f, 0.0f, 0.0f}, glm::vec3(-INFINITY, 1.0f, -INFINITY),
                     glm::vec3(INFINITY, 4.0f, INFINITY));
  CHECK(test::maxDifference(got, glm::vec3(0.1f - pi, pi - 0.2f, 0.3f - pi)) < 1e-5f);
}

TEST_CASE("euler: nearestEuler agrees with a brute-force search over both solutions and whole turns") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> any(-3.1f, 3.1f);
  std::uniform_real_distribution<float> middle(-1.45f, 1.45f);
  std::uniform_real_distribution<float> far(-12.0f, 12.0f);
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(toString(order));
    const int mid = test::orderAxes(order)[1];
    for (int trial = 0; trial < 200; ++trial) {
      glm::vec3 angles(any(rng), any(rng), any(rng));
      angles[mid] = middle(rng);
      const glm::vec3 reference(far(rng), far(rng), far(rng));
      const glm::mat3 r(test::referenceEuler(order, angles));
      CAPTURE(angles.x); CAPTURE(angles.y); CAPTURE(angles.z);
      CAPTURE(reference.x); CAPTURE(reference.y); CAPTURE(reference.z);
      CHECK(test::maxDifference(nearestEuler(order, r, reference), bruteNearest(order, angles, reference)) < 1e-4f);
      // A range of 2 rad around the reference: some angles have no whole-turn shift inside it.
      const glm::vec3 lo = reference - glm::vec3(1.0f), hi = reference + glm::vec3(1.0f);
      CHECK(test::maxDifference(nearestEuler(order, r, reference, lo, hi),
                                bruteNearest(order, angles, reference, lo, hi)) < 1e-4f);
    }
  }
}
