#include "posekit/fk/fk_explain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/joint/joint_motion.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/text/number_text.hpp"

namespace posekit {
namespace {

constexpr const char* kTimes = " \u00b7 ";  // the middle dot between factors, as the README writes products

std::string vecText(const glm::vec3& v) {
  return "(" + formatFloat(v.x) + ", " + formatFloat(v.y) + ", " + formatFloat(v.z) + ")";
}

std::string degreesText(float radians) { return formatForMessage(radiansToDegrees(static_cast<double>(radians))) + " deg"; }

// The elementary rotations of R(order, angles), last-acting axis first (as they multiply).
void appendEulerFactors(std::vector<FkFactor>& chain, EulerOrder order, const glm::vec3& angles) {
  for (int step = 2; step >= 0; --step) {
    const int axis = eulerAxis(order, step);
    chain.push_back({std::string("R") + "xyz"[axis] + "(" + degreesText(angles[axis]) + ")",
                     toMat4(Transform::fromRotation(axisRotation(axis, angles[axis])))});
  }
}

// M(q)'s factors for `joint` (none for a fixed joint).
void appendMotionFactors(std::vector<FkFactor>& chain, const JointDesc& joint, std::span<const float> q) {
  switch (joint.type) {
    case JointType::Fixed:
      return;
    case JointType::Revolute:
      chain.push_back({"Rot(" + vecText(joint.axis) + ", " + degreesText(q[0]) + ")",
                       toMat4(Transform::fromRotation(axisAngleRotation(joint.axis, q[0])))});
      return;
    case JointType::Prismatic:
      chain.push_back({"Translate(" + formatFloat(q[0]) + " * " + vecText(joint.axis) + ")",
                       toMat4(Transform::fromTranslation(joint.axis * q[0]))});
      return;
    case JointType::Spherical:
      appendEulerFactors(chain, joint.order, glm::vec3(q[0], q[1], q[2]));
      return;
    case JointType::Free:
      chain.push_back({"Translate" + vecText(glm::vec3(q[0], q[1], q[2])),
                       toMat4(Transform::fromTranslation(glm::vec3(q[0], q[1], q[2])))});
      appendEulerFactors(chain, joint.order, glm::vec3(q[3], q[4], q[5]));
      return;
  }
}

std::string restOffsetText(const JointDesc& joint) {
  std::string text = "Translate" + vecText(joint.offset.translation);
  if (joint.offset.rotation != glm::vec3(0.0f)) {
    const glm::vec3& r = joint.offset.rotation;
    text += std::string(kTimes) + "R(" + std::string(toString(joint.offset.order)) + ", " +
            formatForMessage(radiansToDegrees(static_cast<double>(r.x))) + ", " +
            formatForMessage(radiansToDegrees(static_cast<double>(r.y))) + ", " +
            formatForMessage(radiansToDegrees(static_cast<double>(r.z))) + " deg)";
  }
  return text;
}

std::string motionText(const JointDesc& joint, std::span<const float> q) {
  std::vector<FkFactor> factors;
  appendMotionFactors(factors, joint, q);
  if (factors.empty()) return "I (a fixed joint)";
  std::string text;
  for (const FkFactor& f : factors) text += (text.empty() ? "" : kTimes) + f.label;
  return text;
}

}  // namespace

std::string formatMatrixRows(const glm::mat4& m) {
  std::string out = "[";
  for (int r = 0; r < 4; ++r) {
    out += r ? ", [" : "[";
    for (int c = 0; c < 4; ++c) {
      if (c) out += ", ";
      appendFloat(out, m[c][r]);
    }
    out += "]";
  }
  return out + "]";
}

FkExplanation explainFk(const Skeleton& skeleton, std::span<const float> params, JointIndex joint) {
  if (params.size() != static_cast<std::size_t>(skeleton.paramCount())) {
    throw std::invalid_argument("explainFk: params has " + std::to_string(params.size()) + " entries, skeleton has " +
                                std::to_string(skeleton.paramCount()) + " parameters");
  }
  if (joint < 0 || joint >= skeleton.jointCount()) {
    throw std::invalid_argument("explainFk: joint " + std::to_string(joint) + " is out of range (skeleton has " +
                                std::to_string(skeleton.jointCount()) + " joints)");
  }
  const JointDesc& desc = skeleton.joint(joint);
  const auto jointParams = [&](const JointDesc& d) { return params.subspan(static_cast<std::size_t>(d.firstParam), static_cast<std::size_t>(d.paramCount())); };
  FkExplanation e;
  e.joint = joint;
  e.restOffset = toMat4(desc.parentFromRest);
  e.motion = toMat4(jointMotion(desc, jointParams(desc)));
  e.local = toMat4(localTransform(desc, jointParams(desc)));

  FkBuffers buffers(skeleton);
  computeForwardKinematics(skeleton, params, buffers);
  e.world = buffers.world[static_cast<std::size_t>(joint)];

  std::vector<JointIndex> path;  // the ancestors, root first
  for (JointIndex j = desc.parent; j != kNoParent; j = skeleton.joint(j).parent) path.push_back(j);
  std::reverse(path.begin(), path.end());
  for (const JointIndex j : path) {
    const JointDesc& a = skeleton.joint(j);
    e.chain.push_back({"L(" + a.name + ")", toMat4(localTransform(a, jointParams(a)))});
  }
  e.chain.push_back({"T0(" + desc.name + ")", e.restOffset});
  appendMotionFactors(e.chain, desc, jointParams(desc));

  e.chainProduct = glm::mat4(1.0f);
  for (const FkFactor& f : e.chain) e.chainProduct = e.chainProduct * f.matrix;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) e.maxDifference = std::max(e.maxDifference, std::abs(e.chainProduct[c][r] - e.world[c][r]));
  }
  return e;
}

std::string formatFkExplanation(const Skeleton& skeleton, std::span<const float> params, const FkExplanation& e) {
  const JointDesc& desc = skeleton.joint(e.joint);
  const auto q = params.subspan(static_cast<std::size_t>(desc.firstParam), static_cast<std::size_t>(desc.paramCount()));
  std::string out = "joint " + desc.name + " (" + std::string(toString(desc.type));
  if (traits(desc.type).hasAxis) out += ", axis " + vecText(desc.axis);
  if (traits(desc.type).hasOrder) out += ", order " + std::string(toString(desc.order));
  out += "), parent " + (desc.parent == kNoParent ? std::string("none (the root)") : skeleton.joint(desc.parent).name) + "\n";
  if (desc.paramCount() > 0) {
    out += "q:";
    for (int p = 0; p < desc.paramCount(); ++p) {
      const float v = q[static_cast<std::size_t>(p)];
      out += " " + std::string(desc.paramName(p)) + " = " +
             (desc.paramKind(p) == ParamKind::Angle ? degreesText(v) : formatForMessage(v) + " m");
    }
    out += "\n";
  }
  out += "T0 = " + restOffsetText(desc) + "\n  " + formatMatrixRows(e.restOffset) + "\n";
  out += "M(q) = " + motionText(desc, q) + "\n  " + formatMatrixRows(e.motion) + "\n";
  out += std::string("L = T0") + kTimes + "M(q)\n  " + formatMatrixRows(e.local) + "\n";
  out += "world (FK)\n  " + formatMatrixRows(e.world) + "\n";
  out += "world =";
  for (std::size_t i = 0; i < e.chain.size(); ++i) out += (i ? kTimes : " ") + e.chain[i].label;
  out += "\n";
  for (const FkFactor& f : e.chain) out += "  " + f.label + " = " + formatMatrixRows(f.matrix) + "\n";
  out += "product = " + formatMatrixRows(e.chainProduct) + "\n";
  out += "max |product - world (FK)| = " + formatForMessage(e.maxDifference) + "\n";
  return out;
}

}  // namespace posekit
