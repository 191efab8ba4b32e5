#include "posekit/ik/two_bone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "posekit/joint/joint_motion.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/math/transform.hpp"

namespace posekit {
namespace {

// Below this sine of the angle between the pole and the upper-joint-to-target line, the chain may
// turn about that line by at most pi * sine / kSwivelBlend per solve, instead of all the way to
// the pole's plane (about 30 degrees).
constexpr float kSwivelBlend = 0.5f;

// Rotation taking unit vector a onto unit vector b by the smallest angle; about a perpendicular
// of a (`fallback` made perpendicular, if it can be) when they are opposite.
glm::mat3 rotationBetween(const glm::vec3& a, const glm::vec3& b, const glm::vec3& fallback) {
  const glm::vec3 cross = glm::cross(a, b);
  const float s = glm::length(cross);
  const float c = glm::dot(a, b);
  if (s > 1e-7f) return axisAngleRotation(cross / s, std::atan2(s, c));
  if (c > 0.0f) return glm::mat3(1.0f);
  glm::vec3 perpendicular = fallback - glm::dot(fallback, a) * a;
  if (glm::length(perpendicular) < 1e-6f) {
    perpendicular = std::abs(a.x) < 0.9f ? glm::cross(a, glm::vec3(1, 0, 0)) : glm::cross(a, glm::vec3(0, 1, 0));
  }
  return axisAngleRotation(glm::normalize(perpendicular), kPiF);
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
  // `from`'s frame relative to `to`'s (an ancestor, or kNoParent for the world) at the current
  // values: only the joints on the way, not the whole skeleton's FK.
  const auto relative = [&](JointIndex to, JointIndex from) {
    Transform t;
    for (JointIndex j = from; j != to; j = skeleton.parents()[j]) t = localTransform(skeleton.joint(j), jointParams(skeleton.joint(j))) * t;
    return t;
  };

  // 1. The middle angle, from the distance. In the middle joint's motion frame A, the end sits at
  //    R(axis, q) c and the upper joint at d; |R c - d|^2 = |c|^2 + |d|^2 - 2 c.n d.n - 2 rho cos(q - psi).
  const Transform frameU = relative(kNoParent, upper.parent) * upper.parentFromRest;
  const Transform worldFromUpper = frameU * jointMotion(upper, jointParams(upper));
  const Transform frameM = worldFromUpper * relative(chain.upper, middle.parent) * middle.parentFromRest;
  const Transform mFromWorld = inverse(frameM);
  const glm::vec3 upperWorld = worldFromUpper.translation;
  const glm::vec3 middleWorld = frameM.translation;
  const glm::vec3 endInMiddle = transformPoint(relative(chain.middle, chain.end), chain.endPoint);
  const glm::vec3 n = middle.axis;
  float& qMiddle = params[middle.firstParam];
  const glm::vec3 c = endInMiddle;  // in the middle joint's own frame: R(axis, q) c in A
  const glm::vec3 d = transformPoint(mFromWorld, upperWorld);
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
  const glm::vec3 endMoved = transformPoint(frameM, axisAngleRotation(n, qMiddle) * c);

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
      const float angle = std::atan2(glm::dot(glm::cross(midPerp, polePerp), line), glm::dot(midPerp, polePerp));
      const float allowed = kPiF * std::min(1.0f, sine / kSwivelBlend);
      turn = axisAngleRotation(line, std::clamp(angle, -allowed, allowed)) * turn;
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

  // The end point again, along the path from the upper joint.
  const glm::vec3 reached =
      transformPoint(frameU * jointMotion(upper, jointParams(upper)) * relative(chain.upper, chain.end), chain.endPoint);
  TwoBoneResult result;
  result.distance = glm::length(reached - target);
  result.reached = result.distance <= tolerance;
  return result;
}

}  // namespace posekit
