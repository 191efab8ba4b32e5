// URDF import: the real robots in tests/data/real/urdf and our own assets/robots/pk_arm.urdf come
// out with the right joints, limits and frames, and bad files are refused with their line.
// Expected frames are chained here from the files' own numbers with a small double-precision
// rotation helper (R = Rz(yaw) Ry(pitch) Rx(roll), written out), never with posekit's RestOffset
// or Euler code.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <console_bridge/console.h>
#include <doctest/doctest.h>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/urdf_import.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

using namespace posekit;

namespace {

const std::string kUrdfDir = std::string(POSEKIT_TEST_DATA_DIR) + "/real/urdf";  // copies of ../shared/data/urdf
const std::string kUr5 = kUrdfDir + "/ur5_robot.urdf";
const std::string kPanda = kUrdfDir + "/panda.urdf";
const std::string kR2d2 = kUrdfDir + "/r2d2_flexible.urdf";
const std::string kPkArm = std::string(POSEKIT_SOURCE_DIR) + "/assets/robots/pk_arm.urdf";
constexpr double kPi = std::numbers::pi;

// ---- the reference: frames as (R, p) in double precision ------------------------------------

glm::dmat3 rotX(double a) { return glm::dmat3(1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a)); }
glm::dmat3 rotY(double a) { return glm::dmat3(std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a)); }
glm::dmat3 rotZ(double a) { return glm::dmat3(std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1); }
// URDF rpy: roll about x, then pitch about y, then yaw about z, all in fixed axes.
glm::dmat3 rpy(double r, double p, double y) { return rotZ(y) * rotY(p) * rotX(r); }

struct Frame {
  glm::dmat3 r{1.0};
  glm::dvec3 p{0.0};
};

// The child frame of a joint whose <origin> is (xyz, rpy), after the joint's own motion `motion`.
Frame then(const Frame& parent, glm::dvec3 xyz, glm::dvec3 angles = glm::dvec3(0.0),
           glm::dmat3 motion = glm::dmat3(1.0), glm::dvec3 slide = glm::dvec3(0.0)) {
  const glm::dmat3 r = parent.r * rpy(angles.x, angles.y, angles.z);
  return {r * motion, parent.p + parent.r * xyz + r * slide};
}

Skeleton loadOk(const std::string& path, std::vector<std::string>* warnings = nullptr) {
  // The file's own axes: world = the root link's frame, so frames compare with the file's numbers.
  const auto result = io::loadUrdfFile(path, {.yUp = false});
  if (!result.ok()) FAIL("loadUrdfFile failed: " << result.error().toString());
  if (warnings) *warnings = result.warnings();
  return result.value();
}

Skeleton readOk(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  const auto result = io::readUrdf(text, "t.urdf", {.yUp = false});
  if (!result.ok()) FAIL("readUrdf failed: " << result.error().toString());
  if (warnings) *warnings = result.warnings();
  return result.value();
}

const JointDesc& jointNamed(const Skeleton& skeleton, const std::string& name) {
  const auto index = skeleton.findJoint(name);
  REQUIRE_MESSAGE(index.has_value(), "no joint " << name);
  return skeleton.joint(*index);
}

// World frames of every joint for the named parameter values (others at their defaults).
class Posed {
 public:
  explicit Posed(const Skeleton& skeleton, std::vector<std::pair<std::string, float>> values = {})
      : skeleton_(skeleton), buffers_(skeleton) {
    Pose pose = defaultPose(skeleton);
    for (const auto& [name, value] : values) pose.params[jointNamed(skeleton, name).firstParam] = value;
    computeForwardKinematics(skeleton, pose, buffers_);
  }
  glm::vec3 position(const std::string& joint) const { return glm::vec3(world(joint)[3]); }
  glm::mat3 rotation(const std::string& joint) const { return glm::mat3(world(joint)); }

  // Position within 1e-5 m and rotation within 1e-5 of the reference frame.
  void checkFrame(const std::string& joint, const Frame& expected) const {
    CAPTURE(joint);
    const glm::vec3 p = position(joint);
    for (int k = 0; k < 3; ++k) CHECK(p[k] == doctest::Approx(expected.p[k]).epsilon(1e-5).scale(1.0));
    const glm::mat3 r = rotation(joint);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) CHECK(r[c][k] == doctest::Approx(expected.r[c][k]).epsilon(1e-5).scale(1.0));
  }
  void checkPosition(const std::string& joint, glm::dvec3 expected) const {
    CAPTURE(joint);
    const glm::vec3 p = position(joint);
    for (int k = 0; k < 3; ++k) CHECK(p[k] == doctest::Approx(expected[k]).epsilon(1e-5).scale(1.0));
  }

 private:
  const glm::mat4& world(const std::string& joint) const {
    return buffers_.world[*skeleton_.findJoint(joint)];
  }
  const Skeleton& skeleton_;
  FkBuffers buffers_;
};

bool isType(const JointDesc& joint, JointType type) { return joint.type == type; }

int countType(const Skeleton& skeleton, JointType type) {
  int n = 0;
  for (const JointDesc& j : skeleton.joints()) n += j.type == type ? 1 : 0;
  return n;
}

int countContaining(const std::vector<std::string>& lines, const std::string& part) {
  int n = 0;
  for (const std::string& line : lines) n += line.find(part) != std::string::npos ? 1 : 0;
  return n;
}

void checkLimit(const JointDesc& joint, float min, float max, float defaultValue) {
  CAPTURE(joint.name);
  CHECK(joint.limits[0].min == min);
  CHECK(joint.limits[0].max == max);
  CHECK(joint.limits[0].defaultValue == defaultValue);
}

void checkVec(const glm::vec3& actual, glm::dvec3 expected) {
  for (int k = 0; k < 3; ++k) CHECK(actual[k] == doctest::Approx(expected[k]).epsilon(1e-6).scale(1.0));
}

// A robot `r` with links a and b joined by joint j; `joint` goes inside <joint>, from line 4.
std::string twoLinks(const std::string& type, const std::string& joint) {
  return "<robot name=\"r\">\n"
         "<link name=\"a\"/>\n"
         "<link name=\"b\"/>\n"
         "<joint name=\"j\" type=\"" + type + "\"><parent link=\"a\"/><child link=\"b\"/>\n" +
         joint + "\n</joint>\n</robot>\n";
}

}  // namespace

TEST_CASE("urdf: UR5 has its joints, names, limits and frames") {
  std::vector<std::string> warnings;
  const Skeleton ur5 = loadOk(kUr5, &warnings);
  CHECK(ur5.name() == "ur5");
  REQUIRE(ur5.jointCount() == 11);  // the root link world, then 10 joints
  const JointDesc& root = ur5.joint(0);
  CHECK(root.name == "world");  // declared last in the file, found as the link without a parent
  CHECK(isType(root, JointType::Fixed));
  CHECK(countType(ur5, JointType::Revolute) == 6);
  CHECK(countType(ur5, JointType::Fixed) == 5);
  for (const char* name : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                           "wrist_2_joint", "wrist_3_joint"}) {
    checkLimit(jointNamed(ur5, name), -6.2831853f, 6.2831853f, 0.0f);
  }
  CHECK(jointNamed(ur5, "shoulder_lift_joint").axis == glm::vec3(0, 1, 0));
  CHECK(jointNamed(ur5, "wrist_2_joint").axis == glm::vec3(0, 0, 1));
  CHECK(ur5.findJoint("base_link-base_fixed_joint").has_value());
  CHECK(jointNamed(ur5, "wrist_3_link-tool0_fixed_joint").parent == *ur5.findJoint("wrist_3_joint"));
  // Seven mesh visuals, each a default box and a warning; the links without visuals have no box.
  CHECK(countContaining(warnings, "is not loaded; drawn as a 0.05 m box") == 7);
  CHECK(warnings.size() == 7);
  CHECK(countContaining(warnings, "ur5_robot.urdf:31: link 'base_link': mesh \"package://ur_description/meshes/ur5/visual/Base.dae\"") == 1);
  CHECK(jointNamed(ur5, "world_joint").explicitProxy == ProxyBox{{0, 0, 0}, {0.05f, 0.05f, 0.05f}, {0, 0, 0}});
  CHECK_FALSE(root.explicitProxy.has_value());
  CHECK_FALSE(jointNamed(ur5, "ee_fixed_joint").explicitProxy.has_value());  // a collision box only
  CHECK_FALSE(jointNamed(ur5, "wrist_3_link-tool0_fixed_joint").explicitProxy.has_value());

  // The chain as the file writes it (pi/2 as 1.570796325).
  const double h = 1.570796325;
  const Frame base = then(Frame{}, {0, 0, 0});
  const Frame pan = then(base, {0, 0, 0.089159});
  const Frame lift = then(pan, {0, 0.13585, 0}, {0, h, 0});
  const Frame elbow = then(lift, {0, -0.1197, 0.425});
  const Frame w1 = then(elbow, {0, 0, 0.39225}, {0, h, 0});
  const Frame w2 = then(w1, {0, 0.093, 0});
  const Frame w3 = then(w2, {0, 0, 0.09465});
  const Frame ee = then(w3, {0, 0.0823, 0}, {0, 0, h});
  const Frame tool0 = then(w3, {0, 0.0823, 0}, {-h, 0, 0});
  const Frame baseFixed = then(base, {0, 0, 0}, {0, 0, -3.14159265});
  const Posed zero(ur5);
  zero.checkFrame("world_joint", base);
  zero.checkFrame("shoulder_pan_joint", pan);
  zero.checkFrame("shoulder_lift_joint", lift);
  zero.checkFrame("elbow_joint", elbow);
  zero.checkFrame("wrist_1_joint", w1);
  zero.checkFrame("wrist_2_joint", w2);
  zero.checkFrame("wrist_3_joint", w3);
  zero.checkFrame("ee_fixed_joint", ee);
  zero.checkFrame("wrist_3_link-tool0_fixed_joint", tool0);
  zero.checkFrame("base_link-base_fixed_joint", baseFixed);
  // The numbers SOURCES.md works out for the same file.
  zero.checkPosition("elbow_joint", {0.425, 0.01615, 0.089159});
  zero.checkPosition("wrist_1_joint", {0.81725, 0.01615, 0.089159});
  zero.checkPosition("wrist_3_joint", {0.81725, 0.10915, -0.005491});
  zero.checkPosition("ee_fixed_joint", {0.81725, 0.19145, -0.005491});

  // Turning the base by pi/2 about z carries the end effector a quarter turn round.
  const Posed turned(ur5, {{"shoulder_pan_joint", static_cast<float>(kPi / 2)}});
  turned.checkPosition("ee_fixed_joint", {-0.19145, 0.81725, -0.005491});
  const Frame turnedPan = then(base, {0, 0, 0.089159}, {0, 0, 0}, rotZ(kPi / 2));
  turned.checkFrame("shoulder_pan_joint", turnedPan);
  turned.checkFrame("shoulder_lift_joint", then(turnedPan, {0, 0.13585, 0}, {0, h, 0}));
}

TEST_CASE("urdf: Panda's fingers are prismatic, and the mimic finger follows the other") {
  std::vector<std::string> warnings;
  const Skeleton panda = loadOk(kPanda, &warnings);
  CHECK(panda.name() == "panda");
  REQUIRE(panda.jointCount() == 12);
  CHECK(panda.joint(0).name == "panda_link0");
  CHECK(countType(panda, JointType::Revolute) == 7);
  CHECK(countType(panda, JointType::Prismatic) == 2);
  CHECK(countType(panda, JointType::Fixed) == 3);
  checkLimit(jointNamed(panda, "panda_joint1"), -2.9671f, 2.9671f, 0.0f);
  checkLimit(jointNamed(panda, "panda_joint4"), -3.1416f, 0.0873f, 0.0f);
  checkLimit(jointNamed(panda, "panda_joint6"), -0.0873f, 3.8223f, 0.0f);
  checkLimit(jointNamed(panda, "panda_finger_joint1"), 0.0f, 0.04f, 0.0f);
  checkLimit(jointNamed(panda, "panda_finger_joint2"), 0.0f, 0.04f, 0.0f);
  CHECK(jointNamed(panda, "panda_finger_joint1").axis == glm::vec3(0, 1, 0));
  CHECK(jointNamed(panda, "panda_finger_joint2").axis == glm::vec3(0, -1, 0));
  CHECK(isType(jointNamed(panda, "panda_joint8"), JointType::Fixed));  // its zero axis is ignored
  CHECK(panda.paramCount() == 9);  // the mimic finger keeps its own parameter, set from its leader

  // <mimic joint="panda_finger_joint1"/> (multiplier 1, offset 0 by default).
  const JointDesc& follower = jointNamed(panda, "panda_finger_joint2");
  REQUIRE(follower.mimic.has_value());
  CHECK(panda.joint(follower.mimic->leader).name == "panda_finger_joint1");
  CHECK(follower.mimic->multiplier == 1.0f);
  CHECK(follower.mimic->offset == 0.0f);
  Pose opened = defaultPose(panda);
  opened.params[jointNamed(panda, "panda_finger_joint1").firstParam] = 0.03f;
  clampToLimits(panda, opened);
  CHECK(opened.params[follower.firstParam] == 0.03f);
  CHECK(countContaining(warnings, "mimic") == 0);
  CHECK(countContaining(warnings, "is not loaded") == 11);
  CHECK(warnings.size() == 11);

  const double h = 1.57079632679;
  const Frame l1 = then(Frame{}, {0, 0, 0.333});
  const Frame l2 = then(l1, {0, 0, 0}, {-h, 0, 0});
  const Frame l3 = then(l2, {0, -0.316, 0}, {h, 0, 0});
  const Frame l4 = then(l3, {0.0825, 0, 0}, {h, 0, 0});
  const Frame l5 = then(l4, {-0.0825, 0.384, 0}, {-h, 0, 0});
  const Frame l6 = then(l5, {0, 0, 0}, {h, 0, 0});
  const Frame l7 = then(l6, {0.088, 0, 0}, {h, 0, 0});
  const Frame l8 = then(l7, {0, 0, 0.107});
  const Frame hand = then(l8, {0, 0, 0}, {0, 0, -0.785398163397});
  const Posed zero(panda);
  zero.checkFrame("panda_joint1", l1);
  zero.checkFrame("panda_joint4", l4);
  zero.checkFrame("panda_joint7", l7);
  zero.checkFrame("panda_joint8", l8);
  zero.checkFrame("panda_hand_joint", hand);
  zero.checkFrame("panda_finger_joint1", then(hand, {0, 0, 0.0584}));
  zero.checkFrame("panda_finger_joint2", then(hand, {0, 0, 0.0584}));
  // SOURCES.md: the flange at (0.088, 0, 0.926) facing down, diag(1, -1, -1); fingers at z 0.8676.
  zero.checkFrame("panda_joint8", Frame{glm::dmat3(1, 0, 0, 0, -1, 0, 0, 0, -1), {0.088, 0, 0.926}});
  zero.checkPosition("panda_finger_joint1", {0.088, 0, 0.8676});

  // Following the mimic by hand (both at d = 0.03) opens the fingers 2d apart.
  const Posed open(panda, {{"panda_finger_joint1", 0.03f}, {"panda_finger_joint2", 0.03f}});
  open.checkFrame("panda_finger_joint1", then(hand, {0, 0, 0.0584}, {0, 0, 0}, glm::dmat3(1.0), {0, 0.03, 0}));
  open.checkFrame("panda_finger_joint2", then(hand, {0, 0, 0.0584}, {0, 0, 0}, glm::dmat3(1.0), {0, -0.03, 0}));
  open.checkPosition("panda_finger_joint1", {0.109213203, -0.021213203, 0.8676});
  open.checkPosition("panda_finger_joint2", {0.066786797, 0.021213203, 0.8676});
}

TEST_CASE("urdf: R2D2 has every movable type, primitive proxies and default origins and axes") {
  std::vector<std::string> warnings;
  const Skeleton r2d2 = loadOk(kR2d2, &warnings);
  CHECK(r2d2.name() == "visual");
  REQUIRE(r2d2.jointCount() == 16);
  CHECK(r2d2.joint(0).name == "base_link");
  CHECK(countType(r2d2, JointType::Fixed) == 8);
  CHECK(countType(r2d2, JointType::Revolute) == 7);
  CHECK(countType(r2d2, JointType::Prismatic) == 1);
  // Continuous: revolute without limits; revolute: [0, 0.548]; prismatic along the default +x.
  for (const char* wheel : {"right_front_wheel_joint", "right_back_wheel_joint", "left_front_wheel_joint",
                            "left_back_wheel_joint"}) {
    CAPTURE(wheel);
    CHECK(jointNamed(r2d2, wheel).axis == glm::vec3(0, 1, 0));
    CHECK_FALSE(jointNamed(r2d2, wheel).limits[0].isLimited());
  }
  CHECK_FALSE(jointNamed(r2d2, "head_swivel").limits[0].isLimited());
  checkLimit(jointNamed(r2d2, "left_gripper_joint"), 0.0f, 0.548f, 0.0f);
  CHECK(jointNamed(r2d2, "right_gripper_joint").axis == glm::vec3(0, 0, -1));
  const JointDesc& extension = jointNamed(r2d2, "gripper_extension");
  CHECK(isType(extension, JointType::Prismatic));
  CHECK(extension.axis == glm::vec3(1, 0, 0));
  checkLimit(extension, -0.38f, 0.0f, 0.0f);
  CHECK(extension.parent == 0);

  // Proxies: cylinder (2r, 2r, length), box as is, sphere 2r, each at its visual origin.
  const auto proxy = [&](const char* joint) {
    CAPTURE(joint);
    REQUIRE(jointNamed(r2d2, joint).explicitProxy.has_value());
    return *jointNamed(r2d2, joint).explicitProxy;
  };
  checkVec(proxy("base_link").size, {0.4, 0.4, 0.6});
  checkVec(proxy("base_to_right_leg").size, {0.6, 0.1, 0.2});
  checkVec(proxy("base_to_right_leg").center, {0, 0, -0.3});
  checkVec(proxy("base_to_right_leg").rotation, {0, 1.57075, 0});
  checkVec(proxy("head_swivel").size, {0.4, 0.4, 0.4});
  checkVec(proxy("gripper_extension").size, {0.02, 0.02, 0.2});
  checkVec(proxy("gripper_extension").rotation, {0, 1.57075, 0});  // "0 1.57075 0 ", trailing space
  checkVec(proxy("right_front_wheel_joint").rotation, {1.57075, 0, 0});
  checkVec(proxy("left_tip_joint").size, {0.05, 0.05, 0.05});  // a mesh
  checkVec(proxy("left_tip_joint").center, {0.09137, 0.00495, 0});
  CHECK(warnings.size() == 4);
  CHECK(countContaining(warnings, "link 'left_tip': mesh \"package://urdf_tutorial/meshes/l_finger_tip.dae\"") == 1);

  const Frame base;
  const Frame rightBase = then(then(base, {0, -0.22, 0.25}), {0, 0, -0.6});
  const Frame leftBase = then(then(base, {0, 0.22, 0.25}), {0, 0, -0.6});
  const Frame pole = then(base, {0.19, 0, 0.2});
  const Frame head = then(base, {0, 0, 0.3});
  const Posed zero(r2d2);
  zero.checkFrame("head_swivel", head);
  zero.checkFrame("tobox", then(head, {0.1814, 0, 0.1414}));
  zero.checkFrame("gripper_extension", pole);
  zero.checkFrame("right_front_wheel_joint", then(rightBase, {0.133333333333, 0, -0.085}));
  zero.checkFrame("left_back_wheel_joint", then(leftBase, {-0.133333333333, 0, -0.085}));
  zero.checkFrame("left_tip_joint", then(pole, {0.2, 0.01, 0}));  // no <origin>: the identity
  zero.checkPosition("tobox", {0.1814, 0, 0.4414});
  zero.checkPosition("right_back_wheel_joint", {-0.133333333333, -0.22, -0.435});
  zero.checkPosition("left_front_wheel_joint", {0.133333333333, 0.22, -0.435});

  const Posed moved(r2d2, {{"gripper_extension", -0.1f}, {"head_swivel", 0.5f}, {"right_gripper_joint", 0.3f}});
  moved.checkPosition("gripper_extension", {0.09, 0, 0.2});
  moved.checkPosition("tobox", {0.1814 * std::cos(0.5), 0.1814 * std::sin(0.5), 0.4414});
  const Frame movedPole = then(base, {0.19, 0, 0.2}, {0, 0, 0}, glm::dmat3(1.0), {-0.1, 0, 0});
  moved.checkFrame("right_gripper_joint", then(movedPole, {0.2, -0.01, 0}, {0, 0, 0}, rotZ(-0.3)));
}

TEST_CASE("urdf: our pk_arm asset imports cleanly, straight up z at zero") {
  std::vector<std::string> warnings;
  const Skeleton arm = loadOk(kPkArm, &warnings);
  CHECK(arm.name() == "pk_arm");
  REQUIRE(arm.jointCount() == 12);  // 12 links: the root and 11 joints
  CHECK(warnings.empty());
  REQUIRE(jointNamed(arm, "finger_right_joint").mimic.has_value());  // follows finger_left_joint
  CHECK(countType(arm, JointType::Prismatic) == 3);
  CHECK(countType(arm, JointType::Revolute) == 6);
  CHECK(countType(arm, JointType::Fixed) == 3);
  checkLimit(jointNamed(arm, "lift"), 0.0f, 0.4f, 0.0f);
  checkLimit(jointNamed(arm, "elbow"), -2.5f, 2.5f, 0.0f);
  CHECK_FALSE(jointNamed(arm, "tool_roll").limits[0].isLimited());
  // The hand's two visuals become their bounds: box x +-0.02, y +-0.07, z 0..0.04 and cylinder
  // r 0.03 over z 0..0.02.
  const auto hand = jointNamed(arm, "hand_mount").explicitProxy;
  REQUIRE(hand.has_value());
  checkVec(hand->center, {0, 0, 0.02});
  checkVec(hand->size, {0.06, 0.14, 0.04});
  CHECK(hand->rotation == glm::vec3(0.0f));
  CHECK_FALSE(jointNamed(arm, "tool_joint").explicitProxy.has_value());

  const Posed zero(arm);
  const double heights[][2] = {{0, 0}, {1, 0.05}, {2, 0.35}, {3, 0.41}, {4, 0.81}, {5, 1.16},
                               {7, 1.27}, {8, 1.29}, {9, 1.33}, {10, 1.33}, {11, 1.39}};
  const char* names[] = {"base", "lift", "shoulder_pan", "shoulder_lift", "elbow", "wrist_roll", "wrist_pitch",
                         "tool_roll", "hand_mount", "finger_left_joint", "finger_right_joint", "tool_joint"};
  for (const auto& [index, z] : heights) zero.checkFrame(names[static_cast<int>(index)], Frame{glm::dmat3(1.0), {0, 0, z}});
  zero.checkFrame("wrist_pitch", Frame{rotX(-kPi / 2), {0, 0, 1.21}});

  // Bending the shoulder forward by pi/2 lays the arm along +x from the shoulder's height.
  const Posed bent(arm, {{"shoulder_lift", static_cast<float>(kPi / 2)}, {"lift", 0.1f}});
  bent.checkFrame("tool_joint", Frame{rotY(kPi / 2), {1.39 - 0.41, 0, 0.41 + 0.1}});
  // The wrist pitch axis is the arm's y: pitching it by 0.4 tilts the tool about y above 1.21.
  const Posed pitched(arm, {{"wrist_pitch", 0.4f}});
  pitched.checkFrame("tool_joint", Frame{rotY(0.4), {0.18 * std::sin(0.4), 0, 1.21 + 0.18 * std::cos(0.4)}});
}

TEST_CASE("urdf: joint types map to posekit types with limits and in-range defaults") {
  const std::string text =
      "<robot name=\"types\">\n"
      "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link name=\"d\"/><link name=\"e\"/>\n"
      "<joint name=\"free\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/>\n"
      "  <origin xyz=\"1 2 3\" rpy=\"0.1 0.2 0.3\"/></joint>\n"
      "<joint name=\"up\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 2\"/>\n"
      "  <limit lower=\"0.2\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "<joint name=\"down\" type=\"prismatic\"><parent link=\"c\"/><child link=\"d\"/>\n"
      "  <limit lower=\"-1\" upper=\"-0.5\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "<joint name=\"spin\" type=\"continuous\"><parent link=\"d\"/><child link=\"e\"/>\n"
      "  <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "</robot>\n";
  const Skeleton s = readOk(text);
  const JointDesc& free = jointNamed(s, "free");
  CHECK(isType(free, JointType::Free));
  CHECK(free.paramCount() == 6);
  for (int p = 0; p < 6; ++p) CHECK_FALSE(free.limits[p].isLimited());
  CHECK(free.offset.translation == glm::vec3(1, 2, 3));
  CHECK(free.offset.rotation == glm::vec3(0.1f, 0.2f, 0.3f));  // rpy as written
  CHECK(static_cast<int>(free.offset.order) == static_cast<int>(EulerOrder::XYZ));
  checkLimit(jointNamed(s, "up"), 0.2f, 1.0f, 0.2f);
  CHECK(jointNamed(s, "up").axis == glm::vec3(0, 0, 1));
  checkLimit(jointNamed(s, "down"), -1.0f, -0.5f, -0.5f);
  CHECK(isType(jointNamed(s, "spin"), JointType::Revolute));
  CHECK_FALSE(jointNamed(s, "spin").limits[0].isLimited());
  // rpy is R = Rz(yaw) Ry(pitch) Rx(roll): the floating joint's frame at zero.
  const Posed zero(s);
  zero.checkFrame("free", Frame{rpy(0.1, 0.2, 0.3), {1, 2, 3}});
}

TEST_CASE("urdf: several visuals give their bounds in the link frame, rotations included") {
  const std::string text =
      "<robot name=\"v\">\n"
      "<link name=\"a\">\n"
      "  <visual><origin rpy=\"0 0 1.5707963267948966\"/><geometry><box size=\"0.2 0.1 0.1\"/></geometry></visual>\n"
      "  <visual><origin xyz=\"0.3 0 0\"/><geometry><sphere radius=\"0.05\"/></geometry></visual>\n"
      "</link>\n"
      "</robot>\n";
  const Skeleton s = readOk(text);
  REQUIRE(s.jointCount() == 1);
  REQUIRE(s.joint(0).explicitProxy.has_value());
  // The box turned a quarter about z spans x +-0.05, y +-0.1; the sphere x 0.25..0.35.
  checkVec(s.joint(0).explicitProxy->center, {0.15, 0, 0});
  checkVec(s.joint(0).explicitProxy->size, {0.4, 0.2, 0.1});
}

TEST_CASE("urdf: bad files are refused with their line and a message") {
  const struct {
    const char* name;
    std::string text;
    const char* message;
  } kBadUrdf[] = {
      {"truncated XML", "<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\">\n<parent",
       "t.urdf:4:2: invalid XML: Failed to read Element name"},
      {"empty file", "", "t.urdf:1: invalid XML: Error document empty."},
      {"wrong root element", "<?xml version=\"1.0\"?>\n<robo name=\"r\"><link name=\"a\"/></robo>\n",
       "t.urdf:2: the root element is <robo>; a URDF file has <robot>"},
      {"unknown joint type", twoLinks("hinge", ""), "t.urdf:4: urdfdom: Joint [j] has no known type [hinge]"},
      {"planar joint", twoLinks("planar", "<axis xyz=\"0 0 1\"/>"), "t.urdf:4: joint 'j': planar joints are not supported"},
      {"missing parent link",
       "<robot name=\"r\">\n<link name=\"b\"/>\n<joint name=\"j\" type=\"fixed\">\n<parent link=\"zz\"/><child link=\"b\"/>\n</joint>\n</robot>\n",
       "t.urdf:3: urdfdom: Failed to build tree: parent link [zz] of joint [j] not found"},
      {"NaN in origin", twoLinks("fixed", "<origin xyz=\"0 nan 0\"/>"),
       "t.urdf:5: joint 'j': origin xyz: nan is not a finite number"},
      {"infinite rpy", twoLinks("fixed", "<origin rpy=\"0 0 -inf\"/>"),
       "t.urdf:5: joint 'j': origin rpy: -inf is not a finite number"},
      {"not a number", twoLinks("fixed", "<origin xyz=\"0 abc 0\"/>"), "t.urdf:5: joint 'j': origin xyz: \"abc\" is not a number"},
      {"two numbers for xyz", twoLinks("fixed", "<origin xyz=\"0 1\"/>"),
       "t.urdf:5: joint 'j': origin xyz: expected 3 numbers, found 2 (\"0 1\")"},
      {"absurd offset", twoLinks("fixed", "<origin xyz=\"0 1e300 0\"/>"),
       "t.urdf:5: joint 'j': origin xyz: 1e+300 is out of range (more than 1000000 in size)"},
      {"absurd box", "<robot name=\"r\">\n<link name=\"a\">\n<visual><geometry>\n<box size=\"1 2e7 1\"/>\n</geometry></visual></link>\n</robot>\n",
       "t.urdf:4: link 'a': box size: 20000000 is out of range (more than 1000000 in size)"},
      {"unknown geometry", "<robot name=\"r\">\n<link name=\"a\">\n<visual><geometry>\n<capsule radius=\"1\" length=\"2\"/>\n</geometry></visual></link>\n</robot>\n",
       "t.urdf:4: link 'a': geometry <capsule> is not supported; expected box, cylinder, sphere or mesh"},
      {"visual without geometry", "<robot name=\"r\">\n<link name=\"a\">\n<visual><origin xyz=\"0 0 0\"/></visual></link>\n</robot>\n",
       "t.urdf:3: link 'a': visual without <geometry>"},
      {"misspelt type attribute", "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" typ=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n",
       "t.urdf:3: urdfdom: joint [j] has no type, check to see if it's a reference"},
      {"negative radius", "<robot name=\"r\">\n<link name=\"a\">\n<visual><geometry>\n<sphere radius=\"-2\"/>\n</geometry></visual></link>\n</robot>\n",
       "t.urdf:4: link 'a': sphere radius: -2 is negative"},
      {"NaN limit", twoLinks("revolute", "<limit lower=\"nan\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"),
       "t.urdf:5: joint 'j': limit lower: nan is not a finite number"},
      {"limits reversed", twoLinks("revolute", "<limit lower=\"2\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"),
       "t.urdf:5: joint 'j': limit lower 2 is above upper 1"},
      {"revolute without limit", twoLinks("revolute", ""), "t.urdf:4: urdfdom: Joint [j] is of type REVOLUTE but it does not specify limits"},
      {"zero axis", twoLinks("continuous", "<axis xyz=\"0 0 0\"/>"), "t.urdf:5: joint 'j': axis is zero"},
      {"mimic of an unknown joint", twoLinks("continuous", "<mimic joint=\"nope\"/>"),
       "t.urdf:5: joint 'j': mimic names unknown joint 'nope'"},
      {"two roots", "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n</robot>\n",
       "t.urdf:2: urdfdom: Failed to find root link: Two root links found: [a] and [b]"},
      {"cycle",
       "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
       "<joint name=\"bc\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
       "<joint name=\"cb\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>\n</robot>\n",
       "t.urdf:3: joint 'bc': the parents form a cycle: \"bc\" -> \"cb\" -> \"bc\""},
      {"link with two parents",
       "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n"
       "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
       "<joint name=\"k\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n",
       "t.urdf:4: joint 'k': link 'b' is already the child of joint 'j' (line 3); a link has one parent"},
      {"duplicate joint",
       "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n"
       "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
       "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n",
       "t.urdf:4: joint 'j': a second joint of this name (the first is on line 3)"},
      {"no robot name", "<robot>\n<link name=\"a\"/>\n</robot>\n", "t.urdf:1: urdfdom: No name given for the robot"},
      {"NUL byte", std::string("<robot name=\"r\">\n<link name=\"a\"/>") + '\0' + "\n</robot>\n",
       "t.urdf:2: the file contains a NUL byte; URDF is text"},
      {"deep nesting", "<robot name=\"r\">\n" + [] { std::string s; for (int i = 0; i < 300; ++i) s += "<x>"; return s; }(),
       "t.urdf:2: XML nested more than 256 elements deep"},
  };
  for (const auto& row : kBadUrdf) {
    CAPTURE(row.name);
    const auto result = io::readUrdf(row.text, "t.urdf");
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().toString() == row.message);
  }
}

TEST_CASE("urdf: loadUrdfFile names the file in errors") {
  const auto missing = io::loadUrdfFile(std::string(POSEKIT_TEST_DATA_DIR) + "/urdf/no-such.urdf");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.starts_with("cannot open"));
  const std::string truncated = std::string(POSEKIT_TEST_DATA_DIR) + "/urdf/truncated.urdf";
  const auto bad = io::loadUrdfFile(truncated);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().path == truncated);
  CHECK(bad.error().line > 0);
  CHECK(bad.error().message.starts_with("invalid XML"));
}

TEST_CASE("urdf: every truncation of a real file is refused with a line, never a crash") {
  const auto text = io::readTextFile(kPanda);
  REQUIRE(text.ok());
  const std::string& full = text.value();
  const std::size_t end = full.rfind("</robot>");
  REQUIRE(end != std::string::npos);
  for (std::size_t length = 0; length < end; length += 37) {
    CAPTURE(length);
    const auto result = io::readUrdf(std::string_view(full).substr(0, length), "cut.urdf");
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().line > 0);
  }
}

namespace {
// Counts what console_bridge is asked to print.
struct CountingHandler : console_bridge::OutputHandler {
  void log(const std::string&, console_bridge::LogLevel, const char*, int) override { ++count; }
  int count = 0;
};
}  // namespace

TEST_CASE("urdf: urdfdom's console messages are captured, and the caller's handler is put back") {
  CountingHandler mine;
  console_bridge::useOutputHandler(&mine);
  const auto result = io::readUrdf(twoLinks("hinge", ""), "t.urdf");  // urdfdom logs two errors
  CHECK_FALSE(result.ok());
  CHECK(console_bridge::getOutputHandler() == &mine);
  CHECK(mine.count == 0);
  console_bridge::log("elsewhere.cpp", 1, console_bridge::CONSOLE_BRIDGE_LOG_ERROR, "%s", "not urdfdom");
  CHECK(mine.count == 1);
  console_bridge::restorePreviousOutputHandler();
}

TEST_CASE("urdf: by default the root turns ROS's z up, x forward, y left into posekit's y up, z forward, x left") {
  const std::string path = std::string(POSEKIT_TEST_DATA_DIR) + "/real/urdf/ur5_robot.urdf";
  const auto asWritten = io::loadUrdfFile(path, {.yUp = false});
  const auto upright = io::loadUrdfFile(path);
  REQUIRE(asWritten.ok());
  REQUIRE(upright.ok());
  const Skeleton& a = asWritten.value();
  const Skeleton& b = upright.value();
  FkBuffers fa(a), fb(b);
  computeForwardKinematics(a, defaultPose(a), fa);
  computeForwardKinematics(b, defaultPose(b), fb);
  for (JointIndex i = 0; i < a.jointCount(); ++i) {
    const glm::vec3 p = glm::vec3(fa.world[static_cast<std::size_t>(i)][3]);
    const glm::vec3 q = glm::vec3(fb.world[static_cast<std::size_t>(i)][3]);
    // (x, y, z) in URDF lands at (y, z, x) in posekit.
    CHECK(q.x == doctest::Approx(p.y).epsilon(1e-5).scale(1.0));
    CHECK(q.y == doctest::Approx(p.z).epsilon(1e-5).scale(1.0));
    CHECK(q.z == doctest::Approx(p.x).epsilon(1e-5).scale(1.0));
  }
  // The shoulder sits 0.089159 m above the base (URDF z): up is +y now.
  const glm::vec3 shoulder(fb.world[static_cast<std::size_t>(*b.findJoint("shoulder_pan_joint"))][3]);
  CHECK(shoulder.y == doctest::Approx(0.089159));
  CHECK(std::abs(shoulder.x) < 1e-6f);
  CHECK(std::abs(shoulder.z) < 1e-6f);
}
