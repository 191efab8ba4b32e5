#include <cmath>
#include <optional>

#include <doctest/doctest.h>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/ray_box.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

const float kSqrt2 = std::sqrt(2.0f);

// A unit-half-size cube centred at (0, 0, -5), turned 45 degrees about y: seen from above it is a
// diamond |x| + |z + 5| <= sqrt 2.
glm::mat4 diamondBox() { return test::translation({0, 0, -5}) * test::rotation(test::kPiF / 4, {0, 1, 0}); }

JointSpec withProxy(JointSpec s, glm::vec3 center, glm::vec3 size, glm::vec3 rotation = glm::vec3(0.0f)) {
  s.proxy = ProxyBox{center, size, rotation};
  return s;
}

// base (free, no box) with children at z = -10 (far, a 1 m cube), z = -4 (near, a 2 m cube
// centred 0.5 further on and turned 45 degrees about z), z = -2 (ghost, an explicit zero-size box)
// and z = -1 (leaf, no proxy and no children, so a derived zero-size box).
Skeleton makeTargets() {
  return test::build({withProxy(spec("base", std::nullopt, JointType::Free), {}, {0, 0, 0}),
                      withProxy(spec("far", "base", JointType::Fixed, {0, 0, -10}), {}, {1, 1, 1}),
                      withProxy(spec("near", "base", JointType::Fixed, {0, 0, -4}), {0, 0, -0.5f}, {2, 2, 2},
                                {0, 0, test::kPiF / 4}),
                      withProxy(spec("ghost", "base", JointType::Fixed, {0, 0, -2}), {}, {0, 0, 0}),
                      spec("leaf", "base", JointType::Fixed, {0, 0, -1})},
                     "targets");
}

}  // namespace

TEST_CASE("ray box: hits a rotated box at the hand-computed distance") {
  const glm::vec3 half(1, 1, 1);
  // Straight down the middle: the diamond's near corner is sqrt 2 in front of the centre.
  const auto centre = intersectOrientedBox({{0, 0, 0}, {0, 0, -1}}, diamondBox(), half);
  REQUIRE(centre.has_value());
  CHECK(*centre == doctest::Approx(5.0f - kSqrt2).epsilon(1e-6));
  // Off to the side by x, the slanted face is met sqrt 2 - |x| in front of the centre.
  for (float x : {0.5f, -0.5f, 1.3f}) {
    CAPTURE(x);
    const auto t = intersectOrientedBox({{x, 0.2f, 0}, {0, 0, -1}}, diamondBox(), half);
    REQUIRE(t.has_value());
    CHECK(*t == doctest::Approx(5.0f - (kSqrt2 - std::abs(x))).epsilon(1e-6));
  }
  // t is measured in units of |direction|.
  const auto doubled = intersectOrientedBox({{0, 0, 0}, {0, 0, -2}}, diamondBox(), half);
  REQUIRE(doubled.has_value());
  CHECK(*doubled == doctest::Approx((5.0f - kSqrt2) / 2).epsilon(1e-6));
  // An oblique ray toward a box turned to face it: centre 5 away along (0.6, 0.8, 0), half-size
  // 0.5 along the ray, so the near face is at 4.5.
  const glm::mat4 facing = test::translation({3, 4, 0}) * test::rotation(std::atan2(4.0f, 3.0f), {0, 0, 1});
  const auto oblique = intersectOrientedBox({{0, 0, 0}, {0.6f, 0.8f, 0}}, facing, {0.5f, 2.0f, 2.0f});
  REQUIRE(oblique.has_value());
  CHECK(*oblique == doctest::Approx(4.5f).epsilon(1e-6));
}

TEST_CASE("ray box: misses beside a rotated box that the unrotated box would have caught") {
  // Half-size (2, 0.25, 0.25) turned 90 degrees about y: long along z, thin along x.
  const glm::mat4 worldFromBox = test::translation({0, 0, -5}) * test::rotation(test::kPiF / 2, {0, 1, 0});
  const glm::vec3 half(2.0f, 0.25f, 0.25f);
  const Ray beside{{1, 0, 0}, {0, 0, -1}};
  CHECK_FALSE(intersectOrientedBox(beside, worldFromBox, half).has_value());
  CHECK(intersectOrientedBox(beside, test::translation({0, 0, -5}), half).has_value());  // unrotated: a hit
  // Through the thin end instead: the end face is 2 in front of the centre.
  const auto end = intersectOrientedBox({{0.2f, 0, 0}, {0, 0, -1}}, worldFromBox, half);
  REQUIRE(end.has_value());
  CHECK(*end == doctest::Approx(3.0f).epsilon(1e-6));
  // Past the diamond's corner.
  CHECK_FALSE(intersectOrientedBox({{1.5f, 0, 0}, {0, 0, -1}}, diamondBox(), {1, 1, 1}).has_value());
  CHECK_FALSE(intersectOrientedBox({{0, 1.1f, 0}, {0, 0, -1}}, diamondBox(), {1, 1, 1}).has_value());
}

TEST_CASE("ray box: a ray starting inside the box hits at t = 0") {
  for (const glm::vec3 direction : {glm::vec3(0, 0, -1), glm::vec3(1, 2, 3), glm::vec3(0, -1, 0)}) {
    CAPTURE(direction.x); CAPTURE(direction.y); CAPTURE(direction.z);
    const auto centre = intersectOrientedBox({{0, 0, -5}, direction}, diamondBox(), {1, 1, 1});
    REQUIRE(centre.has_value());
    CHECK(*centre == 0.0f);
    // (1.2, 0.5, -5) is inside the diamond, though outside an axis-aligned unit cube there.
    const auto corner = intersectOrientedBox({{1.2f, 0.5f, -5}, direction}, diamondBox(), {1, 1, 1});
    REQUIRE(corner.has_value());
    CHECK(*corner == 0.0f);
  }
}

TEST_CASE("ray box: a ray parallel to a face misses outside the slab and hits inside it") {
  const glm::vec3 half(1, 1, 1);
  const glm::mat4 atOrigin(1.0f);
  CHECK_FALSE(intersectOrientedBox({{-5, 2, 0}, {1, 0, 0}}, atOrigin, half).has_value());
  CHECK_FALSE(intersectOrientedBox({{-5, 0, -1.5f}, {1, 0, 0}}, atOrigin, half).has_value());
  const auto inside = intersectOrientedBox({{-5, 0.5f, 0}, {1, 0, 0}}, atOrigin, half);
  REQUIRE(inside.has_value());
  CHECK(*inside == doctest::Approx(4.0f).epsilon(1e-6));
  // A quarter turn about z swaps the box's x and y extents; the rotation's cos is about -4e-8, not 0.
  const glm::mat4 turned = test::rotation(test::kPiF / 2, {0, 0, 1});
  const glm::vec3 flat(1.0f, 0.5f, 1.0f);  // in the world: 0.5 along x, 1 along y
  CHECK_FALSE(intersectOrientedBox({{-5, 1.5f, 0}, {1, 0, 0}}, turned, flat).has_value());
  const auto turnedHit = intersectOrientedBox({{-5, 0.9f, 0}, {1, 0, 0}}, turned, flat);
  REQUIRE(turnedHit.has_value());
  CHECK(*turnedHit == doctest::Approx(4.5f).epsilon(1e-6));
}

TEST_CASE("ray box: a box behind the ray origin is missed") {
  const glm::mat4 behind = test::translation({0, 0, 5});
  CHECK_FALSE(intersectOrientedBox({{0, 0, 0}, {0, 0, -1}}, behind, {1, 1, 1}).has_value());
  CHECK_FALSE(intersectOrientedBox({{0, 0, 0}, {0, 0, -1}}, test::translation({0, 0, 5}) * test::rotation(0.7f, {1, 1, 0}),
                                   {1, 1, 1}).has_value());
  // The same box ahead is hit.
  CHECK(intersectOrientedBox({{0, 0, 0}, {0, 0, 1}}, behind, {1, 1, 1}).has_value());
}

TEST_CASE("ray box: pickJoint returns the nearest box along the ray") {
  const Skeleton targets = makeTargets();
  REQUIRE(*targets.findJoint("far") < *targets.findJoint("near"));  // nearest, not first
  FkBuffers buffers(targets);
  Pose pose = defaultPose(targets);
  computeForwardKinematics(targets, pose, buffers);
  const JointIndex near = *targets.findJoint("near");
  const JointIndex far = *targets.findJoint("far");

  // near's box spans z in [-5.5, -3.5]; far's spans [-10.5, -9.5].
  const auto hit = pickJoint(targets, buffers.world, {{0, 0, 0}, {0, 0, -1}});
  REQUIRE(hit.has_value());
  CHECK(hit->joint == near);
  CHECK(hit->t == doctest::Approx(3.5f).epsilon(1e-6));
  const auto slow = pickJoint(targets, buffers.world, {{0, 0, 0}, {0, 0, -2}});
  REQUIRE(slow.has_value());
  CHECK(slow->t == doctest::Approx(1.75f).epsilon(1e-6));
  // From between the two, looking on: near is behind, far is 2.5 away.
  const auto between = pickJoint(targets, buffers.world, {{0, 0, -7}, {0, 0, -1}});
  REQUIRE(between.has_value());
  CHECK(between->joint == far);
  CHECK(between->t == doctest::Approx(2.5f).epsilon(1e-6));
  // near's box is turned 45 degrees about z: (0, 1.2) is inside its diamond in xy, (0, 1.5) is not.
  const auto corner = pickJoint(targets, buffers.world, {{0, 1.2f, 0}, {0, 0, -1}});
  REQUIRE(corner.has_value());
  CHECK(corner->joint == near);
}

TEST_CASE("ray box: pickJoint returns nullopt for a miss and follows the pose") {
  const Skeleton targets = makeTargets();
  FkBuffers buffers(targets);
  Pose pose = defaultPose(targets);
  computeForwardKinematics(targets, pose, buffers);
  CHECK_FALSE(pickJoint(targets, buffers.world, {{0, 1.5f, 0}, {0, 0, -1}}).has_value());
  CHECK_FALSE(pickJoint(targets, buffers.world, {{0, 0, 0}, {0, 0, 1}}).has_value());
  CHECK_FALSE(pickJoint(targets, buffers.world, {{0, 0, -12}, {0, 0, -1}}).has_value());
  // Slide the root 5 along x: the old ray now misses and a shifted one hits.
  pose.params[*targets.findParam(0, "tx")] = 5.0f;
  computeForwardKinematics(targets, pose, buffers);
  CHECK_FALSE(pickJoint(targets, buffers.world, {{0, 0, 0}, {0, 0, -1}}).has_value());
  const auto shifted = pickJoint(targets, buffers.world, {{5, 0, 0}, {0, 0, -1}});
  REQUIRE(shifted.has_value());
  CHECK(shifted->joint == *targets.findJoint("near"));
}

TEST_CASE("ray box: pickJoint skips zero-size boxes") {
  const Skeleton targets = makeTargets();
  REQUIRE(targets.joint(*targets.findJoint("ghost")).proxy.size == glm::vec3(0.0f));
  REQUIRE(targets.joint(*targets.findJoint("leaf")).proxy.size == glm::vec3(0.0f));
  REQUIRE(targets.joint(0).proxy.size == glm::vec3(0.0f));
  FkBuffers buffers(targets);
  computeForwardKinematics(targets, defaultPose(targets), buffers);
  // The ray runs straight through ghost (z = -2), leaf (z = -1) and base (the origin, where it
  // starts) before reaching near; a zero-size box there would otherwise be met first.
  const auto hit = pickJoint(targets, buffers.world, {{0, 0, 0}, {0, 0, -1}});
  REQUIRE(hit.has_value());
  CHECK(hit->joint == *targets.findJoint("near"));
  // A box flat in one dimension only is skipped too.
  const Skeleton flat = test::build({withProxy(spec("sheet", std::nullopt), {0, 0, -3}, {2, 2, 0})});
  FkBuffers flatBuffers(flat);
  computeForwardKinematics(flat, defaultPose(flat), flatBuffers);
  CHECK_FALSE(pickJoint(flat, flatBuffers.world, {{0, 0, 0}, {0, 0, -1}}).has_value());
}
