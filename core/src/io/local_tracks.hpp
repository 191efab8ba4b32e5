#pragma once
// The local transforms of chosen joints, L = T0 * M(q), as an animation export writes them: the
// rotation as a unit quaternion and the translation, straight from a pose's parameters. No
// matrices and no world transforms: what the glTF export's tracks read of FK, and nothing more.
// - rotations: the rest rotation's quaternion (once, at construction) times the motion's, built
//   from half-angle sines and cosines (all of a pose's in one batch, batch_trig.hpp) and sparse
//   quaternion products: an axis quaternion for a revolute joint, the three axis quaternions of
//   the Euler order (R = Rz * Ry * Rx for "XYZ") for spherical and free ones. They agree with
//   glm::quat_cast of computeForwardKinematics's local matrix to float rounding (a few 1e-7), up
//   to the sign (q and -q are one rotation; the caller picks the hemisphere);
// - translations: FK's own operations in its order (this file is compiled without fused
//   multiply-adds, as forward_kinematics.cpp is), so they are FK's local translations bit for bit.

#include <cstddef>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "posekit/math/euler.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io::detail {

// R_K * R_J * R_I (eulerToQuat's rotation) as a quaternion from the three half angles' sines and
// cosines (indexed by axis: x, y, z), (I, J, K) the order's axes first-acting first: the product
// of the axis quaternions q_a = (cos, sin e_a), with e_J x e_I = -e_K for a cyclic order and +e_K
// otherwise. The axes are template arguments so the components stay in registers, and inline: a
// returned quaternion crossed the stack in two halves and stalled the loads after the call.
template <int I, int J, int K>
[[gnu::always_inline]] inline glm::quat halfAngleEulerQuat(const float* s, const float* c) {
  constexpr bool kEven = (J == (I + 1) % 3);
  // p = q_J * q_I
  float p[3];
  const float pw = c[J] * c[I];
  p[I] = c[J] * s[I];
  p[J] = s[J] * c[I];
  p[K] = kEven ? -(s[J] * s[I]) : s[J] * s[I];
  // q = q_K * p: w = c p_w - s p_K, v = c p + s p_w e_K + s (e_K x p)
  float q[3];
  const float qw = c[K] * pw - s[K] * p[K];
  q[K] = c[K] * p[K] + s[K] * pw;
  if constexpr (kEven) {
    q[I] = c[K] * p[I] - s[K] * p[J];
    q[J] = c[K] * p[J] + s[K] * p[I];
  } else {
    q[I] = c[K] * p[I] + s[K] * p[J];
    q[J] = c[K] * p[J] - s[K] * p[I];
  }
  return glm::quat(qw, q[0], q[1], q[2]);
}

[[gnu::always_inline]] inline glm::quat halfAngleEulerQuat(EulerOrder order, const float* s, const float* c) {
  switch (order) {
    case EulerOrder::XYZ: return halfAngleEulerQuat<0, 1, 2>(s, c);
    case EulerOrder::XZY: return halfAngleEulerQuat<0, 2, 1>(s, c);
    case EulerOrder::YXZ: return halfAngleEulerQuat<1, 0, 2>(s, c);
    case EulerOrder::YZX: return halfAngleEulerQuat<1, 2, 0>(s, c);
    case EulerOrder::ZXY: return halfAngleEulerQuat<2, 0, 1>(s, c);
    case EulerOrder::ZYX: return halfAngleEulerQuat<2, 1, 0>(s, c);
  }
  return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);  // unreachable: every order is handled above
}

// `count` rounded up to whole vectors of the widest target (16 floats), so trig::sinBatch over a
// buffer of that size has no partial vector to copy in and out.
constexpr std::size_t paddedForBatch(std::size_t count) { return (count + 15) & ~std::size_t{15}; }

class LocalTracks {
 public:
  // For `joints` (any joints of `skeleton`, in any order; the results keep that order).
  LocalTracks(const Skeleton& skeleton, std::span<const JointIndex> joints);

  // The local rotations and translations of the joints for `params` (a whole pose,
  // skeleton.paramCount() values, radians and metres). Never allocates.
  void compute(std::span<const float> params);

  // joints[i]'s parentFromJoint after the last compute(): rotation (unit, either sign) and
  // translation. Before any compute(), the rest transform's.
  std::span<const glm::quat> rotations() const { return rotations_; }
  std::span<const glm::vec3> translations() const { return translations_; }

 private:
  struct Entry {
    JointType type;
    bool restRotated;   // the rest rotation is not the identity: q = rest * motion
    EulerOrder order;   // spherical and free
    int firstParam;     // in the pose
    int firstAngle;     // in halfAngles_: the joint's angles' half angles, in parameter order
    glm::quat rest;     // T0's rotation
    glm::vec3 axis;     // revolute: the unit axis
    float restColumns[4][3];  // T0's columns as FK reads them (FkJoint::rest), for the translation
    float slide[3];     // prismatic: FK's axis
  };
  std::vector<Entry> entries_;
  // Consecutive parameters with consecutive places in halfAngles_.
  struct AngleRun {
    int firstParam;
    int firstAngle;
    int count;
  };
  std::vector<int> angleParams_;   // the pose parameters whose half angles the rotations need
  std::vector<AngleRun> angleRuns_;  // the same, as runs
  std::vector<float> halfAngles_;  // per compute: h, then h + pi/2, then their sines (sin h, cos h); padded
  std::vector<glm::quat> rotations_;
  std::vector<glm::vec3> translations_;
};

}  // namespace posekit::io::detail
