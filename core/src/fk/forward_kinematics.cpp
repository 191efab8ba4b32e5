// Forward kinematics, compiled once per instruction set by Google Highway (foreach_target.h
// includes this file again for every target) and dispatched at run time to the widest one the
// CPU has. Everything from here to the HWY_ONCE section is per target; the public functions are
// at the end, once.
//
// Every target computes the same operations in the same order, without fused multiply-adds
// (this file is compiled with -ffp-contract=off), so all targets give the same results; the
// tests check them against the portable EMU128 target to 1e-6.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fk/forward_kinematics.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/cache_control.h>
#include <hwy/highway.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "posekit/skeleton/skeleton.hpp"

#ifndef POSEKIT_FK_KERNELS_SHARED
#define POSEKIT_FK_KERNELS_SHARED
namespace posekit::fk_kernels {
// The batch call's structure-of-arrays scratch is sized for this many lanes (AVX-512: 16 floats).
inline constexpr std::size_t kMaxBatchLanes = 16;
// A batch whose output is larger than this is written with non-temporal stores when aligned.
inline constexpr std::size_t kStreamOutputBytes = std::size_t{1} << 20;
}  // namespace posekit::fk_kernels
#endif

HWY_BEFORE_NAMESPACE();
namespace posekit::fk_kernels {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// ---------------------------------------------------------------------------------------------
// sin and cos, lane by lane.
//
// Cody-Waite reduction by pi/2 (three parts, so q * part is exact in float), then the minimax
// polynomials of Cephes' sinf/cosf on [-pi/4, pi/4] (about 1 ulp), then the quadrant's swap and
// signs. Lanes with |x| > 8192 (never a real joint angle) or NaN are computed from 0 and flagged
// in `outOfRange`; the caller redoes them with std::sin and std::cos. kChecked = false: the
// caller has checked that every lane is in range, and `outOfRange` is left alone.
template <bool kChecked = true, class D, class V>
HWY_INLINE void SinCos(D d, V x, V& sines, V& cosines, V& outOfRange) {
  const hn::RebindToUnsigned<D> du;
  V v = x;
  if constexpr (kChecked) {
    const V inRange = hn::VecFromMask(d, hn::Abs(x) <= hn::Set(d, 8192.0f));
    outOfRange = hn::Or(outOfRange, hn::AndNot(inRange, hn::Set(d, 1.0f)));
    v = hn::And(x, inRange);
  }
  const V round = hn::Set(d, 12582912.0f);  // 1.5 * 2^23: y + round holds round(y) in its low bits
  const V shifted = v * hn::Set(d, 0.636619772367581343f) + round;
  const auto quadrant = hn::BitCast(du, shifted);  // low bits: round(2v/pi) mod 4
  const V q = shifted - round;
  const V r = ((v - q * hn::Set(d, 1.5703125f)) - q * hn::Set(d, 4.837512969970703125e-4f)) -
              q * hn::Set(d, 7.54978995489188216e-8f);
  const V r2 = r * r;
  const V s = r + r * r2 * (hn::Set(d, -1.6666654611e-1f) +
                            r2 * (hn::Set(d, 8.3321608736e-3f) + r2 * hn::Set(d, -1.9515295891e-4f)));
  const V c = hn::Set(d, 1.0f) - hn::Set(d, 0.5f) * r2 +
              r2 * r2 *
                  (hn::Set(d, 4.166664568298827e-2f) +
                   r2 * (hn::Set(d, -1.388731625493765e-3f) + r2 * hn::Set(d, 2.443315711809948e-5f)));
  // Quadrant n: sin(v) = (s, c, -s, -c)[n], cos(v) = (c, -s, -c, s)[n].
  const auto swap = hn::RebindMask(d, hn::TestBit(quadrant, hn::Set(du, 1u)));
  const auto two = hn::Set(du, 2u);
  const auto sinSign = hn::ShiftLeft<30>(hn::And(quadrant, two));
  const auto cosSign = hn::ShiftLeft<30>(hn::And(quadrant + hn::Set(du, 1u), two));
  sines = hn::Xor(hn::IfThenElse(swap, c, s), hn::BitCast(d, sinSign));
  cosines = hn::Xor(hn::IfThenElse(swap, s, c), hn::BitCast(d, cosSign));
}

// sin and cos of every value in `x`, full vectors at a time; the tail goes through a padded copy.
void SinCosAll(const float* HWY_RESTRICT x, int count, float* HWY_RESTRICT sines,
               float* HWY_RESTRICT cosines) {
  const hn::ScalableTag<float> d;
  using V = hn::Vec<decltype(d)>;
  const int lanes = static_cast<int>(hn::Lanes(d));
  V outOfRange = hn::Zero(d);
  int i = 0;
  for (; i + lanes <= count; i += lanes) {
    V s, c;
    SinCos(d, hn::LoadU(d, x + i), s, c, outOfRange);
    hn::StoreU(s, d, sines + i);
    hn::StoreU(c, d, cosines + i);
  }
#if HWY_TARGET <= HWY_AVX3
  // The tail through masked loads and stores (native on AVX-512), not memcpy calls.
  if (i < count) {
    const auto mask = hn::FirstN(d, static_cast<std::size_t>(count - i));
    V s, c;
    SinCos(d, hn::MaskedLoad(mask, d, x + i), s, c, outOfRange);
    hn::BlendedStore(s, mask, d, sines + i);
    hn::BlendedStore(c, mask, d, cosines + i);
  }
#else
  if (i < count) {
    HWY_ALIGN float in[hn::MaxLanes(d)] = {};
    HWY_ALIGN float outS[hn::MaxLanes(d)];
    HWY_ALIGN float outC[hn::MaxLanes(d)];
    std::memcpy(in, x + i, static_cast<std::size_t>(count - i) * sizeof(float));
    V s, c;
    SinCos(d, hn::Load(d, in), s, c, outOfRange);
    hn::Store(s, d, outS);
    hn::Store(c, d, outC);
    std::memcpy(sines + i, outS, static_cast<std::size_t>(count - i) * sizeof(float));
    std::memcpy(cosines + i, outC, static_cast<std::size_t>(count - i) * sizeof(float));
  }
#endif
  if (!hn::AllTrue(d, hn::Eq(outOfRange, hn::Zero(d)))) {
    for (int k = 0; k < count; ++k) {
      if (!(std::abs(x[k]) <= 8192.0f)) {
        sines[k] = std::sin(x[k]);
        cosines[k] = std::cos(x[k]);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// One pose: matrix columns as 4-lane vectors. Highway's 128-bit vectors on the SIMD targets; on
// HWY_SCALAR (the portable fallback, one lane per vector) four floats with the same operations.

#if HWY_TARGET == HWY_SCALAR
struct V4 {
  float v[4];
};
HWY_INLINE V4 operator+(V4 a, V4 b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}}; }
HWY_INLINE V4 operator-(V4 a, V4 b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2], a.v[3] - b.v[3]}}; }
HWY_INLINE V4 operator*(V4 a, V4 b) { return {{a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]}}; }
HWY_INLINE V4 Set4(float x) { return {{x, x, x, x}}; }
HWY_INLINE V4 Load4(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
HWY_INLINE void Store4(V4 a, float* p) { std::memcpy(p, a.v, sizeof a.v); }
#else
using V4 = hn::Vec<hn::Full128<float>>;
HWY_INLINE V4 Set4(float x) { return hn::Set(hn::Full128<float>(), x); }
HWY_INLINE V4 Load4(const float* p) { return hn::LoadU(hn::Full128<float>(), p); }
HWY_INLINE void Store4(V4 a, float* p) { hn::StoreU(a, hn::Full128<float>(), p); }
#endif

struct Mat4 {
  V4 col[4];
};

// m = m * R_axis(angle): only the two columns that turn change.
template <int Axis>
HWY_INLINE void Turn(Mat4& m, float s, float c) {
  constexpr int a = (Axis + 1) % 3, b = (Axis + 2) % 3;  // R_axis: e_a -> c e_a + s e_b, e_b -> c e_b - s e_a
  const V4 colA = m.col[a], colB = m.col[b];
  const V4 vs = Set4(s), vc = Set4(c);
  m.col[a] = vc * colA + vs * colB;
  m.col[b] = vc * colB - vs * colA;
}

// m = m * R(order) = m * R_last * R_middle * R_first, for angles stored (x, y, z).
template <int First, int Middle, int Last>
HWY_INLINE void TurnEuler(Mat4& m, const float* s, const float* c) {
  Turn<Last>(m, s[Last], c[Last]);
  Turn<Middle>(m, s[Middle], c[Middle]);
  Turn<First>(m, s[First], c[First]);
}

HWY_INLINE void TurnEuler(Mat4& m, EulerOrder order, const float* s, const float* c) {
  switch (order) {
    case EulerOrder::XYZ: TurnEuler<0, 1, 2>(m, s, c); break;
    case EulerOrder::XZY: TurnEuler<0, 2, 1>(m, s, c); break;
    case EulerOrder::YXZ: TurnEuler<1, 0, 2>(m, s, c); break;
    case EulerOrder::YZX: TurnEuler<1, 2, 0>(m, s, c); break;
    case EulerOrder::ZXY: TurnEuler<2, 0, 1>(m, s, c); break;
    case EulerOrder::ZYX: TurnEuler<2, 1, 0>(m, s, c); break;
  }
}

// parentFromJoint = T0 * M(q), from the joint's parameters and their sines and cosines.
HWY_INLINE Mat4 LocalMatrix(const FkJoint& joint, const float* q, const float* s, const float* c) {
  Mat4 m{{Load4(joint.rest), Load4(joint.rest + 4), Load4(joint.rest + 8), Load4(joint.rest + 12)}};
  const float ax = joint.axis[0], ay = joint.axis[1], az = joint.axis[2];
  switch (joint.motion) {
    case FkMotion::Fixed:
      break;
    // About +-x, +-y, +-z: R(-axis, t) = R(axis, -t), so the axis' sign goes onto the sine.
    case FkMotion::RevoluteX:
      Turn<0>(m, ax * s[0], c[0]);
      break;
    case FkMotion::RevoluteY:
      Turn<1>(m, ay * s[0], c[0]);
      break;
    case FkMotion::RevoluteZ:
      Turn<2>(m, az * s[0], c[0]);
      break;
    case FkMotion::Revolute: {
      // m = T0 * R with R from Rodrigues' formula: c I + s [axis]x + (1 - c) axis axis^T.
      const float k = 1.0f - c[0];
      const V4 r0 = m.col[0], r1 = m.col[1], r2 = m.col[2];
      m.col[0] = r0 * Set4(c[0] + k * ax * ax) + r1 * Set4(k * ax * ay + s[0] * az) +
                 r2 * Set4(k * ax * az - s[0] * ay);
      m.col[1] = r0 * Set4(k * ax * ay - s[0] * az) + r1 * Set4(c[0] + k * ay * ay) +
                 r2 * Set4(k * ay * az + s[0] * ax);
      m.col[2] = r0 * Set4(k * ax * az + s[0] * ay) + r1 * Set4(k * ay * az - s[0] * ax) +
                 r2 * Set4(c[0] + k * az * az);
      break;
    }
    case FkMotion::Prismatic:
      m.col[3] = m.col[3] + (m.col[0] * Set4(ax) + m.col[1] * Set4(ay) +
                             m.col[2] * Set4(az)) * Set4(q[0]);
      break;
    case FkMotion::Spherical:
      TurnEuler(m, joint.order, s, c);
      break;
    case FkMotion::Free:
      m.col[3] = m.col[3] + (m.col[0] * Set4(q[0]) + m.col[1] * Set4(q[1]) +
                             m.col[2] * Set4(q[2]));
      TurnEuler(m, joint.order, s + 3, c + 3);
      break;
  }
  return m;
}

// world = world(parent) * local for affine matrices, as 16 floats, a full vector at a time: a
// vector holding columns k.. of the result is sum_j dup(parent column j) * broadcast(local row j)
// (within each 128-bit block); local's last row (0 0 0 1) adds parent column 3 to column 3 only,
// exactly. The parent comes as its columns, each repeated across the vector's blocks.
#if HWY_TARGET == HWY_SCALAR
struct ParentColumns {
  V4 col[4];
};
HWY_INLINE ParentColumns LoadParent(const float* p) {
  return {{Load4(p), Load4(p + 4), Load4(p + 8), Load4(p + 12)}};
}
// Stores `local` and world = parent * local, and returns the latter's columns in `result`.
HWY_INLINE void MultiplyAffine(const ParentColumns& p, const Mat4& local, float* HWY_RESTRICT localOut,
                               float* HWY_RESTRICT world, ParentColumns& result) {
  ParentColumns w;  // `result` may be `p`
  for (int k = 0; k < 4; ++k) {
    const float* l = local.col[k].v;
    Store4(local.col[k], localOut + 4 * k);
    w.col[k] = (p.col[0] * Set4(l[0]) + p.col[1] * Set4(l[1])) + (p.col[2] * Set4(l[2]) + p.col[3] * Set4(l[3]));
    Store4(w.col[k], world + 4 * k);
  }
  result = w;
}
HWY_INLINE void StoreRoot(const Mat4& local, float* HWY_RESTRICT localOut, float* HWY_RESTRICT world,
                          ParentColumns& result) {
  for (int k = 0; k < 4; ++k) {
    Store4(local.col[k], localOut + 4 * k);
    Store4(local.col[k], world + 4 * k);
    result.col[k] = local.col[k];
  }
}
#elif HWY_TARGET <= HWY_AVX3  // 16 lanes (lower target bits are wider targets)
// AVX-512: a world matrix held as one vector of its rows (block i = row i). Each term of
// world = parent * local then takes the parent's entries by an in-block broadcast (one cycle)
// instead of a cross-block permute, so a child waits on its parent for broadcast, multiply, add,
// add. The sums are the other targets', term for term: entry (i, k) of world is
// (P[i][0] L[k][0] + P[i][1] L[k][1]) + (P[i][2] L[k][2] + P[i][3] L[k][3]), with L[k][3] the
// affine 0 0 0 1 (the local matrix's last row holds it, up to the sign of zeros).
using DM = hn::Full512<float>;
using VM = hn::Vec<DM>;
struct ParentColumns {
  VM rows;  // block i: row i of the matrix
};
// Lane 4a + b <- lane 4b + a: column-major to rows and back.
HWY_INLINE VM Transpose4x4(VM m) {
  alignas(64) static constexpr std::int32_t kIndex[16] = {0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15};
  return hn::TableLookupLanes(m, hn::SetTableIndices(DM(), kIndex));
}
// Row j of a column-major matrix, in every block.
template <int J>
HWY_INLINE VM RowEverywhere(VM m) {
  alignas(64) static constexpr std::int32_t kIndex[16] = {J, 4 + J, 8 + J, 12 + J, J, 4 + J, 8 + J, 12 + J,
                                                          J, 4 + J, 8 + J, 12 + J, J, 4 + J, 8 + J, 12 + J};
  return hn::TableLookupLanes(m, hn::SetTableIndices(DM(), kIndex));
}
HWY_INLINE VM Pack(const Mat4& local) {
  const DM d;
  const hn::Half<DM> dh;
  return hn::Combine(d, hn::Combine(dh, local.col[3], local.col[2]), hn::Combine(dh, local.col[1], local.col[0]));
}
HWY_INLINE ParentColumns LoadParent(const float* p) { return {Transpose4x4(hn::LoadU(DM(), p))}; }
// Stores `local` and world = parent * local, and returns the latter's rows in `result` (which
// may be `p`).
HWY_INLINE void MultiplyAffine(const ParentColumns& p, const Mat4& local, float* HWY_RESTRICT localOut,
                               float* HWY_RESTRICT world, ParentColumns& result) {
  const DM d;
  const VM l = Pack(local);
  hn::StoreU(l, d, localOut);
  alignas(64) static constexpr float kLastRow[16] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const VM w = (hn::Broadcast<0>(p.rows) * RowEverywhere<0>(l) + hn::Broadcast<1>(p.rows) * RowEverywhere<1>(l)) +
               (hn::Broadcast<2>(p.rows) * RowEverywhere<2>(l) + hn::Broadcast<3>(p.rows) * hn::Load(d, kLastRow));
  hn::StoreU(Transpose4x4(w), d, world);
  result.rows = w;
}
HWY_INLINE void StoreRoot(const Mat4& local, float* HWY_RESTRICT localOut, float* HWY_RESTRICT world,
                          ParentColumns& result) {
  const DM d;
  const VM l = Pack(local);
  hn::StoreU(l, d, localOut);
  hn::StoreU(l, d, world);
  result.rows = Transpose4x4(l);
}
#else
using DM = hn::CappedTag<float, 16>;
using VM = hn::Vec<DM>;
constexpr std::size_t kChunks = 16 / hn::MaxLanes(DM());
static_assert(kChunks == 2 || kChunks == 4);
struct ParentColumns {
  VM col[4];
};
HWY_INLINE ParentColumns LoadParent(const float* p) {
  const DM d;
  return {{hn::LoadDup128(d, p), hn::LoadDup128(d, p + 4), hn::LoadDup128(d, p + 8), hn::LoadDup128(d, p + 12)}};
}
// The columns of a world matrix just computed, held as kChunks vectors, repeated across blocks.
HWY_INLINE ParentColumns SpreadColumns(const VM* chunks) {
  const DM d;
  ParentColumns p;
  if constexpr (kChunks == 4) {
    for (int j = 0; j < 4; ++j) p.col[j] = chunks[j];
  } else {
    for (int j = 0; j < 2; ++j) {
      p.col[2 * j] = hn::ConcatLowerLower(d, chunks[j], chunks[j]);
      p.col[2 * j + 1] = hn::ConcatUpperUpper(d, chunks[j], chunks[j]);
    }
  }
  return p;
}
// `local`'s columns packed into kChunks full vectors.
HWY_INLINE void Pack(const Mat4& local, VM* chunks) {
#if HWY_TARGET == HWY_AVX2
  const DM d;
  chunks[0] = hn::Combine(d, local.col[1], local.col[0]);
  chunks[1] = hn::Combine(d, local.col[3], local.col[2]);
#else
  for (int k = 0; k < 4; ++k) chunks[k] = local.col[k];
#endif
}
// Stores `local` and world = parent * local, and returns the latter's columns in `result` (which
// may be `p`).
HWY_INLINE void MultiplyAffine(const ParentColumns& p, const Mat4& local, float* HWY_RESTRICT localOut,
                               float* HWY_RESTRICT world, ParentColumns& result) {
  const DM d;
  VM l[kChunks], chunks[kChunks];
  Pack(local, l);
  for (std::size_t k = 0; k < kChunks; ++k) {
    hn::StoreU(l[k], d, localOut + k * hn::Lanes(d));
    chunks[k] = (p.col[0] * hn::Broadcast<0>(l[k]) + p.col[1] * hn::Broadcast<1>(l[k])) +
                (p.col[2] * hn::Broadcast<2>(l[k]) + p.col[3] * hn::Broadcast<3>(l[k]));
    hn::StoreU(chunks[k], d, world + k * hn::Lanes(d));
  }
  result = SpreadColumns(chunks);
}
HWY_INLINE void StoreRoot(const Mat4& local, float* HWY_RESTRICT localOut, float* HWY_RESTRICT world,
                          ParentColumns& result) {
  const DM d;
  VM l[kChunks];
  Pack(local, l);
  for (std::size_t k = 0; k < kChunks; ++k) {
    hn::StoreU(l[k], d, localOut + k * hn::Lanes(d));
    hn::StoreU(l[k], d, world + k * hn::Lanes(d));
  }
  result = SpreadColumns(l);
}
#endif

// The whole pose: sines and cosines of every parameter, every local matrix, then the forward
// pass over them. Parents come before children, so world[parent] is ready when a child needs it.
void ComputePose(const FkJoint* HWY_RESTRICT joints, int jointCount, const float* HWY_RESTRICT params,
                 int paramCount, float* HWY_RESTRICT sines, float* HWY_RESTRICT cosines,
                 float* HWY_RESTRICT local, float* HWY_RESTRICT world) {
  SinCosAll(params, paramCount, sines, cosines);
  // The previous joint's world matrix stays in registers: it is the parent more often than not.
  ParentColumns previous{};  // joint 0 is a root and sets it
  for (int i = 0; i < jointCount; ++i) {
    const FkJoint& joint = joints[i];
    const int p = joint.firstParam;
    const Mat4 m = LocalMatrix(joint, params + p, sines + p, cosines + p);
    if (joint.parent == kNoParent) {
      StoreRoot(m, local + 16 * i, world + 16 * i, previous);
    } else if (joint.parent == i - 1) {
      MultiplyAffine(previous, m, local + 16 * i, world + 16 * i, previous);
    } else {
      MultiplyAffine(LoadParent(world + 16 * joint.parent), m, local + 16 * i, world + 16 * i, previous);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Many poses: one pose per lane (structure of arrays), every matrix entry a vector across poses.
// Each entry is computed with exactly the operations of the one-pose path, in the same order, so
// the results are the same; the inputs are gathered and the world matrices transposed back to
// one glm::mat4 per pose and joint inside the call. Where a joint's rest rotation is the
// identity (every joint of human.json) its code path is chosen per joint, and the products with
// the identity's zeros and ones are left out at compile time: x * 1 = x and x + 0 = x exactly, so
// the results do not change (up to the sign of a zero).

using DB = hn::CappedTag<float, kMaxBatchLanes>;
using VB = hn::Vec<DB>;

// The 3x4 part of an affine matrix: m[column][row]; the last row is (0 0 0 1).
struct SoaMat {
  VB m[4][3];
};

// The rotation by an angle (its sine and cosine) about the unit axis (ax, ay, az), Rodrigues'
// formula, as coef[column][row].
HWY_INLINE void AxisAngleSoa(VB sv, VB cv, VB one, VB ax, VB ay, VB az, VB (&coef)[3][3]) {
  const VB k = one - cv;
  coef[0][0] = cv + k * ax * ax;
  coef[0][1] = k * ax * ay + sv * az;
  coef[0][2] = k * ax * az - sv * ay;
  coef[1][0] = k * ax * ay - sv * az;
  coef[1][1] = cv + k * ay * ay;
  coef[1][2] = k * ay * az + sv * ax;
  coef[2][0] = k * ax * az + sv * ay;
  coef[2][1] = k * ay * az - sv * ax;
  coef[2][2] = cv + k * az * az;
}

template <int Axis>
HWY_INLINE void TurnSoa(SoaMat& t, VB s, VB c) {
  constexpr int a = (Axis + 1) % 3, b = (Axis + 2) % 3;
  for (int r = 0; r < 3; ++r) {
    const VB colA = t.m[a][r], colB = t.m[b][r];
    t.m[a][r] = c * colA + s * colB;
    t.m[b][r] = c * colB - s * colA;
  }
}

// parentFromJoint = T0 * M(q) for a turned rest rotation, entry by entry as LocalMatrix computes
// it, from the joint's parameters, sines and cosines at q, s and c (one vector each).
template <FkMotion kMotion, int First, int Middle, int Last>
HWY_INLINE SoaMat LocalSoa(const FkJoint& joint, const float* HWY_RESTRICT q, const float* HWY_RESTRICT s,
                           const float* HWY_RESTRICT c) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  SoaMat t;
  for (int k = 0; k < 4; ++k) {
    for (int r = 0; r < 3; ++r) t.m[k][r] = hn::Set(d, joint.rest[4 * k + r]);
  }
  const VB ax = hn::Set(d, joint.axis[0]), ay = hn::Set(d, joint.axis[1]), az = hn::Set(d, joint.axis[2]);
  if constexpr (kMotion == FkMotion::RevoluteX) {
    TurnSoa<0>(t, ax * hn::Load(d, s), hn::Load(d, c));
  } else if constexpr (kMotion == FkMotion::RevoluteY) {
    TurnSoa<1>(t, ay * hn::Load(d, s), hn::Load(d, c));
  } else if constexpr (kMotion == FkMotion::RevoluteZ) {
    TurnSoa<2>(t, az * hn::Load(d, s), hn::Load(d, c));
  } else if constexpr (kMotion == FkMotion::Revolute) {
    VB coef[3][3];
    AxisAngleSoa(hn::Load(d, s), hn::Load(d, c), hn::Set(d, 1.0f), ax, ay, az, coef);
    const SoaMat r = t;
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) {
        t.m[col][row] = r.m[0][row] * coef[col][0] + r.m[1][row] * coef[col][1] + r.m[2][row] * coef[col][2];
      }
    }
  } else if constexpr (kMotion == FkMotion::Prismatic) {
    const VB v = hn::Load(d, q);
    for (int r = 0; r < 3; ++r) t.m[3][r] = t.m[3][r] + (t.m[0][r] * ax + t.m[1][r] * ay + t.m[2][r] * az) * v;
  } else if constexpr (kMotion == FkMotion::Spherical || kMotion == FkMotion::Free) {
    constexpr std::size_t kAngles = kMotion == FkMotion::Free ? 3 : 0;
    if constexpr (kMotion == FkMotion::Free) {
      const VB x = hn::Load(d, q), y = hn::Load(d, q + n), z = hn::Load(d, q + 2 * n);
      for (int r = 0; r < 3; ++r) t.m[3][r] = t.m[3][r] + (t.m[0][r] * x + t.m[1][r] * y + t.m[2][r] * z);
    }
    TurnSoa<Last>(t, hn::Load(d, s + (kAngles + Last) * n), hn::Load(d, c + (kAngles + Last) * n));
    TurnSoa<Middle>(t, hn::Load(d, s + (kAngles + Middle) * n), hn::Load(d, c + (kAngles + Middle) * n));
    TurnSoa<First>(t, hn::Load(d, s + (kAngles + First) * n), hn::Load(d, c + (kAngles + First) * n));
  }
  (void)q;
  (void)s;
  (void)c;
  (void)n;
  return t;
}

// world = parent * local, as MultiplyAffine sums it: (p0 l0 + p1 l1) + (p2 l2 + p3 l3), where
// l3 is 0 for the rotation columns (adding p3 * 0 changes nothing) and 1 for the translation.
HWY_INLINE SoaMat MultiplySoa(const float* HWY_RESTRICT parentEntries, const SoaMat& l) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  VB parent[12];
  for (int e = 0; e < 12; ++e) parent[e] = hn::Load(d, parentEntries + e * n);
  SoaMat w;
  for (int k = 0; k < 3; ++k) {
    for (int r = 0; r < 3; ++r) {
      w.m[k][r] = (parent[r] * l.m[k][0] + parent[3 + r] * l.m[k][1]) + parent[6 + r] * l.m[k][2];
    }
  }
  for (int r = 0; r < 3; ++r) {
    w.m[3][r] = (parent[r] * l.m[3][0] + parent[3 + r] * l.m[3][1]) + (parent[6 + r] * l.m[3][2] + parent[9 + r]);
  }
  return w;
}

// ---- An identity rest rotation: which entries of the local rotation are known 0 or 1.

enum class EntryKind : std::uint8_t { Zero, One, Value };
struct RotationPattern {
  EntryKind k[3][3];  // [column][row]
};
inline constexpr RotationPattern kIdentityPattern = {{{EntryKind::One, EntryKind::Zero, EntryKind::Zero},
                                                      {EntryKind::Zero, EntryKind::One, EntryKind::Zero},
                                                      {EntryKind::Zero, EntryKind::Zero, EntryKind::One}}};
// The pattern after a turn about `axis`: the two turned columns' entries are values unless both
// inputs of the row were zero.
constexpr RotationPattern Turned(RotationPattern p, int axis) {
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  for (int r = 0; r < 3; ++r) {
    const bool zero = p.k[a][r] == EntryKind::Zero && p.k[b][r] == EntryKind::Zero;
    p.k[a][r] = p.k[b][r] = zero ? EntryKind::Zero : EntryKind::Value;
  }
  return p;
}

// f * x with x of kind X (not Zero): x * 1 = x.
template <EntryKind X>
HWY_INLINE VB Times(VB f, VB x) {
  if constexpr (X == EntryKind::One) {
    (void)x;
    return f;
  } else {
    return f * x;
  }
}

// c * x + s * y (or, kMinus, c * x - s * y) as TurnSoa computes them, the terms with a zero
// entry left out.
template <EntryKind X, EntryKind Y, bool kMinus>
HWY_INLINE VB Turn(VB c, VB x, VB s, VB y) {
  if constexpr (X == EntryKind::Zero && Y == EntryKind::Zero) {
    return x;
  } else if constexpr (Y == EntryKind::Zero) {
    return Times<X>(c, x);
  } else if constexpr (X == EntryKind::Zero) {
    if constexpr (kMinus) return hn::Neg(Times<Y>(s, y));  // 0 - s y
    else return Times<Y>(s, y);
  } else if constexpr (kMinus) {
    return Times<X>(c, x) - Times<Y>(s, y);
  } else {
    return Times<X>(c, x) + Times<Y>(s, y);
  }
}

template <int Axis, RotationPattern P, int R>
HWY_INLINE void TurnSparseRow(VB (&m)[3][3], VB s, VB c) {
  constexpr int a = (Axis + 1) % 3, b = (Axis + 2) % 3;
  constexpr EntryKind A = P.k[a][R], B = P.k[b][R];
  const VB colA = m[a][R], colB = m[b][R];
  m[a][R] = Turn<A, B, false>(c, colA, s, colB);
  m[b][R] = Turn<B, A, true>(c, colB, s, colA);
}

// m = m * R_axis(s, c) for a rotation m of pattern P (the entries of kind Zero and One hold 0
// and 1): the same values as TurnSoa.
template <int Axis, RotationPattern P>
HWY_INLINE void TurnSparse(VB (&m)[3][3], VB s, VB c) {
  TurnSparseRow<Axis, P, 0>(m, s, c);
  TurnSparseRow<Axis, P, 1>(m, s, c);
  TurnSparseRow<Axis, P, 2>(m, s, c);
}

// (pa la + pb lb) + pc lc as MultiplySoa sums a rotation entry, the terms with a zero local
// entry left out.
template <EntryKind KA, EntryKind KB, EntryKind KC>
HWY_INLINE VB SparseDot(VB pa, VB la, VB pb, VB lb, VB pc, VB lc) {
  constexpr bool a = KA != EntryKind::Zero, b = KB != EntryKind::Zero, c = KC != EntryKind::Zero;
  if constexpr (a && b && c) {
    return (Times<KA>(pa, la) + Times<KB>(pb, lb)) + Times<KC>(pc, lc);
  } else if constexpr (a && b) {
    return Times<KA>(pa, la) + Times<KB>(pb, lb);
  } else if constexpr (a && c) {
    return Times<KA>(pa, la) + Times<KC>(pc, lc);
  } else if constexpr (b && c) {
    return Times<KB>(pb, lb) + Times<KC>(pc, lc);
  } else if constexpr (a) {
    return Times<KA>(pa, la);
  } else if constexpr (b) {
    return Times<KB>(pb, lb);
  } else {
    static_assert(c, "a rotation column is never zero");
    return Times<KC>(pc, lc);
  }
}

template <RotationPattern P, int K>
HWY_INLINE void SparseColumn(const VB* parent, const VB (&l)[3][3], SoaMat& w) {
  for (int r = 0; r < 3; ++r) {
    w.m[K][r] = SparseDot<P.k[K][0], P.k[K][1], P.k[K][2]>(parent[r], l[K][0], parent[3 + r], l[K][1], parent[6 + r], l[K][2]);
  }
}

// The world matrix from the local rotation `l` of pattern P and translation `t`, as MultiplySoa
// computes it; a root's is the local matrix itself.
template <RotationPattern P>
HWY_INLINE void SparseWorld(const float* HWY_RESTRICT parentEntries, const VB (&l)[3][3], const VB (&t)[3], SoaMat& w) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  if (parentEntries == nullptr) {
    for (int k = 0; k < 3; ++k) {
      for (int r = 0; r < 3; ++r) w.m[k][r] = l[k][r];
    }
    for (int r = 0; r < 3; ++r) w.m[3][r] = t[r];
    return;
  }
  VB parent[12];
  for (int e = 0; e < 12; ++e) parent[e] = hn::Load(d, parentEntries + e * n);
  SparseColumn<P, 0>(parent, l, w);
  SparseColumn<P, 1>(parent, l, w);
  SparseColumn<P, 2>(parent, l, w);
  for (int r = 0; r < 3; ++r) w.m[3][r] = (parent[r] * t[0] + parent[3 + r] * t[1]) + (parent[6 + r] * t[2] + parent[9 + r]);
}

// worldFromJoint for a joint whose rest rotation is the identity: the local rotation from the
// identity by the motion's turns, tracking its zeros and ones; the translation is T0's, moved
// as LocalSoa moves it (with T0's rotation the identity, (1 x + 0 y) + 0 z is x).
template <FkMotion kMotion, int First, int Middle, int Last>
HWY_INLINE void IdentityRestWorld(const FkJoint& joint, const float* HWY_RESTRICT parentEntries,
                                  const float* HWY_RESTRICT q, const float* HWY_RESTRICT s,
                                  const float* HWY_RESTRICT c, SoaMat& w) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  const VB one = hn::Set(d, 1.0f), zero = hn::Zero(d);
  VB l[3][3] = {{one, zero, zero}, {zero, one, zero}, {zero, zero, one}};
  VB t[3] = {hn::Set(d, joint.rest[12]), hn::Set(d, joint.rest[13]), hn::Set(d, joint.rest[14])};
  const VB ax = hn::Set(d, joint.axis[0]), ay = hn::Set(d, joint.axis[1]), az = hn::Set(d, joint.axis[2]);
  (void)ax;
  (void)ay;
  (void)az;
  (void)n;
  if constexpr (kMotion == FkMotion::Fixed) {
    SparseWorld<kIdentityPattern>(parentEntries, l, t, w);
  } else if constexpr (kMotion == FkMotion::RevoluteX || kMotion == FkMotion::RevoluteY ||
                       kMotion == FkMotion::RevoluteZ) {
    constexpr int kAxis = kMotion == FkMotion::RevoluteX ? 0 : kMotion == FkMotion::RevoluteY ? 1 : 2;
    const VB sign = kAxis == 0 ? ax : kAxis == 1 ? ay : az;
    TurnSparse<kAxis, kIdentityPattern>(l, sign * hn::Load(d, s), hn::Load(d, c));
    SparseWorld<Turned(kIdentityPattern, kAxis)>(parentEntries, l, t, w);
  } else if constexpr (kMotion == FkMotion::Revolute) {
    // (1 coef0 + 0 coef1) + 0 coef2 = coef0: the rotation is the coefficients themselves.
    VB coef[3][3];
    AxisAngleSoa(hn::Load(d, s), hn::Load(d, c), hn::Set(d, 1.0f), ax, ay, az, coef);
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) l[col][row] = coef[col][row];
    }
    constexpr RotationPattern kDense = {{{EntryKind::Value, EntryKind::Value, EntryKind::Value},
                                         {EntryKind::Value, EntryKind::Value, EntryKind::Value},
                                         {EntryKind::Value, EntryKind::Value, EntryKind::Value}}};
    SparseWorld<kDense>(parentEntries, l, t, w);
  } else if constexpr (kMotion == FkMotion::Prismatic) {
    const VB v = hn::Load(d, q);
    t[0] = t[0] + ax * v;
    t[1] = t[1] + ay * v;
    t[2] = t[2] + az * v;
    SparseWorld<kIdentityPattern>(parentEntries, l, t, w);
  } else {
    constexpr std::size_t kAngles = kMotion == FkMotion::Free ? 3 : 0;
    if constexpr (kMotion == FkMotion::Free) {
      t[0] = t[0] + hn::Load(d, q);
      t[1] = t[1] + hn::Load(d, q + n);
      t[2] = t[2] + hn::Load(d, q + 2 * n);
    }
    constexpr RotationPattern kP1 = Turned(kIdentityPattern, Last);
    constexpr RotationPattern kP2 = Turned(kP1, Middle);
    constexpr RotationPattern kP3 = Turned(kP2, First);
    TurnSparse<Last, kIdentityPattern>(l, hn::Load(d, s + (kAngles + Last) * n), hn::Load(d, c + (kAngles + Last) * n));
    TurnSparse<Middle, kP1>(l, hn::Load(d, s + (kAngles + Middle) * n), hn::Load(d, c + (kAngles + Middle) * n));
    TurnSparse<First, kP2>(l, hn::Load(d, s + (kAngles + First) * n), hn::Load(d, c + (kAngles + First) * n));
    SparseWorld<kP3>(parentEntries, l, t, w);
  }
  (void)q;
  (void)s;
  (void)c;
}

// Whether the rest offset's rotation is exactly the identity (zeros of either sign).
HWY_INLINE bool RestRotationIsIdentity(const FkJoint& joint) {
  const float* m = joint.rest;
  return m[0] == 1.0f && m[1] == 0.0f && m[2] == 0.0f && m[4] == 0.0f && m[5] == 1.0f && m[6] == 0.0f &&
         m[8] == 0.0f && m[9] == 0.0f && m[10] == 1.0f;
}

// Writes lane l's matrix (with its last row 0 0 0 1) to out + l * stride floats, for l < valid;
// with `stream`, by non-temporal stores (out + l * stride is then 64-byte aligned on AVX-512,
// 32 on AVX2, 16 on the 128-bit targets), whole 64-byte lines each.
HWY_INLINE void StoreTransposed(const SoaMat& w, float* HWY_RESTRICT out, std::size_t stride, std::size_t valid, bool stream) {
  const DB d;
#if HWY_TARGET == HWY_SCALAR
  (void)valid;
  for (int k = 0; k < 4; ++k) {
    for (int r = 0; r < 3; ++r) out[4 * k + r] = hn::GetLane(w.m[k][r]);
    out[4 * k + 3] = k == 3 ? 1.0f : 0.0f;
  }
  (void)stride;
  (void)stream;
  (void)d;
#elif HWY_TARGET <= HWY_AVX3
  // AVX-512, in two steps of shuffles. Per column: u[k] with block b = (x, y, z, last row) of
  // the column for lane 4b + k, by an in-block unpack of x and y and a two-source in-block
  // shuffle with z whose fourth entry is zeroed by mask (6 shuffles); the translation column
  // takes z interleaved with ones instead (8). Then per k a 4x4 transpose of the 128-bit blocks
  // of the four columns' u[k] with two-source block shuffles (vshuff32x4, 8): 58 in all, against
  // 80 for the concatenations, swaps and blends this replaced.
  __m512 u[4][4];  // [k][column]
  constexpr __mmask16 kRows = 0x7777;  // entries 0-2 of every block
  for (int col = 0; col < 3; ++col) {
    const __m512 a = w.m[col][0].raw, b = w.m[col][1].raw, c = w.m[col][2].raw;
    const __m512 even = _mm512_unpacklo_ps(a, b), odd = _mm512_unpackhi_ps(a, b);
    u[0][col] = _mm512_maskz_shuffle_ps(kRows, even, c, _MM_SHUFFLE(0, 0, 1, 0));
    u[1][col] = _mm512_maskz_shuffle_ps(kRows, even, c, _MM_SHUFFLE(1, 1, 3, 2));
    u[2][col] = _mm512_maskz_shuffle_ps(kRows, odd, c, _MM_SHUFFLE(2, 2, 1, 0));
    u[3][col] = _mm512_maskz_shuffle_ps(kRows, odd, c, _MM_SHUFFLE(3, 3, 3, 2));
  }
  {
    const __m512 a = w.m[3][0].raw, b = w.m[3][1].raw, c = w.m[3][2].raw, one = _mm512_set1_ps(1.0f);
    const __m512 even = _mm512_unpacklo_ps(a, b), odd = _mm512_unpackhi_ps(a, b);
    const __m512 cEven = _mm512_unpacklo_ps(c, one), cOdd = _mm512_unpackhi_ps(c, one);
    u[0][3] = _mm512_shuffle_ps(even, cEven, _MM_SHUFFLE(1, 0, 1, 0));
    u[1][3] = _mm512_shuffle_ps(even, cEven, _MM_SHUFFLE(3, 2, 3, 2));
    u[2][3] = _mm512_shuffle_ps(odd, cOdd, _MM_SHUFFLE(1, 0, 1, 0));
    u[3][3] = _mm512_shuffle_ps(odd, cOdd, _MM_SHUFFLE(3, 2, 3, 2));
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const __m512* v = u[k];
    const __m512 x0 = _mm512_shuffle_f32x4(v[0], v[1], _MM_SHUFFLE(2, 0, 2, 0));
    const __m512 x1 = _mm512_shuffle_f32x4(v[0], v[1], _MM_SHUFFLE(3, 1, 3, 1));
    const __m512 x2 = _mm512_shuffle_f32x4(v[2], v[3], _MM_SHUFFLE(2, 0, 2, 0));
    const __m512 x3 = _mm512_shuffle_f32x4(v[2], v[3], _MM_SHUFFLE(3, 1, 3, 1));
    const __m512 lanes[4] = {_mm512_shuffle_f32x4(x0, x2, _MM_SHUFFLE(2, 0, 2, 0)),
                             _mm512_shuffle_f32x4(x1, x3, _MM_SHUFFLE(2, 0, 2, 0)),
                             _mm512_shuffle_f32x4(x0, x2, _MM_SHUFFLE(3, 1, 3, 1)),
                             _mm512_shuffle_f32x4(x1, x3, _MM_SHUFFLE(3, 1, 3, 1))};
    for (std::size_t b = 0; b < 4; ++b) {
      if (4 * b + k < valid) {
        if (stream) {
          _mm512_stream_ps(out + (4 * b + k) * stride, lanes[b]);
        } else {
          _mm512_storeu_ps(out + (4 * b + k) * stride, lanes[b]);
        }
      }
    }
  }
  (void)d;
#else
  const hn::Repartition<std::uint64_t, DB> d64;
  // Per column: a 4x4 transpose within each 128-bit block, so block b of t[k][col] is column
  // `col` of lane 4b + k.
  VB t[4][4];
  for (int col = 0; col < 4; ++col) {
    const VB a = w.m[col][0], b = w.m[col][1], c = w.m[col][2];
    const VB last = col == 3 ? hn::Set(d, 1.0f) : hn::Zero(d);
    const auto ab0 = hn::BitCast(d64, hn::InterleaveLower(d, a, b)), ab1 = hn::BitCast(d64, hn::InterleaveUpper(d, a, b));
    const auto cd0 = hn::BitCast(d64, hn::InterleaveLower(d, c, last)), cd1 = hn::BitCast(d64, hn::InterleaveUpper(d, c, last));
    t[0][col] = hn::BitCast(d, hn::InterleaveLower(d64, ab0, cd0));
    t[1][col] = hn::BitCast(d, hn::InterleaveUpper(d64, ab0, cd0));
    t[2][col] = hn::BitCast(d, hn::InterleaveLower(d64, ab1, cd1));
    t[3][col] = hn::BitCast(d, hn::InterleaveUpper(d64, ab1, cd1));
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const VB* v = t[k];
#if HWY_TARGET == HWY_AVX2
    const VB halves[4] = {hn::ConcatLowerLower(d, v[1], v[0]), hn::ConcatLowerLower(d, v[3], v[2]),
                          hn::ConcatUpperUpper(d, v[1], v[0]), hn::ConcatUpperUpper(d, v[3], v[2])};
    for (std::size_t h = 0; h < 2; ++h) {
      if (4 * h + k >= valid) continue;
      float* to = out + (4 * h + k) * stride;
      if (stream) {
        hn::Stream(halves[2 * h], d, to);
        hn::Stream(halves[2 * h + 1], d, to + 8);
      } else {
        hn::StoreU(halves[2 * h], d, to);
        hn::StoreU(halves[2 * h + 1], d, to + 8);
      }
    }
#else
    if (k < valid) {
      for (int col = 0; col < 4; ++col) {
        if (stream) {
          hn::Stream(v[col], d, out + k * stride + 4 * col);
        } else {
          hn::StoreU(v[col], d, out + k * stride + 4 * col);
        }
      }
    }
#endif
  }
#endif
}

// Which of a joint's parameters are angles: [first, end) of its own.
HWY_INLINE void AngleParams(FkMotion motion, int& first, int& end) {
  first = 0;
  end = 0;
  switch (motion) {
    case FkMotion::Fixed:
    case FkMotion::Prismatic:
      break;
    case FkMotion::RevoluteX:
    case FkMotion::RevoluteY:
    case FkMotion::RevoluteZ:
    case FkMotion::Revolute:
      end = 1;
      break;
    case FkMotion::Spherical:
      end = 3;
      break;
    case FkMotion::Free:
      first = 3;
      end = 6;
      break;
  }
}

// The sines and cosines of the group's angles (q: one vector per parameter) into s and c at the
// same offsets, a full vector at a time; lanes out of SinCos' range (or NaN) are redone with
// std::sin and std::cos. The joint pass then only loads them, so it makes no calls.
HWY_INLINE void SinCosGroup(const FkJoint* HWY_RESTRICT joints, int jointCount, const float* HWY_RESTRICT q,
                            std::size_t count, float* HWY_RESTRICT s, float* HWY_RESTRICT c) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  VB outOfRange = hn::Zero(d);
  for (int i = 0; i < jointCount; ++i) {
    int first, end;
    AngleParams(joints[i].motion, first, end);
    for (int k = first; k < end; ++k) {
      const std::size_t at = static_cast<std::size_t>(joints[i].firstParam + k) * n;
      VB sv, cv;
      SinCos(d, hn::Load(d, q + at), sv, cv, outOfRange);
      hn::Store(sv, d, s + at);
      hn::Store(cv, d, c + at);
    }
  }
  if (HWY_UNLIKELY(!hn::AllTrue(d, hn::Eq(outOfRange, hn::Zero(d))))) {
    // Also rewrites the unused slots of lengths beyond the range; nothing reads those.
    for (std::size_t k = 0; k < count * n; ++k) {
      if (!(std::abs(q[k]) <= 8192.0f)) {
        s[k] = std::sin(q[k]);
        c[k] = std::cos(q[k]);
      }
    }
  }
}

// One joint for every lane: worldFromJoint = worldFromParent * (T0 * M(q)), with the joint's
// parameters and their sines and cosines at q, s and c (one vector each); `parent` is the
// parent's 12 entry vectors, null for a root. Stores the 12 entry vectors at `entries` (for the
// children; null for a joint without any) and the lanes' matrices at out + lane * stride. The
// motion, the Euler order and whether the rest rotation is the identity are template arguments,
// so nothing is switched on inside and the identity's zeros and ones are known at compile time.
template <bool kIdentityRest, FkMotion kMotion, int First = 0, int Middle = 1, int Last = 2>
HWY_INLINE void JointSoa(const FkJoint& joint, const float* HWY_RESTRICT parent, const float* HWY_RESTRICT q,
                         const float* HWY_RESTRICT s, const float* HWY_RESTRICT c, float* HWY_RESTRICT entries,
                         float* HWY_RESTRICT out, std::size_t stride, std::size_t valid, bool stream) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  SoaMat w;
  if constexpr (kIdentityRest) {
    IdentityRestWorld<kMotion, First, Middle, Last>(joint, parent, q, s, c, w);
  } else {
    const SoaMat local = LocalSoa<kMotion, First, Middle, Last>(joint, q, s, c);
    if (parent == nullptr) {
      w = local;
    } else {
      w = MultiplySoa(parent, local);
    }
  }
  if (entries != nullptr) {
    for (int k = 0; k < 4; ++k) {
      for (int r = 0; r < 3; ++r) hn::Store(w.m[k][r], d, entries + (3 * k + r) * n);
    }
  }
  StoreTransposed(w, out, stride, valid, stream);
}

template <bool kIdentityRest, FkMotion kMotion>
HWY_INLINE void JointSoaOrder(const FkJoint& joint, const float* HWY_RESTRICT parent, const float* HWY_RESTRICT q,
                              const float* HWY_RESTRICT s, const float* HWY_RESTRICT c, float* HWY_RESTRICT entries,
                              float* HWY_RESTRICT out, std::size_t stride, std::size_t valid, bool stream) {
  switch (joint.order) {
    case EulerOrder::XYZ: JointSoa<kIdentityRest, kMotion, 0, 1, 2>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case EulerOrder::XZY: JointSoa<kIdentityRest, kMotion, 0, 2, 1>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case EulerOrder::YXZ: JointSoa<kIdentityRest, kMotion, 1, 0, 2>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case EulerOrder::YZX: JointSoa<kIdentityRest, kMotion, 1, 2, 0>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case EulerOrder::ZXY: JointSoa<kIdentityRest, kMotion, 2, 0, 1>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case EulerOrder::ZYX: JointSoa<kIdentityRest, kMotion, 2, 1, 0>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
  }
}

template <bool kIdentityRest>
HWY_INLINE void JointSoaAny(const FkJoint& joint, const float* HWY_RESTRICT parent, const float* HWY_RESTRICT q,
                            const float* HWY_RESTRICT s, const float* HWY_RESTRICT c, float* HWY_RESTRICT entries,
                            float* HWY_RESTRICT out, std::size_t stride, std::size_t valid, bool stream) {
  switch (joint.motion) {
    case FkMotion::Fixed: JointSoa<kIdentityRest, FkMotion::Fixed>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::RevoluteX: JointSoa<kIdentityRest, FkMotion::RevoluteX>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::RevoluteY: JointSoa<kIdentityRest, FkMotion::RevoluteY>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::RevoluteZ: JointSoa<kIdentityRest, FkMotion::RevoluteZ>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::Revolute: JointSoa<kIdentityRest, FkMotion::Revolute>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::Prismatic: JointSoa<kIdentityRest, FkMotion::Prismatic>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::Spherical: JointSoaOrder<kIdentityRest, FkMotion::Spherical>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
    case FkMotion::Free: JointSoaOrder<kIdentityRest, FkMotion::Free>(joint, parent, q, s, c, entries, out, stride, valid, stream); break;
  }
}

// q[p * n + l] = parameter p of pose l (of `valid` poses from `base`, `count` parameters each),
// lanes past the last pose repeating it: 4x4 blocks transposed in registers, the rest one by one.
HWY_INLINE void TransposeParams(const float* HWY_RESTRICT base, std::size_t count, std::size_t valid,
                                std::size_t n, float* HWY_RESTRICT q) {
  std::size_t l0 = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::Full128<float> d4;
  const hn::Repartition<std::uint64_t, decltype(d4)> d64;
  for (; l0 + 4 <= n; l0 += 4) {
    const float* rows[4];
    for (std::size_t j = 0; j < 4; ++j) rows[j] = base + (l0 + j < valid ? l0 + j : valid - 1) * count;
    std::size_t p = 0;
    for (; p + 4 <= count; p += 4) {
      const auto a = hn::LoadU(d4, rows[0] + p), b = hn::LoadU(d4, rows[1] + p);
      const auto c = hn::LoadU(d4, rows[2] + p), e = hn::LoadU(d4, rows[3] + p);
      const auto ab0 = hn::BitCast(d64, hn::InterleaveLower(d4, a, b)), ab1 = hn::BitCast(d64, hn::InterleaveUpper(d4, a, b));
      const auto ce0 = hn::BitCast(d64, hn::InterleaveLower(d4, c, e)), ce1 = hn::BitCast(d64, hn::InterleaveUpper(d4, c, e));
      hn::StoreU(hn::BitCast(d4, hn::InterleaveLower(d64, ab0, ce0)), d4, q + p * n + l0);
      hn::StoreU(hn::BitCast(d4, hn::InterleaveUpper(d64, ab0, ce0)), d4, q + (p + 1) * n + l0);
      hn::StoreU(hn::BitCast(d4, hn::InterleaveLower(d64, ab1, ce1)), d4, q + (p + 2) * n + l0);
      hn::StoreU(hn::BitCast(d4, hn::InterleaveUpper(d64, ab1, ce1)), d4, q + (p + 3) * n + l0);
    }
    for (; p < count; ++p) {
      for (std::size_t j = 0; j < 4; ++j) q[p * n + l0 + j] = rows[j][p];
    }
  }
#endif
  for (; l0 < n; ++l0) {
    const float* pose = base + (l0 < valid ? l0 : valid - 1) * count;
    for (std::size_t p = 0; p < count; ++p) q[p * n + l0] = pose[p];
  }
}

// Whether to write the output with non-temporal stores: only when it is larger than
// kStreamOutputBytes (it would not stay in the L2 cache anyway) and aligned for them.
HWY_INLINE bool StreamOutput(const float* world, std::size_t bytes) {
#if HWY_TARGET == HWY_SCALAR
  (void)world;
  (void)bytes;
  return false;
#else
  constexpr std::size_t kAlign = HWY_TARGET <= HWY_AVX3 ? 64 : HWY_TARGET == HWY_AVX2 ? 32 : 16;
  return bytes > kStreamOutputBytes && reinterpret_cast<std::uintptr_t>(world) % kAlign == 0;
#endif
}

// `lanes` holds (jointCount * 12 + 3 * paramCount) * kMaxBatchLanes + jointCount floats, aligned
// for the widest vector: every joint's world matrix for the poses in flight, 12 vectors per joint
// (entry 3 * column + row), then their parameters, one vector per parameter, then the
// parameters' sines and their cosines likewise, then per joint 1 if it has children, else 0
// (a joint without children does not keep its world matrix for them).
void ComputeBatch(const FkJoint* HWY_RESTRICT joints, int jointCount, const float* HWY_RESTRICT params,
                  int paramCount, std::size_t poses, float* HWY_RESTRICT world, float* HWY_RESTRICT lanes) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  const std::size_t stride = 16 * static_cast<std::size_t>(jointCount);
  const std::size_t count = static_cast<std::size_t>(paramCount);
  float* HWY_RESTRICT q = lanes + static_cast<std::size_t>(jointCount) * 12 * n;
  float* HWY_RESTRICT s = q + count * n;
  float* HWY_RESTRICT c = s + count * n;
  float* HWY_RESTRICT hasChildren = c + count * n;
  for (int i = 0; i < jointCount; ++i) hasChildren[i] = 0.0f;
  for (int i = 0; i < jointCount; ++i) {
    if (joints[i].parent != kNoParent) hasChildren[joints[i].parent] = 1.0f;
  }
  const bool stream = StreamOutput(world, poses * stride * sizeof(float));
  for (std::size_t first = 0; first < poses; first += n) {
    const std::size_t valid = poses - first < n ? poses - first : n;
    // The poses' parameters, transposed: lanes past the last pose repeat it.
    TransposeParams(params + first * count, count, valid, n, q);
    SinCosGroup(joints, jointCount, q, count, s, c);
    float* out = world + first * stride;
    for (int i = 0; i < jointCount; ++i) {
      const FkJoint& joint = joints[i];
      const std::size_t at = static_cast<std::size_t>(joint.firstParam) * n;
      const float* parent =
          joint.parent == kNoParent ? nullptr : lanes + static_cast<std::size_t>(joint.parent) * 12 * n;
      float* entries = hasChildren[i] != 0.0f ? lanes + static_cast<std::size_t>(i) * 12 * n : nullptr;
      float* jointOut = out + 16 * static_cast<std::size_t>(i);
      if (RestRotationIsIdentity(joint)) {
        JointSoaAny<true>(joint, parent, q + at, s + at, c + at, entries, jointOut, stride, valid, stream);
      } else {
        JointSoaAny<false>(joint, parent, q + at, s + at, c + at, entries, jointOut, stride, valid, stream);
      }
    }
  }
  if (stream) hwy::FlushStream();
  (void)d;
}

// The target this copy of the kernels was compiled for (a HWY_* bit).
std::int64_t KernelTarget() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace posekit::fk_kernels
HWY_AFTER_NAMESPACE();

#if HWY_ONCE

#include <stdexcept>
#include <string>

#include "posekit/fk/fk_targets.hpp"
#include "posekit/fk/forward_kinematics.hpp"

namespace posekit {
namespace fk_kernels {
HWY_EXPORT(ComputePose);
HWY_EXPORT(ComputeBatch);
HWY_EXPORT(KernelTarget);
}  // namespace fk_kernels

namespace {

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

// The batch scratch: 12 floats per joint and lane, three per parameter and lane (the value, its
// sine and its cosine), one per joint, and room to align it to 64 bytes.
std::size_t batchLaneFloats(const Skeleton& skeleton) {
  return (static_cast<std::size_t>(skeleton.jointCount()) * 12 + 3 * static_cast<std::size_t>(skeleton.paramCount())) *
             fk_kernels::kMaxBatchLanes +
         static_cast<std::size_t>(skeleton.jointCount()) + 16;
}

void computePose(const Skeleton& skeleton, const float* params, FkBuffers& buffers, glm::mat4* world) {
  HWY_DYNAMIC_DISPATCH(fk_kernels::ComputePose)(
      skeleton.fkJoints().data(), skeleton.jointCount(), params, skeleton.paramCount(),
      buffers.sines.data(), buffers.cosines.data(), &buffers.local.data()[0][0][0], &world[0][0][0]);
}

}  // namespace

FkBuffers::FkBuffers(const Skeleton& skeleton)
    : local(skeleton.jointCount(), glm::mat4(1.0f)),
      world(skeleton.jointCount(), glm::mat4(1.0f)),
      sines(skeleton.paramCount(), 0.0f),
      cosines(skeleton.paramCount(), 1.0f),
      lanes(batchLaneFloats(skeleton), 0.0f) {}

void computeForwardKinematics(const Skeleton& skeleton, std::span<const float> params,
                              FkBuffers& buffers) {
  checkScratch("computeForwardKinematics", skeleton, buffers);
  if (static_cast<int>(params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument("computeForwardKinematics: params has " +
                                std::to_string(params.size()) + " values, skeleton has " +
                                std::to_string(skeleton.paramCount()) + " parameters");
  }
  if (skeleton.jointCount() == 0) return;
  computePose(skeleton, params.data(), buffers, buffers.world.data());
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
  if (scratch.lanes.size() != batchLaneFloats(skeleton)) {
    throw std::invalid_argument("computeWorldTransformsBatch: buffers hold " + std::to_string(scratch.lanes.size()) +
                                " batch lane floats; the skeleton needs " + std::to_string(batchLaneFloats(skeleton)));
  }
  if (poses == 0 || jointCount == 0) return;
  float* lanes = scratch.lanes.data();
  lanes += (64 - reinterpret_cast<std::uintptr_t>(lanes) % 64) % 64 / sizeof(float);
  HWY_DYNAMIC_DISPATCH(fk_kernels::ComputeBatch)(skeleton.fkJoints().data(), skeleton.jointCount(), params.data(),
                                                 skeleton.paramCount(), poses, &world.data()[0][0][0], lanes);
}

// ---------------------------------------------------------------------------------------------
// Choosing the target.

namespace {

std::int64_t gForced = 0;  // the target forceFkTarget chose, 0 for none

FkTarget describe(std::int64_t bits) { return FkTarget{bits, hwy::TargetName(bits)}; }

}  // namespace

std::vector<FkTarget> supportedFkTargets() {
  // Lift a forced target while asking, so the list has everything this CPU and this build have.
  hwy::SetSupportedTargetsForTest(0);
  std::vector<FkTarget> targets;
  for (std::int64_t bits : hwy::SupportedAndGeneratedTargets()) targets.push_back(describe(bits));
  if (gForced != 0) hwy::SetSupportedTargetsForTest(gForced);
  return targets;  // lower bits are wider targets, so this is widest first
}

void forceFkTarget(const FkTarget& target) {
  gForced = target.bits;
  hwy::SetSupportedTargetsForTest(target.bits);
}

void resetFkTarget() {
  gForced = 0;
  hwy::SetSupportedTargetsForTest(0);
}

FkTarget activeFkTarget() { return describe(HWY_DYNAMIC_DISPATCH(fk_kernels::KernelTarget)()); }

}  // namespace posekit

#endif  // HWY_ONCE
