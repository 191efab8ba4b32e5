#include "posekit/pose/mirror.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "posekit/joint/joint_motion.hpp"
#include "posekit/math/euler.hpp"

namespace posekit {
namespace {

// S T S for the reflection S = diag(-1, 1, 1): negate the x row and the x column.
Transform reflectX(const Transform& t) {
  Transform r = t;
  for (int c = 0; c < 3; ++c) r.rotation[c][0] = -r.rotation[c][0];
  r.rotation[0] = -r.rotation[0];
  r.translation.x = -r.translation.x;
  return r;
}

// The Euler triple for `rotation` nearest `hint` among those that fit the three limits.
glm::vec3 eulerNear(EulerOrder order, const glm::mat3& rotation, const glm::vec3& hint, const ParamLimit* limits) {
  return nearestEuler(order, rotation, hint, {limits[0].min, limits[1].min, limits[2].min},
                      {limits[0].max, limits[1].max, limits[2].max});
}

// Writes into `target` the parameters of joint `dst` that give it local transform `wanted`.
void solveParams(const JointDesc& src, const JointDesc& dst, const Transform& wanted, std::span<const float> source,
                 std::span<float> target) {
  const Transform motion = inverse(dst.parentFromRest) * wanted;
  switch (dst.type) {
    case JointType::Fixed:
      break;
    case JointType::Revolute: {
      const glm::mat3& r = motion.rotation;
      const glm::vec3 vee(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);  // 2 sin(theta) * axis
      const float s = 0.5f * glm::dot(vee, dst.axis);
      const float c = 0.5f * (r[0][0] + r[1][1] + r[2][2] - 1.0f);
      // S R(a, t) S = R(S a, -t): the angle keeps its sign when the axes mirror with a flip.
      const glm::vec3 mirroredAxis(-src.axis.x, src.axis.y, src.axis.z);
      const float hint = glm::dot(mirroredAxis, dst.axis) > 0.0f ? -source[0] : source[0];
      target[0] = nearestTurn(std::atan2(s, c), hint, dst.limits[0].min, dst.limits[0].max);
      break;
    }
    case JointType::Prismatic:
      target[0] = glm::dot(motion.translation, dst.axis);
      break;
    case JointType::Spherical: {
      const glm::vec3 hint(source[0], -source[1], -source[2]);
      const glm::vec3 angles = eulerNear(dst.order, motion.rotation, hint, dst.limits.data());
      for (int a = 0; a < 3; ++a) target[a] = angles[a];
      break;
    }
    case JointType::Free: {
      for (int a = 0; a < 3; ++a) target[a] = motion.translation[a];
      const glm::vec3 hint(source[3], -source[4], -source[5]);
      const glm::vec3 angles = eulerNear(dst.order, motion.rotation, hint, dst.limits.data() + 3);
      for (int a = 0; a < 3; ++a) target[3 + a] = angles[a];
      break;
    }
  }
}

}  // namespace

Pose mirrorPose(const Skeleton& skeleton, const Pose& pose, MirrorMode mode) {
  Pose result = pose;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointIndex from = skeleton.mirror(i);
    const Side side = skeleton.side(i);
    bool write = false;
    switch (mode) {
      case MirrorMode::LeftToRight: write = side == Side::Right && from != i; break;
      case MirrorMode::RightToLeft: write = side == Side::Left && from != i; break;
      case MirrorMode::Flip: write = true; break;
    }
    if (!write) continue;
    const JointDesc& src = skeleton.joint(from);
    const JointDesc& dst = skeleton.joint(i);
    if (src.type != dst.type) continue;  // counterparts that move differently cannot mirror
    const std::span<const float> srcParams = pose.jointParams(src);
    solveParams(src, dst, reflectX(localTransform(src, srcParams)), srcParams,
                std::span(result.params).subspan(dst.firstParam, dst.paramCount()));
  }
  clampToLimits(skeleton, result);
  return result;
}

}  // namespace posekit
