// Sampled curves (one float per frame): values worked out by hand, bit-for-bit agreement with the
// keyed Linear curve of the same values (evaluate, hints, keyAtOrBefore, extrapolation), shared
// buffers, refused input, key reduction, and the Euler filter's float-buffer pass agreeing with
// its keyed pass.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/animation/animation.hpp"
#include "posekit/animation/curve.hpp"
#include "posekit/animation/euler_tools.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

// The keyed curve the sampled one stands for, built here from the values (not by toKeyed).
Curve keyedLinear(double first, const std::vector<float>& values, Extrapolation extrapolation) {
  std::vector<Key> keys;
  for (std::size_t i = 0; i < values.size(); ++i) {
    keys.push_back(Key{first + static_cast<double>(i), values[i], Interpolation::Linear, {}, {}});
  }
  return Curve(std::move(keys), extrapolation);
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string sampledMessage(std::vector<float> values) {
  try {
    (void)Curve::sampled(0.0, std::move(values));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST_CASE("sampled curve: values at and between samples and outside them, by hand") {
  const Curve hold = Curve::sampled(10.0, std::vector<float>{1.0f, 3.0f, 2.0f});
  CHECK(hold.isSampled());
  CHECK(hold.firstFrame() == 10.0);
  CHECK(hold.lastFrame() == 12.0);
  CHECK(hold.evaluate(10.0) == 1.0f);
  CHECK(hold.evaluate(10.5) == 2.0f);
  CHECK(hold.evaluate(11.0) == 3.0f);
  CHECK(hold.evaluate(11.25) == 2.75f);
  CHECK(hold.evaluate(12.0) == 2.0f);
  CHECK(hold.evaluate(9.0) == 1.0f);
  CHECK(hold.evaluate(100.0) == 2.0f);
  CHECK(hold.evaluate(std::numeric_limits<double>::quiet_NaN()) == 1.0f);
  const Curve cycle = Curve::sampled(10.0, std::vector<float>{1.0f, 3.0f, 2.0f}, Extrapolation::Cycle);
  CHECK(cycle.evaluate(13.0) == 3.0f);  // 13 reads 11
  CHECK(cycle.evaluate(9.5) == 2.5f);   // 9.5 reads 11.5
  CHECK(Curve::sampled(0.0, std::vector<float>{4.0f}).evaluate(7.0) == 4.0f);
}

TEST_CASE("sampled curve: reads as Linear keys without handles, and keys() is empty") {
  const Curve c = Curve::sampled(2.5, std::vector<float>{0.5f, -1.0f});
  CHECK(c.keys().empty());
  REQUIRE(c.keyCount() == 2);
  CHECK(c.key(1) == Key{3.5, -1.0f, Interpolation::Linear, {}, {}});
  CHECK(c.keyFrame(0) == 2.5);
  CHECK(c.keyValue(1) == -1.0f);
  CHECK((c.keyInterpolation(0) == Interpolation::Linear));
  CHECK(c.samples().size() == 2);
  CHECK(c.autoSlope(0) == 0.0f);
  const Curve keyed = c.toKeyed();
  CHECK_FALSE(keyed.isSampled());
  CHECK(keyed == keyedLinear(2.5, {0.5f, -1.0f}, Extrapolation::Hold));
  CHECK_FALSE(keyed == c);  // another kind, even with the same values
}

TEST_CASE("sampled curve: bit for bit the keyed Linear curve of the same values, in and outside the range") {
  std::mt19937 rng(1312);
  std::uniform_real_distribution<float> value(-3.0f, 3.0f);
  for (const double first : {0.0, -7.0, 2.5}) {
    for (const Extrapolation extrapolation : kAllExtrapolations) {
      CAPTURE(first);
      std::vector<float> values(257);
      for (float& v : values) v = value(rng);
      const Curve sampled = Curve::sampled(first, values, extrapolation);
      const Curve keyed = keyedLinear(first, values, extrapolation);
      std::uniform_real_distribution<double> frame(first - 300.0, first + 560.0);
      int sampledHint = 0, keyedHint = 0, mismatches = 0, keyMismatches = 0;
      for (int i = 0; i < 20000; ++i) {
        const double f = i % 4 == 0 ? std::floor(frame(rng)) : frame(rng);
        mismatches += sameBits(sampled.evaluate(f), keyed.evaluate(f)) ? 0 : 1;
        mismatches += sameBits(sampled.evaluate(f, sampledHint), keyed.evaluate(f, keyedHint)) ? 0 : 1;
        int h1 = 0, h2 = 0;
        keyMismatches += sampled.keyAtOrBefore(f, h1) == keyed.keyAtOrBefore(f, h2) ? 0 : 1;
      }
      // In frame order with hints, as playback reads.
      for (double f = first - 2.0; f < first + 260.0; f += 0.37) {
        mismatches += sameBits(sampled.evaluate(f, sampledHint), keyed.evaluate(f, keyedHint)) ? 0 : 1;
      }
      CHECK(mismatches == 0);
      CHECK(keyMismatches == 0);
    }
  }
}

TEST_CASE("sampled curve: copies share the sample buffer, and equality compares values") {
  const Curve a = Curve::sampled(0.0, std::vector<float>(100000, 0.25f));
  const Curve b = a;  // NOLINT(performance-unnecessary-copy-initialization): the copy is the point
  CHECK(b.sampleBuffer() == a.sampleBuffer());
  CHECK(b.samples().data() == a.samples().data());
  CHECK(a == Curve::sampled(0.0, std::vector<float>(100000, 0.25f)));
  CHECK_FALSE(a == Curve::sampled(1.0, std::vector<float>(100000, 0.25f)));
  CHECK_FALSE(a == Curve::sampled(0.0, std::vector<float>(100000, 0.25f), Extrapolation::Cycle));
}

TEST_CASE("sampled curve: refuses no samples, non-finite samples (naming the first) and a non-finite first frame") {
  CHECK(sampledMessage({}) == "Curve: no samples; a sampled curve needs at least one");
  CHECK(sampledMessage({0.0f, 1.0f, std::numeric_limits<float>::infinity(), std::nanf("")}) ==
        "Curve: samples[2] is not finite");
  CHECK_THROWS_AS((void)Curve::sampled(std::numeric_limits<double>::infinity(), std::vector<float>{1.0f}),
                  std::invalid_argument);
  CHECK_THROWS_AS((void)Curve::sampled(0.0, std::shared_ptr<const std::vector<float>>()), std::invalid_argument);
}

TEST_CASE("sampled curve: reduced keeps every sample within the tolerance with fewer keys") {
  std::vector<float> line(1000);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 0.5f + 0.125f * static_cast<float>(i);
  const Curve straight = Curve::sampled(0.0, line).reduced(1e-4f);
  REQUIRE(straight.keyCount() == 2);
  CHECK(straight.keys()[0].frame == 0.0);
  CHECK(straight.keys()[1].frame == 999.0);
  CHECK(straight.keys()[1].value == line.back());

  std::vector<float> wave(1200);
  for (std::size_t i = 0; i < wave.size(); ++i) wave[i] = std::sin(static_cast<float>(i) * 0.005f);
  const Curve reduced = Curve::sampled(0.0, wave, Extrapolation::Cycle).reduced(1e-3f);
  CHECK((reduced.extrapolation() == Extrapolation::Cycle));
  CHECK(reduced.keyCount() < wave.size() / 4);
  CHECK(reduced.keyCount() > 10);
  float worst = 0.0f;
  for (std::size_t i = 0; i < wave.size(); ++i) worst = std::max(worst, std::abs(reduced.evaluate(static_cast<double>(i)) - wave[i]));
  CHECK(worst <= 1e-3f + 1e-6f);
}

TEST_CASE("sampled curve: the Euler filter's pass over samples gives the keyed pass's values") {
  const Skeleton human = test::makeHuman();
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> angle(-3.1f, 3.1f);
  Animation sampled(human, 30.0, 0.0, 199.0);
  Animation keyed(human, 30.0, 0.0, 199.0);
  for (JointIndex j = 0; j < human.jointCount(); ++j) {
    const int e = human.joint(j).eulerParam();
    if (e < 0) continue;
    for (int a = 0; a < 3; ++a) {
      if (j % 3 == 1 && a == 1) continue;  // some joints with an unanimated angle
      std::vector<float> values(200);
      // Smooth turns with jumps of a whole turn and flips, as exporters wrap angles.
      for (std::size_t f = 0; f < values.size(); ++f) {
        const float smooth = 0.04f * static_cast<float>(f) * (a + 1.0f) + 0.1f * angle(rng);
        values[f] = std::remainder(smooth, 2.0f * test::kPiF);
      }
      sampled.setCurve(e + a, Curve::sampled(0.0, values));
      keyed.setCurve(e + a, keyedLinear(0.0, values, Extrapolation::Hold));
    }
  }
  const EulerFilterResult fromSamples = filterEuler(human, sampled);
  const EulerFilterResult fromKeys = filterEuler(human, keyed);
  CHECK(fromSamples.keysChanged > 0);
  CHECK(fromSamples.keysChanged == fromKeys.keysChanged);
  CHECK(fromSamples.keysAdded == fromKeys.keysAdded);
  CHECK(fromSamples.jointsChanged == fromKeys.jointsChanged);
  REQUIRE(sampled.channels().size() == keyed.channels().size());
  int differ = 0;
  for (std::size_t c = 0; c < sampled.channels().size(); ++c) {
    const Curve& s = sampled.channels()[c].curve;
    const Curve& k = keyed.channels()[c].curve;
    CHECK(s.isSampled());
    REQUIRE(s.keyCount() == k.keyCount());
    for (std::size_t i = 0; i < s.keyCount(); ++i) differ += s.key(i) == k.key(i) ? 0 : 1;
  }
  CHECK(differ == 0);
}
