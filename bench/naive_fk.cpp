#include "naive_fk.hpp"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

namespace posekit::bench {
namespace {

const glm::vec3 kAxes[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};

// posekit's order "ABC" (A acts first) is R = Rc * Rb * Ra, which is glm's eulerAngleCBA(c, b, a).
glm::mat4 restRotation(EulerOrder order, const glm::vec3& r) {
  switch (order) {
    case EulerOrder::XYZ: return glm::eulerAngleZYX(r.z, r.y, r.x);
    case EulerOrder::XZY: return glm::eulerAngleYZX(r.y, r.z, r.x);
    case EulerOrder::YXZ: return glm::eulerAngleZXY(r.z, r.x, r.y);
    case EulerOrder::YZX: return glm::eulerAngleXZY(r.x, r.z, r.y);
    case EulerOrder::ZXY: return glm::eulerAngleYXZ(r.y, r.x, r.z);
    case EulerOrder::ZYX: return glm::eulerAngleXYZ(r.x, r.y, r.z);
  }
  return glm::mat4(1.0f);
}

// m * R(order, angles) as three glm::rotate calls, last-acting axis first (glm::rotate post-multiplies).
glm::mat4 rotateEuler(glm::mat4 m, EulerOrder order, const float* angles) {
  for (int step = 2; step >= 0; --step) {
    const int axis = eulerAxis(order, step);
    m = glm::rotate(m, angles[axis], kAxes[axis]);
  }
  return m;
}

void visit(const NaiveRig& rig, int j, const glm::mat4& parentWorld, const float* params,
           glm::mat4* world) {
  const NaiveJoint& joint = rig.joints[j];
  world[j] = parentWorld * naiveLocal(joint, params);
  for (int child : joint.children) visit(rig, child, world[j], params, world);
}

}  // namespace

NaiveRig makeNaiveRig(const Skeleton& skeleton) {
  NaiveRig rig;
  rig.paramCount = skeleton.paramCount();
  rig.joints.resize(skeleton.jointCount());
  for (int i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& desc = skeleton.joint(i);
    NaiveJoint& joint = rig.joints[i];
    joint.type = desc.type;
    joint.restTranslation = desc.offset.translation;
    joint.restRotation = desc.offset.rotation;
    joint.restOrder = desc.offset.order;
    joint.axis = desc.axis;
    joint.order = desc.order;
    joint.firstParam = desc.firstParam;
    if (desc.parent == kNoParent) {
      rig.root = i;
    } else {
      rig.joints[desc.parent].children.push_back(i);
    }
  }
  return rig;
}

glm::mat4 naiveLocal(const NaiveJoint& joint, const float* params) {
  const float* q = params + joint.firstParam;
  glm::mat4 m = glm::translate(glm::mat4(1.0f), joint.restTranslation) *
                restRotation(joint.restOrder, joint.restRotation);
  switch (joint.type) {
    case JointType::Fixed:
      break;
    case JointType::Revolute:
      m = m * glm::rotate(glm::mat4(1.0f), q[0], joint.axis);
      break;
    case JointType::Prismatic:
      m = m * glm::translate(glm::mat4(1.0f), joint.axis * q[0]);
      break;
    case JointType::Spherical:
      m = rotateEuler(m, joint.order, q);
      break;
    case JointType::Free:
      m = glm::translate(m, glm::vec3(q[0], q[1], q[2]));
      m = rotateEuler(m, joint.order, q + 3);
      break;
  }
  return m;
}

void naiveForwardKinematics(const NaiveRig& rig, std::span<const float> params,
                            std::vector<glm::mat4>& world) {
  visit(rig, rig.root, glm::mat4(1.0f), params.data(), world.data());
}

void naiveForwardKinematicsBatch(const NaiveRig& rig, std::span<const float> params,
                                 std::vector<glm::mat4>& world) {
  const std::size_t paramCount = static_cast<std::size_t>(rig.paramCount);
  const std::size_t jointCount = rig.joints.size();
  const std::size_t poses = world.size() / jointCount;
  for (std::size_t k = 0; k < poses; ++k) {
    visit(rig, rig.root, glm::mat4(1.0f), params.data() + k * paramCount,
          world.data() + k * jointCount);
  }
}

}  // namespace posekit::bench
