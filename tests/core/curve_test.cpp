// Animation curves: each interpolation at and between keys (values worked out by hand), cubic
// never overshooting, Bezier handles, extrapolation, hints, and refused key lists.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/animation/curve.hpp"

using namespace posekit;

namespace {

Key key(double frame, float value, Interpolation interp = Interpolation::Linear, Handle in = {}, Handle out = {}) {
  return Key{frame, value, interp, in, out};
}

std::string invalidArgumentMessage(const std::vector<Key>& keys) {
  try {
    Curve curve(keys);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST_CASE("curve: step holds each key's value until the next key") {
  const Curve curve({key(0, 1, Interpolation::Step), key(10, 5, Interpolation::Step), key(20, -2)});
  CHECK(curve.evaluate(0) == 1.0f);
  CHECK(curve.evaluate(5) == 1.0f);
  CHECK(curve.evaluate(9.999) == 1.0f);
  CHECK(curve.evaluate(10) == 5.0f);
  CHECK(curve.evaluate(19.5) == 5.0f);
  CHECK(curve.evaluate(20) == -2.0f);
}

TEST_CASE("curve: linear runs straight between keys, fractional frames included") {
  const Curve curve({key(0, 0), key(10, 10), key(20, 0), key(20.5, 1), key(22.5, 3)});
  CHECK(curve.evaluate(2.5) == 2.5f);
  CHECK(curve.evaluate(10) == 10.0f);
  CHECK(curve.evaluate(15) == 5.0f);
  CHECK(curve.evaluate(17.5) == 2.5f);
  CHECK(curve.evaluate(20.25) == 0.5f);
  CHECK(curve.evaluate(21.5) == 2.0f);
}

TEST_CASE("curve: cubic through a peak has flat tangents and eases like smoothstep") {
  // Key 1 is a maximum and keys 0 and 2 are the ends: all slopes 0, so each segment is
  // v0 + (v1 - v0)(3u^2 - 2u^3).
  const Curve curve({key(0, 0, Interpolation::Cubic), key(10, 10, Interpolation::Cubic), key(20, 0)});
  for (int i = 0; i < 3; ++i) CHECK(curve.autoSlope(i) == 0.0f);
  CHECK(curve.evaluate(0) == 0.0f);
  CHECK(curve.evaluate(2.5) == doctest::Approx(1.5625));  // u = 1/4: 3/16 - 2/64 = 0.15625
  CHECK(curve.evaluate(5) == 5.0f);
  CHECK(curve.evaluate(10) == 10.0f);
  CHECK(curve.evaluate(12.5) == doctest::Approx(8.4375));
  CHECK(curve.evaluate(15) == 5.0f);
}

TEST_CASE("curve: cubic tangent between two rises is the weighted harmonic mean of the secants") {
  // Secants 1 and 2 over equal spans: (w0 + w1) / (w0 / 1 + w1 / 2) with w0 = w1 = 30 gives 4/3.
  const Curve even({key(0, 0, Interpolation::Cubic), key(10, 10, Interpolation::Cubic), key(20, 30)});
  CHECK(even.autoSlope(1) == doctest::Approx(4.0 / 3.0));
  // u = 1/2: h01 = 1/2, h11 = -1/8; 10/2 - 10 * (4/3) / 8 = 10/3.
  CHECK(even.evaluate(5) == doctest::Approx(10.0 / 3.0));
  // Second segment, u = 1/2: 10/2 + 10 * (4/3) / 8 + 30/2 = 65/3.
  CHECK(even.evaluate(15) == doctest::Approx(65.0 / 3.0));

  // Uneven spans h0 = 10, h1 = 5, secants 1 and 2: w0 = 2*5 + 10 = 20, w1 = 5 + 2*10 = 25,
  // slope 45 / (20 + 12.5) = 18/13.
  const Curve uneven({key(0, 0, Interpolation::Cubic), key(10, 10, Interpolation::Cubic), key(15, 20)});
  CHECK(uneven.autoSlope(1) == doctest::Approx(18.0 / 13.0));
  CHECK(uneven.autoSlope(0) == 0.0f);
  CHECK(uneven.autoSlope(2) == 0.0f);
}

TEST_CASE("curve: cubic never leaves the range of its two keys, and follows monotone keys monotonically") {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> value(-100.0f, 100.0f);
  std::uniform_real_distribution<double> gap(0.05, 30.0);
  for (int trial = 0; trial < 200; ++trial) {
    const bool monotone = trial % 2 == 0;
    const int count = 2 + trial % 9;
    std::vector<Key> keys;
    double frame = gap(rng) - 15.0;
    float v = value(rng);
    for (int k = 0; k < count; ++k) {
      keys.push_back(key(frame, v, Interpolation::Cubic));
      frame += gap(rng);
      // Monotone sets rise by random steps, some tiny and some flat; others jump anywhere.
      v = monotone ? v + (trial % 4 == 0 && k % 3 == 0 ? 0.0f : std::abs(value(rng)) * (k % 2 ? 0.001f : 1.0f))
                   : value(rng);
    }
    const Curve curve(keys);
    CAPTURE(trial);
    for (int k = 0; k + 1 < count; ++k) {
      const float lo = std::min(keys[k].value, keys[k + 1].value);
      const float hi = std::max(keys[k].value, keys[k + 1].value);
      float previous = keys[k].value;
      for (int s = 0; s <= 400; ++s) {
        const double f = keys[k].frame + (keys[k + 1].frame - keys[k].frame) * s / 400.0;
        const float x = curve.evaluate(f);
        CAPTURE(k);
        CAPTURE(f);
        REQUIRE(x >= lo);
        REQUIRE(x <= hi);
        if (monotone) {
          REQUIRE(x >= previous);
          previous = x;
        }
      }
    }
  }
}

TEST_CASE("curve: Bezier handles a third of the segment along the line reproduce linear") {
  // Segment 0 -> 12 from 3 to 9: the line rises 6 over 12 frames, so handles are (4, 2) and (-4, -2).
  const Curve bezier({key(0, 3, Interpolation::Bezier, {}, {4, 2}), key(12, 9, Interpolation::Linear, {-4, -2})});
  const Curve linear({key(0, 3), key(12, 9)});
  for (double f = 0; f <= 12; f += 0.375) {
    CAPTURE(f);
    CHECK(bezier.evaluate(f) == doctest::Approx(linear.evaluate(f)).epsilon(1e-6));
  }
  CHECK(bezier.evaluate(3) == doctest::Approx(4.5));
}

TEST_CASE("curve: Bezier with zero handles is a straight line too") {
  // x(t) and y(t) are then the same smoothstep of t, scaled, so y is linear in x.
  const Curve curve({key(10, -2, Interpolation::Bezier), key(20, 8)});
  CHECK(curve.evaluate(12.5) == doctest::Approx(0.5));
  CHECK(curve.evaluate(15) == doctest::Approx(3.0));
  CHECK(curve.evaluate(19) == doctest::Approx(7.0));
}

TEST_CASE("curve: Bezier values, worked out by hand") {
  // Frames 0 -> 3, handles one frame in and three up: x(t) = 3t exactly (abscissae 0, 1, 2, 3)
  // and y(t) = 3*3 t(1-t)^2 + 3*3 t^2(1-t) = 9 t (1 - t).
  const Curve curve({key(0, 0, Interpolation::Bezier, {}, {1, 3}), key(3, 0, Interpolation::Linear, {-1, 3})});
  CHECK(curve.evaluate(1.5) == doctest::Approx(2.25));   // t = 1/2
  CHECK(curve.evaluate(0.75) == doctest::Approx(1.6875)); // t = 1/4: 9 * 3/16
  CHECK(curve.evaluate(2.25) == doctest::Approx(1.6875)); // t = 3/4
  CHECK(curve.evaluate(0) == 0.0f);
  CHECK(curve.evaluate(3) == 0.0f);
}

TEST_CASE("curve: raising the out handle raises the early part of the segment") {
  const Curve straight({key(0, 0, Interpolation::Bezier, {}, {4, 4}), key(12, 12, Interpolation::Linear, {-4, -4})});
  const Curve raised({key(0, 0, Interpolation::Bezier, {}, {4, 10}), key(12, 12, Interpolation::Linear, {-4, -4})});
  for (double f = 0.5; f <= 6; f += 0.5) {
    CAPTURE(f);
    CHECK(raised.evaluate(f) > straight.evaluate(f) + 0.1f);
  }
  CHECK(raised.evaluate(12) == 12.0f);
  // The segment overshoots the second key when its handle reaches above it: Bezier is not clamped.
  CHECK(raised.evaluate(6) > 6.0f);
}

TEST_CASE("curve: Bezier handle frames are clamped to the segment") {
  const Curve wide({key(0, 0, Interpolation::Bezier, {}, {100, 5}), key(10, 10, Interpolation::Linear, {-50, 3})});
  const Curve clamped({key(0, 0, Interpolation::Bezier, {}, {10, 5}), key(10, 10, Interpolation::Linear, {-10, 3})});
  const Curve backwards({key(0, 0, Interpolation::Bezier, {}, {-4, 5}), key(10, 10, Interpolation::Linear, {6, 3})});
  const Curve zero({key(0, 0, Interpolation::Bezier, {}, {0, 5}), key(10, 10, Interpolation::Linear, {0, 3})});
  float previous = -1.0f;
  for (double f = 0; f <= 10; f += 0.25) {
    CAPTURE(f);
    CHECK(wide.evaluate(f) == clamped.evaluate(f));
    CHECK(backwards.evaluate(f) == zero.evaluate(f));
    CHECK(std::isfinite(wide.evaluate(f)));
    previous = wide.evaluate(f);
  }
  CHECK(previous == 10.0f);
}

TEST_CASE("curve: hold extrapolation keeps the end values") {
  const Curve curve({key(10, 2, Interpolation::Cubic), key(20, 7)});
  CHECK((curve.extrapolation() == Extrapolation::Hold));
  CHECK(curve.evaluate(-1000) == 2.0f);
  CHECK(curve.evaluate(9.99) == 2.0f);
  CHECK(curve.evaluate(20.01) == 7.0f);
  CHECK(curve.evaluate(1e9) == 7.0f);
  CHECK(curve.evaluate(std::nan("")) == 2.0f);
}

TEST_CASE("curve: cycle extrapolation repeats the key range") {
  const Curve curve({key(10, 0), key(20, 10)}, Extrapolation::Cycle);
  CHECK(curve.evaluate(15) == 5.0f);
  CHECK(curve.evaluate(20) == 10.0f);   // inside the range: the last key
  CHECK(curve.evaluate(25) == 5.0f);    // 25 -> 15
  CHECK(curve.evaluate(30) == 0.0f);    // 30 -> 10
  CHECK(curve.evaluate(37.5) == 7.5f);  // 37.5 -> 17.5
  CHECK(curve.evaluate(5) == 5.0f);     // 5 -> 15
  CHECK(curve.evaluate(-1) == 9.0f);    // -1 -> 19
  CHECK(curve.evaluate(-10) == 0.0f);   // -10 -> 10
  CHECK(curve.evaluate(10 + 1000 * 10 + 2.5) == 2.5f);
}

TEST_CASE("curve: a single key is constant, even when cycling") {
  const Curve hold({key(4, 1.5f, Interpolation::Cubic)});
  const Curve cycle({key(4, 1.5f)}, Extrapolation::Cycle);
  for (double f : {-10.0, 4.0, 4.5, 100.0}) {
    CHECK(hold.evaluate(f) == 1.5f);
    CHECK(cycle.evaluate(f) == 1.5f);
  }
}

TEST_CASE("curve: a hint changes nothing but speed, whatever order frames come in") {
  std::mt19937 rng(99);
  std::vector<Key> keys;
  for (int k = 0; k < 50; ++k) {
    keys.push_back(key(k * 2.5, std::uniform_real_distribution<float>(-3, 3)(rng), kAllInterpolations[k % 4],
                       {-0.7, 0.2f}, {0.9, -0.4f}));
  }
  const Curve curve(keys, Extrapolation::Cycle);
  std::vector<double> frames;
  for (int i = 0; i < 2000; ++i) frames.push_back(-20.0 + i * 0.09);
  std::vector<float> expected;
  for (double f : frames) expected.push_back(curve.evaluate(f));
  std::vector<std::size_t> order(frames.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  int hint = 0;
  for (std::size_t i : order) {
    CAPTURE(frames[i]);
    REQUIRE(curve.evaluate(frames[i], hint) == expected[i]);
  }
  hint = 123456;  // a stale hint from some other curve
  CHECK(curve.evaluate(30.1, hint) == curve.evaluate(30.1));
  hint = -5;
  CHECK(curve.keyAtOrBefore(-1, hint) == -1);
  CHECK(curve.keyAtOrBefore(2.5, hint) == 1);
  CHECK(curve.keyAtOrBefore(1000, hint) == 49);
}

TEST_CASE("curve: keys before and through a frame, keyed and sampled, a key within the tolerance counting as at it") {
  const Curve keyed({key(0, 0), key(5, 1), key(12, 2)});
  CHECK(keyed.keysBefore(-1) == 0);
  CHECK(keyed.keysThrough(-1) == 0);
  CHECK(keyed.keysBefore(5) == 1);
  CHECK(keyed.keysThrough(5) == 2);
  CHECK(keyed.keysBefore(5 + 0.5 * kFrameTolerance) == 1);  // still at the key
  CHECK(keyed.keysThrough(5 - 0.5 * kFrameTolerance) == 2);
  CHECK(keyed.keysBefore(5 + 2 * kFrameTolerance) == 2);    // past it
  CHECK(keyed.keysThrough(5 - 2 * kFrameTolerance) == 1);
  CHECK(keyed.keysBefore(8) == 2);
  CHECK(keyed.keysThrough(8) == 2);
  CHECK(keyed.keysBefore(100) == 3);
  CHECK(keyed.keysThrough(12) == 3);
  const Curve sampled = Curve::sampled(10, std::vector<float>(100, 0.0f));  // keys at frames 10 to 109
  CHECK(sampled.keysBefore(10) == 0);
  CHECK(sampled.keysThrough(10) == 1);
  CHECK(sampled.keysBefore(42.5) == 33);
  CHECK(sampled.keysThrough(42.5) == 33);
  CHECK(sampled.keysBefore(42) == 32);
  CHECK(sampled.keysThrough(42) == 33);
  CHECK(sampled.keysThrough(500) == 100);
}

TEST_CASE("curve: key lists that are empty, unsorted, doubled or not finite are refused") {
  CHECK(invalidArgumentMessage({}) == "Curve: no keys; a curve needs at least one");
  CHECK(invalidArgumentMessage({key(0, 0), key(5, 1), key(3, 2)}) ==
        "Curve: keys[2].frame 3 is not after keys[1].frame 5");
  CHECK(invalidArgumentMessage({key(0, 0), key(0, 1)}) == "Curve: keys[1].frame 0 is not after keys[0].frame 0");
  CHECK(invalidArgumentMessage({key(0, 0), key(std::nan(""), 1)}) == "Curve: keys[1].frame is not finite");
  CHECK(invalidArgumentMessage({key(0, std::numeric_limits<float>::infinity())}) ==
        "Curve: keys[0].value is not finite");
  CHECK(invalidArgumentMessage({key(0, 0, Interpolation::Bezier, {}, {std::nan(""), 0})}) ==
        "Curve: keys[0]: a handle is not finite");
}

TEST_CASE("curve: interpolation and extrapolation names read back") {
  for (Interpolation interp : kAllInterpolations) CHECK((parseInterpolation(toString(interp)) == interp));
  for (Extrapolation e : kAllExtrapolations) CHECK((parseExtrapolation(toString(e)) == e));
  CHECK(toString(Interpolation::Bezier) == "bezier");
  CHECK(toString(Extrapolation::Cycle) == "cycle");
  CHECK_FALSE(parseInterpolation("Cubic").has_value());
  CHECK_FALSE(parseExtrapolation("loop").has_value());
}

TEST_CASE("curve: cycleFrame moves a frame by whole periods between the first and last keys") {
  const struct { double frame, first, last, expected; } kRows[] = {
      {12.0, 0.0, 10.0, 2.0},   // one period past
      {-3.0, 0.0, 10.0, 7.0},   // before the first key: from the end back
      {25.0, 5.0, 10.0, 5.0},   // three periods past the first key: the first key
      {7.5, 5.0, 10.0, 7.5},    // inside: unchanged
      {-14.5, 2.0, 4.0, 3.5},   // -16.5 from the first key, nine periods back is 1.5
  };
  for (const auto& row : kRows) {
    CAPTURE(row.frame);
    CHECK(cycleFrame(row.frame, row.first, row.last) == doctest::Approx(row.expected));
  }
}
