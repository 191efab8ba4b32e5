// batch_trig.hpp's functions, compiled once per instruction set (foreach_target.h includes this
// file again for every target), as forward_kinematics.cpp is.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "math/batch_trig.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace posekit::trig {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Calls f(d, in, out) on whole vectors, then once more on a zero-padded copy of the tail. `out` may
// be `a` or `b` (BlendQueue writes results over its inputs): each vector is loaded before its store.
template <class F>
HWY_INLINE void ForEachVector(const float* a, const float* b, float* out, int count,
                              F f) {
  const hn::ScalableTag<float> d;
  const std::size_t n = hn::Lanes(d);
  const std::size_t total = static_cast<std::size_t>(count);
  std::size_t i = 0;
  for (; i + n <= total; i += n) {
    hn::StoreU(f(d, hn::LoadU(d, a + i), b != nullptr ? hn::LoadU(d, b + i) : hn::Zero(d)), d, out + i);
  }
  if (i == total) return;
  HWY_ALIGN float tailA[hn::MaxLanes(d)] = {};
  HWY_ALIGN float tailB[hn::MaxLanes(d)] = {};
  HWY_ALIGN float result[hn::MaxLanes(d)];
  std::copy(a + i, a + total, tailA);
  if (b != nullptr) std::copy(b + i, b + total, tailB);
  hn::Store(f(d, hn::Load(d, tailA), hn::Load(d, tailB)), d, result);
  std::copy(result, result + (total - i), out + i);
}

void SinBatch(const float* x, float* out, int count) {
  ForEachVector(x, nullptr, out, count, [](auto d, auto v, auto) { return hn::Sin(d, v); });
}

// atan2 from atan of the smaller magnitude over the larger (in [0, 1]), then the octant: past the
// diagonal pi/2 - a, left of the y axis pi - a, and y's sign.
void Atan2Batch(const float* y, const float* x, float* out, int count) {
  ForEachVector(y, x, out, count, [](auto d, auto vy, auto vx) {
    const hn::RebindToSigned<decltype(d)> di;
    const auto signBit = hn::SignBit(d);
    const auto ay = hn::AndNot(signBit, vy);
    const auto ax = hn::AndNot(signBit, vx);
    const auto larger = hn::Max(ax, ay);
    const auto positive = hn::Gt(larger, hn::Zero(d));
    const auto ratio = hn::IfThenElseZero(positive, hn::Div(hn::Min(ax, ay), hn::IfThenElse(positive, larger, hn::Set(d, 1.0f))));
    auto a = hn::Atan(d, ratio);
    a = hn::IfThenElse(hn::Gt(ay, ax), hn::Sub(hn::Set(d, 1.57079632679489662f), a), a);
    const auto left = hn::RebindMask(d, hn::Lt(hn::BitCast(di, vx), hn::Zero(di)));  // x's sign bit: -0 too
    a = hn::IfThenElse(left, hn::Sub(hn::Set(d, 3.14159265358979324f), a), a);
    return hn::Or(a, hn::And(signBit, vy));
  });
}

// The target this copy was compiled for (a HWY_* bit), for the tests.
std::int64_t TrigTarget() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace posekit::trig
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace posekit::trig {
HWY_EXPORT(SinBatch);
HWY_EXPORT(Atan2Batch);
HWY_EXPORT(TrigTarget);

void sinBatch(const float* x, float* out, int count) { HWY_DYNAMIC_DISPATCH(SinBatch)(x, out, count); }

void atan2Batch(const float* y, const float* x, float* out, int count) {
  HWY_DYNAMIC_DISPATCH(Atan2Batch)(y, x, out, count);
}

std::int64_t activeTrigTarget() { return HWY_DYNAMIC_DISPATCH(TrigTarget)(); }
}  // namespace posekit::trig
#endif  // HWY_ONCE
