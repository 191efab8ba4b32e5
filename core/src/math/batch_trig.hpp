#pragma once
// Sines and arc tangents of many floats at once, vectorized by Google Highway and dispatched at
// run time like FK (forceFkTarget chooses the target for these too). For the hot loops that
// would otherwise call std::sin or std::atan2 per value; the results agree with the standard
// library's to a few ulp (Highway's polynomials: 3 ulp for sin and atan), not bit for bit.

#include <cstdint>

namespace posekit::trig {

// out[i] = sin(x[i]) for |x[i]| up to about 39,000; `out` may alias `x`.
void sinBatch(const float* x, float* out, int count);

// out[i] = atan2(y[i], x[i]), in [-pi, pi], with std::atan2's signs (atan2(+-0, -1) = +-pi);
// atan2(0, 0) is 0.
void atan2Batch(const float* y, const float* x, float* out, int count);

// The target (a HWY_* bit) the calls dispatch to now, for the tests.
std::int64_t activeTrigTarget();

}  // namespace posekit::trig
