// Random poses from a seed. The expected values come from tests/tools/randomize_reference.py, an
// independent MT19937 written out in Python with the mapping randomize.hpp documents; they are
// literals here so that a change of generator, mapping or draw order on any platform fails.

#include <cmath>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/math/conventions.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/pose/randomize.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

ParamLimit limit(float minDegrees, float maxDegrees) {
  return {degreesToRadians(minDegrees), degreesToRadians(maxDegrees), 0.0f};
}

// hips (free, unlimited) > knee (revolute -10..140) > slide (prismatic 0..0.25 m) > hand (revolute,
// mimic 0.5 x knee); hips > shoulder (spherical x -90..90, y -45..30, z ..60) > loose (prismatic, unlimited).
Skeleton makeRig() {
  JointSpec knee = test::spec("knee", "hips", JointType::Revolute);
  knee.limits[0] = limit(-10.0f, 140.0f);
  JointSpec slide = test::spec("slide", "knee", JointType::Prismatic);
  slide.limits[0] = {0.0f, 0.25f, 0.0f};
  JointSpec hand = test::spec("hand", "slide", JointType::Revolute);
  hand.limits[0] = limit(-30.0f, 30.0f);
  hand.mimic = MimicSpec{"knee", 0.5f, 0.0f};
  JointSpec shoulder = test::spec("shoulder", "hips", JointType::Spherical);
  shoulder.limits[0] = limit(-90.0f, 90.0f);
  shoulder.limits[1] = limit(-45.0f, 30.0f);
  shoulder.limits[2] = {-std::numeric_limits<float>::infinity(), degreesToRadians(60.0f), 0.0f};
  return test::build({test::spec("hips", std::nullopt, JointType::Free), knee, slide, hand, shoulder,
                      test::spec("loose", "shoulder", JointType::Prismatic)},
                     "randomize");
}

int param(const Skeleton& skeleton, const char* joint, int dof = 0) { return skeleton.joint(*skeleton.findJoint(joint)).firstParam + dof; }

}  // namespace

TEST_CASE("randomize: std::mt19937 gives the standard's 10000th value") {
  std::mt19937 generator;  // the default seed, 5489
  generator.discard(9999);
  CHECK(generator() == 4123659995u);
}

TEST_CASE("randomize: a seed gives the reference pose over the whole figure") {
  const Skeleton skeleton = makeRig();
  const struct {
    unsigned seed;
    float values[8];  // hips rx ry rz, knee, slide, shoulder rx ry rz (randomize_reference.py)
  } kExpected[] = {
      {42, {-0.788287878f, 1.86323428f, 2.83192158f, 0.305698216f, 0.182998478f, 0.878675163f, -0.00175609475f, -0.641512573f}},
      {7, {-2.66213393f, -1.71317947f, 1.75878167f, 0.660534263f, 0.109602302f, 1.50238144f, 0.161615506f, -1.23324323f}},
  };
  const int sampled[8] = {param(skeleton, "hips", 3), param(skeleton, "hips", 4), param(skeleton, "hips", 5),
                          param(skeleton, "knee"),    param(skeleton, "slide"),   param(skeleton, "shoulder", 0),
                          param(skeleton, "shoulder", 1), param(skeleton, "shoulder", 2)};
  for (const auto& row : kExpected) {
    CAPTURE(row.seed);
    Pose pose = defaultPose(skeleton);
    pose.params[param(skeleton, "hips", 1)] = 0.9f;  // an unlimited translation: kept
    pose.params[param(skeleton, "loose")] = -0.3f;
    randomizePose(skeleton, row.seed, randomizeScope(skeleton, std::nullopt, false), pose);
    for (int i = 0; i < 8; ++i) {
      CAPTURE(i);
      CHECK(pose.params[sampled[i]] == doctest::Approx(row.values[i]).epsilon(1e-6));
    }
    CHECK(pose.params[param(skeleton, "hips", 0)] == 0.0f);
    CHECK(pose.params[param(skeleton, "hips", 1)] == 0.9f);
    CHECK(pose.params[param(skeleton, "loose")] == -0.3f);
    // The mimic hand follows the sampled knee (0.5 x), clamped to its own +-30 degrees.
    const float knee = pose.params[param(skeleton, "knee")];
    CHECK(pose.params[param(skeleton, "hand")] ==
          doctest::Approx(std::clamp(0.5f * knee, degreesToRadians(-30.0f), degreesToRadians(30.0f))));
    CHECK(withinLimits(skeleton, pose));
  }
}

TEST_CASE("randomize: a subtree or one joint changes only its own DOFs") {
  const Skeleton skeleton = makeRig();
  Pose start = defaultPose(skeleton);
  for (float& v : start.params) v = 0.01f;
  const JointIndex knee = *skeleton.findJoint("knee");

  Pose subtree = start;
  const std::vector<int> scope = randomizeScope(skeleton, knee, true);
  CHECK(scope == std::vector<int>{param(skeleton, "knee"), param(skeleton, "slide"), param(skeleton, "hand")});
  randomizePose(skeleton, 42, scope, subtree);
  // The first two draws of seed 42 go to the knee and the slide (randomize_reference.py).
  CHECK(subtree.params[param(skeleton, "knee")] == doctest::Approx(0.806010723f).epsilon(1e-6));
  CHECK(subtree.params[param(skeleton, "slide")] == doctest::Approx(0.199135736f).epsilon(1e-6));
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    if (p == param(skeleton, "knee") || p == param(skeleton, "slide") || p == param(skeleton, "hand")) continue;
    CAPTURE(p);
    CHECK(subtree.params[p] == 0.01f);
  }

  Pose one = start;
  CHECK(randomizeScope(skeleton, knee, false) == std::vector<int>{param(skeleton, "knee")});
  randomizePose(skeleton, 42, randomizeScope(skeleton, knee, false), one);
  CHECK(one.params[param(skeleton, "knee")] == subtree.params[param(skeleton, "knee")]);
  CHECK(one.params[param(skeleton, "slide")] == 0.01f);
  CHECK(one.params[param(skeleton, "hand")] == doctest::Approx(0.5f * one.params[param(skeleton, "knee")]));

  CHECK_THROWS_AS(randomizeScope(skeleton, 99, false), std::invalid_argument);
  Pose wrong;
  CHECK_THROWS_AS(randomizePose(skeleton, 1, scope, wrong), std::invalid_argument);
}

TEST_CASE("randomize: many seeds stay inside the ranges, unlimited angles within +-180 degrees") {
  const Skeleton skeleton = makeRig();
  const int shoulderZ = param(skeleton, "shoulder", 2);
  const int hipsX = param(skeleton, "hips", 3);
  float lowestZ = 0.0f;
  for (unsigned seed = 0; seed < 500; ++seed) {
    Pose pose = defaultPose(skeleton);
    randomizePose(skeleton, seed, randomizeScope(skeleton, std::nullopt, false), pose);
    CAPTURE(seed);
    REQUIRE(withinLimits(skeleton, pose));
    CHECK(std::abs(pose.params[hipsX]) <= kPiF);
    CHECK(pose.params[shoulderZ] >= -kPiF);
    lowestZ = std::min(lowestZ, pose.params[shoulderZ]);
  }
  CHECK(lowestZ < degreesToRadians(-150.0f));  // the unlimited end really reaches towards -180
  const auto range = randomRange(skeleton, shoulderZ);
  REQUIRE(range);
  CHECK(range->first == -kPiF);
  CHECK(range->second == degreesToRadians(60.0f));
  CHECK_FALSE(randomRange(skeleton, param(skeleton, "loose")));
  CHECK_FALSE(randomRange(skeleton, param(skeleton, "hand")));
}

TEST_CASE("randomize: a mimic joint outside the scope keeps its value") {
  const Skeleton skeleton = makeRig();
  Pose pose = defaultPose(skeleton);  // the hand at 0, though 0.5 x the knee's 0 is 0 too
  pose.params[param(skeleton, "hand")] = 0.2f;  // not what the knee implies: left as it is
  randomizePose(skeleton, 42, randomizeScope(skeleton, *skeleton.findJoint("shoulder"), false), pose);
  CHECK(pose.params[param(skeleton, "hand")] == 0.2f);
  CHECK(pose.params[param(skeleton, "knee")] == 0.0f);
}
