// The oriented-box separating-axis test against two brute-force referees on random boxes: an
// exact one (convex solids meet exactly when an edge of one meets the other solid: segments
// clipped by slabs here) and a sampling one (a point of one box inside the other).
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "posekit/geometry/box_overlap.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

std::array<glm::vec3, 8> corners(const OrientedBox& box) {
  std::array<glm::vec3, 8> out;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 local((i & 1 ? 1.0f : -1.0f) * box.halfSize.x, (i & 2 ? 1.0f : -1.0f) * box.halfSize.y,
                          (i & 4 ? 1.0f : -1.0f) * box.halfSize.z);
    out[static_cast<std::size_t>(i)] = glm::vec3(box.worldFromBox * glm::vec4(local, 1.0f));
  }
  return out;
}

glm::vec3 toBox(const OrientedBox& box, const glm::vec3& world) {
  return glm::vec3(glm::inverse(box.worldFromBox) * glm::vec4(world, 1.0f));
}

bool inside(const OrientedBox& box, const glm::vec3& world) {
  const glm::vec3 p = toBox(box, world);
  return std::abs(p.x) <= box.halfSize.x && std::abs(p.y) <= box.halfSize.y && std::abs(p.z) <= box.halfSize.z;
}

// Does the segment a-b meet the solid box? Liang-Barsky clipping against the three slabs.
bool segmentMeetsBox(const OrientedBox& box, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 p = toBox(box, a);
  const glm::vec3 d = toBox(box, b) - p;
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12f) {
      if (std::abs(p[k]) > box.halfSize[k]) return false;
      continue;
    }
    double t0 = (-box.halfSize[k] - p[k]) / d[k], t1 = (box.halfSize[k] - p[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

bool edgesMeet(const OrientedBox& a, const OrientedBox& b) {
  const auto c = corners(a);
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;  // each edge once: from the corner with the bit clear
      if (segmentMeetsBox(b, c[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(i | bit)])) return true;
    }
  }
  return false;
}

bool exactIntersect(const OrientedBox& a, const OrientedBox& b) { return edgesMeet(a, b) || edgesMeet(b, a); }

// A point of a's volume (a 9 x 9 x 9 grid, its faces included) inside b.
bool sampledIntersect(const OrientedBox& a, const OrientedBox& b) {
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j)
      for (int k = 0; k <= 8; ++k) {
        const glm::vec3 local = (glm::vec3(i, j, k) / 4.0f - 1.0f) * a.halfSize;
        if (inside(b, glm::vec3(a.worldFromBox * glm::vec4(local, 1.0f)))) return true;
      }
  return false;
}

OrientedBox randomBox(std::mt19937& random, int style) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), size(0.05f, 0.8f), angle(-test::kPiF, test::kPiF);
  glm::mat4 rotation(1.0f);
  if (style == 1) {  // a quarter turn about a coordinate axis: faces parallel to an aligned box's
    rotation = test::rotation(test::kPiF / 2.0f, {0, 0, 1});
  } else if (style == 2) {
    rotation = test::rotation(angle(random), glm::normalize(glm::vec3(unit(random), unit(random), unit(random)) + 1e-3f));
  }
  return {test::translation({unit(random), unit(random), unit(random)}) * rotation,
          {size(random), size(random), size(random)}};
}

}  // namespace

TEST_CASE("box overlap: the separating-axis test agrees with brute force on random boxes") {
  std::mt19937 random(7);
  int meets = 0, misses = 0, checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const OrientedBox a = randomBox(random, trial % 3);
    const OrientedBox b = randomBox(random, (trial / 3) % 3);
    const float depth = boxOverlapDepth(a, b);
    CHECK(depth == doctest::Approx(boxOverlapDepth(b, a)).epsilon(1e-4));
    if (std::abs(depth) < 1e-4f) continue;  // touching within rounding: either answer is right
    ++checked;
    const bool exact = exactIntersect(a, b);
    CAPTURE(trial);
    CAPTURE(depth);
    CHECK(boxesIntersect(a, b) == exact);
    if (sampledIntersect(a, b) || sampledIntersect(b, a)) CHECK(depth > 0.0f);  // a shared point: they meet
    (exact ? meets : misses) += 1;
  }
  // Both answers are exercised in earnest.
  CHECK(checked > 2900);
  CHECK(meets > 500);
  CHECK(misses > 500);
}

TEST_CASE("box overlap: two aligned unit cubes overlap by the length they share") {
  const OrientedBox a{glm::mat4(1.0f), {0.5f, 0.5f, 0.5f}};
  const OrientedBox b{test::translation({0.8f, 0.0f, 0.0f}), {0.5f, 0.5f, 0.5f}};
  CHECK(boxOverlapDepth(a, b) == doctest::Approx(0.2f));
  const OrientedBox c{test::translation({1.3f, 0.0f, 0.0f}), {0.5f, 0.5f, 0.5f}};
  CHECK(boxOverlapDepth(a, c) == doctest::Approx(-0.3f));
  CHECK_FALSE(boxesIntersect(a, c));
  // A cube turned 45 degrees about z, its edge pointing at a's face: it reaches sqrt(2)/2 from its centre.
  const OrientedBox d{test::translation({1.2f, 0.0f, 0.0f}) * test::rotation(test::kPiF / 4.0f, {0, 0, 1}), {0.5f, 0.5f, 0.5f}};
  CHECK(boxOverlapDepth(a, d) == doctest::Approx(0.5f + std::sqrt(0.5f) - 1.2f).epsilon(1e-4));
}
