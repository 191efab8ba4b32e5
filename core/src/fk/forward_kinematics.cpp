#include "posekit/fk/forward_kinematics.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace posekit {
namespace {

// sin and cos of every value in `x`, written to `sines` and `cosines`.
//
// FK spends much of its time on trigonometry, so this runs first, over the whole parameter
// vector, as one loop the compiler vectorizes: Cody-Waite reduction by pi/2, then the minimax
// polynomials of Cephes' sinf/cosf on [-pi/4, pi/4] (about 1 ulp). Every data-dependent choice
// is integer bit arithmetic, because under GCC's default -ftrapping-math a float compare or
// select blocks if-conversion and with it vectorization. Values too large for the reduction
// (|x| > 8192 radians, never a real joint angle) and NaNs are redone with std::sin/std::cos.
// Translation parameters get a sine too; computing it is cheaper than skipping it.
void sinCosAll(const float* x, int count, float* sines, float* cosines) {
  constexpr float kTwoOverPi = 0.636619772367581343f;
  constexpr float kPiOver2Hi = 1.5703125f;  // pi/2 in three parts, so q * part is exact in float
  constexpr float kPiOver2Mid = 4.837512969970703125e-4f;
  constexpr float kPiOver2Lo = 7.54978995489188216e-8f;
  constexpr float kRound = 12582912.0f;     // 1.5 * 2^23: y + kRound holds round(y) in its low bits
  constexpr std::uint32_t kReducibleBits = std::bit_cast<std::uint32_t>(8192.0f);

  std::uint32_t outOfRange = 0;
  for (int i = 0; i < count; ++i) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x[i]);
    const std::uint32_t inRange = 0u - static_cast<std::uint32_t>((bits & 0x7fffffffu) <= kReducibleBits);
    outOfRange |= ~inRange;
    const float v = std::bit_cast<float>(bits & inRange);  // 0 when out of range; redone below
    const float shifted = v * kTwoOverPi + kRound;
    const std::uint32_t quadrant = std::bit_cast<std::uint32_t>(shifted);  // low bits: round(2v/pi) mod 4
    const float q = shifted - kRound;
    const float r = ((v - q * kPiOver2Hi) - q * kPiOver2Mid) - q * kPiOver2Lo;
    const float r2 = r * r;
    const float s = r + r * r2 * (-1.6666654611e-1f + r2 * (8.3321608736e-3f + r2 * -1.9515295891e-4f));
    const float c = 1.0f - 0.5f * r2 +
                    r2 * r2 * (4.166664568298827e-2f + r2 * (-1.388731625493765e-3f + r2 * 2.443315711809948e-5f));
    // Quadrant n: sin(v) = (s, c, -s, -c)[n], cos(v) = (c, -s, -c, s)[n].
    const std::uint32_t sb = std::bit_cast<std::uint32_t>(s), cb = std::bit_cast<std::uint32_t>(c);
    const std::uint32_t swap = 0u - (quadrant & 1u);
    const std::uint32_t sinBits = (cb & swap) | (sb & ~swap);
    const std::uint32_t cosBits = (sb & swap) | (cb & ~swap);
    sines[i] = std::bit_cast<float>(sinBits ^ ((quadrant & 2u) << 30));
    cosines[i] = std::bit_cast<float>(cosBits ^ (((quadrant + 1u) & 2u) << 30));
  }
  if (outOfRange != 0) {
    for (int i = 0; i < count; ++i) {
      if (!(std::abs(x[i]) <= 8192.0f)) {
        sines[i] = std::sin(x[i]);
        cosines[i] = std::cos(x[i]);
      }
    }
  }
}

// The pass works on 4-wide float vectors (GCC and Clang vector extensions: SSE on x86-64, NEON
// on ARM), one per matrix column, so every column operation is a single instruction.
using Vec4 = float __attribute__((vector_size(16)));
struct Mat4 {
  Vec4 col[4];
};

inline Vec4 load(const float* f) {
  Vec4 v;
  std::memcpy(&v, f, sizeof v);
  return v;
}

// m = m * R_axis(angle): only the two columns that turn change. The axis is a template
// parameter so the columns stay in registers.
template <int Axis>
inline void turn(Mat4& m, float s, float c) {
  constexpr int a = (Axis + 1) % 3, b = (Axis + 2) % 3;  // R_axis: e_a -> c e_a + s e_b, e_b -> c e_b - s e_a
  const Vec4 colA = m.col[a], colB = m.col[b];
  m.col[a] = c * colA + s * colB;
  m.col[b] = c * colB - s * colA;
}

// m = m * R(order) = m * R_last * R_middle * R_first, for angles stored (x, y, z).
template <int First, int Middle, int Last>
inline void turnEuler(Mat4& m, const float* s, const float* c) {
  turn<Last>(m, s[Last], c[Last]);
  turn<Middle>(m, s[Middle], c[Middle]);
  turn<First>(m, s[First], c[First]);
}

inline void turnEuler(Mat4& m, EulerOrder order, const float* s, const float* c) {
  switch (order) {
    case EulerOrder::XYZ: turnEuler<0, 1, 2>(m, s, c); break;
    case EulerOrder::XZY: turnEuler<0, 2, 1>(m, s, c); break;
    case EulerOrder::YXZ: turnEuler<1, 0, 2>(m, s, c); break;
    case EulerOrder::YZX: turnEuler<1, 2, 0>(m, s, c); break;
    case EulerOrder::ZXY: turnEuler<2, 0, 1>(m, s, c); break;
    case EulerOrder::ZYX: turnEuler<2, 1, 0>(m, s, c); break;
  }
}

// parentFromJoint = T0 * M(q), from the joint's parameters and their sines and cosines.
inline Mat4 localMatrix(const FkJoint& joint, const float* q, const float* s, const float* c) {
  Mat4 m{{load(joint.rest), load(joint.rest + 4), load(joint.rest + 8), load(joint.rest + 12)}};
  const float ax = joint.axis[0], ay = joint.axis[1], az = joint.axis[2];
  switch (joint.motion) {
    case FkMotion::Fixed:
      break;
    // About +-x, +-y, +-z: R(-axis, t) = R(axis, -t), so the axis' sign goes onto the sine.
    case FkMotion::RevoluteX:
      turn<0>(m, ax * s[0], c[0]);
      break;
    case FkMotion::RevoluteY:
      turn<1>(m, ay * s[0], c[0]);
      break;
    case FkMotion::RevoluteZ:
      turn<2>(m, az * s[0], c[0]);
      break;
    case FkMotion::Revolute: {
      // m = T0 * R with R from Rodrigues' formula: c I + s [axis]x + (1 - c) axis axis^T.
      const float k = 1.0f - c[0];
      const Vec4 r0 = m.col[0], r1 = m.col[1], r2 = m.col[2];
      m.col[0] = r0 * (c[0] + k * ax * ax) + r1 * (k * ax * ay + s[0] * az) + r2 * (k * ax * az - s[0] * ay);
      m.col[1] = r0 * (k * ax * ay - s[0] * az) + r1 * (c[0] + k * ay * ay) + r2 * (k * ay * az + s[0] * ax);
      m.col[2] = r0 * (k * ax * az + s[0] * ay) + r1 * (k * ay * az - s[0] * ax) + r2 * (c[0] + k * az * az);
      break;
    }
    case FkMotion::Prismatic:
      m.col[3] += (m.col[0] * ax + m.col[1] * ay + m.col[2] * az) * q[0];
      break;
    case FkMotion::Spherical:
      turnEuler(m, joint.order, s, c);
      break;
    case FkMotion::Free:
      m.col[3] += m.col[0] * q[0] + m.col[1] * q[1] + m.col[2] * q[2];
      turnEuler(m, joint.order, s + 3, c + 3);
      break;
  }
  return m;
}

// The forward pass. Parents come before children, so world[parent] is ready when a child needs it.
void runForwardPass(std::span<const FkJoint> joints, const float* params, const float* sines,
                    const float* cosines, glm::mat4* local, glm::mat4* world) {
  const int count = static_cast<int>(joints.size());
  for (int i = 0; i < count; ++i) {
    const FkJoint& joint = joints[i];
    const int p = joint.firstParam;
    const Mat4 m = localMatrix(joint, params + p, sines + p, cosines + p);
    std::memcpy(static_cast<void*>(&local[i]), &m, sizeof m);
    if (joint.parent == kNoParent) {
      std::memcpy(static_cast<void*>(&world[i]), &m, sizeof m);
      continue;
    }
    // world = world(parent) * local, for affine matrices (last row 0 0 0 1).
    const float* pw = &world[joint.parent][0][0];
    const Vec4 p0 = load(pw), p1 = load(pw + 4), p2 = load(pw + 8), p3 = load(pw + 12);
    Mat4 w;
    for (int k = 0; k < 4; ++k) w.col[k] = p0 * m.col[k][0] + p1 * m.col[k][1] + p2 * m.col[k][2];
    w.col[3] += p3;
    std::memcpy(static_cast<void*>(&world[i]), &w, sizeof w);
  }
}

void checkScratch(const char* function, const Skeleton& skeleton, const FkBuffers& buffers) {
  const auto joints = static_cast<std::size_t>(skeleton.jointCount());
  const auto params = static_cast<std::size_t>(skeleton.paramCount());
  if (buffers.local.size() != joints || buffers.world.size() != joints ||
      buffers.sines.size() != params || buffers.cosines.size() != params) {
    throw std::invalid_argument(std::string(function) + ": buffers hold " + std::to_string(buffers.local.size()) +
                                " local and " + std::to_string(buffers.world.size()) + " world transforms and " +
                                std::to_string(buffers.sines.size()) + " sines and " +
                                std::to_string(buffers.cosines.size()) + " cosines; the skeleton has " +
                                std::to_string(joints) + " joints and " + std::to_string(params) + " parameters");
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
  runForwardPass(skeleton.fkJoints(), params.data(), buffers.sines.data(), buffers.cosines.data(),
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
    runForwardPass(skeleton.fkJoints(), q, scratch.sines.data(), scratch.cosines.data(),
                   scratch.local.data(), world.data() + k * jointCount);
  }
}

}  // namespace posekit
