#include "posekit/fk/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/vec4.hpp>

#include "posekit/math/transform.hpp"

namespace posekit {
namespace {

// sin and cos of every value in `x`, written to `sines` and `cosines`.
//
// FK spends most of its time on trigonometry, so this runs first over the whole parameter vector
// as one branch-free loop the compiler vectorizes: Cody-Waite reduction by pi/2, then the
// minimax polynomials of Cephes' sinf/cosf on [-pi/4, pi/4] (about 1 ulp). Values too large for
// the reduction (|x| > 8192 radians, never a real joint angle) are redone with std::sin/std::cos.
// Translation parameters get a sine too; computing it is cheaper than skipping it.
void sinCosAll(const float* x, int count, float* sines, float* cosines) {
  constexpr float kTwoOverPi = 0.636619772367581343f;
  constexpr float kPiOver2Hi = 1.5703125f;  // pi/2 split so q * part is exact in float
  constexpr float kPiOver2Mid = 4.837512969970703125e-4f;
  constexpr float kPiOver2Lo = 7.54978995489188216e-8f;
  constexpr float kReducible = 8192.0f;

  float largest = 0.0f;
  for (int i = 0; i < count; ++i) {
    const float v = x[i];
    largest = std::max(largest, std::abs(v));
    const float q = std::nearbyint(v * kTwoOverPi);
    const int quadrant = static_cast<int>(q);
    const float r = ((v - q * kPiOver2Hi) - q * kPiOver2Mid) - q * kPiOver2Lo;
    const float r2 = r * r;
    const float s = r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
    const float c = 1.0f - 0.5f * r2 +
                    r2 * r2 * (4.166664568298827e-2f + r2 * (-1.388731625493765e-3f + r2 * 2.443315711809948e-5f));
    // Quadrant n: sin(v) = (s, c, -s, -c)[n], cos(v) = (c, -s, -c, s)[n].
    const bool swap = (quadrant & 1) != 0;
    const float sinSign = (quadrant & 2) != 0 ? -1.0f : 1.0f;
    const float cosSign = ((quadrant + 1) & 2) != 0 ? -1.0f : 1.0f;
    sines[i] = sinSign * (swap ? c : s);
    cosines[i] = cosSign * (swap ? s : c);
  }
  if (!(largest <= kReducible)) {
    for (int i = 0; i < count; ++i) {
      if (!(std::abs(x[i]) <= kReducible)) {
        sines[i] = std::sin(x[i]);
        cosines[i] = std::cos(x[i]);
      }
    }
  }
}

// Post-multiplies the rotation columns of `m` by the elementary rotation about `axis` with the
// given sine and cosine: m = m * R_axis. Only the two columns that turn change.
inline void turnColumns(glm::mat4& m, int axis, float s, float c) {
  const int a = (axis + 1) % 3;  // R_axis maps e_a to c e_a + s e_b, e_b to c e_b - s e_a
  const int b = (axis + 2) % 3;
  const glm::vec4 colA = m[a];
  const glm::vec4 colB = m[b];
  m[a] = c * colA + s * colB;
  m[b] = c * colB - s * colA;
}

// m = m * R(order) for Euler angles whose sines and cosines start at `s` and `c`, (x, y, z).
inline void turnEuler(glm::mat4& m, EulerOrder order, const float* s, const float* c) {
  const int last = eulerAxis(order, 2), middle = eulerAxis(order, 1), first = eulerAxis(order, 0);
  turnColumns(m, last, s[last], c[last]);
  turnColumns(m, middle, s[middle], c[middle]);
  turnColumns(m, first, s[first], c[first]);
}

// parentFromJoint = T0 * M(q), from the joint's parameters and their sines and cosines.
inline glm::mat4 localMatrix(const JointDesc& joint, const float* q, const float* s, const float* c) {
  glm::mat4 m = toMat4(joint.parentFromRest);
  switch (joint.type) {
    case JointType::Fixed:
      break;
    case JointType::Revolute: {
      // Rodrigues' formula from the precomputed sine and cosine, then m = T0 * R.
      const glm::vec3 a = joint.axis;
      const float k = 1.0f - c[0];
      const glm::vec3 col0(c[0] + k * a.x * a.x, k * a.x * a.y + s[0] * a.z, k * a.x * a.z - s[0] * a.y);
      const glm::vec3 col1(k * a.x * a.y - s[0] * a.z, c[0] + k * a.y * a.y, k * a.y * a.z + s[0] * a.x);
      const glm::vec3 col2(k * a.x * a.z + s[0] * a.y, k * a.y * a.z - s[0] * a.x, c[0] + k * a.z * a.z);
      const glm::vec4 r0 = m[0], r1 = m[1], r2 = m[2];
      m[0] = r0 * col0.x + r1 * col0.y + r2 * col0.z;
      m[1] = r0 * col1.x + r1 * col1.y + r2 * col1.z;
      m[2] = r0 * col2.x + r1 * col2.y + r2 * col2.z;
      break;
    }
    case JointType::Prismatic:
      m[3] += (m[0] * joint.axis.x + m[1] * joint.axis.y + m[2] * joint.axis.z) * q[0];
      break;
    case JointType::Spherical:
      turnEuler(m, joint.order, s, c);
      break;
    case JointType::Free:
      m[3] += m[0] * q[0] + m[1] * q[1] + m[2] * q[2];
      turnEuler(m, joint.order, s + 3, c + 3);
      break;
  }
  return m;
}

// a * b for affine matrices whose last row is (0, 0, 0, 1).
inline glm::mat4 affineProduct(const glm::mat4& a, const glm::mat4& b) {
  glm::mat4 r;
  r[0] = a[0] * b[0].x + a[1] * b[0].y + a[2] * b[0].z;
  r[1] = a[0] * b[1].x + a[1] * b[1].y + a[2] * b[1].z;
  r[2] = a[0] * b[2].x + a[1] * b[2].y + a[2] * b[2].z;
  r[3] = a[0] * b[3].x + a[1] * b[3].y + a[2] * b[3].z + a[3];
  return r;
}

// The forward pass. Parents come before children, so world[parent] is ready when a child needs it.
void runForwardPass(const Skeleton& skeleton, const float* params, const float* sines,
                    const float* cosines, glm::mat4* local, glm::mat4* world) {
  const std::span<const JointDesc> joints = skeleton.joints();
  const int count = static_cast<int>(joints.size());
  for (int i = 0; i < count; ++i) {
    const JointDesc& joint = joints[i];
    const int p = joint.firstParam;
    local[i] = localMatrix(joint, params + p, sines + p, cosines + p);
    world[i] = joint.parent == kNoParent ? local[i] : affineProduct(world[joint.parent], local[i]);
  }
}

void checkScratch(const char* function, const Skeleton& skeleton, const FkBuffers& buffers) {
  const auto joints = static_cast<std::size_t>(skeleton.jointCount());
  const auto params = static_cast<std::size_t>(skeleton.paramCount());
  if (buffers.local.size() != joints || buffers.world.size() != joints ||
      buffers.sines.size() != params || buffers.cosines.size() != params) {
    throw std::invalid_argument(std::string(function) + ": buffers sized for " +
                                std::to_string(buffers.world.size()) + " joints and " +
                                std::to_string(buffers.sines.size()) + " parameters, skeleton has " +
                                std::to_string(joints) + " and " + std::to_string(params));
  }
}

}  // namespace

FkBuffers::FkBuffers(const Skeleton& skeleton)
    : local(skeleton.jointCount(), glm::mat4(1.0f)),
      world(skeleton.jointCount(), glm::mat4(1.0f)),
      sines(skeleton.paramCount(), 0.0f),
      cosines(skeleton.paramCount(), 1.0f) {}

void computeForwardKinematics(const Skeleton& skeleton, std::span<const float> params,
                              FkBuffers& buffers) {
  checkScratch("computeForwardKinematics", skeleton, buffers);
  if (static_cast<int>(params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument("computeForwardKinematics: params has " +
                                std::to_string(params.size()) + " values, skeleton has " +
                                std::to_string(skeleton.paramCount()) + " parameters");
  }
  sinCosAll(params.data(), skeleton.paramCount(), buffers.sines.data(), buffers.cosines.data());
  runForwardPass(skeleton, params.data(), buffers.sines.data(), buffers.cosines.data(),
                 buffers.local.data(), buffers.world.data());
}

void computeWorldTransformsBatch(const Skeleton& skeleton, std::span<const float> params,
                                 std::span<glm::mat4> world, FkBuffers& scratch) {
  checkScratch("computeWorldTransformsBatch", skeleton, scratch);
  const std::size_t paramCount = static_cast<std::size_t>(skeleton.paramCount());
  const std::size_t jointCount = static_cast<std::size_t>(skeleton.jointCount());
  const std::size_t poses = paramCount == 0 ? world.size() / jointCount : params.size() / paramCount;
  if (params.size() != poses * paramCount || world.size() != poses * jointCount) {
    throw std::invalid_argument("computeWorldTransformsBatch: params has " +
                                std::to_string(params.size()) + " values and world " +
                                std::to_string(world.size()) + " entries; with " +
                                std::to_string(paramCount) + " parameters and " +
                                std::to_string(jointCount) + " joints per pose they must describe the same number of poses");
  }
  for (std::size_t k = 0; k < poses; ++k) {
    const float* q = params.data() + k * paramCount;
    sinCosAll(q, static_cast<int>(paramCount), scratch.sines.data(), scratch.cosines.data());
    runForwardPass(skeleton, q, scratch.sines.data(), scratch.cosines.data(), scratch.local.data(),
                   world.data() + k * jointCount);
  }
}

}  // namespace posekit
