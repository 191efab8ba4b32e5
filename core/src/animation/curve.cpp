#include "posekit/animation/curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "posekit/text/number_text.hpp"

namespace posekit {
namespace {

constexpr std::array<std::string_view, 4> kInterpolationNames = {"step", "linear", "cubic", "bezier"};
constexpr std::array<std::string_view, 2> kExtrapolationNames = {"hold", "cycle"};

[[noreturn]] void badKey(std::size_t i, const std::string& what) {
  throw std::invalid_argument("Curve: keys[" + std::to_string(i) + "]" + what);
}

// Fritsch-Carlson monotone tangents with Brodlie's weights (the PCHIP rule): zero at the ends and
// at extremes, otherwise a weighted harmonic mean of the neighbouring secants. The mean is at most
// three times the smaller secant, which keeps each Hermite segment monotone, so it never
// overshoots its two keys.
std::vector<float> autoSlopes(const std::vector<Key>& keys) {
  std::vector<float> slopes(keys.size(), 0.0f);
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const double h0 = keys[i].frame - keys[i - 1].frame;
    const double h1 = keys[i + 1].frame - keys[i].frame;
    const double d0 = (static_cast<double>(keys[i].value) - keys[i - 1].value) / h0;
    const double d1 = (static_cast<double>(keys[i + 1].value) - keys[i].value) / h1;
    if (d0 * d1 <= 0.0) continue;  // a local extreme or a flat side: flat tangent
    const double w0 = 2.0 * h1 + h0;
    const double w1 = h1 + 2.0 * h0;
    slopes[i] = static_cast<float>((w0 + w1) / (w0 / d0 + w1 / d1));
  }
  return slopes;
}

// The t in [0, 1] with x(t) = s for the normalized Bezier x(t) with control abscissae 0, a, b, 1
// (0 <= a, b <= 1, so x is monotone). Newton's method kept inside a shrinking bracket, bisecting
// whenever Newton would leave it.
double solveBezierParameter(double a, double b, double s) {
  const double c3 = 1.0 + 3.0 * a - 3.0 * b;
  const double c2 = 3.0 * b - 6.0 * a;
  const double c1 = 3.0 * a;
  double lo = 0.0;
  double hi = 1.0;
  double t = s;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double error = ((c3 * t + c2) * t + c1) * t - s;
    if (std::abs(error) < 1e-14) break;
    if (error < 0.0) lo = t; else hi = t;
    if (hi - lo < 1e-15) break;
    const double slope = (3.0 * c3 * t + 2.0 * c2) * t + c1;
    const double next = slope > 0.0 ? t - error / slope : lo - 1.0;
    t = next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  return t;
}

}  // namespace

std::string_view toString(Interpolation interp) { return kInterpolationNames[static_cast<int>(interp)]; }

std::optional<Interpolation> parseInterpolation(std::string_view text) {
  for (Interpolation interp : kAllInterpolations) {
    if (toString(interp) == text) return interp;
  }
  return std::nullopt;
}

std::string_view toString(Extrapolation extrapolation) {
  return kExtrapolationNames[static_cast<int>(extrapolation)];
}

std::optional<Extrapolation> parseExtrapolation(std::string_view text) {
  for (Extrapolation extrapolation : kAllExtrapolations) {
    if (toString(extrapolation) == text) return extrapolation;
  }
  return std::nullopt;
}

Curve::Curve(std::vector<Key> keys, Extrapolation extrapolation)
    : keys_(std::move(keys)), extrapolation_(extrapolation) {
  if (keys_.empty()) throw std::invalid_argument("Curve: no keys; a curve needs at least one");
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const Key& key = keys_[i];
    if (!std::isfinite(key.frame)) badKey(i, ".frame is not finite");
    if (!std::isfinite(key.value)) badKey(i, ".value is not finite");
    if (!std::isfinite(key.in.frame) || !std::isfinite(key.in.value) || !std::isfinite(key.out.frame) ||
        !std::isfinite(key.out.value)) {
      badKey(i, ": a handle is not finite");
    }
    if (i > 0 && !(key.frame > keys_[i - 1].frame)) {
      badKey(i, ".frame " + formatForMessage(key.frame) + " is not after keys[" + std::to_string(i - 1) +
                    "].frame " + formatForMessage(keys_[i - 1].frame));
    }
  }
  frames_.reserve(keys_.size());
  for (const Key& key : keys_) frames_.push_back(key.frame);
  slopes_ = autoSlopes(keys_);
}

Curve Curve::sampled(double firstFrame, std::vector<float> samples, Extrapolation extrapolation) {
  return sampled(firstFrame, std::make_shared<const std::vector<float>>(std::move(samples)), extrapolation);
}

Curve Curve::sampled(double firstFrame, std::shared_ptr<const std::vector<float>> samples,
                     Extrapolation extrapolation) {
  if (!std::isfinite(firstFrame)) throw std::invalid_argument("Curve: the first sample's frame is not finite");
  if (samples == nullptr || samples->empty()) {
    throw std::invalid_argument("Curve: no samples; a sampled curve needs at least one");
  }
  const auto bad = std::find_if(samples->begin(), samples->end(), [](float v) { return !std::isfinite(v); });
  if (bad != samples->end()) {
    throw std::invalid_argument("Curve: samples[" + std::to_string(bad - samples->begin()) + "] is not finite");
  }
  Curve curve;
  curve.extrapolation_ = extrapolation;
  curve.samples_ = std::move(samples);
  curve.sampleStart_ = firstFrame;
  return curve;
}

Curve Curve::toKeyed() const {
  if (!samples_) return *this;
  std::vector<Key> keys;
  keys.reserve(samples_->size());
  for (std::size_t i = 0; i < samples_->size(); ++i) keys.push_back(key(i));
  return Curve(std::move(keys), extrapolation_);
}

Curve Curve::reduced(float tolerance) const {
  const std::size_t n = keyCount();
  for (std::size_t i = 0; i < n; ++i) {
    if (keyInterpolation(i) != Interpolation::Linear) return *this;
  }
  // Greedy, in one pass (the "swing door"): from the last kept key a, the lines through a that
  // pass within tolerance of every key so far have slopes in [low, high]; the segment reaches on
  // while the line to the next key has such a slope.
  std::vector<Key> keys;
  keys.push_back(key(0));
  std::size_t a = 0;
  while (a + 1 < n) {
    const double fa = keyFrame(a), va = keyValue(a);
    double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
    std::size_t b = a + 1;
    while (b + 1 < n) {
      const double df = keyFrame(b) - fa;
      low = std::max(low, (static_cast<double>(keyValue(b)) - tolerance - va) / df);
      high = std::min(high, (static_cast<double>(keyValue(b)) + tolerance - va) / df);
      const double slope = (keyValue(b + 1) - va) / (keyFrame(b + 1) - fa);
      if (!(slope >= low && slope <= high)) break;
      ++b;
    }
    Key k = key(b);
    k.in = k.out = Handle{};
    keys.push_back(k);
    a = b;
  }
  return Curve(std::move(keys), extrapolation_);
}

bool Curve::operator==(const Curve& other) const {
  if (extrapolation_ != other.extrapolation_ || isSampled() != other.isSampled()) return false;
  if (samples_) {
    return sampleStart_ == other.sampleStart_ && (samples_ == other.samples_ || *samples_ == *other.samples_);
  }
  return keys_ == other.keys_;
}

// The index i of the sample at or before `frame` (within [first, last]): first + i <= frame, and
// frame < first + i + 1 unless i is the last, with the frames rounded as a keyed curve's are.
namespace {
std::size_t sampleAtOrBefore(double first, std::size_t n, double frame) {
  const double offset = std::floor(frame - first);
  std::size_t i = offset > 0.0 ? std::min(static_cast<std::size_t>(offset), n - 1) : 0;
  while (i > 0 && first + static_cast<double>(i) > frame) --i;
  while (i + 1 < n && first + static_cast<double>(i + 1) <= frame) ++i;
  return i;
}
}  // namespace

std::size_t Curve::keysBefore(double frame) const {
  std::size_t lo = 0, hi = keyCount();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (keyFrame(mid) < frame - kFrameTolerance) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

std::size_t Curve::keysThrough(double frame) const {
  std::size_t lo = 0, hi = keyCount();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (!(frame + kFrameTolerance < keyFrame(mid))) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

int Curve::keyAtOrBefore(double frame, int& hint) const {
  if (samples_) {
    if (!(frame >= sampleStart_)) {  // also NaN
      hint = 0;
      return -1;
    }
    return hint = static_cast<int>(sampleAtOrBefore(sampleStart_, samples_->size(), frame));
  }
  const int n = static_cast<int>(frames_.size());
  if (!(frame >= frames_[0])) {  // also NaN
    hint = 0;
    return -1;
  }
  // Playback mostly stays in the hinted segment or moves to the next one.
  const int h = std::clamp(hint, 0, n - 1);
  if (frames_[h] <= frame) {
    if (h + 1 == n || frame < frames_[h + 1]) return h;
    if (h + 2 == n || frame < frames_[h + 2]) return hint = h + 1;
  }
  const auto after = std::upper_bound(frames_.begin(), frames_.end(), frame);
  return hint = static_cast<int>(after - frames_.begin()) - 1;
}

double cycleFrame(double frame, double first, double last) {
  const double period = last - first;
  double offset = std::fmod(frame - first, period);
  if (offset < 0.0) offset += period;
  if (!(offset < period)) offset = 0.0;  // -tiny + period rounded up to period
  return std::min(first + offset, last);
}

float Curve::evaluate(double frame) const {
  int hint = 0;
  return evaluate(frame, hint);
}

float Curve::evaluate(double frame, int& hint) const {
  if (samples_) return evaluateSampled(frame);
  const double first = frames_.front();
  const double last = frames_.back();
  if (frame >= first && frame <= last) return evaluateInRange(frame, hint);
  if (extrapolation_ == Extrapolation::Cycle && keys_.size() > 1 && std::isfinite(frame)) {
    return evaluateInRange(cycleFrame(frame, first, last), hint);
  }
  return frame >= last ? keys_.back().value : keys_.front().value;  // NaN reads the first key
}

// As the keyed Linear curve through the samples would, bit for bit: the same segment, the same u
// and the same arithmetic.
float Curve::evaluateSampled(double frame) const {
  const std::vector<float>& v = *samples_;
  const std::size_t n = v.size();
  const double first = sampleStart_;
  const double last = first + static_cast<double>(n - 1);
  if (!(frame >= first && frame <= last)) {
    if (extrapolation_ == Extrapolation::Cycle && n > 1 && std::isfinite(frame)) {
      frame = cycleFrame(frame, first, last);
    } else {
      return frame >= last ? v.back() : v.front();  // NaN reads the first sample
    }
  }
  const std::size_t i = sampleAtOrBefore(first, n, frame);
  const double f0 = first + static_cast<double>(i);
  if (i + 1 == n || frame == f0) return v[i];
  const double length = (first + static_cast<double>(i + 1)) - f0;
  const double u = (frame - f0) / length;
  const double v0 = v[i];
  const double v1 = v[i + 1];
  return static_cast<float>(v0 + (v1 - v0) * u);
}

float Curve::evaluateInRange(double frame, int& hint) const {
  const int i = keyAtOrBefore(frame, hint);
  if (i + 1 == static_cast<int>(keys_.size()) || frame == frames_[i]) return keys_[i].value;
  return evaluateSegment(i, frame);
}

float Curve::evaluateSegment(int i, double frame) const {
  const Key& k0 = keys_[i];
  const Key& k1 = keys_[i + 1];
  const double length = k1.frame - k0.frame;
  const double u = (frame - k0.frame) / length;
  const double v0 = k0.value;
  const double v1 = k1.value;
  switch (k0.interp) {
    case Interpolation::Step:
      return k0.value;
    case Interpolation::Linear:
      return static_cast<float>(v0 + (v1 - v0) * u);
    case Interpolation::Cubic: {
      // Hermite basis with tangents scaled from per-frame to per-segment.
      const double m0 = static_cast<double>(slopes_[i]) * length;
      const double m1 = static_cast<double>(slopes_[i + 1]) * length;
      const double u2 = u * u;
      const double u3 = u2 * u;
      const double value = (2.0 * u3 - 3.0 * u2 + 1.0) * v0 + (u3 - 2.0 * u2 + u) * m0 +
                           (3.0 * u2 - 2.0 * u3) * v1 + (u3 - u2) * m1;
      // Monotone, so within [v0, v1]: the double's rounding error is far below half a float step,
      // and both ends are floats, so the conversion cannot step outside either.
      return static_cast<float>(value);
    }
    case Interpolation::Bezier: {
      const double a = std::clamp(k0.out.frame, 0.0, length) / length;
      const double b = (length + std::clamp(k1.in.frame, -length, 0.0)) / length;
      const double t = solveBezierParameter(a, b, u);
      const double p1 = v0 + k0.out.value;
      const double p2 = v1 + k1.in.value;
      const double s = 1.0 - t;
      return static_cast<float>(s * s * s * v0 + 3.0 * s * s * t * p1 + 3.0 * s * t * t * p2 + t * t * t * v1);
    }
  }
  return k0.value;
}

}  // namespace posekit
