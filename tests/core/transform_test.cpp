#include <cmath>
#include <limits>
#include <random>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "posekit/math/transform.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

// A few rigid transforms with non-trivial rotations about skew axes, built with glm::rotate.
Transform sampleA() {
  return {glm::mat3(test::rotation(0.7f, {1, 2, 3})), {0.5f, -1.0f, 2.0f}};
}
Transform sampleB() {
  return {glm::mat3(test::rotation(-1.3f, {-2, 0.5f, 1})), {-0.25f, 0.75f, 1.5f}};
}
Transform sampleC() {
  return {glm::mat3(test::rotation(2.9f, {0, 1, -1})), {3.0f, 0.0f, -0.5f}};
}

bool sameTransform(const Transform& a, const Transform& b, float tolerance) {
  return test::maxDifference(a.rotation, b.rotation) <= tolerance &&
         test::maxDifference(a.translation, b.translation) <= tolerance;
}

}  // namespace

TEST_CASE("transform: a * b applies b first, then a") {
  const Transform shift = Transform::fromTranslation({1, 0, 0});
  const Transform quarterZ = Transform::fromRotation(glm::mat3(test::rotation(test::kPiF / 2, {0, 0, 1})));
  const glm::vec3 p(1, 0, 0);
  // shift * quarterZ: rotate (1,0,0) to (0,1,0), then shift to (1,1,0).
  CHECK(test::maxDifference(transformPoint(shift * quarterZ, p), {1, 1, 0}) < 1e-6f);
  // quarterZ * shift: shift to (2,0,0), then rotate to (0,2,0).
  CHECK(test::maxDifference(transformPoint(quarterZ * shift, p), {0, 2, 0}) < 1e-6f);
}

TEST_CASE("transform: composing agrees with applying one after the other and with the 4x4 product") {
  const Transform a = sampleA(), b = sampleB();
  const glm::vec3 p(0.3f, -0.8f, 1.7f);
  CHECK(test::maxDifference(transformPoint(a * b, p), transformPoint(a, transformPoint(b, p))) < 1e-5f);
  const glm::mat4 expected = toMat4(a) * toMat4(b);  // glm's own 4x4 product
  CHECK(test::maxDifference(toMat4(a * b), expected) < 1e-6f);
}

TEST_CASE("transform: composition is associative") {
  const Transform a = sampleA(), b = sampleB(), c = sampleC();
  CHECK(sameTransform((a * b) * c, a * (b * c), 1e-5f));
  // and not commutative: the samples are chosen so the orders differ.
  CHECK_FALSE(sameTransform(a * b, b * a, 1e-2f));
}

TEST_CASE("transform: t * inverse(t) and inverse(t) * t are the identity") {
  for (const Transform& t : {sampleA(), sampleB(), sampleC(), Transform::identity()}) {
    CHECK(sameTransform(t * inverse(t), Transform::identity(), 1e-5f));
    CHECK(sameTransform(inverse(t) * t, Transform::identity(), 1e-5f));
  }
}

TEST_CASE("transform: inverse undoes a point mapping and matches glm::inverse") {
  const Transform t = sampleB();
  const glm::vec3 p(2.0f, -3.0f, 0.5f);
  CHECK(test::maxDifference(transformPoint(inverse(t), transformPoint(t, p)), p) < 1e-5f);
  CHECK(test::maxDifference(toMat4(inverse(t)), glm::inverse(toMat4(t))) < 1e-5f);
  // A pure translation inverts to the opposite translation; a pure rotation to its transpose.
  const Transform back = inverse(Transform::fromTranslation({1, -2, 3}));
  CHECK(test::maxDifference(back.translation, {-1, 2, -3}) == 0.0f);
  CHECK(test::maxDifference(back.rotation, glm::mat3(1.0f)) == 0.0f);
}

TEST_CASE("transform: transformPoint translates, transformVector ignores the translation") {
  const Transform t{glm::mat3(test::rotation(test::kPiF / 2, {0, 0, 1})), {10, 20, 30}};
  // Rz(90) takes (1, 2, 3) to (-2, 1, 3).
  CHECK(test::maxDifference(transformPoint(t, {1, 2, 3}), {8, 21, 33}) < 1e-5f);
  CHECK(test::maxDifference(transformVector(t, {1, 2, 3}), {-2, 1, 3}) < 1e-6f);
  CHECK(test::maxDifference(transformVector(Transform::fromTranslation({5, 5, 5}), {1, 2, 3}), {1, 2, 3}) == 0.0f);
}

TEST_CASE("transform: toMat4 is column-vector, column-major, with the translation in m[3]") {
  const Transform t = sampleA();
  const glm::mat4 m = toMat4(t);
  CHECK(m[3] == glm::vec4(0.5f, -1.0f, 2.0f, 1.0f));
  for (int c = 0; c < 3; ++c) {
    CAPTURE(c);
    CHECK(m[c] == glm::vec4(t.rotation[c], 0.0f));  // the last row is (0, 0, 0, 1)
  }
  // The homogeneous product maps points like transformPoint and vectors (w = 0) like transformVector.
  const glm::vec3 p(1.5f, -0.5f, 2.5f);
  CHECK(test::maxDifference(glm::vec3(m * glm::vec4(p, 1.0f)), transformPoint(t, p)) < 1e-6f);
  CHECK(test::maxDifference(glm::vec3(m * glm::vec4(p, 0.0f)), transformVector(t, p)) < 1e-6f);
  // glm::translate puts its translation in the same place.
  CHECK(toMat4(Transform::fromTranslation({4, 5, 6})) == glm::translate(glm::mat4(1.0f), glm::vec3(4, 5, 6)));
}

TEST_CASE("transform: fromMat4(toMat4(t)) round-trips exactly and fromMat4 ignores the last row") {
  for (const Transform& t : {sampleA(), sampleB(), sampleC()}) {
    const Transform back = fromMat4(toMat4(t));
    CHECK(back.rotation == t.rotation);
    CHECK(back.translation == t.translation);
  }
  glm::mat4 m = toMat4(sampleA());
  m[0][3] = 0.25f;  // row 3 of column 0
  m[3][3] = 2.0f;
  const Transform t = fromMat4(m);
  CHECK(t.rotation == sampleA().rotation);
  CHECK(t.translation == sampleA().translation);
}

TEST_CASE("transform: rotations from glm::rotate are rotations and rigid") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> any(-1.0f, 1.0f);
  for (int trial = 0; trial < 100; ++trial) {
    const glm::vec3 axis(any(rng), any(rng), any(rng) + 0.01f);
    const glm::mat4 r = test::rotation(4.0f * any(rng), axis);
    CAPTURE(trial);
    CHECK(isRotation(glm::mat3(r)));
    CHECK(isRigid(r));
    CHECK(isRigid(test::translation({any(rng), 5.0f * any(rng), 100.0f * any(rng)}) * r));
  }
  CHECK(isRotation(glm::mat3(1.0f)));
  CHECK(isRigid(glm::mat4(1.0f)));
}

TEST_CASE("transform: scale, shear, reflection and a non-affine last row are not rigid") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.1f;  // x += 0.1 y
  glm::mat4 lastRow(1.0f);
  lastRow[2][3] = 0.5f;  // row 3, column 2: a perspective term
  glm::mat4 lastCorner(1.0f);
  lastCorner[3][3] = 2.0f;
  glm::mat4 nanTranslation(1.0f);
  nanTranslation[3][0] = nan;
  const struct {
    const char* name;
    glm::mat4 m;
    bool rotationPart;  // whether the upper 3x3 alone is still a rotation
  } kNotRigid[] = {
      {"uniform scale 2", glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)), false},
      {"scale 1.01 in z", glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, 1.01f)), false},
      {"scaled rotation", test::rotation(0.5f, {0, 1, 0}) * 0.5f, false},
      {"shear", shear, false},
      {"reflection in z (det -1)", glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, -1)), false},
      {"point reflection (det -1)", glm::scale(glm::mat4(1.0f), glm::vec3(-1)), false},
      {"last row (0, 0, 0.5, 1)", lastRow, true},
      {"last row (0, 0, 0, 2)", lastCorner, true},
      {"NaN translation", nanTranslation, true},
  };
  for (const auto& row : kNotRigid) {
    CAPTURE(row.name);
    CHECK_FALSE(isRigid(row.m));
    CHECK(isRotation(glm::mat3(row.m)) == row.rotationPart);
  }
  // The 3x3 of a reflection is orthogonal (R^T R = I), so only the determinant rejects it.
  glm::mat3 reflection(1.0f);
  reflection[2][2] = -1.0f;
  CHECK(glm::transpose(reflection) * reflection == glm::mat3(1.0f));
  CHECK_FALSE(isRotation(reflection));
  CHECK_FALSE(isRotation(glm::mat3(nan)));
}

TEST_CASE("transform: the tolerance decides how far from orthonormal still counts") {
  glm::mat3 r = glm::mat3(test::rotation(0.3f, {1, 0, 0}));
  r[0][0] += 1e-4f;
  CHECK_FALSE(isRotation(r));           // default tolerance 1e-5
  CHECK(isRotation(r, 1e-3f));
  CHECK(isRigid(glm::mat4(r), 1e-3f));
}

TEST_CASE("transform: the mean (I + R) / 2 of I and a -90 degree z rotation R is not rigid") {
  // R = rows (0 1 0 0), (-1 0 0 0), (0 0 1 0), (0 0 0 1), and (I + R) / 2 = rows (1/2 1/2 0 0),
  // (-1/2 1/2 0 0), (0 0 1 0), (0 0 0 1): its 2x2 block has determinant 1/2. glm stores m[column][row].
  glm::mat4 rot90(1.0f);  // rows (0 1 0 0), (-1 0 0 0), (0 0 1 0), (0 0 0 1)
  rot90[0][0] = 0.0f;  rot90[1][0] = 1.0f;
  rot90[0][1] = -1.0f; rot90[1][1] = 0.0f;
  CHECK(isRigid(rot90));  // the rotation itself is rigid
  const glm::mat4 mean = 0.5f * glm::mat4(1.0f) + 0.5f * rot90;
  glm::mat4 expected(1.0f);  // rows (1/2 1/2 0 0), (-1/2 1/2 0 0), (0 0 1 0), (0 0 0 1)
  expected[0][0] = 0.5f;  expected[1][0] = 0.5f;
  expected[0][1] = -0.5f; expected[1][1] = 0.5f;
  CHECK(mean == expected);
  CHECK_FALSE(isRigid(mean));
  CHECK_FALSE(isRotation(glm::mat3(mean)));
  // The same with the rotation built by glm::rotate (+90 degrees rather than -90).
  CHECK_FALSE(isRigid(0.5f * glm::mat4(1.0f) + 0.5f * test::rotation(test::kPiF / 2, {0, 0, 1})));
}

TEST_CASE("transform: orthonormalize repairs a slightly perturbed rotation and stays close") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> any(-1.0f, 1.0f);
  for (int trial = 0; trial < 50; ++trial) {
    CAPTURE(trial);
    const glm::mat3 exact = glm::mat3(test::rotation(3.0f * any(rng), {any(rng), any(rng), any(rng) + 0.01f}));
    glm::mat3 perturbed = exact;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) perturbed[c][r] += 1e-3f * any(rng);
    REQUIRE_FALSE(isRotation(perturbed));
    const glm::mat3 repaired = orthonormalize(perturbed);
    CHECK(isRotation(repaired));
    CHECK(test::maxDifference(repaired, exact) < 1e-2f);
  }
  // An exact rotation is left where it is.
  const glm::mat3 r = glm::mat3(test::rotation(1.0f, {0, 1, 1}));
  CHECK(test::maxDifference(orthonormalize(r), r) < 1e-6f);
}

TEST_CASE("transform: orthonormalize keeps x, then y's direction, and a reflection stays a reflection") {
  glm::mat3 skewed(1.0f);
  skewed[0] = glm::vec3(2, 0, 0);
  skewed[1] = glm::vec3(0.5f, 3, 0);
  skewed[2] = glm::vec3(0, 0.2f, 0.9f);
  const glm::mat3 fixed = orthonormalize(skewed);
  CHECK(test::maxDifference(fixed, glm::mat3(1.0f)) < 1e-6f);  // Gram-Schmidt from x: the identity

  glm::mat3 mirrored(1.0f);
  mirrored[2][2] = -1.0f;
  mirrored[0][1] = 1e-3f;
  const glm::mat3 stillMirrored = orthonormalize(mirrored);
  CHECK(glm::determinant(stillMirrored) == doctest::Approx(-1.0f).epsilon(1e-5));
}

TEST_CASE("transform: axisAngleRotation equals glm::rotate") {
  const struct { glm::vec3 axis; float angle; } kCases[] = {
      {{1, 0, 0}, 0.5f}, {{0, 1, 0}, -1.2f}, {{0, 0, 1}, 3.0f}, {{1, 0, 0}, test::kPiF},
      {{0.6f, 0.8f, 0}, 2.0f}, {{0.48f, 0.6f, 0.64f}, -2.7f}, {{-0.6f, 0, 0.8f}, 0.0f},
  };
  for (const auto& row : kCases) {
    CAPTURE(row.axis.x); CAPTURE(row.axis.y); CAPTURE(row.axis.z); CAPTURE(row.angle);
    CHECK(test::maxDifference(axisAngleRotation(row.axis, row.angle),
                              glm::mat3(test::rotation(row.angle, row.axis))) < 1e-6f);
  }
  // Right-handed: a quarter turn about +z takes +x to +y.
  CHECK(test::maxDifference(axisAngleRotation({0, 0, 1}, test::kPiF / 2) * glm::vec3(1, 0, 0), {0, 1, 0}) < 1e-6f);
}
