// BVH: hand-written files with known answers, the channel-order rule, and round trips
// (rig + animation -> BVH -> import -> the same world positions every frame).

#include <cmath>
#include <random>
#include <string>

#include <doctest/doctest.h>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/rig_json.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

std::vector<glm::vec3> worldPositions(const Skeleton& skeleton, std::span<const float> params) {
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, params, fk);
  std::vector<glm::vec3> out;
  for (const glm::mat4& m : fk.world) out.emplace_back(m[3]);
  return out;
}

float rigSize(const Skeleton& skeleton) {
  float size = 0.0f;
  for (const glm::vec3& p : worldPositions(skeleton, defaultPose(skeleton).params)) size = std::max(size, test::maxDifference(p, glm::vec3(0.0f)));
  return std::max(size, 1e-3f);
}

// Every joint of `a` that `b` has by name sits at the same world position in every frame.
void requireSameMotion(const Skeleton& a, const Animation& animationA, const Skeleton& b, const Animation& animationB,
                       float relativeTolerance) {
  REQUIRE(animationB.end() - animationB.start() == doctest::Approx(animationA.end() - animationA.start()));
  REQUIRE(animationB.fps() == doctest::Approx(animationA.fps()).epsilon(1e-9));
  const float tolerance = relativeTolerance * rigSize(a);
  int compared = 0;
  for (double f = 0; f <= animationA.end() - animationA.start(); f += 1.0) {
    const auto pa = worldPositions(a, samplePose(a, animationA, animationA.start() + f).params);
    const auto pb = worldPositions(b, samplePose(b, animationB, animationB.start() + f).params);
    for (JointIndex i = 0; i < a.jointCount(); ++i) {
      const auto j = b.findJoint(a.joint(i).name);
      REQUIRE_MESSAGE(j, a.joint(i).name);
      const float d = test::maxDifference(pa[static_cast<std::size_t>(i)], pb[static_cast<std::size_t>(*j)]);
      if (d > tolerance) FAIL_CHECK("frame " << f << " joint " << a.joint(i).name << " off by " << d);
      ++compared;
    }
  }
  CHECK(compared > 0);
}

io::BvhFigure requireBvh(const std::string& text, const io::BvhReadOptions& options = {}) {
  auto result = io::readBvh(text, "test.bvh", options);
  if (!result) FAIL(result.error().toString());
  return std::move(result).value();
}

Animation keyEveryFrame(const Skeleton& skeleton, int frames, double fps, unsigned seed) {
  std::mt19937 rng(seed);
  Animation animation(skeleton, fps, 0.0, frames - 1);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const auto [lo, hi] = test::randomKeyRange(skeleton, p);
    std::uniform_real_distribution<float> value(lo, hi);
    std::vector<Key> keys;
    for (int f = 0; f < frames; f += 3) keys.push_back(Key{static_cast<double>(f), value(rng), Interpolation::Cubic, {}, {}});
    animation.setCurve(p, Curve(std::move(keys)));
  }
  return animation;
}

}  // namespace

TEST_CASE("bvh: a hand-written file gives the joints, types and world positions worked out by hand") {
  // The root moves to (1, 2, 3) and turns 90 degrees about z; the child's listing
  // "Zrotation Xrotation" composes Rz * Rx: x acts first.
  const std::string text =
      "HIERARCHY\r\n"
      "ROOT hips\r\n"
      "{\r\n"
      "\tOFFSET 0 0 0\r\n"
      "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
      "\tJOINT knee\r\n"
      "\t{\r\n"
      "\t\tOFFSET 0 -2 0\r\n"
      "\t\tCHANNELS 1 Xrotation\r\n"
      "\t\tEnd Site\r\n"
      "\t\t{\r\n"
      "\t\t\tOFFSET 0 0 1\r\n"
      "\t\t}\r\n"
      "\t}\r\n"
      "}\r\n"
      "MOTION\r\n"
      "Frames: 2\r\n"
      "Frame Time: 0.04\r\n"
      "0 0 0 0 0 0 0\r\n"
      "1 2 3 90 0 0 90\r\n";
  const io::BvhFigure animation = requireBvh(text);
  const Skeleton& s = animation.skeleton;
  REQUIRE(s.jointCount() == 3);
  CHECK(s.joint(0).name == std::string("hips"));
  CHECK((s.joint(0).type == JointType::Free));
  CHECK((s.joint(0).order == EulerOrder::YXZ));  // Z X Y listed, reversed
  CHECK(s.joint(1).name == "knee");
  CHECK((s.joint(1).type == JointType::Revolute));
  CHECK(s.joint(2).name == "knee_end");
  CHECK((s.joint(2).type == JointType::Fixed));
  CHECK(animation.animation.fps() == doctest::Approx(25.0));
  CHECK(animation.animation.end() == 1.0);

  const auto rest = worldPositions(s, samplePose(s, animation.animation, 0).params);
  CHECK(test::maxDifference(rest[1], {0, -2, 0}) < 1e-6f);
  CHECK(test::maxDifference(rest[2], {0, -2, 1}) < 1e-6f);
  // Frame 1: hips at (1,2,3) turned 90 about z: the knee offset (0,-2,0) maps to (2, 0, 0).
  // The knee turns 90 about x: the end site's (0,0,1) becomes (0,-1,0) in hips space, then
  // (1, 0, 0) after the hips' turn.
  const auto moved = worldPositions(s, samplePose(s, animation.animation, 1).params);
  CHECK(test::maxDifference(moved[0], {1, 2, 3}) < 1e-6f);
  CHECK(test::maxDifference(moved[1], {3, 2, 3}) < 1e-5f);
  CHECK(test::maxDifference(moved[2], {4, 2, 3}) < 1e-5f);
}

TEST_CASE("bvh: the rotation listing composes left to right, so our order is the listing reversed") {
  // "Zrotation Xrotation Yrotation" with z = 90, x = 90: R = Rz(90) * Rx(90) * Ry(0).
  // The child at (0, 0, 1): Rx(90) takes it to (0, -1, 0), then Rz(90) to (1, 0, 0).
  // The other reading, Ry * Rx * Rz (our "ZXY"), leaves (0, 0, 1) alone under Rz and sends it to
  // (0, -1, 0) with Rx(90): the two differ, so the test tells them apart.
  const std::string text =
      "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
      " JOINT b\n {\n  OFFSET 0 0 1\n  CHANNELS 0\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.5\n90 90 0\n";
  const io::BvhFigure animation = requireBvh(text);
  CHECK((animation.skeleton.joint(0).type == JointType::Spherical));
  CHECK((animation.skeleton.joint(0).order == EulerOrder::YXZ));
  const auto p = worldPositions(animation.skeleton, samplePose(animation.skeleton, animation.animation, 0).params);
  CHECK(test::maxDifference(p[1], {1, 0, 0}) < 1e-6f);
}

TEST_CASE("bvh: a spherical joint in each of the six orders exports and re-imports exactly") {
  for (EulerOrder order : kAllEulerOrders) {
    const std::string orderName(toString(order));
    CAPTURE(orderName);
    SkeletonBuilder builder("orders");
    JointSpec root;
    root.name = "root";
    root.type = JointType::Free;
    root.order = order;
    builder.addJoint(root);
    JointSpec ball;
    ball.name = "ball";
    ball.parent = "root";
    ball.type = JointType::Spherical;
    ball.offset.translation = {0.1f, 0.4f, -0.2f};
    ball.order = order;
    builder.addJoint(ball);
    JointSpec tip;
    tip.name = "tip";
    tip.parent = "ball";
    tip.offset.translation = {0.0f, 0.3f, 0.1f};
    builder.addJoint(tip);
    const Skeleton skeleton = builder.build();
    const Animation animation = keyEveryFrame(skeleton, 20, 30.0, 11u + static_cast<unsigned>(order));

    const std::string text = io::writeBvh(skeleton, animation);
    // The listing is our order reversed: for "XYZ", "Zrotation Yrotation Xrotation".
    const std::string name(toString(order));
    const std::string listing = std::string(1, name[2]) + "rotation " + name[1] + "rotation " + name[0] + "rotation";
    CHECK(text.find("CHANNELS 3 " + listing) != std::string::npos);

    io::BvhReadOptions raw;  // the angles as written: the Euler filter would pick others for these random ones
    raw.eulerFilter = false;
    const io::BvhFigure back = requireBvh(text, raw);
    CHECK((back.skeleton.joint(*back.skeleton.findJoint("ball")).order == order));
    CHECK((back.skeleton.joint(*back.skeleton.findJoint("ball")).type == JointType::Spherical));
    // No rest rotation, so the angles are written as they are: the re-imported curves hold the
    // same values (to float rounding through degrees).
    for (double f = 0; f < 20; f += 1) {
      const Pose a = samplePose(skeleton, animation, f);
      const Pose b = samplePose(back.skeleton, back.animation, f);
      for (int p = 0; p < skeleton.paramCount(); ++p) CHECK(b.params[static_cast<std::size_t>(p)] == doctest::Approx(a.params[static_cast<std::size_t>(p)]).epsilon(1e-6));
    }
    requireSameMotion(skeleton, animation, back.skeleton, back.animation, 1e-5f);
  }
}

TEST_CASE("bvh: the human rig with every DOF animated round-trips to the same world positions") {
  auto rig = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(rig);
  const Skeleton& skeleton = rig.value();
  const Animation animation = keyEveryFrame(skeleton, 40, 24.0, 5u);
  const io::BvhFigure back = requireBvh(io::writeBvh(skeleton, animation));
  requireSameMotion(skeleton, animation, back.skeleton, back.animation, 1e-5f);
  // The jaw is a free joint that is not the root: six channels, OFFSET 0 0 0.
  const JointIndex jaw = *back.skeleton.findJoint("jaw");
  CHECK((back.skeleton.joint(jaw).type == JointType::Free));
  CHECK(back.skeleton.joint(jaw).offset.translation == glm::vec3(0.0f));
  // Leaves gained End Sites.
  CHECK(back.skeleton.findJoint("toe_l_end"));
}

TEST_CASE("bvh: rest rotations, prismatic and off-axis joints are baked in (the robot arm)") {
  auto rig = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/robot_arm.json");
  REQUIRE(rig);
  const Skeleton& skeleton = rig.value();
  const Animation animation = keyEveryFrame(skeleton, 30, 30.0, 9u);
  const std::string text = io::writeBvh(skeleton, animation);
  const io::BvhFigure back = requireBvh(text);
  requireSameMotion(skeleton, animation, back.skeleton, back.animation, 1e-5f);

  // Blender's reading: position channels replace OFFSET. Since every joint with position channels
  // is written with OFFSET 0 0 0, both readings agree.
  const io::BvhFigure blender = requireBvh(text, {.scale = 1.0, .positionsReplaceOffset = true});
  requireSameMotion(skeleton, animation, blender.skeleton, blender.animation, 1e-5f);
}

TEST_CASE("bvh: a pose exports as one frame at the given frame rate") {
  auto rig = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(rig);
  Pose pose = defaultPose(rig.value());
  pose.params[3] = 0.4f;
  pose.params[10] = -0.7f;
  const std::string text = io::writeBvh(rig.value(), pose, 60.0);
  CHECK(text.find("Frames: 1\n") != std::string::npos);
  const io::BvhFigure back = requireBvh(text);
  CHECK(back.animation.fps() == doctest::Approx(60.0));
  const auto a = worldPositions(rig.value(), pose.params);
  const auto b = worldPositions(back.skeleton, samplePose(back.skeleton, back.animation, 0).params);
  for (JointIndex i = 0; i < rig.value().jointCount(); ++i) {
    CHECK(test::maxDifference(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(*back.skeleton.findJoint(rig.value().joint(i).name))]) < 1e-5f);
  }
}

TEST_CASE("bvh: scale multiplies offsets and positions; replace-offset drops OFFSET where positions are") {
  const std::string text =
      "HIERARCHY\nROOT r\n{\n OFFSET 10 20 30\n CHANNELS 3 Xposition Yposition Zposition\n"
      " JOINT c\n {\n  OFFSET 0 100 0\n  CHANNELS 3 Xrotation Yrotation Zrotation\n"
      "  End Site\n  {\n   OFFSET 0 50 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 0 0 0\n";
  const io::BvhFigure added = requireBvh(text, {.scale = 0.01});
  auto p = worldPositions(added.skeleton, samplePose(added.skeleton, added.animation, 0).params);
  CHECK(test::maxDifference(p[0], {0.11f, 0.22f, 0.33f}) < 1e-6f);
  CHECK(test::maxDifference(p[1], {0.11f, 1.22f, 0.33f}) < 1e-6f);
  CHECK(test::maxDifference(p[2], {0.11f, 1.72f, 0.33f}) < 1e-6f);
  CHECK((added.skeleton.joint(0).type == JointType::Free));  // positions only: rotations locked
  CHECK(added.skeleton.paramLimit(3).max == 0.0f);

  const io::BvhFigure replaced = requireBvh(text, {.scale = 1.0, .positionsReplaceOffset = true});
  p = worldPositions(replaced.skeleton, samplePose(replaced.skeleton, replaced.animation, 0).params);
  CHECK(test::maxDifference(p[0], {1, 2, 3}) < 1e-6f);
  CHECK(test::maxDifference(p[1], {1, 102, 3}) < 1e-5f);

  CHECK_FALSE(io::readBvh(text, "s.bvh", {.scale = 0.0}));
  CHECK_FALSE(io::readBvh(text, "s.bvh", {.scale = NAN}));
}

TEST_CASE("bvh: writing what was read gives the same text again") {
  const std::string text =
      "HIERARCHY\nROOT hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
      "\tJOINT leg\n\t{\n\t\tOFFSET 0 -1 0\n\t\tCHANNELS 3 Yrotation Xrotation Zrotation\n"
      "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 -1 0\n\t\t}\n\t}\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.25\n0 1 0 10 20 30 -5 6 7\n0.5 1 0 11 21 31 -4 5 6\n";
  const io::BvhFigure animation = requireBvh(text);
  CHECK(io::writeBvh(animation.skeleton, animation.animation) == text);
}

TEST_CASE("bvh: a 100,000-frame clip imports whole, its last row in the last key") {
  std::string text =
      "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      " JOINT spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "  End Site\n  {\n   OFFSET 0 10 0\n  }\n }\n}\nMOTION\nFrames: 100000\nFrame Time: 0.008333\n";
  for (int f = 0; f < 100000; ++f) {
    text += std::to_string(f % 100) + " 0 " + std::to_string(f / 1000) + " 0 0 0 " + std::to_string(f % 360 - 180) + " 0 0\n";
  }
  io::BvhReadOptions raw;  // the last row as written (the Euler filter would unwrap the spine's 277 turns)
  raw.eulerFilter = false;
  const io::BvhFigure animation = requireBvh(text, raw);
  CHECK(animation.animation.end() == 99999.0);
  const Pose last = samplePose(animation.skeleton, animation.animation, 99999.0);
  CHECK(last.params[0] == 99.0f);   // hips tx: 99999 % 100
  CHECK(last.params[2] == 99.0f);   // hips tz: 99999 / 1000
  const int spineZ = animation.skeleton.joint(*animation.skeleton.findJoint("spine")).firstParam + 2;
  CHECK(last.params[static_cast<std::size_t>(spineZ)] == doctest::Approx(glm::radians(99999.0 - 360.0 * 277 - 180.0)));
}
