#pragma once
// Forward kinematics: one pass over the skeleton's flat arrays, parent before child,
// world(i) = world(parent(i)) * T0(i) * M(q_i). Results go into storage the caller owns.

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// Sized for one skeleton; make one when a skeleton loads and reuse it for every pose.
struct FkBuffers {
  explicit FkBuffers(const Skeleton& skeleton);

  std::vector<glm::mat4> local;  // parentFromJoint, per joint
  std::vector<glm::mat4> world;  // worldFromJoint, per joint
  std::vector<float> sines;      // scratch: sin and cos of every parameter
  std::vector<float> cosines;
  std::vector<float> lanes;      // scratch for computeWorldTransformsBatch: world matrices of the
                                 // poses in flight and their parameters, one pose per SIMD lane
};

// Fills buffers.local and buffers.world for `params` (size skeleton.paramCount()). Never allocates.
// Throws std::invalid_argument when a size does not match the skeleton.
void computeForwardKinematics(const Skeleton& skeleton, std::span<const float> params,
                              FkBuffers& buffers);
inline void computeForwardKinematics(const Skeleton& skeleton, const Pose& pose,
                                     FkBuffers& buffers) {
  computeForwardKinematics(skeleton, pose.params, buffers);
}

// Many poses of one skeleton: `params` holds poseCount * paramCount values pose after pose,
// `world` receives poseCount * jointCount transforms pose after pose. `scratch` must be sized for
// the skeleton; its contents are overwritten (scratch.local and scratch.world are left as they
// were). Never allocates. The same results as computeForwardKinematics pose by pose, computed
// with one pose per SIMD lane (16 at a time on AVX-512, 8 on AVX2, 4 on SSE4). An output of
// more than 1 MiB (past the L2 cache) is written with non-temporal stores, when `world` is
// aligned for them: 64 bytes on AVX-512, 32 on AVX2 (a std::vector's 16 is enough on SSE4).
void computeWorldTransformsBatch(const Skeleton& skeleton, std::span<const float> params,
                                 std::span<glm::mat4> world, FkBuffers& scratch);

}  // namespace posekit
