#include "posekit/joint/swing_twist.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

namespace posekit {
namespace {

// The point nearest (y0, y1) (both >= 0, outside or on the ellipse) on the quarter ellipse
// x0^2/e0^2 + x1^2/e1^2 = 1, x >= 0 (Eberly, "Distance from a Point to an Ellipse": the root of
// the distance's derivative found by bisection, which cannot fail).
std::pair<double, double> nearestOnQuarterEllipse(double e0, double e1, double y0, double y1) {
  if (e0 <= 0.0 && e1 <= 0.0) return {0.0, 0.0};
  if (e0 <= 0.0) return {0.0, std::min(y1, e1)};  // a segment along the second axis
  if (e1 <= 0.0) return {std::min(y0, e0), 0.0};
  const bool swapped = e0 < e1;  // the method wants e0 >= e1
  if (swapped) {
    std::swap(e0, e1);
    std::swap(y0, y1);
  }
  double x0 = 0.0, x1 = 0.0;
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1;
      double g = z0 * z0 + z1 * z1 - 1.0;
      if (g != 0.0) {
        const double r0 = (e0 / e1) * (e0 / e1);
        const double n0 = r0 * z0;
        double s0 = z1 - 1.0, s1 = g < 0.0 ? 0.0 : std::hypot(n0, z1) - 1.0, s = 0.0;
        for (int i = 0; i < 200; ++i) {
          s = 0.5 * (s0 + s1);
          if (s == s0 || s == s1) break;
          const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1.0);
          g = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
          if (g > 0.0) s0 = s;
          else if (g < 0.0) s1 = s;
          else break;
        }
        x0 = r0 * y0 / (s + r0);
        x1 = y1 / (s + 1.0);
      } else {
        x0 = y0;
        x1 = y1;
      }
    } else {
      x1 = e1;
    }
  } else {
    const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
      const double xde0 = numer0 / denom0;
      x0 = e0 * xde0;
      x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
    } else {
      x0 = e0;
    }
  }
  if (swapped) std::swap(x0, x1);
  return {x0, x1};
}

float quadrantRadius(const SwingTwistLimit& limit, int axis, float value) {
  return limit.halfAngles[static_cast<std::size_t>(2 * axis + (value < 0.0f ? 1 : 0))];
}

// (a/Ra)^2 + (b/Rb)^2 with the quadrant's radii, each shrunk value by `slack` first (a zero
// radius allows only |value| <= slack).
bool insideCone(const SwingTwistLimit& limit, float a, float b, float slack) {
  const auto term = [&](int axis, float value) {
    const float r = quadrantRadius(limit, axis, value);
    const float v = std::max(0.0f, std::abs(value) - slack);
    if (r <= 0.0f) return v > 0.0f ? 2.0f : 0.0f;
    return (v / r) * (v / r);
  };
  return term(0, a) + term(1, b) <= 1.0f;
}

float angularDistance(float from, float to) { return std::abs(wrapAngle(from - to)); }

}  // namespace

std::array<glm::vec3, 2> swingAxes(const glm::vec3& twistAxis) {
  glm::vec3 e(1.0f, 0.0f, 0.0f);
  if (std::abs(twistAxis.x) >= 0.9f) e = std::abs(twistAxis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 a = glm::normalize(e - glm::dot(e, twistAxis) * twistAxis);
  return {a, glm::cross(twistAxis, a)};
}

SwingTwistAngles decomposeSwingTwist(const SwingTwistLimit& limit, const glm::mat3& rotation) {
  return decomposeSwingTwist(limit, glm::quat_cast(rotation));
}

SwingTwistAngles decomposeSwingTwist(const SwingTwistLimit& limit, glm::quat q) {
  if (q.w < 0.0f) q = -q;
  const glm::vec3 t = limit.twistAxis;
  const glm::vec3 v(q.x, q.y, q.z);
  const float along = glm::dot(v, t);
  SwingTwistAngles out;
  // The twist is q's part about t, (w, along t) normalised; the swing what is left, q * twist^-1.
  glm::quat swing = q;
  const float twistNorm2 = along * along + q.w * q.w;
  if (twistNorm2 > 1e-12f) {
    out.twist = wrapAngle(2.0f * std::atan2(along, q.w));
    const float inverseNorm = 1.0f / std::sqrt(twistNorm2);
    const glm::quat twist(q.w * inverseNorm, along * inverseNorm * t);
    swing = q * glm::conjugate(twist);
  }
  if (swing.w < 0.0f) swing = -swing;
  const glm::vec3 sv(swing.x, swing.y, swing.z);
  const float s = glm::length(sv);
  if (s > 0.0f) {
    const glm::vec3 rotationVector = sv * (2.0f * std::atan2(s, swing.w) / s);
    const auto axes = swingAxes(t);
    out.a = glm::dot(rotationVector, axes[0]);
    out.b = glm::dot(rotationVector, axes[1]);
  }
  return out;
}

glm::mat3 composeSwingTwist(const SwingTwistLimit& limit, const SwingTwistAngles& angles) {
  const auto axes = swingAxes(limit.twistAxis);
  const glm::vec3 rotationVector = angles.a * axes[0] + angles.b * axes[1];
  const float angle = glm::length(rotationVector);
  const glm::quat swing = angle > 0.0f ? glm::angleAxis(angle, rotationVector / angle) : glm::quat(1, 0, 0, 0);
  const glm::quat twist = glm::angleAxis(angles.twist, limit.twistAxis);
  return glm::mat3_cast(swing * twist);
}

bool insideSwingTwist(const SwingTwistLimit& limit, const SwingTwistAngles& angles, float slack) {
  return insideCone(limit, angles.a, angles.b, slack) && angles.twist >= limit.twistMin - slack &&
         angles.twist <= limit.twistMax + slack;
}

float swingConeFraction(const SwingTwistLimit& limit, const SwingTwistAngles& angles) {
  const auto term = [&](int axis, float value) {
    const float r = quadrantRadius(limit, axis, value);
    if (r <= 0.0f) return value != 0.0f ? std::numeric_limits<float>::infinity() : 0.0f;
    return (value / r) * (value / r);
  };
  return std::sqrt(term(0, angles.a) + term(1, angles.b));
}

SwingTwistAngles clampSwingTwistAngles(const SwingTwistLimit& limit, const SwingTwistAngles& angles) {
  SwingTwistAngles out = angles;
  if (!insideCone(limit, angles.a, angles.b, 0.0f)) {
    const auto [x0, x1] = nearestOnQuarterEllipse(quadrantRadius(limit, 0, angles.a), quadrantRadius(limit, 1, angles.b),
                                                  std::abs(angles.a), std::abs(angles.b));
    out.a = std::copysign(static_cast<float>(x0), angles.a);
    out.b = std::copysign(static_cast<float>(x1), angles.b);
  }
  if (angles.twist < limit.twistMin || angles.twist > limit.twistMax) {
    out.twist = angularDistance(angles.twist, limit.twistMin) <= angularDistance(angles.twist, limit.twistMax)
                    ? limit.twistMin
                    : limit.twistMax;
  }
  return out;
}

}  // namespace posekit
