#include "posekit/math/euler.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "posekit/math/conventions.hpp"

namespace posekit {
namespace {

constexpr std::array<std::string_view, 6> kOrderNames = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};

// The axes of each order, first-acting first.
constexpr std::array<std::array<int, 3>, 6> kOrderAxes = {{
    {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

// Even permutations of (x, y, z) decompose with one sign pattern, odd ones with the mirrored one.
constexpr bool isEvenPermutation(EulerOrder order) {
  return order == EulerOrder::XYZ || order == EulerOrder::YZX || order == EulerOrder::ZXY;
}


}  // namespace

std::string_view toString(EulerOrder order) { return kOrderNames[static_cast<int>(order)]; }

std::optional<EulerOrder> parseEulerOrder(std::string_view text) {
  for (EulerOrder order : kAllEulerOrders) {
    if (toString(order) == text) return order;
  }
  return std::nullopt;
}

int eulerAxis(EulerOrder order, int step) { return kOrderAxes[static_cast<int>(order)][step]; }

glm::mat3 axisRotation(int axis, float angle) {
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  glm::mat3 r(1.0f);
  const int a = (axis + 1) % 3;  // the two axes that turn, in right-handed order
  const int b = (axis + 2) % 3;
  r[a][a] = c;
  r[a][b] = s;   // column a is the image of axis a: c * e_a + s * e_b
  r[b][a] = -s;
  r[b][b] = c;
  return r;
}

glm::mat3 eulerToMatrix(EulerOrder order, const glm::vec3& angles) {
  const int i = eulerAxis(order, 0), j = eulerAxis(order, 1), k = eulerAxis(order, 2);
  return axisRotation(k, angles[k]) * axisRotation(j, angles[j]) * axisRotation(i, angles[i]);
}

glm::quat eulerToQuat(EulerOrder order, const glm::vec3& angles) {
  const auto axisQuat = [&](int axis) {
    const float half = 0.5f * angles[axis];
    glm::quat q(std::cos(half), 0.0f, 0.0f, 0.0f);
    q[axis] = std::sin(half);  // glm::quat's x, y, z are [0], [1], [2]
    return q;
  };
  const int i = eulerAxis(order, 0), j = eulerAxis(order, 1), k = eulerAxis(order, 2);
  return axisQuat(k) * axisQuat(j) * axisQuat(i);
}

// With R = Rk(c) Rj(b) Ri(a) for the cyclic (even) order i, j, k, entries in glm's [column][row]:
//   R[i][k] = -sin b,  R[j][k] = sin a cos b,  R[k][k] = cos a cos b,
//   R[i][j] = cos b sin c,  R[i][i] = cos b cos c.
// An odd order is the even one seen in a mirror, which flips the sign of every angle; the same
// formulas hold with the off-diagonal signs flipped.
EulerArcTangents matrixToEulerArcTangents(EulerOrder order, const glm::mat3& r) {
  const int i = eulerAxis(order, 0), j = eulerAxis(order, 1), k = eulerAxis(order, 2);
  const float sign = isEvenPermutation(order) ? 1.0f : -1.0f;

  const float sinMiddle = std::clamp(-sign * r[i][k], -1.0f, 1.0f);
  const float cosMiddle = std::sqrt(r[i][i] * r[i][i] + r[i][j] * r[i][j]);  // entries of a rotation: no overflow
  EulerArcTangents t;  // every angle atan2(0, 1) = 0 to begin with
  t.y[j] = sinMiddle;
  t.x[j] = cosMiddle;
  if (cosMiddle > 1e-6f) {
    t.y[i] = sign * r[j][k];
    t.x[i] = r[k][k];
    t.y[k] = sign * r[i][j];
    t.x[k] = r[i][i];
  } else {
    // Gimbal lock: the first and last axes coincide. Put all of their shared turn in the last
    // (the first stays atan2(0, 1) = 0). Column j is then Rk(c) e_j = cos c e_j - sin c e_i
    // (mirrored for odd orders), whatever b is.
    t.y[k] = -sign * r[j][i];
    t.x[k] = r[j][j];
  }
  return t;
}

glm::vec3 matrixToEuler(EulerOrder order, const glm::mat3& r) {
  const EulerArcTangents t = matrixToEulerArcTangents(order, r);
  return {std::atan2(t.y[0], t.x[0]), std::atan2(t.y[1], t.x[1]), std::atan2(t.y[2], t.x[2])};
}

std::array<glm::vec3, 2> matrixToEulerBoth(EulerOrder order, const glm::mat3& rotation) {
  const glm::vec3 first = matrixToEuler(order, rotation);
  const int j = eulerAxis(order, 1);
  if (std::abs(std::abs(first[j]) - kPiF / 2) < 1e-6f) return {first, first};
  return {first, alternateEuler(order, first)};
}

glm::vec3 alternateEuler(EulerOrder order, const glm::vec3& angles) {
  const int i = eulerAxis(order, 0), j = eulerAxis(order, 1), k = eulerAxis(order, 2);
  glm::vec3 alt;
  alt[i] = wrapAngle(angles[i] + kPiF);
  alt[j] = wrapAngle(kPiF - angles[j]);
  alt[k] = wrapAngle(angles[k] + kPiF);
  return alt;
}

float gimbalLockDistance(EulerOrder order, const glm::vec3& angles) {
  const float middle = wrapAngle(angles[eulerAxis(order, 1)]);
  // Distance to the nearer of +90 and -90 degrees on the circle.
  return std::min(std::abs(middle - kPiF / 2), std::abs(middle + kPiF / 2));
}

float wrapAngle(float angle) {
  float wrapped = std::remainder(angle, 2.0f * kPiF);  // in [-pi, pi]
  if (wrapped <= -kPiF) wrapped += 2.0f * kPiF;
  return wrapped;
}

float nearestTurn(float angle, float reference, float lo, float hi, bool* fits) {
  constexpr double kTurn = 2.0 * kPi;
  const double nearest = angle + kTurn * std::round((static_cast<double>(reference) - angle) / kTurn);
  // Shifts further from `reference` only get further, so the nearest inside the range is the
  // first one reached from `nearest` towards it.
  double inRange = nearest;
  if (nearest < lo) {
    inRange += kTurn * std::ceil((lo - nearest) / kTurn);
  } else if (nearest > hi) {
    inRange -= kTurn * std::ceil((nearest - hi) / kTurn);
  }
  const float result = static_cast<float>(inRange);
  const bool inside = result >= lo && result <= hi;
  if (fits != nullptr) *fits = inside;
  return inside ? result : static_cast<float>(nearest);
}

// Without limits (what sampling and IK call per joint, so kept lean): nearestTurn with no range,
// and the alternate solution left unwrapped, as the shift to the reference takes whole turns off
// anyway. The same result as the ranged overload with infinite ranges.
glm::vec3 nearestEuler(EulerOrder order, const glm::mat3& rotation, const glm::vec3& reference) {
  return nearestEulerOfSolution(order, matrixToEuler(order, rotation), reference);
}

glm::vec3 nearestEulerOfSolution(EulerOrder order, const glm::vec3& first, const glm::vec3& reference) {
  constexpr double kTurn = 2.0 * kPi;
  const auto nearest = [&](glm::vec3 angles) {
    for (int a = 0; a < 3; ++a) {
      const double difference = static_cast<double>(reference[a]) - angles[a];
      if (std::abs(difference) < kPi) continue;  // already the nearest: no whole turn to take
      angles[a] = static_cast<float>(angles[a] + kTurn * std::round(difference / kTurn));
    }
    return angles;
  };
  const int i = eulerAxis(order, 0), j = eulerAxis(order, 1), k = eulerAxis(order, 2);
  const glm::vec3 best = nearest(first);
  if (std::abs(std::abs(first[j]) - kPiF / 2) < 1e-6f) return best;  // gimbal lock: one solution
  glm::vec3 alternate;
  alternate[i] = first[i] + kPiF;
  alternate[j] = kPiF - first[j];
  alternate[k] = first[k] + kPiF;
  const glm::vec3 other = nearest(alternate);
  const glm::vec3 d0 = best - reference, d1 = other - reference;
  return glm::dot(d1, d1) < glm::dot(d0, d0) ? other : best;
}

namespace {

// Of `candidates` (triples of the same rotation), each angle shifted by whole turns with
// nearestTurn, the one with the fewest angles outside [lo, hi], then nearest `reference` by
// squared distance; ties keep the earlier candidate. Returns the shifted triple and its index.
std::pair<glm::vec3, int> nearestCandidate(std::span<const glm::vec3> candidates, const glm::vec3& reference,
                                           const glm::vec3& lo, const glm::vec3& hi) {
  std::pair<glm::vec3, int> best{candidates.front(), 0};
  int bestOutside = 4;
  float bestDistance = std::numeric_limits<float>::infinity();
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    glm::vec3 shifted;
    int outside = 0;
    for (int a = 0; a < 3; ++a) {
      bool fits = true;
      shifted[a] = nearestTurn(candidates[c][a], reference[a], lo[a], hi[a], &fits);
      outside += fits ? 0 : 1;
    }
    const glm::vec3 d = shifted - reference;
    const float distance = d.x * d.x + d.y * d.y + d.z * d.z;
    if (outside < bestOutside || (outside == bestOutside && distance < bestDistance)) {
      best = {shifted, static_cast<int>(c)};
      bestOutside = outside;
      bestDistance = distance;
    }
  }
  return best;
}

}  // namespace

// matrixToEulerBoth rather than alternateEuler: at gimbal lock its two entries are equal.
glm::vec3 nearestEuler(EulerOrder order, const glm::mat3& rotation, const glm::vec3& reference, const glm::vec3& lo,
                       const glm::vec3& hi) {
  const std::array<glm::vec3, 2> candidates = matrixToEulerBoth(order, rotation);
  return nearestCandidate(candidates, reference, lo, hi).first;
}

// Ties keep `angles` (the first candidate), so a triple already nearest is not touched.
glm::vec3 nearestEquivalentEuler(EulerOrder order, const glm::vec3& angles, const glm::vec3& reference,
                                 const glm::vec3& lo, const glm::vec3& hi, bool* alternate) {
  const std::array<glm::vec3, 2> candidates = {angles, alternateEuler(order, angles)};
  const auto [best, index] = nearestCandidate(candidates, reference, lo, hi);
  if (alternate != nullptr) *alternate = index == 1;
  return best;
}

}  // namespace posekit
