// Every path that clamps a pose brings a swing-twist joint onto its cone the same way: the joint
// panel's slider, loading a pose file, sampling an animation, IK (solveIk and solveTwoBone) and
// the command line's --set (tests/cli/swing_cli_test.cpp). On the bundled human, thigh_l taken
// to 150 degrees of flexion (its cone allows 120) and 20 of abduction.
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/ik/ik_solver.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/ik/two_bone.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/pose/pose.hpp"
#include "support/human_session.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

namespace {

struct Thigh {
  int rx, rz;
};

Thigh thighParams(const Skeleton& skeleton) {
  const JointIndex thigh = *skeleton.findJoint("thigh_l");
  return {*skeleton.findParam(thigh, "rx"), *skeleton.findParam(thigh, "rz")};
}

// The input every path gets, and what clampToLimits makes of it.
Pose outsidePose(const Skeleton& skeleton) {
  Pose pose = defaultPose(skeleton);
  const Thigh t = thighParams(skeleton);
  pose.params[t.rx] = degreesToRadians(-150.0f);
  pose.params[t.rz] = degreesToRadians(20.0f);
  return pose;
}

Pose expectedPose(const Skeleton& skeleton) {
  Pose pose = outsidePose(skeleton);
  clampToLimits(skeleton, pose);
  return pose;
}

void checkSame(const Pose& actual, const Pose& expected, float tolerance = 0.0f) {
  REQUIRE(actual.params.size() == expected.params.size());
  for (std::size_t p = 0; p < actual.params.size(); ++p) {
    CAPTURE(p);
    CHECK(std::abs(actual.params[p] - expected.params[p]) <= tolerance);
  }
}

}  // namespace

TEST_CASE("swing paths: the reference clamp takes thigh_l onto its cone, at most 120 degrees of flexion") {
  auto session = test::humanSession();
  const Skeleton& skeleton = session.editor().skeleton();
  const JointDesc& thigh = skeleton.joint(*skeleton.findJoint("thigh_l"));
  REQUIRE(thigh.swingTwist.has_value());
  CHECK_FALSE(withinLimits(skeleton, outsidePose(skeleton)));
  const Pose expected = expectedPose(skeleton);
  CHECK(withinLimits(skeleton, expected));
  const glm::vec3 angles(expected.params[thigh.firstParam], expected.params[thigh.firstParam + 1],
                         expected.params[thigh.firstParam + 2]);
  const SwingTwistAngles split = decomposeSwingTwist(*thigh.swingTwist, eulerToMatrix(thigh.order, angles));
  // rx -150 after rz 20 (order YZX) swings the bone up past the horizontal: a swing of about
  // (-117, 85) degrees, far outside the 45 degrees of abduction. Its nearest allowed point lies on
  // the flexion-abduction quarter: (a / 120)^2 + (b / 45)^2 = 1, a < 0 < b.
  const float a = radiansToDegrees(split.a), b = radiansToDegrees(split.b);
  CHECK(a < -80.0f);
  CHECK(b > 0.0f);
  CHECK(b < 45.0f);
  CHECK((a / 120.0f) * (a / 120.0f) + (b / 45.0f) * (b / 45.0f) == doctest::Approx(1.0f).epsilon(1e-3));
  // The bone still points forward and down-ish: not through the body.
  const glm::vec3 bone = eulerToMatrix(thigh.order, angles) * glm::vec3(0, -1, 0);
  CHECK(bone.z > 0.8f);
}

TEST_CASE("swing paths: the joint panel's slider") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const Thigh t = thighParams(skeleton);
  editor.beginDrag("Set thigh_l.rz");
  editor.dragParam(t.rz, degreesToRadians(20.0f));  // inside: kept as it is
  editor.endDrag();
  editor.beginDrag("Set thigh_l.rx");
  editor.dragParam(t.rx, degreesToRadians(-150.0f));
  editor.endDrag();
  checkSame(editor.pose(), expectedPose(skeleton));
}

TEST_CASE("swing paths: loading a pose file, with a warning naming the joint") {
  auto session = test::humanSession();
  const Skeleton& skeleton = session.editor().skeleton();
  test::TempDir dir;
  const std::string path = dir.write("pose.json", R"({"format": "posekit-pose", "version": 1, "rig": "human",
    "values": {"thigh_l": {"rx": -150, "rz": 20}}})");
  const auto loaded = io::loadPoseFile(path, skeleton);
  REQUIRE(loaded.ok());
  checkSame(loaded.value(), expectedPose(skeleton));
  REQUIRE(loaded.warnings().size() == 1);
  CHECK(loaded.warnings()[0].find("pose.json:2:27: values.thigh_l: outside the swing cone or twist range; clamped to rx ") !=
        std::string::npos);
  REQUIRE(session.openPose(path));
  checkSame(session.editor().pose(), expectedPose(skeleton));
}

TEST_CASE("swing paths: sampling an animation") {
  auto session = test::humanSession();
  const Skeleton& skeleton = session.editor().skeleton();
  test::TempDir dir;
  const std::string path = dir.write("anim.json", R"({"format": "posekit-anim", "version": 1, "rig": "human",
    "fps": 24, "start": 0, "end": 10, "channels": [
      {"joint": "thigh_l", "dof": "rx", "keys": [{"frame": 0, "value": -150}, {"frame": 10, "value": -150}]},
      {"joint": "thigh_l", "dof": "rz", "keys": [{"frame": 0, "value": 20}, {"frame": 10, "value": 20}]}]})");
  REQUIRE(session.openAnimation(path));
  session.editor().setFrame(5);
  // The sampled cubic between equal keys is -150 to within a float rounding, so the clamp lands
  // within as much.
  checkSame(session.editor().pose(), expectedPose(skeleton), 1e-6f);
}

TEST_CASE("swing paths: IK starts from the clamped pose and never leaves the cone") {
  auto session = test::humanSession();
  const Skeleton& skeleton = session.editor().skeleton();
  const Pose expected = expectedPose(skeleton);
  const JointIndex knee = *skeleton.findJoint("knee_l");
  const JointIndex hips = *skeleton.findJoint("hips");
  IkWorkspace workspace(skeleton);
  FkBuffers fk(skeleton);
  const auto& world = fk.world;
  // A target where the knee is in the clamped pose: the clamped start already reaches it.
  computeForwardKinematics(skeleton, expected, fk);
  IkEffector effector;
  effector.joint = knee;
  effector.chainRoot = hips;
  effector.targetPosition = glm::vec3(world[knee][3]);
  Pose pose = outsidePose(skeleton);
  const IkResult result = solveIk(skeleton, std::span(&effector, 1), pose.params, workspace);
  CHECK(result.converged);
  checkSame(pose, expected, 1e-4f);
  // A target only 150 degrees of flexion would reach: the knee gets as near as the cone lets it.
  computeForwardKinematics(skeleton, outsidePose(skeleton), fk);
  effector.targetPosition = glm::vec3(world[knee][3]);
  pose = defaultPose(skeleton);
  solveIk(skeleton, std::span(&effector, 1), pose.params, workspace);
  // Held at the cone's edge, its Euler values stay near where they were (no drift by whole turns).
  const JointDesc& thigh = skeleton.joint(*skeleton.findJoint("thigh_l"));
  for (int k = 0; k < 3; ++k) CHECK(std::abs(pose.params[thigh.firstParam + k]) < 2.0f * kPiF);
  CHECK(withinLimits(skeleton, pose));
  // The two-bone solver, reaching up in front of the chest with the foot.
  const JointIndex ankle = *skeleton.findJoint("ankle_l");
  computeForwardKinematics(skeleton, defaultPose(skeleton), fk);
  const glm::vec3 hip = glm::vec3(world[*skeleton.findJoint("thigh_l")][3]);
  pose = defaultPose(skeleton);
  solveTwoBone(skeleton, {*skeleton.findJoint("thigh_l"), knee, ankle, glm::vec3(0.0f)}, hip + glm::vec3(0, 0.4f, 0.3f),
               glm::vec3(0, 0, 1), pose.params);
  CHECK(withinLimits(skeleton, pose));
}
