// core's batched sin and atan2 (core/src/math/batch_trig.hpp), on every instruction set this CPU
// runs, against the standard library.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "math/batch_trig.hpp"
#include "posekit/fk/fk_targets.hpp"

namespace posekit {
namespace {

// Runs `check` once per supported target, forced, and restores dispatch afterwards.
template <class F>
void onEveryTarget(F check) {
  for (const FkTarget& target : supportedFkTargets()) {
    CAPTURE(target.name);
    forceFkTarget(target);
    CHECK(trig::activeTrigTarget() == target.bits);
    check();
  }
  resetFkTarget();
}

TEST_CASE("batch trig: sinBatch equals std::sin to 2e-7 on every target, any count (tails padded)") {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> angle(-7.0f, 7.0f);
  std::vector<float> x(37);
  for (float& v : x) v = angle(random);
  x[0] = 0.0f;
  x[1] = -0.0f;
  x[2] = 3.14159265f;
  onEveryTarget([&] {
    for (const int count : {0, 1, 3, 4, 5, 16, 17, 37}) {
      std::vector<float> out(x.size(), 99.0f);
      trig::sinBatch(x.data(), out.data(), count);
      for (int i = 0; i < count; ++i) CHECK(std::abs(out[i] - std::sin(x[i])) <= 2e-7f);
      for (std::size_t i = count; i < out.size(); ++i) CHECK(out[i] == 99.0f);  // nothing written past count
    }
  });
}

TEST_CASE("batch trig: atan2Batch equals std::atan2 in every quadrant, on the axes and at signed zeros") {
  std::vector<float> y, x;
  std::mt19937 random(5);
  std::uniform_real_distribution<float> value(-2.0f, 2.0f);
  for (int i = 0; i < 200; ++i) {
    y.push_back(value(random));
    x.push_back(value(random));
  }
  // Axes, diagonals, signed zeros, tiny and unequal magnitudes.
  const float edges[] = {0.0f, -0.0f, 1.0f, -1.0f, 1e-30f, -1e-30f, 0.5f, 3.0f};
  for (const float a : edges) {
    for (const float b : edges) {
      y.push_back(a);
      x.push_back(b);
    }
  }
  onEveryTarget([&] {
    std::vector<float> out(y.size());
    trig::atan2Batch(y.data(), x.data(), out.data(), static_cast<int>(y.size()));
    for (std::size_t i = 0; i < y.size(); ++i) {
      CAPTURE(y[i]);
      CAPTURE(x[i]);
      const float expected = std::atan2(y[i], x[i]);
      CHECK(std::abs(out[i] - expected) <= 4e-7f);
      CHECK(std::signbit(out[i]) == std::signbit(expected));
    }
  });
}

}  // namespace
}  // namespace posekit
