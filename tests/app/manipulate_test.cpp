// Turning and moving a joint in world space, re-solved into its parameters: checked against FK of
// the result (the joint's new world frame is the motion applied to the old one), for every Euler
// order, with limits, and without 360-degree jumps across the +-180 seam.

#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "../support/fixtures.hpp"
#include "editor/manipulate.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

using namespace posekit;
using editor::rotateJoint;
using editor::translateJoint;
using namespace ::test;

namespace {

glm::mat3 turn(float degrees, glm::vec3 axis) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), degreesToRadians(degrees), glm::normalize(axis)));
}

struct Posed {
  const Skeleton& skeleton;
  Pose pose;
  FkBuffers fk;
  Posed(const Skeleton& s, Pose p) : skeleton(s), pose(std::move(p)), fk(s) { computeForwardKinematics(s, pose, fk); }
};

// A parent turned off the world axes, so the joint's rest frame is not the identity.
Skeleton twoJoints(JointType type, EulerOrder order, glm::vec3 axis = {0, 0, 1}) {
  JointSpec parent = spec("parent", std::nullopt, JointType::Fixed);
  parent.offset.rotation = {0.3f, -0.5f, 0.8f};
  JointSpec child = withAxis(spec("child", "parent", type, {0.2f, 0.1f, -0.3f}), axis);
  child.offset.rotation = {-0.4f, 0.2f, 0.1f};
  child.order = order;
  return build({parent, child});
}

}  // namespace

TEST_CASE("rotateJoint: the joint's new world orientation is the turn applied to the old, for every order") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> angle(-2.5f, 2.5f);
  for (EulerOrder order : kAllEulerOrders) {
    for (JointType type : {JointType::Spherical, JointType::Free}) {
      const Skeleton skeleton = twoJoints(type, order);
      for (int trial = 0; trial < 20; ++trial) {
        Pose pose = defaultPose(skeleton);
        const int first = skeleton.joint(1).eulerParam();
        for (int i = 0; i < 3; ++i) pose.params[first + i] = angle(rng);
        const Posed before(skeleton, pose);
        const glm::mat3 delta = turn(angle(rng) * 20.0f, {angle(rng), angle(rng), angle(rng) + 0.01f});
        const Posed after(skeleton, rotateJoint(skeleton, before.fk.world, pose, 1, delta));
        CAPTURE(toString(order));
        CHECK(maxDifference(glm::mat3(after.fk.world[1]), delta * glm::mat3(before.fk.world[1])) < 2e-5f);
        // The origin stays where it was: a turn, not a move.
        CHECK(maxDifference(glm::vec3(after.fk.world[1][3]), glm::vec3(before.fk.world[1][3])) < 1e-6f);
      }
    }
  }
}

TEST_CASE("rotateJoint: small turns make small changes across the +-180 degree seam (no 360 jumps)") {
  const Skeleton skeleton = twoJoints(JointType::Spherical, EulerOrder::XYZ);
  Pose pose = defaultPose(skeleton);
  pose.params[0] = degreesToRadians(178.0f);
  for (int step = 0; step < 10; ++step) {
    const Posed before(skeleton, pose);
    // One degree about the joint's own first Euler axis as it stands in the world: x for XYZ is
    // applied first, so it stands turned by the y and z rotations after it (both zero here).
    const glm::vec3 xAxis = glm::mat3(before.fk.world[0]) * skeleton.joint(1).parentFromRest.rotation * glm::vec3(1, 0, 0);
    const Pose next = rotateJoint(skeleton, before.fk.world, pose, 1, turn(1.0f, xAxis));
    CHECK(next.params[0] == doctest::Approx(pose.params[0] + degreesToRadians(1.0f)).epsilon(1e-4));
    CHECK(std::abs(next.params[1]) < 1e-4f);
    CHECK(std::abs(next.params[2]) < 1e-4f);
    pose = next;
  }
  CHECK(radiansToDegrees(pose.params[0]) == doctest::Approx(188.0f).epsilon(1e-4));
}

TEST_CASE("rotateJoint: revolute joints take the turn about their axis and drop the rest") {
  const Skeleton skeleton = twoJoints(JointType::Revolute, EulerOrder::XYZ, {0, 1, 1});
  const Pose pose = defaultPose(skeleton);
  const Posed before(skeleton, pose);
  const glm::vec3 worldAxis = glm::mat3(before.fk.world[1]) * skeleton.joint(1).axis;
  const glm::vec3 across = glm::cross(worldAxis, glm::vec3(1, 0, 0));
  // 30 degrees about the axis, then a swing about a perpendicular axis that the joint cannot follow.
  const Pose next = rotateJoint(skeleton, before.fk.world, pose, 1, turn(10.0f, across) * turn(30.0f, worldAxis));
  CHECK(radiansToDegrees(next.params[0]) == doctest::Approx(30.0f).epsilon(0.02));
  const Pose back = rotateJoint(skeleton, before.fk.world, pose, 1, turn(-50.0f, worldAxis));
  CHECK(radiansToDegrees(back.params[0]) == doctest::Approx(-50.0f).epsilon(1e-4));
}

TEST_CASE("rotateJoint and translateJoint: results stay within the joint's limits") {
  JointSpec root = spec("root", std::nullopt, JointType::Free);
  for (int i = 0; i < 6; ++i) root = withLimit(root, i, -0.5f, 0.5f);
  const Skeleton skeleton = build({root});
  const Pose pose = defaultPose(skeleton);
  const Posed before(skeleton, pose);
  const Pose turned = rotateJoint(skeleton, before.fk.world, pose, 0, turn(80.0f, {0, 0, 1}));
  CHECK(turned.params[5] == doctest::Approx(0.5f));
  const Pose moved = translateJoint(skeleton, before.fk.world, pose, 0, {2.0f, -0.25f, 0.0f});
  CHECK(moved.params[0] == doctest::Approx(0.5f));
  CHECK(moved.params[1] == doctest::Approx(-0.25f));
  CHECK(moved.params[2] == 0.0f);
}

TEST_CASE("translateJoint: a free joint's origin moves by the world delta; a prismatic joint by its component") {
  const Skeleton free = twoJoints(JointType::Free, EulerOrder::ZXY);
  Pose pose = defaultPose(free);
  pose.params[4] = 0.7f;  // a turned joint: its translation is in its rest frame, not its own
  const Posed before(free, pose);
  const glm::vec3 delta(0.3f, -0.2f, 0.15f);
  const Posed after(free, translateJoint(free, before.fk.world, pose, 1, delta));
  CHECK(maxDifference(glm::vec3(after.fk.world[1][3]), glm::vec3(before.fk.world[1][3]) + delta) < 1e-6f);

  const Skeleton slide = twoJoints(JointType::Prismatic, EulerOrder::XYZ, {1, 0, 0});
  const Pose rest = defaultPose(slide);
  const Posed at(slide, rest);
  const glm::vec3 axis = glm::mat3(at.fk.world[1]) * glm::vec3(1, 0, 0);
  const glm::vec3 side = glm::normalize(glm::cross(axis, glm::vec3(0, 1, 0)));
  const Pose slid = translateJoint(slide, at.fk.world, rest, 1, 0.25f * axis + 0.4f * side);
  CHECK(slid.params[0] == doctest::Approx(0.25f));
}
