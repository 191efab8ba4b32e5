#include "posekit/joint/joint_motion.hpp"

#include <glm/vec3.hpp>

#include "posekit/math/euler.hpp"

namespace posekit {

Transform jointMotion(const JointDesc& joint, std::span<const float> q) {
  switch (joint.type) {
    case JointType::Fixed:
      return Transform::identity();
    case JointType::Revolute:
      return Transform::fromRotation(axisAngleRotation(joint.axis, q[0]));
    case JointType::Prismatic:
      return Transform::fromTranslation(joint.axis * q[0]);
    case JointType::Spherical:
      return Transform::fromRotation(eulerToMatrix(joint.order, glm::vec3(q[0], q[1], q[2])));
    case JointType::Free:
      return {eulerToMatrix(joint.order, glm::vec3(q[3], q[4], q[5])), glm::vec3(q[0], q[1], q[2])};
  }
  return Transform::identity();  // unreachable: every type is handled above
}

Transform localTransform(const JointDesc& joint, std::span<const float> params) {
  return joint.parentFromRest * jointMotion(joint, params);
}

}  // namespace posekit
