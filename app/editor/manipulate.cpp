#include "editor/manipulate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

namespace posekit::editor {
namespace {

float clampToLimit(const ParamLimit& limit, float value, bool clamp) {
  return clamp ? std::clamp(value, limit.min, limit.max) : value;
}

// The angle of `rotation` about the unit `axis`: its swing-twist decomposition's twist.
float twistAbout(const glm::mat3& rotation, const glm::vec3& axis) {
  glm::quat q = glm::quat_cast(rotation);
  if (q.w < 0.0f) q = -q;  // the short way round: a turn within +-pi
  const float along = glm::dot(glm::vec3(q.x, q.y, q.z), axis);
  return 2.0f * std::atan2(along, q.w);
}

}  // namespace

glm::mat3 restFrameRotation(const Skeleton& skeleton, std::span<const glm::mat4> world, JointIndex joint) {
  const JointDesc& desc = skeleton.joint(joint);
  const glm::mat3 parent = desc.parent == kNoParent ? glm::mat3(1.0f) : glm::mat3(world[desc.parent]);
  return parent * desc.parentFromRest.rotation;
}

bool canRotate(const JointDesc& joint) {
  return joint.type == JointType::Revolute || joint.type == JointType::Spherical || joint.type == JointType::Free;
}

bool canTranslate(const JointDesc& joint) { return joint.type == JointType::Prismatic || joint.type == JointType::Free; }

Pose rotateJoint(const Skeleton& skeleton, std::span<const glm::mat4> world, const Pose& pose, JointIndex joint,
                 const glm::mat3& worldRotation, bool clamp) {
  const JointDesc& desc = skeleton.joint(joint);
  Pose next = pose;
  const glm::mat3 rest = restFrameRotation(skeleton, world, joint);
  // In the rest frame: M' = rest^T * worldRotation * rest * M.
  const glm::mat3 delta = glm::transpose(rest) * worldRotation * rest;
  if (desc.type == JointType::Revolute) {
    const int p = desc.firstParam;
    const float turn = twistAbout(delta, desc.axis);
    next.params[p] = clampToLimit(desc.limits[0], pose.params[p] + turn, clamp);
    return next;
  }
  if (desc.type != JointType::Spherical && desc.type != JointType::Free) return next;
  const int first = desc.eulerParam();
  const int offset = first - desc.firstParam;
  const glm::vec3 current(pose.params[first], pose.params[first + 1], pose.params[first + 2]);
  const glm::mat3 turned = delta * eulerToMatrix(desc.order, current);
  glm::vec3 lo(-std::numeric_limits<float>::infinity()), hi(std::numeric_limits<float>::infinity());
  for (int i = 0; clamp && i < 3; ++i) {
    lo[i] = desc.limits[offset + i].min;
    hi[i] = desc.limits[offset + i].max;
  }
  const glm::vec3 angles = nearestEuler(desc.order, turned, current, lo, hi);
  for (int i = 0; i < 3; ++i) next.params[first + i] = clampToLimit(desc.limits[offset + i], angles[i], clamp);
  return next;
}

Pose translateJoint(const Skeleton& skeleton, std::span<const glm::mat4> world, const Pose& pose, JointIndex joint,
                    const glm::vec3& worldDelta, bool clamp) {
  const JointDesc& desc = skeleton.joint(joint);
  Pose next = pose;
  const glm::mat3 rest = restFrameRotation(skeleton, world, joint);
  if (desc.type == JointType::Prismatic) {
    const int p = desc.firstParam;
    next.params[p] = clampToLimit(desc.limits[0], pose.params[p] + glm::dot(rest * desc.axis, worldDelta), clamp);
  } else if (desc.type == JointType::Free) {
    const glm::vec3 local = glm::transpose(rest) * worldDelta;
    for (int i = 0; i < 3; ++i) {
      next.params[desc.firstParam + i] = clampToLimit(desc.limits[i], pose.params[desc.firstParam + i] + local[i], clamp);
    }
  }
  return next;
}

}  // namespace posekit::editor
