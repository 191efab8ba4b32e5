#pragma once
// The naive FK baseline fk_bench compares posekit against: what a first attempt with glm looks
// like. Every call rebuilds every joint's glm::mat4 from glm helpers (glm::translate for the rest
// offset, glm::eulerAngle*** for the rest rotation, glm::rotate / glm::translate for the joint's
// motion), then walks the tree recursively over per-joint std::vector<int> child lists from the
// root, world = parentWorld * local with full 4x4 products. It computes the same matrices as
// posekit::computeForwardKinematics (fk_bench checks this at setup before timing anything).

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "posekit/joint/joint_type.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::bench {

struct NaiveJoint {
  JointType type = JointType::Fixed;
  glm::vec3 restTranslation{0.0f};
  glm::vec3 restRotation{0.0f};  // Euler angles (x, y, z), radians, in restOrder
  EulerOrder restOrder = EulerOrder::XYZ;
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // revolute and prismatic
  EulerOrder order = EulerOrder::XYZ;  // spherical and free
  int firstParam = 0;
  std::vector<int> children;
};

struct NaiveRig {
  std::vector<NaiveJoint> joints;
  int root = 0;
  int paramCount = 0;
};

// Copies what the baseline needs out of a skeleton (once, outside any timing).
NaiveRig makeNaiveRig(const Skeleton& skeleton);

// parentFromJoint for one joint, rebuilt from glm helpers.
glm::mat4 naiveLocal(const NaiveJoint& joint, const float* params);

// world[i] = worldFromJoint i for one pose; `world` must hold rig.joints.size() matrices.
void naiveForwardKinematics(const NaiveRig& rig, std::span<const float> params,
                            std::vector<glm::mat4>& world);

// Many poses, pose after pose, into `world` (poses * joints matrices).
void naiveForwardKinematicsBatch(const NaiveRig& rig, std::span<const float> params,
                                 std::vector<glm::mat4>& world);

}  // namespace posekit::bench
