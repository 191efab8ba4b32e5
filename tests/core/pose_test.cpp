#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/pose/pose.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Parameters: root.tx..rz (0..5, unlimited but tx defaults to 0.2 and ty to 1.0),
// knee.angle (6, [0, 2], default 0.5), slide.distance (7, [-0.1, inf), default 0),
// ball.rx..rz (8..10: rx [-1, 1] default -0.25, ry unlimited, rz (-inf, 0.5]).
Skeleton limitedRig() {
  JointSpec rootSpec = spec("root", std::nullopt, JointType::Free);
  rootSpec.limits[0].defaultValue = 0.2f;
  rootSpec.limits[1].defaultValue = 1.0f;
  JointSpec ball = test::withLimit(spec("ball", "root", JointType::Spherical), 0, -1.0f, 1.0f, -0.25f);
  ball.limits[2] = ParamLimit{-kInf, 0.5f, 0.0f};
  return test::build({rootSpec, test::withLimit(spec("knee", "root", JointType::Revolute), 0, 0.0f, 2.0f, 0.5f),
                      test::withLimit(spec("slide", "root", JointType::Prismatic), 0, -0.1f, kInf, 0.0f), ball});
}

}  // namespace

TEST_CASE("pose: defaultPose holds every parameter's default, in skeleton order") {
  const Skeleton skeleton = limitedRig();
  REQUIRE(skeleton.paramCount() == 11);
  const Pose pose = defaultPose(skeleton);
  const std::vector<float> expected = {0.2f, 1.0f, 0, 0, 0, 0, 0.5f, 0, -0.25f, 0, 0};
  CHECK(pose.params == expected);
  // A rig with no parameters has an empty pose.
  CHECK(defaultPose(test::makeChain(3, JointType::Fixed)).params.empty());
}

TEST_CASE("pose: jointParams is the joint's slice of the pose") {
  const Skeleton skeleton = limitedRig();
  Pose pose = defaultPose(skeleton);
  for (std::size_t i = 0; i < pose.params.size(); ++i) pose.params[i] = static_cast<float>(i);
  const auto ball = pose.jointParams(skeleton.joint(*skeleton.findJoint("ball")));
  REQUIRE(ball.size() == 3);
  CHECK(ball[0] == 8.0f);
  CHECK(ball[2] == 10.0f);
  CHECK(pose.jointParams(skeleton.joint(*skeleton.findJoint("knee"))).size() == 1);
}

TEST_CASE("pose: clampToLimits clamps both ends and leaves unlimited values alone") {
  const Skeleton skeleton = limitedRig();
  Pose pose;
  //            tx     ty     tz    rx     ry    rz    knee   slide  ball.rx ball.ry ball.rz
  pose.params = {-50.0f, 1e6f, 3.0f, -7.0f, 7.0f, 0.1f, -0.3f, -5.0f, 1.5f, -100.0f, 9.0f};
  clampToLimits(skeleton, pose);
  const std::vector<float> expected = {-50.0f, 1e6f, 3.0f, -7.0f, 7.0f, 0.1f, 0.0f, -0.1f, 1.0f, -100.0f, 0.5f};
  CHECK(pose.params == expected);

  pose.params = {0, 0, 0, 0, 0, 0, 2.5f, 1e9f, -1.5f, 0, -1e9f};
  clampToLimits(skeleton, pose);
  CHECK(pose.params[6] == 2.0f);   // knee above its max
  CHECK(pose.params[7] == 1e9f);   // slide has no max
  CHECK(pose.params[8] == -1.0f);  // ball.rx below its min
  CHECK(pose.params[10] == -1e9f); // ball.rz has no min

  // Values already inside, and on the bounds, are untouched.
  pose.params = {0, 0, 0, 0, 0, 0, 2.0f, -0.1f, 0.3f, 0, 0.5f};
  const Pose before = pose;
  clampToLimits(skeleton, pose);
  CHECK(pose == before);
}

TEST_CASE("pose: withinLimits is true inside and on the bounds, false outside and for NaN") {
  const Skeleton skeleton = limitedRig();
  CHECK(withinLimits(skeleton, defaultPose(skeleton)));
  Pose pose = defaultPose(skeleton);
  pose.params[6] = 2.0f;   // knee at its max
  pose.params[7] = -0.1f;  // slide at its min
  pose.params[0] = -1e30f; // unlimited
  CHECK(withinLimits(skeleton, pose));
  pose.params[6] = 2.001f;
  CHECK_FALSE(withinLimits(skeleton, pose));
  pose.params[6] = 1.0f;
  pose.params[8] = -1.01f;
  CHECK_FALSE(withinLimits(skeleton, pose));
  pose.params[8] = 0.0f;
  pose.params[10] = 0.6f;
  CHECK_FALSE(withinLimits(skeleton, pose));
  pose.params[10] = 0.0f;
  pose.params[9] = std::numeric_limits<float>::quiet_NaN();  // even an unlimited one
  CHECK_FALSE(withinLimits(skeleton, pose));
  // clampToLimits brings an out-of-range pose inside.
  Pose wild = defaultPose(skeleton);
  wild.params[6] = -3.0f;
  wild.params[8] = 4.0f;
  clampToLimits(skeleton, wild);
  CHECK(withinLimits(skeleton, wild));
}

TEST_CASE("pose: a pose of the wrong size throws std::invalid_argument naming the function") {
  const Skeleton skeleton = limitedRig();  // 11 parameters
  const struct { const char* name; std::size_t size; const char* clampMessage; const char* withinMessage; } kWrong[] = {
      {"empty", 0, "clampToLimits: pose has 0 values, skeleton has 11 parameters",
       "withinLimits: pose has 0 values, skeleton has 11 parameters"},
      {"one short", 10, "clampToLimits: pose has 10 values, skeleton has 11 parameters",
       "withinLimits: pose has 10 values, skeleton has 11 parameters"},
      {"one long", 12, "clampToLimits: pose has 12 values, skeleton has 11 parameters",
       "withinLimits: pose has 12 values, skeleton has 11 parameters"},
  };
  for (const auto& row : kWrong) {
    CAPTURE(row.name);
    Pose pose;
    pose.params.assign(row.size, 99.0f);
    CHECK_THROWS_WITH_AS(clampToLimits(skeleton, pose), row.clampMessage, std::invalid_argument);
    CHECK(pose.params == std::vector<float>(row.size, 99.0f));  // left as it was
    CHECK_THROWS_WITH_AS((void)withinLimits(skeleton, pose), row.withinMessage, std::invalid_argument);
  }
}

TEST_CASE("pose: clampEdited clamps what the edit changed and leaves the rest where it was") {
  const Skeleton skeleton = limitedRig();
  std::vector<float> before = defaultPose(skeleton).params;
  before[6] = 3.0f;  // knee outside [0, 2], left there while limits were ignored
  std::vector<float> next = before;
  next[7] = -0.5f;   // slide edited below its -0.1
  next[8] = std::numeric_limits<float>::quiet_NaN();  // ball.rx edited to NaN
  next[9] = 40.0f;   // ball.ry is unlimited
  clampEdited(skeleton, before, next);
  CHECK(next[6] == 3.0f);
  CHECK(next[7] == -0.1f);
  CHECK(next[8] == -0.25f);
  CHECK(next[9] == 40.0f);
  // Ignoring limits: the out-of-range edit stays, a NaN still becomes the default.
  std::vector<float> ignored = before;
  ignored[7] = -0.5f;
  ignored[8] = std::numeric_limits<float>::quiet_NaN();
  clampEdited(skeleton, before, ignored, true);
  CHECK(ignored[7] == -0.5f);
  CHECK(ignored[8] == -0.25f);
  // When every value changed it is clampToLimits.
  const std::vector<float> nan(before.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<float> all = {5.0f, -7.0f, 1.0f, 0.1f, 0.2f, 0.3f, -4.0f, -3.0f, 9.0f, 2.0f, 7.0f};
  Pose expected{all};
  clampToLimits(skeleton, expected);
  clampEdited(skeleton, nan, all);
  CHECK(all == expected.params);
  CHECK_THROWS_AS(clampEdited(skeleton, before, std::span<float>(next).first(3)), std::invalid_argument);
}
