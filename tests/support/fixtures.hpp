#pragma once
// Test fixtures: small rigs built with SkeletonBuilder, and independent reference maths built from
// glm::rotate / glm::translate (never from posekit's own euler or transform code), so expected
// values do not come from the code under test.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "posekit/joint/joint_type.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"

namespace test {

using posekit::EulerOrder;
using posekit::JointSpec;
using posekit::JointType;

inline constexpr float kPiF = 3.14159265358979323846f;
inline constexpr double kPiD = 3.14159265358979323846;

// ---- comparisons -------------------------------------------------------------------------------

inline float maxDifference(const glm::mat4& a, const glm::mat4& b) {
  float worst = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

inline float maxDifference(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

inline float maxDifference(const glm::vec3& a, const glm::vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

// ---- reference maths (glm only) ----------------------------------------------------------------

inline glm::mat4 rotation(float angle, const glm::vec3& axis) {
  return glm::rotate(glm::mat4(1.0f), angle, axis);
}

inline glm::mat4 translation(const glm::vec3& t) { return glm::translate(glm::mat4(1.0f), t); }

// The axes of each Euler order, first-acting first, written out here rather than asked of posekit.
inline std::array<int, 3> orderAxes(EulerOrder order) {
  switch (order) {
    case EulerOrder::XYZ: return {0, 1, 2};
    case EulerOrder::XZY: return {0, 2, 1};
    case EulerOrder::YXZ: return {1, 0, 2};
    case EulerOrder::YZX: return {1, 2, 0};
    case EulerOrder::ZXY: return {2, 0, 1};
    case EulerOrder::ZYX: return {2, 1, 0};
  }
  return {0, 1, 2};
}

// R(order, angles) = R_last * R_middle * R_first, each factor from glm::rotate.
inline glm::mat4 referenceEuler(EulerOrder order, const glm::vec3& angles) {
  const std::array<glm::vec3, 3> unit = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
  const auto axes = orderAxes(order);
  return rotation(angles[axes[2]], unit[axes[2]]) * rotation(angles[axes[1]], unit[axes[1]]) *
         rotation(angles[axes[0]], unit[axes[0]]);
}

// T0 = Translate(translation) * R(order, rotation).
inline glm::mat4 referenceRest(const posekit::RestOffset& offset) {
  return translation(offset.translation) * referenceEuler(offset.order, offset.rotation);
}

// M(q) for a joint of `type`; `axis` need not be unit length.
inline glm::mat4 referenceMotion(JointType type, const glm::vec3& axis, EulerOrder order,
                                 std::span<const float> q) {
  switch (type) {
    case JointType::Fixed: return glm::mat4(1.0f);
    case JointType::Revolute: return rotation(q[0], axis);
    case JointType::Prismatic: return translation(glm::normalize(axis) * q[0]);
    case JointType::Spherical: return referenceEuler(order, {q[0], q[1], q[2]});
    case JointType::Free:
      return translation({q[0], q[1], q[2]}) * referenceEuler(order, {q[3], q[4], q[5]});
  }
  return glm::mat4(1.0f);
}

// ---- random values within limits ---------------------------------------------------------------

// Euler angles (the joint's order) of a random rotation inside a swing-twist joint's limits: the
// swing at a uniform fraction in [0, `fraction`] of the way to the cone's boundary in a uniform
// direction, the twist uniform in the middle `fraction` of its range.
inline glm::vec3 randomInsideSwingTwist(const posekit::JointDesc& joint, std::mt19937& rng, float fraction = 0.95f) {
  const posekit::SwingTwistLimit& limit = *joint.swingTwist;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float theta = 6.2831853f * unit(rng), scale = fraction * unit(rng);
  const float c = std::cos(theta), s = std::sin(theta);
  const float a = scale * c * (c >= 0.0f ? limit.halfAngles[0] : limit.halfAngles[1]);
  const float b = scale * s * (s >= 0.0f ? limit.halfAngles[2] : limit.halfAngles[3]);
  const float mid = 0.5f * (limit.twistMin + limit.twistMax), half = 0.5f * fraction * (limit.twistMax - limit.twistMin);
  const float twist = mid + half * (2.0f * unit(rng) - 1.0f);
  return posekit::matrixToEuler(joint.order, posekit::composeSwingTwist(limit, {a, b, twist}));
}

// Where tests that key every DOF at random draw a DOF's keys from: its limits, or where a side is
// unlimited [-3, 3] rad or [-0.5, 0.5] m; the (unlimited) angles of a swing-twist joint within
// +-0.12 rad, which keeps every cone of the bundled human (its smallest half-angle is 20 degrees)
// even where cubic curves overshoot between keys.
inline std::pair<float, float> randomKeyRange(const posekit::Skeleton& skeleton, int param) {
  const posekit::ParamLimit& limit = skeleton.paramLimit(param);
  const posekit::JointDesc& joint = skeleton.joint(skeleton.jointOfParam(param));
  const bool angle = joint.paramKind(param - joint.firstParam) == posekit::ParamKind::Angle;
  if (joint.swingTwist) return {-0.12f, 0.12f};
  return {std::isfinite(limit.min) ? limit.min : (angle ? -3.0f : -0.5f),
          std::isfinite(limit.max) ? limit.max : (angle ? 3.0f : 0.5f)};
}

// ---- joint specs -------------------------------------------------------------------------------

inline JointSpec spec(std::string name, std::optional<std::string> parent,
                      JointType type = JointType::Fixed, glm::vec3 offset = glm::vec3(0.0f)) {
  JointSpec s;
  s.name = std::move(name);
  s.parent = std::move(parent);
  s.type = type;
  s.offset.translation = offset;
  return s;
}

inline JointSpec withAxis(JointSpec s, glm::vec3 axis) {
  s.axis = axis;
  return s;
}

inline JointSpec withLimit(JointSpec s, int param, float min, float max, float defaultValue = 0.0f) {
  s.limits[param] = posekit::ParamLimit{min, max, defaultValue};
  return s;
}

inline posekit::Skeleton build(const std::vector<JointSpec>& specs, std::string name = "test") {
  posekit::SkeletonBuilder builder(std::move(name));
  for (const JointSpec& s : specs) builder.addJoint(s);
  return builder.build();
}

// ---- rigs --------------------------------------------------------------------------------------

// `count` joints j0 .. j{count-1} of one type, each child `link` from its parent (j0 at the
// origin), all revolute/prismatic axes `axis`.
inline posekit::Skeleton makeChain(int count, JointType type, glm::vec3 axis = {0, 0, 1},
                                   glm::vec3 link = {1, 0, 0}) {
  std::vector<JointSpec> specs;
  for (int i = 0; i < count; ++i) {
    std::optional<std::string> parent;
    if (i > 0) parent = "j" + std::to_string(i - 1);
    specs.push_back(withAxis(spec("j" + std::to_string(i), parent, type, i > 0 ? link : glm::vec3(0.0f)), axis));
  }
  return build(specs, "chain");
}

// A planar arm in the xy plane: revolute joints about z at the origin, (1, 0, 0) and (1.5, 0, 0),
// links of 1, 0.5 and 0.25 along x, and a fixed "tip" at the end of the last link.
inline posekit::Skeleton makePlanarArm() {
  return build({spec("shoulder", std::nullopt, JointType::Revolute),
                spec("elbow", "shoulder", JointType::Revolute, {1.0f, 0, 0}),
                spec("wrist", "elbow", JointType::Revolute, {0.5f, 0, 0}),
                spec("tip", "wrist", JointType::Fixed, {0.25f, 0, 0})},
               "planar arm");
}

// A small human in T-pose, facing +z with its left side on +x (posekit's conventions).
//   Hips (free) at (0, 0.95, 0); Spine, Chest, Neck, Head (spherical) up the y axis:
//   +0.10, +0.25, +0.20, +0.10.
//   Per side s = +1 (Left) / -1 (Right):
//     {Side}Shoulder  fixed      on Chest, (0.05 s, 0.15, 0)  -> world (0.05 s, 1.45, 0)
//     {Side}Arm       spherical  (0.12 s, 0, 0)               -> (0.17 s, 1.45, 0)
//     {Side}ForeArm   revolute about (0, -s, 0), so +angle bends forward (+z); (0.28 s, 0, 0)
//                                                             -> (0.45 s, 1.45, 0)
//     {Side}Hand      spherical  (0.25 s, 0, 0): forearm length 0.25 -> (0.70 s, 1.45, 0)
//     {Side}UpLeg     spherical  on Hips, (0.09 s, -0.05, 0)  -> (0.09 s, 0.90, 0)
//     {Side}Leg       revolute about +x, so +angle bends the shin backwards (-z); (0, -0.42, 0)
//                                                             -> (0.09 s, 0.48, 0)
//     {Side}Foot      spherical  (0, -0.40, 0)                -> (0.09 s, 0.08, 0)
//     {Side}ToeBase   fixed      (0, -0.05, 0.12)             -> (0.09 s, 0.03, 0.12)
//   Elbows are limited to [0, 2.6] rad and knees to [0, 2.5] rad, defaults 0.
inline posekit::Skeleton makeHuman() {
  std::vector<JointSpec> specs = {
      spec("Hips", std::nullopt, JointType::Free, {0, 0.95f, 0}),
      spec("Spine", "Hips", JointType::Spherical, {0, 0.10f, 0}),
      spec("Chest", "Spine", JointType::Spherical, {0, 0.25f, 0}),
      spec("Neck", "Chest", JointType::Spherical, {0, 0.20f, 0}),
      spec("Head", "Neck", JointType::Spherical, {0, 0.10f, 0}),
  };
  for (const auto& [side, s] : {std::pair<std::string, float>("Left", 1.0f), std::pair<std::string, float>("Right", -1.0f)}) {
    specs.push_back(spec(side + "Shoulder", "Chest", JointType::Fixed, {0.05f * s, 0.15f, 0}));
    specs.push_back(spec(side + "Arm", side + "Shoulder", JointType::Spherical, {0.12f * s, 0, 0}));
    specs.push_back(withLimit(withAxis(spec(side + "ForeArm", side + "Arm", JointType::Revolute, {0.28f * s, 0, 0}),
                                       {0, -s, 0}),
                              0, 0.0f, 2.6f));
    specs.push_back(spec(side + "Hand", side + "ForeArm", JointType::Spherical, {0.25f * s, 0, 0}));
    specs.push_back(spec(side + "UpLeg", "Hips", JointType::Spherical, {0.09f * s, -0.05f, 0}));
    specs.push_back(withLimit(withAxis(spec(side + "Leg", side + "UpLeg", JointType::Revolute, {0, -0.42f, 0}),
                                       {1, 0, 0}),
                              0, 0.0f, 2.5f));
    specs.push_back(spec(side + "Foot", side + "Leg", JointType::Spherical, {0, -0.40f, 0}));
    specs.push_back(spec(side + "ToeBase", side + "Foot", JointType::Fixed, {0, -0.05f, 0.12f}));
  }
  return build(specs, "human");
}

}  // namespace test
