#include "posekit/ik/two_bone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/math/transform.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit {
namespace {

// Below this sine of the angle between the pole and the upper-joint-to-target line, the chain may
// turn about that line by at most pi * sine / kSwivelBlend per solve, instead of all the way to
// the pole's plane (about 30 degrees).
constexpr float kSwivelBlend = 0.5f;

// Rotation taking unit vector a onto unit vector b by the smallest angle; about a perpendicular
// of a (`fallback` made perpendicular, if it can be) when they are opposite. The angle's cosine
// and sine are the dot and cross products' lengths (scaled to c^2 + s^2 = 1): no angle needed.
glm::mat3 rotationBetween(const glm::vec3& a, const glm::vec3& b, const glm::vec3& fallback) {
  const glm::vec3 cross = glm::cross(a, b);
  const float s = glm::length(cross);
  const float c = glm::dot(a, b);
  if (s > 1e-7f) {
    const float h = std::sqrt(s * s + c * c);
    return axisAngleRotation(cross / s, c / h, s / h);
  }
  if (c > 0.0f) return glm::mat3(1.0f);
  glm::vec3 perpendicular = fallback - glm::dot(fallback, a) * a;
  if (glm::length(perpendicular) < 1e-6f) {
    perpendicular = std::abs(a.x) < 0.9f ? glm::cross(a, glm::vec3(1, 0, 0)) : glm::cross(a, glm::vec3(0, 1, 0));
  }
  return axisAngleRotation(glm::normalize(perpendicular), kPiF);
}

// v turned about the unit vector `axis` by the angle with cosine c and sine s (Rodrigues' formula
// on the vector: what axisAngleRotation(axis, angle) * v gives, without the matrix).
glm::vec3 turnVector(const glm::vec3& axis, float c, float s, const glm::vec3& v) {
  return c * v + s * glm::cross(axis, v) + ((1.0f - c) * glm::dot(axis, v)) * axis;
}

// The three elementary turns of an Euler triple, first-acting first: R(order, angles) * v is the
// turns applied to v in this order, four products each instead of two matrix products. Each turn
// is axisRotation(axis, angle) (euler.hpp): coordinates a and b, the two after the axis, turn.
struct EulerTurns {
  std::array<int, 3> a{}, b{};
  std::array<float, 3> c{}, s{};

  EulerTurns(EulerOrder order, float x, float y, float z) {
    const std::array<float, 3> angles = {x, y, z};
    for (int step = 0; step < 3; ++step) {
      const int axis = eulerAxis(order, step);
      a[step] = axis == 2 ? 0 : axis + 1;
      b[step] = axis == 0 ? 2 : axis - 1;
      c[step] = std::cos(angles[axis]);
      s[step] = std::sin(angles[axis]);
    }
  }

  template <std::size_t N>
  void apply(std::array<glm::vec3, N>& vectors) const {
    for (int step = 0; step < 3; ++step) {
      for (glm::vec3& v : vectors) {
        const float va = v[a[step]], vb = v[b[step]];
        v[a[step]] = c[step] * va - s[step] * vb;
        v[b[step]] = s[step] * va + c[step] * vb;
      }
    }
  }
};

// M(q) * p and M(q) * t for `joint`'s motion M (joint_motion.hpp) without building M.
glm::vec3 motionTimes(const JointDesc& joint, std::span<const float> q, const glm::vec3& p) {
  switch (joint.type) {
    case JointType::Fixed:
      return p;
    case JointType::Revolute:
      return turnVector(joint.axis, std::cos(q[0]), std::sin(q[0]), p);
    case JointType::Prismatic:
      return p + joint.axis * q[0];
    case JointType::Spherical:
    case JointType::Free: {
      const bool free = joint.type == JointType::Free;
      const int r = free ? 3 : 0;
      std::array<glm::vec3, 1> v = {p};
      EulerTurns(joint.order, q[r], q[r + 1], q[r + 2]).apply(v);
      return free ? v[0] + glm::vec3(q[0], q[1], q[2]) : v[0];
    }
  }
  return p;  // unreachable: every type is handled above
}

Transform motionTimes(const JointDesc& joint, std::span<const float> q, const Transform& t) {
  switch (joint.type) {
    case JointType::Fixed:
      return t;
    case JointType::Revolute: {
      const glm::mat3 r = axisAngleRotation(joint.axis, q[0]);
      return {r * t.rotation, r * t.translation};
    }
    case JointType::Prismatic:
      return {t.rotation, t.translation + joint.axis * q[0]};
    case JointType::Spherical:
    case JointType::Free: {
      const bool free = joint.type == JointType::Free;
      const int r = free ? 3 : 0;
      std::array<glm::vec3, 4> v = {t.rotation[0], t.rotation[1], t.rotation[2], t.translation};
      EulerTurns(joint.order, q[r], q[r + 1], q[r + 2]).apply(v);
      return {glm::mat3(v[0], v[1], v[2]), free ? v[3] + glm::vec3(q[0], q[1], q[2]) : v[3]};
    }
  }
  return t;  // unreachable: every type is handled above
}

}  // namespace

std::optional<TwoBoneChain> findTwoBoneChain(const Skeleton& skeleton, JointIndex end) {
  if (end < 0 || end >= skeleton.jointCount()) return std::nullopt;
  // The end's position in each ancestor's frame at rest, built up from the end's parent.
  glm::vec3 endInFrame(0.0f);
  JointIndex middle = kNoParent;
  for (JointIndex j = end; skeleton.parents()[j] != kNoParent;) {
    endInFrame = transformPoint(skeleton.joint(j).parentFromRest, endInFrame);
    j = skeleton.parents()[j];
    const JointDesc& desc = skeleton.joint(j);
    if (desc.type != JointType::Revolute) continue;
    // A joint turning about the bone (a forearm twist) does not bend the chain.
    const glm::vec3 off = endInFrame - glm::dot(endInFrame, desc.axis) * desc.axis;
    if (glm::length(off) > 0.1f * glm::length(endInFrame)) {
      middle = j;
      break;
    }
  }
  if (middle == kNoParent) return std::nullopt;
  for (JointIndex j = skeleton.parents()[middle]; j != kNoParent; j = skeleton.parents()[j]) {
    const JointType type = skeleton.joint(j).type;
    if (type == JointType::Spherical || type == JointType::Free) return TwoBoneChain{j, middle, end, glm::vec3(0.0f)};
  }
  return std::nullopt;
}

TwoBoneResult solveTwoBone(const Skeleton& skeleton, const TwoBoneChain& chain, const glm::vec3& target,
                           const glm::vec3& pole, std::span<float> params, float tolerance) {
  const int joints = skeleton.jointCount();
  const auto inRange = [joints](JointIndex j) { return j >= 0 && j < joints; };
  if (!inRange(chain.upper) || !inRange(chain.middle) || !inRange(chain.end)) {
    throw std::invalid_argument("solveTwoBone: joints " + std::to_string(chain.upper) + ", " +
                                std::to_string(chain.middle) + ", " + std::to_string(chain.end) + " with " +
                                std::to_string(joints) + " joints in the skeleton");
  }
  const JointDesc& upper = skeleton.joint(chain.upper);
  const JointDesc& middle = skeleton.joint(chain.middle);
  if ((upper.type != JointType::Spherical && upper.type != JointType::Free) || middle.type != JointType::Revolute ||
      !skeleton.isAncestor(chain.upper, chain.middle) || !skeleton.isAncestor(chain.middle, chain.end)) {
    throw std::invalid_argument("solveTwoBone: '" + upper.name + "', '" + middle.name + "', '" +
                                skeleton.joint(chain.end).name +
                                "' is not a spherical or free joint, a revolute descendant and a descendant of that");
  }
  const auto jointParams = [&params](const JointDesc& joint) {
    return std::span<const float>(params).subspan(static_cast<std::size_t>(joint.firstParam),
                                                  static_cast<std::size_t>(joint.paramCount()));
  };
  // `from`'s frame times `t`, relative to `to`'s frame (an ancestor, or kNoParent for the world), at
  // the current values: only the joints on the way, not the whole skeleton's FK. Each motion turns
  // the product so far in place (no motion matrix), then the rest offset multiplies it.
  const auto relative = [&](JointIndex to, JointIndex from, Transform t) {
    for (JointIndex j = from; j != to; j = skeleton.parents()[j]) {
      const JointDesc& joint = skeleton.joint(j);
      t = joint.parentFromRest * motionTimes(joint, jointParams(joint), t);
    }
    return t;
  };
  const auto relativePoint = [&](JointIndex to, JointIndex from, glm::vec3 p) {
    for (JointIndex j = from; j != to; j = skeleton.parents()[j]) {
      const JointDesc& joint = skeleton.joint(j);
      p = transformPoint(joint.parentFromRest, motionTimes(joint, jointParams(joint), p));
    }
    return p;
  };

  // 1. The middle angle, from the distance. In the middle joint's motion frame A, the end sits at
  //    R(axis, q) c and the upper joint at d; |R c - d|^2 = |c|^2 + |d|^2 - 2 c.n d.n - 2 rho cos(q - psi).
  //    frameU: the upper joint's rest frame in the world; upperFromA: A in the upper joint's frame.
  const Transform frameU = relative(kNoParent, upper.parent, upper.parentFromRest);
  const Transform worldFromUpper = frameU * motionTimes(upper, jointParams(upper), Transform{});
  const Transform upperFromA = relative(chain.upper, middle.parent, middle.parentFromRest);
  const glm::vec3 upperWorld = worldFromUpper.translation;
  const glm::vec3 middleWorld = transformPoint(worldFromUpper, upperFromA.translation);
  const glm::vec3 n = middle.axis;
  float& qMiddle = params[middle.firstParam];
  const glm::vec3 c = relativePoint(chain.middle, chain.end, chain.endPoint);  // in the middle joint's own frame
  const glm::vec3 d = transformPoint(inverse(upperFromA), glm::vec3(0.0f));
  const glm::vec3 cPerp = c - glm::dot(c, n) * n, dPerp = d - glm::dot(d, n) * n;
  const float rho = glm::length(cPerp) * glm::length(dPerp);
  const float base = glm::dot(c, c) + glm::dot(d, d) - 2.0f * glm::dot(c, n) * glm::dot(d, n);
  const float psi = std::atan2(glm::dot(dPerp, glm::cross(n, cPerp)), glm::dot(dPerp, cPerp));
  const float reach = glm::length(target - upperWorld);
  const ParamLimit& limit = middle.limits[0];
  if (rho > 1e-12f) {
    const float x = std::clamp((base - reach * reach) / (2.0f * rho), -1.0f, 1.0f);
    const float bend = std::acos(x);
    // Both solutions, each within half a turn of the current angle, each clamped; the one whose
    // clamped distance errs least wins, and between equals the one nearer the current angle.
    std::array<float, 2> candidates = {nearestTurn(psi + bend, qMiddle), nearestTurn(psi - bend, qMiddle)};
    float bestError = 0.0f, best = qMiddle;
    for (int k = 0; k < 2; ++k) {
      const float q = std::clamp(candidates[k], limit.min, limit.max);
      const float distance = std::sqrt(std::max(base - 2.0f * rho * std::cos(q - psi), 0.0f));
      const float error = std::abs(distance - reach) + 1e-6f * std::abs(q - qMiddle);
      if (k == 0 || error < bestError) {
        bestError = error;
        best = q;
      }
    }
    qMiddle = best;
  }
  // The end in the upper joint's frame with the new middle angle (kept for the check at the end).
  const glm::vec3 endInUpper = transformPoint(upperFromA, turnVector(n, std::cos(qMiddle), std::sin(qMiddle), c));
  const glm::vec3 endMoved = transformPoint(worldFromUpper, endInUpper);

  // 2. Aim: the smallest rotation about the upper joint taking the end onto the target line.
  const glm::vec3 toTarget = target - upperWorld;
  const glm::vec3 toEnd = endMoved - upperWorld;
  glm::mat3 turn(1.0f);
  if (glm::length(toTarget) > 1e-9f && glm::length(toEnd) > 1e-9f) {
    const glm::vec3 line = glm::normalize(toTarget);
    turn = rotationBetween(glm::normalize(toEnd), line, middleWorld - upperWorld);
    // 3. Swivel about the line towards the pole's side, by at most pi * sine / kSwivelBlend when the
    //    pole runs nearly along the line.
    const glm::vec3 mid = turn * (middleWorld - upperWorld);
    const glm::vec3 midPerp = mid - glm::dot(mid, line) * line;
    const float poleLength = glm::length(pole);
    const glm::vec3 polePerp = pole - glm::dot(pole, line) * line;
    const float sine = poleLength > 0.0f ? glm::length(polePerp) / poleLength : 0.0f;
    if (glm::length(midPerp) > 1e-9f && sine > 1e-6f) {
      // The angle from midPerp to polePerp about the line, as its cosine and sine (scaled).
      const float cosine = glm::dot(midPerp, polePerp), sinus = glm::dot(glm::cross(midPerp, polePerp), line);
      const float h = std::sqrt(cosine * cosine + sinus * sinus);
      if (sine >= kSwivelBlend && h > 0.0f) {
        turn = axisAngleRotation(line, cosine / h, sinus / h) * turn;  // the whole way: no angle needed
      } else {
        const float allowed = kPiF * std::min(1.0f, sine / kSwivelBlend);
        turn = axisAngleRotation(line, std::clamp(std::atan2(sinus, cosine), -allowed, allowed)) * turn;
      }
    }
  }

  // 4. The upper joint's new orientation as Euler angles nearest its current ones, within limits.
  const glm::mat3 motion = glm::transpose(frameU.rotation) * (turn * worldFromUpper.rotation);
  const int first = upper.firstParam + (upper.type == JointType::Free ? 3 : 0);
  const int limitOffset = upper.type == JointType::Free ? 3 : 0;
  const glm::vec3 now(params[first], params[first + 1], params[first + 2]);
  glm::vec3 bestAngles = now;
  float bestDistance = 0.0f;
  const std::array<glm::vec3, 2> solutions = matrixToEulerBoth(upper.order, orthonormalize(motion));
  for (int k = 0; k < 2; ++k) {
    glm::vec3 angles;
    float distance = 0.0f;  // clamping counts far more than moving: it misses the target
    for (int a = 0; a < 3; ++a) {
      const float unclamped = nearestTurn(solutions[k][a], now[a]);
      const ParamLimit& l = upper.limits[limitOffset + a];
      angles[a] = std::clamp(unclamped, l.min, l.max);
      distance += std::abs(angles[a] - now[a]) + 100.0f * std::abs(angles[a] - unclamped);
    }
    if (k == 0 || distance < bestDistance) {
      bestDistance = distance;
      bestAngles = angles;
    }
  }
  for (int a = 0; a < 3; ++a) params[first + a] = bestAngles[a];
  clampSwingTwist(upper, params);  // the cone, as clampToLimits applies it

  // The end point again, from the angles written: the upper joint's motion at its new values
  // applied to the end in its frame (the joints below it are as written already).
  const glm::vec3 reached = transformPoint(frameU, motionTimes(upper, jointParams(upper), endInUpper));
  TwoBoneResult result;
  result.distance = glm::length(reached - target);
  result.reached = result.distance <= tolerance;
  return result;
}

}  // namespace posekit
