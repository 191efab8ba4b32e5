#pragma once
// An animation curve: one DOF's value over frames, as keys with an interpolation per segment.
//
// A key's `interp` shapes the segment that follows it (the last key's is kept but unused):
//   Step    holds the key's value until the next key.
//   Linear  a straight line to the next key.
//   Cubic   Hermite with automatic tangents that never overshoot (monotone, as PCHIP /
//           Fritsch-Carlson with Brodlie's weights): a key that is a local minimum or maximum, and
//           the first and last keys, get slope 0; a key between a rise and a rise gets the weighted
//           harmonic mean of the two neighbouring slopes. The curve stays within its two keys.
//   Bezier  the 2D cubic Bezier P0 = (f0, v0), P1 = P0 + out0, P2 = (f1, v1) + in1, P3 = (f1, v1),
//           evaluated by solving x(t) = frame for t, then y(t). Handle frame offsets are clamped
//           to the segment (out.frame in [0, f1 - f0], in.frame in [-(f1 - f0), 0]) so x(t) is
//           monotone. Zero handles (the default) give a straight line.
// The tangents come from the neighbouring keys whatever their segments' interpolation.
//
// Frames are doubles (fractional allowed); values are radians or metres, like a Pose.
//
// A curve is either keyed (the keys above) or sampled: one float per whole frame from a first
// frame on (frame step 1), linear between samples, as BVH and other per-frame data come. A sampled
// curve holds no Key structs: its samples sit in one shared, immutable buffer, so copies of the
// curve (undo snapshots, the editor's working copy) share it. Read either kind through keyCount()
// and key(i) (a sample reads as a Linear key with zero handles); keys() is the keyed curve's keys
// and empty for a sampled one. A sampled curve evaluates bit for bit like the keyed Linear curve
// of the same values on frames first, first + 1, ... (toKeyed()).

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace posekit {

// Two frames closer than this are the same frame (a key "at" a frame, the current frame).
inline constexpr double kFrameTolerance = 1e-6;

enum class Interpolation : std::uint8_t { Step, Linear, Cubic, Bezier };

inline constexpr std::array<Interpolation, 4> kAllInterpolations = {
    Interpolation::Step, Interpolation::Linear, Interpolation::Cubic, Interpolation::Bezier};

// "step", "linear", "cubic", "bezier"; parse returns nullopt for anything else.
std::string_view toString(Interpolation interp);
std::optional<Interpolation> parseInterpolation(std::string_view text);

// Outside its first and last keys a curve either holds the end value, or repeats the key range
// (frame f outside [first, last] reads the curve at first + ((f - first) mod (last - first))).
enum class Extrapolation : std::uint8_t { Hold, Cycle };

inline constexpr std::array<Extrapolation, 2> kAllExtrapolations = {Extrapolation::Hold,
                                                                    Extrapolation::Cycle};

// `frame` moved by whole periods (last - first) into [first, last]: what Cycle reads at a frame
// outside its keys. Needs first < last and a finite frame.
double cycleFrame(double frame, double first, double last);

std::string_view toString(Extrapolation extrapolation);  // "hold", "cycle"
std::optional<Extrapolation> parseExtrapolation(std::string_view text);

// A Bezier handle as an offset from its key: frames and value units (radians or metres).
struct Handle {
  double frame = 0.0;
  float value = 0.0f;
  bool operator==(const Handle&) const = default;
};

struct Key {
  double frame = 0.0;
  float value = 0.0f;
  Interpolation interp = Interpolation::Linear;  // of the segment from this key to the next
  Handle in;   // Bezier: the incoming handle, used when the segment before this key is Bezier
  Handle out;  // Bezier: the outgoing handle, used when this key's own segment is Bezier
  bool operator==(const Key&) const = default;
};

class Curve {
 public:
  // Needs at least one key, finite numbers and strictly increasing frames; throws
  // std::invalid_argument naming the first offending key otherwise.
  explicit Curve(std::vector<Key> keys, Extrapolation extrapolation = Extrapolation::Hold);

  // A sampled curve: samples[i] at frame firstFrame + i. Needs at least one sample, finite
  // numbers; throws std::invalid_argument naming the first offending sample otherwise.
  static Curve sampled(double firstFrame, std::vector<float> samples,
                       Extrapolation extrapolation = Extrapolation::Hold);
  // The same, sharing a buffer (not copied; the caller must not change it afterwards).
  static Curve sampled(double firstFrame, std::shared_ptr<const std::vector<float>> samples,
                       Extrapolation extrapolation = Extrapolation::Hold);

  bool isSampled() const { return samples_ != nullptr; }
  // A sampled curve's values, one per frame from firstFrame(); empty for a keyed curve.
  std::span<const float> samples() const {
    return samples_ ? std::span<const float>(*samples_) : std::span<const float>();
  }
  // The shared buffer of a sampled curve (nullptr for a keyed one): equal pointers, equal samples.
  const std::shared_ptr<const std::vector<float>>& sampleBuffer() const { return samples_; }

  // The keys of a keyed curve; empty for a sampled curve (use keyCount and key).
  std::span<const Key> keys() const { return keys_; }
  // Keys of either kind: a sample i reads as Key{firstFrame + i, value, Linear}.
  std::size_t keyCount() const { return samples_ ? samples_->size() : keys_.size(); }
  Key key(std::size_t i) const {
    if (!samples_) return keys_[i];
    return Key{sampleStart_ + static_cast<double>(i), (*samples_)[i], Interpolation::Linear, {}, {}};
  }
  double keyFrame(std::size_t i) const { return samples_ ? sampleStart_ + static_cast<double>(i) : frames_[i]; }
  float keyValue(std::size_t i) const { return samples_ ? (*samples_)[i] : keys_[i].value; }
  Interpolation keyInterpolation(std::size_t i) const { return samples_ ? Interpolation::Linear : keys_[i].interp; }

  // The keyed curve of the same keys (for a sampled one: a Linear key per sample); a keyed curve
  // is returned as it is.
  Curve toKeyed() const;
  // A keyed Linear curve through as few of the keys as keep every key within `tolerance` (value
  // units) of it (greedy: each segment reaches as far as it can); the first and last keys stay.
  // For a sampled curve or a keyed one whose keys are all Linear; others are returned as they are.
  Curve reduced(float tolerance) const;

  Extrapolation extrapolation() const { return extrapolation_; }
  double firstFrame() const { return samples_ ? sampleStart_ : frames_.front(); }
  double lastFrame() const {
    return samples_ ? sampleStart_ + static_cast<double>(samples_->size() - 1) : frames_.back();
  }

  // The value at `frame`. A NaN frame gives the first key's value.
  float evaluate(double frame) const;
  // The same value, bit for bit; `hint` (any int, start with 0) is where the last call's segment
  // was and is updated, so calls in frame order find their segment in constant time.
  float evaluate(double frame, int& hint) const;

  // The index of the last key at or before `frame` (no extrapolation), or -1 before the first.
  // `hint` as above.
  int keyAtOrBefore(double frame, int& hint) const;

  // How many keys lie before `frame` by more than kFrameTolerance: the index of the first key at
  // or after it. keysThrough: how many lie before it or at it (within the tolerance), the index of
  // the first key after it. Binary searches: a sampled curve has a key every frame.
  std::size_t keysBefore(double frame) const;
  std::size_t keysThrough(double frame) const;

  // The cubic tangent at key i, in value units per frame (0 for a sampled curve).
  float autoSlope(int i) const { return samples_ ? 0.0f : slopes_[i]; }

  // Same kind, keys or samples (and first frame) and extrapolation; a sampled curve never equals
  // a keyed one, even with the same values (compare toKeyed() for that).
  bool operator==(const Curve& other) const;

 private:
  Curve() = default;
  float evaluateInRange(double frame, int& hint) const;  // frame within [first, last]
  float evaluateSampled(double frame) const;
  float evaluateSegment(int i, double frame) const;      // frame within [keys[i], keys[i + 1]]

  std::vector<Key> keys_;
  std::vector<double> frames_;  // keys_[i].frame, packed for searching
  std::vector<float> slopes_;   // cubic auto tangents, per key
  Extrapolation extrapolation_ = Extrapolation::Hold;
  // Sampled curves: the values from sampleStart_ on (keys_, frames_ and slopes_ stay empty).
  std::shared_ptr<const std::vector<float>> samples_;
  double sampleStart_ = 0.0;
};

}  // namespace posekit
