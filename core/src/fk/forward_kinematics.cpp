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
// one glm::mat4 per pose and joint inside the call.

using DB = hn::CappedTag<float, kMaxBatchLanes>;
using VB = hn::Vec<DB>;

// The 3x4 part of an affine matrix: m[column][row]; the last row is (0 0 0 1).
struct SoaMat {
  VB m[4][3];
};

template <int Axis>
HWY_INLINE void TurnSoa(SoaMat& t, VB s, VB c) {
  constexpr int a = (Axis + 1) % 3, b = (Axis + 2) % 3;
  for (int r = 0; r < 3; ++r) {
    const VB colA = t.m[a][r], colB = t.m[b][r];
    t.m[a][r] = c * colA + s * colB;
    t.m[b][r] = c * colB - s * colA;
  }
}

template <int First, int Middle, int Last>
HWY_INLINE void TurnEulerSoa(SoaMat& t, const VB* s, const VB* c) {
  TurnSoa<Last>(t, s[Last], c[Last]);
  TurnSoa<Middle>(t, s[Middle], c[Middle]);
  TurnSoa<First>(t, s[First], c[First]);
}

HWY_INLINE void TurnEulerSoa(SoaMat& t, EulerOrder order, const VB* s, const VB* c) {
  switch (order) {
    case EulerOrder::XYZ: TurnEulerSoa<0, 1, 2>(t, s, c); break;
    case EulerOrder::XZY: TurnEulerSoa<0, 2, 1>(t, s, c); break;
    case EulerOrder::YXZ: TurnEulerSoa<1, 0, 2>(t, s, c); break;
    case EulerOrder::YZX: TurnEulerSoa<1, 2, 0>(t, s, c); break;
    case EulerOrder::ZXY: TurnEulerSoa<2, 0, 1>(t, s, c); break;
    case EulerOrder::ZYX: TurnEulerSoa<2, 1, 0>(t, s, c); break;
  }
}

// The joint's `count` parameters for every lane (from `q`, one vector per parameter), and the
// sines and cosines of those that are angles (from `angleFrom` on). `checked`: some lane of some
// parameter may be out of SinCos' range, so those lanes are redone with std::sin and std::cos.
struct JointValues {
  VB q[kMaxParamsPerJoint];
  VB s[kMaxParamsPerJoint];
  VB c[kMaxParamsPerJoint];
};

HWY_INLINE void GatherJoint(const float* HWY_RESTRICT q, int count, int angleFrom, bool checked, JointValues& v) {
  const DB d;
  VB outOfRange = hn::Zero(d);
  for (int k = 0; k < count; ++k) {
    v.q[k] = hn::Load(d, q + k * hn::Lanes(d));
    if (k < angleFrom) continue;
    if (HWY_UNLIKELY(checked)) {
      SinCos<true>(d, v.q[k], v.s[k], v.c[k], outOfRange);
    } else {
      SinCos<false>(d, v.q[k], v.s[k], v.c[k], outOfRange);
    }
  }
  if (checked && HWY_UNLIKELY(!hn::AllTrue(d, hn::Eq(outOfRange, hn::Zero(d))))) {
    HWY_ALIGN float x[kMaxBatchLanes], sv[kMaxBatchLanes], cv[kMaxBatchLanes];
    for (int k = angleFrom; k < count; ++k) {
      hn::Store(v.q[k], d, x);
      hn::Store(v.s[k], d, sv);
      hn::Store(v.c[k], d, cv);
      for (std::size_t l = 0; l < hn::Lanes(d); ++l) {
        if (!(std::abs(x[l]) <= 8192.0f)) {
          sv[l] = std::sin(x[l]);
          cv[l] = std::cos(x[l]);
        }
      }
      v.s[k] = hn::Load(d, sv);
      v.c[k] = hn::Load(d, cv);
    }
  }
}

// parentFromJoint = T0 * M(q), entry by entry as LocalMatrix computes it.
HWY_INLINE SoaMat LocalSoa(const FkJoint& joint, const float* HWY_RESTRICT q, bool checked) {
  const DB d;
  SoaMat t;
  for (int k = 0; k < 4; ++k) {
    for (int r = 0; r < 3; ++r) t.m[k][r] = hn::Set(d, joint.rest[4 * k + r]);
  }
  const VB ax = hn::Set(d, joint.axis[0]), ay = hn::Set(d, joint.axis[1]), az = hn::Set(d, joint.axis[2]);
  JointValues v;
  switch (joint.motion) {
    case FkMotion::Fixed:
      break;
    case FkMotion::RevoluteX:
      GatherJoint(q, 1, 0, checked, v);
      TurnSoa<0>(t, ax * v.s[0], v.c[0]);
      break;
    case FkMotion::RevoluteY:
      GatherJoint(q, 1, 0, checked, v);
      TurnSoa<1>(t, ay * v.s[0], v.c[0]);
      break;
    case FkMotion::RevoluteZ:
      GatherJoint(q, 1, 0, checked, v);
      TurnSoa<2>(t, az * v.s[0], v.c[0]);
      break;
    case FkMotion::Revolute: {
      GatherJoint(q, 1, 0, checked, v);
      const VB s = v.s[0], c = v.c[0];
      const VB k = hn::Set(d, 1.0f) - c;
      const VB coef[3][3] = {
          {c + k * ax * ax, k * ax * ay + s * az, k * ax * az - s * ay},
          {k * ax * ay - s * az, c + k * ay * ay, k * ay * az + s * ax},
          {k * ax * az + s * ay, k * ay * az - s * ax, c + k * az * az},
      };
      const SoaMat r = t;
      for (int col = 0; col < 3; ++col) {
        for (int row = 0; row < 3; ++row) {
          t.m[col][row] = r.m[0][row] * coef[col][0] + r.m[1][row] * coef[col][1] + r.m[2][row] * coef[col][2];
        }
      }
      break;
    }
    case FkMotion::Prismatic:
      GatherJoint(q, 1, 1, checked, v);
      for (int r = 0; r < 3; ++r) {
        t.m[3][r] = t.m[3][r] + (t.m[0][r] * ax + t.m[1][r] * ay + t.m[2][r] * az) * v.q[0];
      }
      break;
    case FkMotion::Spherical:
      GatherJoint(q, 3, 0, checked, v);
      TurnEulerSoa(t, joint.order, v.s, v.c);
      break;
    case FkMotion::Free:
      GatherJoint(q, 6, 3, checked, v);
      for (int r = 0; r < 3; ++r) {
        t.m[3][r] = t.m[3][r] + (t.m[0][r] * v.q[0] + t.m[1][r] * v.q[1] + t.m[2][r] * v.q[2]);
      }
      TurnEulerSoa(t, joint.order, v.s + 3, v.c + 3);
      break;
  }
  return t;
}

// world = parent * local, as MultiplyAffine sums it: (p0 l0 + p1 l1) + (p2 l2 + p3 l3), where
// l3 is 0 for the rotation columns (adding p3 * 0 changes nothing) and 1 for the translation.
HWY_INLINE SoaMat MultiplySoa(const VB* HWY_RESTRICT parent, const SoaMat& l) {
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

// Writes lane l's matrix (with its last row 0 0 0 1) to out + l * stride floats, for l < valid.
HWY_INLINE void StoreTransposed(const SoaMat& w, float* HWY_RESTRICT out, std::size_t stride, std::size_t valid) {
  const DB d;
#if HWY_TARGET == HWY_SCALAR
  (void)valid;
  for (int k = 0; k < 4; ++k) {
    for (int r = 0; r < 3; ++r) out[4 * k + r] = hn::GetLane(w.m[k][r]);
    out[4 * k + 3] = k == 3 ? 1.0f : 0.0f;
  }
  (void)stride;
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
#if HWY_TARGET <= HWY_AVX3
    const VB t0 = hn::ConcatLowerLower(d, v[2], v[0]), t1 = hn::ConcatLowerLower(d, v[3], v[1]);
    const VB t2 = hn::ConcatUpperUpper(d, v[2], v[0]), t3 = hn::ConcatUpperUpper(d, v[3], v[1]);
    const VB lanes[4] = {hn::OddEvenBlocks(hn::SwapAdjacentBlocks(t1), t0), hn::OddEvenBlocks(t1, hn::SwapAdjacentBlocks(t0)),
                         hn::OddEvenBlocks(hn::SwapAdjacentBlocks(t3), t2), hn::OddEvenBlocks(t3, hn::SwapAdjacentBlocks(t2))};
    for (std::size_t b = 0; b < 4; ++b) {
      if (4 * b + k < valid) hn::StoreU(lanes[b], d, out + (4 * b + k) * stride);
    }
#elif HWY_TARGET == HWY_AVX2
    if (k < valid) {
      hn::StoreU(hn::ConcatLowerLower(d, v[1], v[0]), d, out + k * stride);
      hn::StoreU(hn::ConcatLowerLower(d, v[3], v[2]), d, out + k * stride + 8);
    }
    if (4 + k < valid) {
      hn::StoreU(hn::ConcatUpperUpper(d, v[1], v[0]), d, out + (4 + k) * stride);
      hn::StoreU(hn::ConcatUpperUpper(d, v[3], v[2]), d, out + (4 + k) * stride + 8);
    }
#else
    if (k < valid) {
      for (int col = 0; col < 4; ++col) hn::StoreU(v[col], d, out + k * stride + 4 * col);
    }
#endif
  }
#endif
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

// Whether all `count` parameter vectors at `q` are within SinCos' range, none NaN.
HWY_INLINE bool AllInRange(const float* HWY_RESTRICT q, std::size_t count) {
  const DB d;
  const VB limit = hn::Set(d, 8192.0f), one = hn::Set(d, 1.0f);
  VB outOfRange = hn::Zero(d);
  for (std::size_t p = 0; p < count; ++p) {
    outOfRange = hn::Or(outOfRange, hn::AndNot(hn::VecFromMask(d, hn::Abs(hn::Load(d, q + p * hn::Lanes(d))) <= limit), one));
  }
  return hn::AllTrue(d, hn::Eq(outOfRange, hn::Zero(d)));
}

// `lanes` holds (jointCount * 12 + paramCount) * kMaxBatchLanes floats, aligned for the widest
// vector: every joint's world matrix for the poses in flight, 12 vectors per joint (entry
// 3 * column + row), then their parameters, one vector per parameter.
void ComputeBatch(const FkJoint* HWY_RESTRICT joints, int jointCount, const float* HWY_RESTRICT params,
                  int paramCount, std::size_t poses, float* HWY_RESTRICT world, float* HWY_RESTRICT lanes) {
  const DB d;
  const std::size_t n = hn::Lanes(d);
  const std::size_t stride = 16 * static_cast<std::size_t>(jointCount);
  const std::size_t count = static_cast<std::size_t>(paramCount);
  float* HWY_RESTRICT q = lanes + static_cast<std::size_t>(jointCount) * 12 * n;
  for (std::size_t first = 0; first < poses; first += n) {
    const std::size_t valid = poses - first < n ? poses - first : n;
    // The poses' parameters, transposed: lanes past the last pose repeat it.
    TransposeParams(params + first * count, count, valid, n, q);
    float* out = world + first * stride;
    // Every parameter within SinCos' range (and none NaN), the common case: no checks per angle.
    const bool inRange = AllInRange(q, count);
    for (int i = 0; i < jointCount; ++i) {
      const FkJoint& joint = joints[i];
      const SoaMat local = LocalSoa(joint, q + static_cast<std::size_t>(joint.firstParam) * n, !inRange);
      float* entries = lanes + static_cast<std::size_t>(i) * 12 * n;
      SoaMat w;
      if (joint.parent == kNoParent) {
        w = local;
      } else {
        VB parent[12];
        const float* p = lanes + static_cast<std::size_t>(joint.parent) * 12 * n;
        for (int e = 0; e < 12; ++e) parent[e] = hn::Load(d, p + e * n);
        w = MultiplySoa(parent, local);
      }
      for (int k = 0; k < 4; ++k) {
        for (int r = 0; r < 3; ++r) hn::Store(w.m[k][r], d, entries + (3 * k + r) * n);
      }
      StoreTransposed(w, out + 16 * static_cast<std::size_t>(i), stride, valid);
    }
  }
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

// The batch scratch: 12 floats per joint and lane, one per parameter and lane, and room to align
// it to 64 bytes.
std::size_t batchLaneFloats(const Skeleton& skeleton) {
  return (static_cast<std::size_t>(skeleton.jointCount()) * 12 + static_cast<std::size_t>(skeleton.paramCount())) *
             fk_kernels::kMaxBatchLanes + 16;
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
