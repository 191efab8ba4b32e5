#include "kdl_fk.hpp"

#include <stdexcept>

#include <kdl/frames.hpp>
#include <kdl/segment.hpp>

#include "posekit/math/euler.hpp"

namespace posekit::bench {
namespace {

KDL::Vector toKdl(const glm::vec3& v) { return {v.x, v.y, v.z}; }

KDL::Rotation toKdl(const glm::mat3& r) {
  return {r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]};
}

const glm::vec3 kAxes[3] = {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};

}  // namespace

std::unique_ptr<KdlRig> makeKdlRig(const Skeleton& skeleton) {
  auto rig = std::make_unique<KdlRig>();
  rig->paramCount = skeleton.paramCount();
  rig->lastSegment.resize(skeleton.jointCount());
  rig->kdlJoint.assign(skeleton.paramCount(), -1);
  int kdlJoints = 0;
  for (int i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    const Transform& rest = joint.parentFromRest;
    const KDL::Rotation restRotation = toKdl(rest.rotation);
    const KDL::Vector restOrigin = toKdl(rest.translation);
    std::string hook = joint.parent == kNoParent ? rig->tree.getRootSegment()->first : rig->lastSegment[joint.parent];
    // One DOF: the first one as kdl_parser makes a URDF joint: the KDL joint about (along) T0's
    // turned axis through T0's origin, and T0 as the segment's tip; the ones after it follow in
    // the frame before them.
    bool first = true;
    auto add = [&](KDL::Joint::JointType type, const glm::vec3& axis, int param) {
      const std::string name = joint.name + "#" + std::to_string(param);
      const KDL::Segment segment =
          first ? KDL::Segment(name, KDL::Joint(name, restOrigin, restRotation * toKdl(axis), type), KDL::Frame(restRotation, restOrigin))
                : KDL::Segment(name, KDL::Joint(name, KDL::Vector::Zero(), toKdl(axis), type), KDL::Frame::Identity());
      if (!rig->tree.addSegment(segment, hook)) throw std::runtime_error("kdl: cannot add segment " + name);
      rig->kdlJoint[joint.firstParam + param] = kdlJoints++;
      hook = name;
      first = false;
    };
    auto addEuler = [&](int firstParam) {
      for (int step = 2; step >= 0; --step) {  // the last-acting axis is nearest the parent
        const int axis = eulerAxis(joint.order, step);
        add(KDL::Joint::RotAxis, kAxes[axis], firstParam + axis);
      }
    };
    switch (joint.type) {
      case JointType::Fixed: {
        const KDL::Segment segment(joint.name, KDL::Joint(joint.name, KDL::Joint::None), KDL::Frame(restRotation, restOrigin));
        if (!rig->tree.addSegment(segment, hook)) throw std::runtime_error("kdl: cannot add segment " + joint.name);
        hook = joint.name;
        break;
      }
      case JointType::Revolute:
        add(KDL::Joint::RotAxis, joint.axis, 0);
        break;
      case JointType::Prismatic:
        add(KDL::Joint::TransAxis, joint.axis, 0);
        break;
      case JointType::Spherical:
        addEuler(0);
        break;
      case JointType::Free:
        for (int axis = 0; axis < 3; ++axis) add(KDL::Joint::TransAxis, kAxes[axis], axis);
        addEuler(3);
        break;
    }
    rig->lastSegment[i] = hook;
  }
  rig->solver = std::make_unique<KDL::TreeFkSolverPos_recursive>(rig->tree);
  rig->q = KDL::JntArray(rig->tree.getNrOfJoints());
  return rig;
}

void kdlForwardKinematics(KdlRig& rig, std::span<const float> params, std::span<glm::mat4> world) {
  for (int p = 0; p < rig.paramCount; ++p) rig.q(rig.kdlJoint[p]) = params[p];
  KDL::Frame frame;
  for (std::size_t i = 0; i < rig.lastSegment.size(); ++i) {
    rig.solver->JntToCart(rig.q, frame, rig.lastSegment[i]);
    glm::mat4& m = world[i];
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) m[c][r] = static_cast<float>(frame.M(r, c));
      m[c][3] = 0.0f;
    }
    for (int r = 0; r < 3; ++r) m[3][r] = static_cast<float>(frame.p(r));
    m[3][3] = 1.0f;
  }
}

void kdlForwardKinematicsBatch(KdlRig& rig, std::span<const float> params, std::span<glm::mat4> world) {
  const std::size_t paramCount = static_cast<std::size_t>(rig.paramCount);
  const std::size_t jointCount = rig.lastSegment.size();
  const std::size_t poses = world.size() / jointCount;
  for (std::size_t k = 0; k < poses; ++k) {
    kdlForwardKinematics(rig, params.subspan(k * paramCount, paramCount), world.subspan(k * jointCount, jointCount));
  }
}

}  // namespace posekit::bench
