#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "posekit/math/transform.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kQuarterPi = std::numbers::pi_v<float> / 4;

template <class F>
JointSpec tweak(JointSpec s, F change) {
  change(s);
  return s;
}

JointSpec root() { return spec("hips", std::nullopt, JointType::Free); }
JointSpec elbow() { return spec("elbow", "hips", JointType::Revolute, {0, 0.3f, 0}); }
JointSpec slider() { return spec("slider", "hips", JointType::Prismatic, {0, 0.3f, 0}); }

std::string namesInOrder(const Skeleton& skeleton) {
  std::string names;
  for (const JointDesc& joint : skeleton.joints()) names += (names.empty() ? "" : " ") + joint.name;
  return names;
}

}  // namespace

TEST_CASE("skeleton builder: rejects bad specs with the full message, the field and the joint") {
  const struct Row {
    const char* name;
    std::vector<JointSpec> specs;
    const char* message;
    const char* field;
    int joint;
    int param;
  } kBad[] = {
      {"no joints", {}, "joints: no joints", "joints", -1, -1},
      {"empty name", {root(), spec("", "hips")}, "joint 1: name: empty name", "name", 1, -1},
      {"duplicate name", {root(), spec("arm", "hips"), spec("arm", "hips")},
       "joint 2 'arm': name: duplicate name \"arm\" (joint 1 has it too)", "name", 2, -1},
      {"unknown parent", {root(), spec("arm", "torso")},
       "joint 1 'arm': parent: unknown joint \"torso\"", "parent", 1, -1},
      {"two roots", {root(), spec("arm", "hips"), spec("other", std::nullopt)},
       "joint 2 'other': parent: a second root (\"hips\" has no parent either); exactly one joint may have parent null",
       "parent", 2, -1},
      {"three-joint cycle", {root(), spec("a", "c"), spec("b", "a"), spec("c", "b")},
       "joint 1 'a': parent: the parents form a cycle: \"a\" -> \"c\" -> \"b\" -> \"a\"", "parent", 1, -1},
      {"cycle reached through a joint not on it",
       {root(), spec("tail", "a"), spec("a", "c"), spec("b", "a"), spec("c", "b")},
       "joint 2 'a': parent: the parents form a cycle: \"a\" -> \"c\" -> \"b\" -> \"a\"", "parent", 2, -1},
      {"self-parent", {root(), spec("loop", "loop")},
       "joint 1 'loop': parent: the parents form a cycle: \"loop\" -> \"loop\"", "parent", 1, -1},
      {"no root, only a cycle", {spec("a", "b"), spec("b", "a")},
       "joint 0 'a': parent: no root (every joint has a parent); the parents form a cycle: \"a\" -> \"b\" -> \"a\"",
       "parent", 0, -1},
      {"zero-length revolute axis", {root(), test::withAxis(elbow(), {0, 0, 0})},
       "joint 1 'elbow': axis: zero-length axis", "axis", 1, -1},
      {"zero-length prismatic axis", {root(), test::withAxis(slider(), {1e-7f, 0, 0})},
       "joint 1 'slider': axis: zero-length axis", "axis", 1, -1},
      {"NaN in the axis", {root(), test::withAxis(elbow(), {0, kNaN, 1})},
       "joint 1 'elbow': axis: not a finite number", "axis", 1, -1},
      {"inf in the axis", {root(), test::withAxis(slider(), {kInf, 0, 0})},
       "joint 1 'slider': axis: not a finite number", "axis", 1, -1},
      {"NaN in the translation", {root(), tweak(elbow(), [](JointSpec& s) { s.offset.translation.y = kNaN; })},
       "joint 1 'elbow': offset.translation: not a finite number", "offset.translation", 1, -1},
      {"inf in the translation", {tweak(root(), [](JointSpec& s) { s.offset.translation.x = -kInf; })},
       "joint 0 'hips': offset.translation: not a finite number", "offset.translation", 0, -1},
      {"NaN in the rotation", {root(), tweak(elbow(), [](JointSpec& s) { s.offset.rotation.z = kNaN; })},
       "joint 1 'elbow': offset.rotation: not a finite number", "offset.rotation", 1, -1},
      {"inf in the rotation", {root(), tweak(elbow(), [](JointSpec& s) { s.offset.rotation.x = kInf; })},
       "joint 1 'elbow': offset.rotation: not a finite number", "offset.rotation", 1, -1},
      {"NaN in the proxy centre", {root(), tweak(elbow(), [](JointSpec& s) { s.proxy = ProxyBox{{kNaN, 0, 0}, {1, 1, 1}, {}}; })},
       "joint 1 'elbow': proxy: not a finite number", "proxy", 1, -1},
      {"inf in the proxy size", {root(), tweak(elbow(), [](JointSpec& s) { s.proxy = ProxyBox{{}, {1, kInf, 1}, {}}; })},
       "joint 1 'elbow': proxy: not a finite number", "proxy", 1, -1},
      {"NaN in the proxy rotation", {root(), tweak(elbow(), [](JointSpec& s) { s.proxy = ProxyBox{{}, {1, 1, 1}, {0, 0, kNaN}}; })},
       "joint 1 'elbow': proxy: not a finite number", "proxy", 1, -1},
      {"negative proxy size", {root(), tweak(elbow(), [](JointSpec& s) { s.proxy = ProxyBox{{}, {0.1f, 0.3f, -0.1f}, {}}; })},
       "joint 1 'elbow': proxy: negative size", "proxy", 1, -1},
      {"angle min above max (1 rad, 0.5 rad)", {root(), test::withLimit(elbow(), 0, 1.0f, 0.5f, 0.75f)},
       "joint 1 'elbow': limits.angle: min 57.2958 deg is above max 28.6479 deg", "limits.angle", 1, 0},
      {"length min above max", {root(), test::withLimit(slider(), 0, 0.3f, 0.1f, 0.2f)},
       "joint 1 'slider': limits.distance: min 0.3 m is above max 0.1 m", "limits.distance", 1, 0},
      {"free joint's rx min above max", {test::withLimit(root(), 3, 0.5f, -0.5f, 0.0f)},
       "joint 0 'hips': limits.rx: min 28.6479 deg is above max -28.6479 deg", "limits.rx", 0, 3},
      {"default above max", {root(), test::withLimit(elbow(), 0, -kQuarterPi, kQuarterPi, 2 * kQuarterPi)},
       "joint 1 'elbow': limits.angle: default 90 deg is outside [-45 deg, 45 deg]", "limits.angle", 1, 0},
      {"default below a one-sided min", {root(), test::withLimit(elbow(), 0, 0.0f, kInf, -1.0f)},
       "joint 1 'elbow': limits.angle: default -57.2958 deg is outside [0 deg, inf deg]", "limits.angle", 1, 0},
      {"length default below min", {root(), test::withLimit(slider(), 0, 0.0f, 0.5f, -0.1f)},
       "joint 1 'slider': limits.distance: default -0.1 m is outside [0 m, 0.5 m]", "limits.distance", 1, 0},
      {"free joint's ty default outside", {test::withLimit(root(), 1, 0.5f, 2.0f, 0.0f)},
       "joint 0 'hips': limits.ty: default 0 m is outside [0.5 m, 2 m]", "limits.ty", 0, 1},
      {"NaN min", {root(), test::withLimit(elbow(), 0, kNaN, 1.0f)},
       "joint 1 'elbow': limits.angle: not a finite number", "limits.angle", 1, 0},
      {"NaN max", {root(), test::withLimit(slider(), 0, 0.0f, kNaN)},
       "joint 1 'slider': limits.distance: not a finite number", "limits.distance", 1, 0},
      {"infinite default", {root(), test::withLimit(elbow(), 0, -kInf, kInf, kInf)},
       "joint 1 'elbow': limits.angle: not a finite number", "limits.angle", 1, 0},
      {"spherical rz NaN default",
       {root(), test::withLimit(spec("ball", "hips", JointType::Spherical), 2, -1.0f, 1.0f, kNaN)},
       "joint 1 'ball': limits.rz: not a finite number", "limits.rz", 1, 2},
  };
  for (const Row& row : kBad) {
    CAPTURE(row.name);
    SkeletonBuilder builder("bad");
    for (const JointSpec& s : row.specs) builder.addJoint(s);
    bool threw = false;
    try {
      (void)builder.build();
    } catch (const SkeletonError& e) {
      threw = true;
      CHECK(std::string(e.what()) == row.message);
      CHECK(e.field() == row.field);
      CHECK(e.joint() == row.joint);
      CHECK(e.param() == row.param);
      // The detail is the message after "<field>: ".
      const std::string message = row.message;
      const std::string lead = std::string(row.field) + ": ";
      CHECK(e.detail() == message.substr(message.find(lead) + lead.size()));
    }
    CHECK(threw);
  }
}

TEST_CASE("skeleton builder: axis and limit rules apply only to the types that have them") {
  // A spherical joint's axis is unused, so a zero one is fine; a fixed joint's limits are unused.
  const Skeleton skeleton = test::build({root(), test::withAxis(spec("ball", "hips", JointType::Spherical), {0, 0, 0}),
                                         test::withLimit(spec("weld", "hips"), 0, 1.0f, -1.0f)});
  CHECK(skeleton.jointCount() == 3);
  // A revolute joint's limits beyond its one parameter are unused too.
  const Skeleton other = test::build({test::withLimit(spec("j", std::nullopt, JointType::Revolute), 1, 1.0f, -1.0f)});
  CHECK(other.paramCount() == 1);
}

TEST_CASE("skeleton builder: joints added child-first come out parent-before-child") {
  SkeletonBuilder builder("reversed");
  CHECK(builder.addJoint(spec("hand", "forearm")) == 0);
  CHECK(builder.addJoint(spec("forearm", "arm", JointType::Revolute)) == 1);
  CHECK(builder.addJoint(spec("head", "hips", JointType::Spherical)) == 2);
  CHECK(builder.addJoint(spec("arm", "hips", JointType::Spherical)) == 3);
  CHECK(builder.addJoint(spec("hips", std::nullopt, JointType::Free)) == 4);
  CHECK(builder.specCount() == 5);
  const Skeleton skeleton = builder.build();
  CHECK(skeleton.name() == "reversed");
  REQUIRE(skeleton.jointCount() == 5);
  const auto parents = skeleton.parents();
  REQUIRE(parents.size() == 5);
  CHECK(parents[0] == kNoParent);
  CHECK(skeleton.joint(0).name == "hips");
  for (int i = 1; i < skeleton.jointCount(); ++i) {
    CAPTURE(skeleton.joint(i).name);
    CHECK(parents[i] >= 0);
    CHECK(parents[i] < i);
    CHECK(skeleton.joint(i).parent == parents[i]);
  }
  // Each joint's parent is the one its spec named.
  const auto parentName = [&](const char* name) {
    return skeleton.joint(skeleton.joint(*skeleton.findJoint(name)).parent).name;
  };
  CHECK(parentName("hand") == "forearm");
  CHECK(parentName("forearm") == "arm");
  CHECK(parentName("arm") == "hips");
  CHECK(parentName("head") == "hips");
  // Siblings keep the order they were added in.
  CHECK(*skeleton.findJoint("head") < *skeleton.findJoint("arm"));
}

TEST_CASE("skeleton builder: lookup by name, params, children and the owner of each param") {
  // hips (free, 6) > spine (spherical, 3) > neck (fixed, 0); hips > knee (revolute, 1);
  // hips > slide (prismatic, 1).
  const Skeleton skeleton = test::build({root(), spec("spine", "hips", JointType::Spherical, {0, 0.1f, 0}),
                                         spec("knee", "hips", JointType::Revolute, {0.1f, -0.4f, 0}),
                                         spec("slide", "hips", JointType::Prismatic),
                                         spec("neck", "spine", JointType::Fixed, {0, 0.5f, 0})});
  CHECK(skeleton.paramCount() == 6 + 3 + 1 + 1 + 0);
  CHECK(namesInOrder(skeleton) == "hips spine neck knee slide");
  const JointIndex hips = *skeleton.findJoint("hips");
  const JointIndex spine = *skeleton.findJoint("spine");
  const JointIndex neck = *skeleton.findJoint("neck");
  const JointIndex knee = *skeleton.findJoint("knee");
  const JointIndex slide = *skeleton.findJoint("slide");
  CHECK(skeleton.joint(knee).name == "knee");
  CHECK_FALSE(skeleton.findJoint("Knee").has_value());
  CHECK_FALSE(skeleton.findJoint("").has_value());
  CHECK_FALSE(skeleton.findJoint("zzz").has_value());

  // Parameters follow the skeleton order: hips 0..5, spine 6..8, knee 9, slide 10.
  CHECK(skeleton.joint(hips).firstParam == 0);
  CHECK(skeleton.joint(spine).firstParam == 6);
  CHECK(skeleton.joint(knee).firstParam == 9);
  CHECK(skeleton.joint(slide).firstParam == 10);
  CHECK(skeleton.findParam(hips, "tx") == 0);
  CHECK(skeleton.findParam(hips, "rz") == 5);
  CHECK(skeleton.findParam(spine, "ry") == 7);
  CHECK(skeleton.findParam(knee, "angle") == 9);
  CHECK(skeleton.findParam(slide, "distance") == 10);
  CHECK_FALSE(skeleton.findParam(knee, "distance").has_value());
  CHECK_FALSE(skeleton.findParam(neck, "angle").has_value());
  CHECK_FALSE(skeleton.findParam(spine, "tx").has_value());

  const JointIndex expectedOwner[] = {hips, hips, hips, hips, hips, hips, spine, spine, spine, knee, slide};
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    CAPTURE(p);
    CHECK(skeleton.jointOfParam(p) == expectedOwner[p]);
  }

  const auto hipsChildren = skeleton.children(hips);
  REQUIRE(hipsChildren.size() == 3);
  CHECK(hipsChildren[0] == spine);
  CHECK(hipsChildren[1] == knee);
  CHECK(hipsChildren[2] == slide);
  REQUIRE(skeleton.children(spine).size() == 1);
  CHECK(skeleton.children(spine)[0] == neck);
  CHECK(skeleton.children(neck).empty());
  CHECK(skeleton.children(knee).empty());
}

TEST_CASE("skeleton builder: paramCount sums the per-type counts") {
  for (JointType type : kAllJointTypes) {
    CAPTURE(toString(type));
    CHECK(test::makeChain(4, type).paramCount() == 4 * paramCount(type));
  }
  CHECK(paramCount(JointType::Fixed) == 0);
  CHECK(paramCount(JointType::Revolute) == 1);
  CHECK(paramCount(JointType::Prismatic) == 1);
  CHECK(paramCount(JointType::Spherical) == 3);
  CHECK(paramCount(JointType::Free) == 6);
  CHECK(test::makeHuman().paramCount() == 6 + 4 * 3 + 2 * (3 + 1 + 3 + 3 + 1 + 3));
}

TEST_CASE("skeleton builder: limits, offsets and the unit axis are stored as given") {
  JointSpec knee = test::withLimit(test::withAxis(spec("knee", "hips", JointType::Revolute), {0, 3, 4}), 0, -0.1f, 2.0f, 0.5f);
  knee.offset.rotation = {0.1f, 0.2f, 0.3f};
  knee.offset.order = EulerOrder::ZYX;
  const Skeleton skeleton = test::build({root(), knee});
  const JointDesc& desc = skeleton.joint(1);
  CHECK(test::maxDifference(desc.axis, {0, 0.6f, 0.8f}) < 1e-7f);
  CHECK(desc.limits[0] == ParamLimit{-0.1f, 2.0f, 0.5f});
  CHECK(skeleton.paramLimit(desc.firstParam) == ParamLimit{-0.1f, 2.0f, 0.5f});
  CHECK(desc.offset == knee.offset);
  CHECK(test::maxDifference(toMat4(desc.parentFromRest), test::referenceRest(knee.offset)) < 1e-6f);
  // An axis already unit to float precision (its length rounds to 1 - 6e-8) is kept bit for bit,
  // though dividing by that length would change it.
  const glm::vec3 unit(0x1.33e20ep-1f, 0x1.1ccc86p-1f, 0x1.25ab52p-1f);
  REQUIRE(unit / glm::length(unit) != unit);
  const Skeleton unitAxis = test::build({test::withAxis(spec("j", std::nullopt, JointType::Revolute), unit)});
  CHECK(unitAxis.joint(0).axis == unit);
}

TEST_CASE("skeleton builder: the mirror map pairs _l/_r, .L/.R and Left/Right, others map to themselves") {
  const Skeleton skeleton = test::build({root(), spec("arm_l", "hips"), spec("arm_r", "hips"),
                                         spec("leg.L", "hips"), spec("leg.R", "hips"),
                                         spec("LeftArm", "hips"), spec("RightArm", "hips"),
                                         spec("foot_l", "hips"),  // no foot_r
                                         spec("Spine", "hips")});
  const auto index = [&](const char* name) { return *skeleton.findJoint(name); };
  const struct { const char* a; const char* b; } kPairs[] = {
      {"arm_l", "arm_r"}, {"leg.L", "leg.R"}, {"LeftArm", "RightArm"}};
  for (const auto& pair : kPairs) {
    CAPTURE(pair.a);
    CHECK(skeleton.mirror(index(pair.a)) == index(pair.b));
    CHECK(skeleton.mirror(index(pair.b)) == index(pair.a));
  }
  for (const char* alone : {"hips", "foot_l", "Spine"}) {
    CAPTURE(alone);
    CHECK(skeleton.mirror(index(alone)) == index(alone));
  }
  const Skeleton human = test::makeHuman();
  CHECK(human.mirror(*human.findJoint("LeftForeArm")) == *human.findJoint("RightForeArm"));
  CHECK(human.mirror(*human.findJoint("RightToeBase")) == *human.findJoint("LeftToeBase"));
  CHECK(human.mirror(*human.findJoint("Head")) == *human.findJoint("Head"));
}

TEST_CASE("skeleton builder: mirroredName swaps side markers and leaves unsided names alone") {
  const struct { const char* name; const char* mirrored; } kSided[] = {
      {"hand_l", "hand_r"}, {"hand_r", "hand_l"}, {"Hand_L", "Hand_R"}, {"Hand_R", "Hand_L"},
      {"arm.L", "arm.R"},   {"arm.R", "arm.L"},   {"arm.l", "arm.r"},   {"arm.r", "arm.l"},
      {"LeftArm", "RightArm"}, {"RightUpLeg", "LeftUpLeg"}, {"Left_Arm", "Right_Arm"},
      {"left_arm", "right_arm"}, {"rightFoot", "leftFoot"},
  };
  for (const auto& row : kSided) {
    CAPTURE(row.name);
    const auto mirrored = mirroredName(row.name);
    REQUIRE(mirrored.has_value());
    CHECK(*mirrored == row.mirrored);
    CHECK(mirroredName(*mirrored) == row.name);  // and back
  }
  for (const char* unsided : {"Hips", "Spine1", "_l", ".R", "Left", "Right", "Leftover", "lefty", "hand_x",
                              "l", ""}) {
    CAPTURE(unsided);
    CHECK_FALSE(mirroredName(unsided).has_value());
  }
}

TEST_CASE("skeleton builder: a joint without a proxy gets a box along the bone to its first child") {
  const struct { const char* name; glm::vec3 toChild; } kBones[] = {
      {"up", {0, 0.4f, 0}},
      {"down", {0, -0.42f, 0}},
      {"along x", {0.28f, 0, 0}},
      {"skew", {0.3f, -0.4f, 1.2f}},
      {"mostly backwards", {0.01f, -0.02f, -0.5f}},
  };
  for (const auto& row : kBones) {
    CAPTURE(row.name);
    const Skeleton skeleton = test::build({spec("bone", std::nullopt, JointType::Spherical),
                                           spec("child", "bone", JointType::Fixed, row.toChild),
                                           spec("second", "bone", JointType::Fixed, {5, 5, 5})});
    const ProxyBox& box = skeleton.joint(0).proxy;
    CHECK_FALSE(skeleton.joint(0).explicitProxy.has_value());
    const float length = glm::length(row.toChild);
    CHECK(test::maxDifference(box.center, 0.5f * row.toChild) < 1e-6f);
    CHECK(box.size.y == doctest::Approx(length).epsilon(1e-6));
    CHECK(box.size.x == box.size.z);
    CHECK(box.size.x > 0.0f);
    CHECK(box.size.x < length);
    // The box's long side (its local +y) points along the bone, toward the first child.
    const Transform jointFromBox = box.jointFromBox();
    CHECK(isRotation(jointFromBox.rotation));
    CHECK(test::maxDifference(transformVector(jointFromBox, {0, 1, 0}), row.toChild / length) < 1e-5f);
    // Both ends of the long side sit on the joint and on the child.
    CHECK(test::maxDifference(transformPoint(jointFromBox, {0, -0.5f * box.size.y, 0}), {0, 0, 0}) < 1e-5f);
    CHECK(test::maxDifference(transformPoint(jointFromBox, {0, 0.5f * box.size.y, 0}), row.toChild) < 1e-5f);
  }
}

TEST_CASE("skeleton builder: a leaf without a proxy has zero size; an explicit proxy is kept") {
  ProxyBox given;
  given.center = {0.1f, 0.2f, 0.3f};
  given.size = {0.4f, 0.5f, 0.6f};
  given.rotation = {0.7f, 0.8f, 0.9f};
  JointSpec boxed = spec("boxed", "hips", JointType::Fixed, {0, 1, 0});
  boxed.proxy = given;
  const Skeleton skeleton = test::build({root(), boxed, spec("leaf", "boxed", JointType::Fixed, {0, 1, 0}),
                                         spec("onTop", "hips", JointType::Fixed, {0, 0, 0}),
                                         spec("atZero", "onTop", JointType::Fixed, {0, 0, 0})});
  const JointDesc& leaf = skeleton.joint(*skeleton.findJoint("leaf"));
  CHECK_FALSE(leaf.explicitProxy.has_value());
  CHECK(leaf.proxy.size == glm::vec3(0.0f));
  const JointDesc& kept = skeleton.joint(*skeleton.findJoint("boxed"));
  CHECK(kept.explicitProxy == given);
  CHECK(kept.proxy == given);  // not replaced by the bone to "leaf"
  // A child sitting on the joint leaves no bone to draw.
  CHECK(skeleton.joint(*skeleton.findJoint("onTop")).proxy.size == glm::vec3(0.0f));
}

TEST_CASE("skeleton builder: eulerParam is where a joint's rx is in the pose, -1 without Euler angles") {
  // Params laid out in skeleton order: root free 0..5 (rx at 3), hinge 6, ball 7..9 (rx at 7), slide 10.
  const Skeleton s = test::build({spec("root", std::nullopt, JointType::Free), spec("hinge", "root", JointType::Revolute),
                                  spec("ball", "hinge", JointType::Spherical), spec("slide", "ball", JointType::Prismatic),
                                  spec("tip", "slide", JointType::Fixed)});
  const auto euler = [&](const char* name) { return s.joint(*s.findJoint(name)).eulerParam(); };
  CHECK(euler("root") == 3);
  CHECK(euler("hinge") == -1);
  CHECK(euler("ball") == 7);
  CHECK(euler("slide") == -1);
  CHECK(euler("tip") == -1);
  CHECK(s.joint(*s.findJoint("ball")).paramName(0) == "rx");
}
