// Rig files ("posekit-rig" v1): what a good file becomes, what a bad one is told, and that
// writing and reading back loses nothing. Expected numbers are worked out by hand from the text.
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/rig_json.hpp"
#include "posekit/skeleton/skeleton.hpp"

using namespace posekit;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kRobotArmRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/robot_arm.json";

// Degrees in the file to the float the skeleton holds.
float deg(double degrees) { return static_cast<float>(degrees * std::numbers::pi / 180.0); }

Skeleton readOk(const std::string& text) {
  const auto result = io::readRig(text, "rig.json");
  if (!result.ok()) FAIL("readRig failed: " << result.error().toString());
  return result.value();
}

const JointDesc& jointNamed(const Skeleton& skeleton, const std::string& name) {
  const auto index = skeleton.findJoint(name);
  REQUIRE_MESSAGE(index.has_value(), "no joint " << name);
  return skeleton.joint(*index);
}

float maxDifference(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

// A rig whose second joint (file line 3, from column 3) is `joint`.
std::string rigWithJoint(const std::string& joint) {
  return "{\"format\": \"posekit-rig\", \"version\": 1, \"joints\": [\n"
         "  {\"name\": \"root\", \"parent\": null, \"type\": \"fixed\"},\n"
         "  " + joint + "\n"
         "]}\n";
}

// Every field the reader fills, compared exactly.
void checkSameSkeleton(const Skeleton& a, const Skeleton& b) {
  CHECK(a.name() == b.name());
  CHECK(a.paramCount() == b.paramCount());
  REQUIRE(a.jointCount() == b.jointCount());
  for (JointIndex i = 0; i < a.jointCount(); ++i) {
    const JointDesc& ja = a.joint(i);
    const JointDesc& jb = b.joint(i);
    CAPTURE(ja.name);
    CHECK(ja.name == jb.name);
    CHECK(ja.parent == jb.parent);
    CHECK(static_cast<int>(ja.type) == static_cast<int>(jb.type));
    CHECK(ja.offset.translation == jb.offset.translation);
    CHECK(ja.offset.rotation == jb.offset.rotation);
    CHECK(static_cast<int>(ja.offset.order) == static_cast<int>(jb.offset.order));
    CHECK(ja.axis == jb.axis);
    CHECK(static_cast<int>(ja.order) == static_cast<int>(jb.order));
    CHECK(ja.firstParam == jb.firstParam);
    for (int p = 0; p < ja.paramCount(); ++p) {
      CAPTURE(p);
      CHECK(ja.limits[p].min == jb.limits[p].min);
      CHECK(ja.limits[p].max == jb.limits[p].max);
      CHECK(ja.limits[p].defaultValue == jb.limits[p].defaultValue);
    }
    CHECK(ja.explicitProxy.has_value() == jb.explicitProxy.has_value());
    if (ja.explicitProxy && jb.explicitProxy) CHECK(*ja.explicitProxy == *jb.explicitProxy);
    CHECK(ja.proxy == jb.proxy);
    CHECK(ja.swingTwist == jb.swingTwist);
  }
}

// writeRig of the rig in a file.
std::string writtenFromFile(const std::string& path) {
  const auto rig = io::loadRigFile(path);
  REQUIRE_MESSAGE(rig.ok(), (rig.ok() ? std::string() : rig.error().toString()));
  return io::writeRig(rig.value());
}

// Relative closeness only, for numbers far below 1 where an absolute tolerance says nothing.
doctest::Approx relative(double expected) { return doctest::Approx(expected).epsilon(1e-6).scale(0.0); }

// Odd floats, centimetres and radians, a rest rotation in every Euler order.
constexpr const char* kOddRig = R"({
  "format": "posekit-rig", "version": 1, "name": "odd", "up": "y",
  "units": {"length": "cm", "angle": "rad"},
  "joints": [
    {"name": "root", "parent": null, "type": "free", "order": "ZYX",
     "offset": {"translation": [0.1, 1e-7, 123.456], "rotation": [0.1, 1e-7, 1.23456], "order": "XYZ"},
     "dofs": [{"name": "tx", "min": -0.1, "max": 123.456, "default": 1e-7}, {"name": "rz", "min": -3.3, "max": 0.1}]},
    {"name": "j_xzy", "parent": "root", "type": "spherical", "order": "XZY",
     "offset": {"translation": [-0.1, 33.3, 1e-7], "rotation": [123.456, -0.1, 2], "order": "XZY"}},
    {"name": "j_yxz", "parent": "j_xzy", "type": "spherical", "order": "YXZ",
     "offset": {"translation": [1, 2, 3], "rotation": [0.3, 0.2, 0.1], "order": "YXZ"},
     "dofs": [{"name": "ry", "min": 1e-7, "max": 0.1}]},
    {"name": "j_yzx", "parent": "j_yxz", "type": "spherical", "order": "YZX",
     "offset": {"rotation": [-1e-7, 0.7, -0.7], "order": "YZX"}},
    {"name": "j_zxy", "parent": "j_yzx", "type": "spherical", "order": "ZXY",
     "offset": {"translation": [0, 0, -123.456], "rotation": [1.5, 1.5, 1.5], "order": "ZXY"}},
    {"name": "j_zyx", "parent": "j_zxy", "type": "spherical", "order": "ZYX",
     "offset": {"translation": [7, 0, 0], "rotation": [3, -3, 0.1], "order": "ZYX"}},
    {"name": "hinge", "parent": "j_zyx", "type": "revolute", "axis": [0.1, 1e-7, 123.456],
     "offset": {"translation": [0.1, 0.1, 0.1]},
     "dofs": [{"name": "angle", "min": -0.1, "max": 1e-7}]},
    {"name": "slide", "parent": "hinge", "type": "prismatic", "axis": [1, 2, 3],
     "offset": {"translation": [33.3, -0.1, 7]},
     "dofs": [{"name": "distance", "min": -0.1, "max": 123.456, "default": 1e-7}],
     "proxy": {"center": [0.1, 1e-7, 123.456], "size": [1, 2, 3], "rotation": [0.1, -0.2, 3]}},
    {"name": "tip.L", "parent": "slide", "type": "fixed", "offset": {"translation": [1e-7, 0, 0]},
     "proxy": {"center": [0, 0, 0], "size": [0.5, 0.5, 0.5]}}
  ]
})";

}  // namespace

TEST_CASE("io: minimal rig is one fixed root with nothing else") {
  const Skeleton s = readOk(R"({"format": "posekit-rig", "version": 1,
                                "joints": [{"name": "root", "parent": null, "type": "fixed"}]})");
  CHECK(s.name().empty());
  REQUIRE(s.jointCount() == 1);
  CHECK(s.paramCount() == 0);
  const JointDesc& root = s.joint(0);
  CHECK(root.name == "root");
  CHECK(root.parent == kNoParent);
  CHECK(toString(root.type) == toString(JointType::Fixed));
  CHECK(root.offset.translation == glm::vec3(0.0f));
  CHECK(root.offset.rotation == glm::vec3(0.0f));
  CHECK(root.parentFromRest.translation == glm::vec3(0.0f));
  CHECK(maxDifference(root.parentFromRest.rotation, glm::mat3(1.0f)) == 0.0f);
  CHECK_FALSE(root.explicitProxy.has_value());
  CHECK(root.proxy == ProxyBox{});  // a leaf with no proxy draws nothing
}

TEST_CASE("io: rig joints in any file order come out parent before child") {
  // Children listed before their parents; "leaf" is deepest and comes first.
  const Skeleton s = readOk(R"({"format": "posekit-rig", "version": 1, "name": "shuffled", "joints": [
    {"name": "leaf", "parent": "mid", "type": "fixed"},
    {"name": "mid", "parent": "top", "type": "revolute", "axis": [1, 0, 0]},
    {"name": "side", "parent": "top", "type": "spherical"},
    {"name": "top", "parent": null, "type": "free"},
    {"name": "side_tip", "parent": "side", "type": "fixed"}
  ]})");
  CHECK(s.name() == "shuffled");
  REQUIRE(s.jointCount() == 5);
  CHECK(s.paramCount() == 1 + 3 + 6);  // revolute + spherical + free
  CHECK(s.joint(0).name == "top");
  CHECK(s.parents()[0] == kNoParent);
  for (JointIndex i = 1; i < s.jointCount(); ++i) {
    CAPTURE(s.joint(i).name);
    CHECK(s.parents()[i] >= 0);
    CHECK(s.parents()[i] < i);
  }
  const auto parentName = [&](const char* name) { return s.joint(jointNamed(s, name).parent).name; };
  CHECK(parentName("leaf") == "mid");
  CHECK(parentName("mid") == "top");
  CHECK(parentName("side") == "top");
  CHECK(parentName("side_tip") == "side");
  // Parameters are laid out in skeleton order, joint after joint.
  int next = 0;
  for (const JointDesc& j : s.joints()) {
    CAPTURE(j.name);
    CHECK(j.firstParam == next);
    next += j.paramCount();
  }
}

TEST_CASE("io: rig offsets give parentFromRest: metres, then degrees in offset.order") {
  const Skeleton s = readOk(rigWithJoint(
      R"({"name": "a", "parent": "root", "type": "fixed",
          "offset": {"translation": [1, 2, 3], "rotation": [90, 0, 90]}},
        {"name": "b", "parent": "root", "type": "fixed",
          "offset": {"translation": [-0.5, 0, 0.25], "rotation": [90, 0, 90], "order": "ZYX"}})"));
  const JointDesc& a = jointNamed(s, "a");
  CHECK(a.offset.translation == glm::vec3(1, 2, 3));
  CHECK(a.offset.rotation.x == deg(90));
  CHECK(a.offset.rotation.y == 0.0f);
  CHECK(a.offset.rotation.z == deg(90));
  CHECK(toString(a.offset.order) == toString(EulerOrder::XYZ));  // the default
  CHECK(a.parentFromRest.translation == glm::vec3(1, 2, 3));
  // XYZ: R = Rz(90) Rx(90). x -> x -> y;  y -> z -> z;  z -> -y -> x.
  const glm::mat3 xyz(glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0));
  CHECK(maxDifference(a.parentFromRest.rotation, xyz) < 1e-6f);

  const JointDesc& b = jointNamed(s, "b");
  CHECK(toString(b.offset.order) == toString(EulerOrder::ZYX));
  CHECK(b.parentFromRest.translation == glm::vec3(-0.5f, 0.0f, 0.25f));
  // ZYX: R = Rx(90) Rz(90). x -> y -> z;  y -> -x -> -x;  z -> z -> -y.
  const glm::mat3 zyx(glm::vec3(0, 0, 1), glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0));
  CHECK(maxDifference(b.parentFromRest.rotation, zyx) < 1e-6f);
}

TEST_CASE("io: rig axes are normalized") {
  const Skeleton s = readOk(rigWithJoint(
      R"({"name": "hinge", "parent": "root", "type": "revolute", "axis": [0, 3, 4]},
        {"name": "slide", "parent": "root", "type": "prismatic", "axis": [0, 0, -2]})"));
  const JointDesc& hinge = jointNamed(s, "hinge");
  CHECK(hinge.axis.x == 0.0f);
  CHECK(hinge.axis.y == doctest::Approx(0.6).epsilon(1e-6));
  CHECK(hinge.axis.z == doctest::Approx(0.8).epsilon(1e-6));
  CHECK(jointNamed(s, "slide").axis == glm::vec3(0, 0, -1));
}

TEST_CASE("io: rig units cm, mm and rad scale every length and angle") {
  const Skeleton cm = readOk(R"({"format": "posekit-rig", "version": 1, "units": {"length": "cm", "angle": "rad"},
    "joints": [
      {"name": "root", "parent": null, "type": "free",
       "offset": {"translation": [10, -250, 4], "rotation": [0.5, -1, 2]},
       "dofs": [{"name": "ty", "min": -20, "max": 30, "default": 5}, {"name": "rx", "min": -1.5, "max": 0.25}],
       "proxy": {"center": [1, 2, 3], "size": [20, 40, 60], "rotation": [0, 0.5, 0]}}
    ]})");
  const JointDesc& root = cm.joint(0);
  CHECK(root.offset.translation.x == doctest::Approx(0.1).epsilon(1e-6));
  CHECK(root.offset.translation.y == doctest::Approx(-2.5).epsilon(1e-6));
  CHECK(root.offset.translation.z == relative(0.04));
  CHECK(root.offset.rotation == glm::vec3(0.5f, -1.0f, 2.0f));  // radians as written
  CHECK(root.limits[1].min == doctest::Approx(-0.2).epsilon(1e-6));  // ty
  CHECK(root.limits[1].max == doctest::Approx(0.3).epsilon(1e-6));
  CHECK(root.limits[1].defaultValue == relative(0.05));
  CHECK(root.limits[3].min == -1.5f);  // rx, radians
  CHECK(root.limits[3].max == 0.25f);
  REQUIRE(root.explicitProxy.has_value());
  CHECK(root.explicitProxy->center.z == relative(0.03));
  CHECK(root.explicitProxy->size.y == doctest::Approx(0.4).epsilon(1e-6));
  CHECK(root.explicitProxy->rotation.y == 0.5f);

  const Skeleton mm = readOk(R"({"format": "posekit-rig", "version": 1, "units": {"length": "mm"},
    "joints": [{"name": "root", "parent": null, "type": "prismatic", "axis": [1, 0, 0],
                "offset": {"translation": [100, 0, -5], "rotation": [0, 45, 0]},
                "dofs": [{"name": "distance", "min": -50, "max": 250}]}]})");
  const JointDesc& slide = mm.joint(0);
  CHECK(slide.offset.translation.x == doctest::Approx(0.1).epsilon(1e-6));
  CHECK(slide.offset.translation.z == relative(-0.005));
  CHECK(slide.offset.rotation.y == deg(45));  // angle unit stays degrees
  CHECK(slide.limits[0].min == doctest::Approx(-0.05).epsilon(1e-6));
  CHECK(slide.limits[0].max == doctest::Approx(0.25).epsilon(1e-6));
  CHECK(slide.limits[0].defaultValue == 0.0f);
}

TEST_CASE("io: rig dofs are matched by name; unlisted ones are unlimited with default 0") {
  const Skeleton s = readOk(rigWithJoint(
      R"({"name": "ball", "parent": "root", "type": "spherical", "order": "YZX",
          "dofs": [{"name": "rz", "min": -30, "max": 45, "default": 10}, {"name": "rx", "max": 20}]})"));
  const JointDesc& ball = jointNamed(s, "ball");
  CHECK(toString(ball.order) == toString(EulerOrder::YZX));
  // rx (index 0): only a max.
  CHECK(ball.limits[0].min == -std::numeric_limits<float>::infinity());
  CHECK(ball.limits[0].max == deg(20));
  CHECK(ball.limits[0].defaultValue == 0.0f);
  // ry (index 1): not listed.
  CHECK(ball.limits[1].min == -std::numeric_limits<float>::infinity());
  CHECK(ball.limits[1].max == std::numeric_limits<float>::infinity());
  CHECK(ball.limits[1].defaultValue == 0.0f);
  CHECK_FALSE(ball.limits[1].isLimited());
  // rz (index 2): listed first in the file.
  CHECK(ball.limits[2].min == deg(-30));
  CHECK(ball.limits[2].max == deg(45));
  CHECK(ball.limits[2].defaultValue == deg(10));
}

TEST_CASE("io: rig dof without a default gets the in-range value nearest 0") {
  const Skeleton s = readOk(rigWithJoint(
      R"({"name": "free", "parent": "root", "type": "free", "dofs": [
           {"name": "tx", "min": 0.25, "max": 2},
           {"name": "ty", "min": -3, "max": -0.5},
           {"name": "tz", "min": -1, "max": 1},
           {"name": "rx", "min": 10},
           {"name": "ry", "max": -15},
           {"name": "rz"}]})"));
  const JointDesc& j = jointNamed(s, "free");
  CHECK(j.limits[0].defaultValue == 0.25f);
  CHECK(j.limits[1].defaultValue == -0.5f);
  CHECK(j.limits[2].defaultValue == 0.0f);
  CHECK(j.limits[3].defaultValue == deg(10));
  CHECK(j.limits[3].max == std::numeric_limits<float>::infinity());
  CHECK(j.limits[4].defaultValue == deg(-15));
  CHECK(j.limits[4].min == -std::numeric_limits<float>::infinity());
  CHECK(j.limits[5] == ParamLimit{});
}

TEST_CASE("io: rig proxies are read in metres and degrees, and derived along the bone when absent") {
  const Skeleton s = readOk(rigWithJoint(
      R"({"name": "boxed", "parent": "root", "type": "fixed", "offset": {"translation": [0, 0.5, 0]},
          "proxy": {"center": [0.1, -0.2, 0.3], "size": [0.4, 0.5, 0.6], "rotation": [0, 0, 90]}},
        {"name": "up", "parent": "boxed", "type": "fixed", "offset": {"translation": [0, 0.5, 0]}},
        {"name": "across", "parent": "up", "type": "fixed", "offset": {"translation": [0.3, 0, 0]}},
        {"name": "short", "parent": "across", "type": "fixed", "offset": {"translation": [0.02, 0, 0]}})"));
  const JointDesc& boxed = jointNamed(s, "boxed");
  REQUIRE(boxed.explicitProxy.has_value());
  CHECK(boxed.explicitProxy->center == glm::vec3(0.1f, -0.2f, 0.3f));
  CHECK(boxed.explicitProxy->size == glm::vec3(0.4f, 0.5f, 0.6f));
  CHECK(boxed.explicitProxy->rotation == glm::vec3(0.0f, 0.0f, deg(90)));
  CHECK(boxed.proxy == *boxed.explicitProxy);

  // The root's first child "boxed" sits at (0, 0.5, 0): a bone 0.5 long straight up, thickness
  // 0.2 * 0.5 = 0.1 clamped to 0.08, centred half way, no rotation.
  const JointDesc& root = jointNamed(s, "root");
  CHECK_FALSE(root.explicitProxy.has_value());
  CHECK(root.proxy.center.y == doctest::Approx(0.25));
  CHECK(root.proxy.size.x == doctest::Approx(0.08));
  CHECK(root.proxy.size.y == doctest::Approx(0.5));
  CHECK(root.proxy.size.z == doctest::Approx(0.08));
  CHECK(glm::length(root.proxy.rotation) < 1e-6f);

  // "up" -> "across" at (0.3, 0, 0): thickness 0.06, +Y turned onto +X is -90 deg about z.
  const JointDesc& up = jointNamed(s, "up");
  CHECK_FALSE(up.explicitProxy.has_value());
  CHECK(up.proxy.center.x == doctest::Approx(0.15));
  CHECK(up.proxy.center.y == doctest::Approx(0.0));
  CHECK(up.proxy.size.x == doctest::Approx(0.06));
  CHECK(up.proxy.size.y == doctest::Approx(0.3));
  CHECK(std::abs(up.proxy.rotation.x) < 1e-6f);
  CHECK(std::abs(up.proxy.rotation.y) < 1e-6f);
  CHECK(up.proxy.rotation.z == doctest::Approx(-std::numbers::pi / 2).epsilon(1e-6));

  // "across" -> "short" 0.02 long: thickness 0.004 clamped up to 0.01.
  const JointDesc& across = jointNamed(s, "across");
  CHECK(across.proxy.size.x == doctest::Approx(0.01));
  CHECK(across.proxy.size.y == doctest::Approx(0.02));

  // A leaf without a proxy draws nothing.
  CHECK(jointNamed(s, "short").proxy == ProxyBox{});
}

TEST_CASE("io: rig comment fields and a byte-order mark are accepted") {
  const Skeleton s = readOk("\xEF\xBB\xBF" R"({"format": "posekit-rig", "version": 1, "comment": ["anything", {"goes": 1}],
    "joints": [{"name": "root", "parent": null, "type": "fixed", "comment": "the root"}]})");
  CHECK(s.jointCount() == 1);
}

TEST_CASE("io: malformed rigs give one error with file, line, column and field") {
  struct Row {
    const char* name;
    std::string text;
    std::string message;
  };
  const std::string head = R"({"format": "posekit-rig", "version": 1, )";
  const std::vector<Row> rows = {
      {"truncated JSON", "{\"format\": \"posekit-rig\", \"version\": 1, \"joints\": [\n  {\"name\": \"root\", \"parent\": null,",
       "rig.json:2:35: invalid JSON: syntax error while parsing object key - unexpected end of input; expected string literal"},
      {"truncated inside a string", "{\"format\": \"posekit-rig\", \"version\": 1, \"joints\": [\n  {\"name\": \"ro",
       "rig.json:2:15: invalid JSON: invalid string: missing closing quote; last read: '\"ro'"},
      {"not JSON at all", "rig: human\njoints: 27\n", "rig.json:1:1: invalid JSON: invalid literal; last read: 'r'"},
      {"empty file", "", "rig.json:1:1: invalid JSON: unexpected end of input; expected '[', '{', or a literal"},
      {"only whitespace", "\n\n   ", "rig.json:3:4: invalid JSON: unexpected end of input; expected '[', '{', or a literal"},
      {"trailing comma", head + R"("joints": [],})",
       "rig.json:1:54: invalid JSON: syntax error while parsing object key - unexpected '}'; expected string literal"},
      {"top level is an array", "[1, 2, 3]", "rig.json:1:1: expected an object, found an array"},
      {"missing format", R"({"version": 1, "joints": []})", "rig.json:1:1: missing field \"format\""},
      {"wrong format string", R"({"format": "posekit-pose", "version": 1, "joints": []})",
       "rig.json:1:12: format: expected \"posekit-rig\", found \"posekit-pose\""},
      {"format not a string", R"({"format": 1, "version": 1, "joints": []})",
       "rig.json:1:12: format: expected a string, found a number"},
      {"missing version", R"({"format": "posekit-rig", "joints": []})", "rig.json:1:1: missing field \"version\""},
      {"version 2", R"({"format": "posekit-rig", "version": 2, "joints": []})",
       "rig.json:1:38: version: unsupported version 2; this posekit reads version 1"},
      {"version 1.5", R"({"format": "posekit-rig", "version": 1.5, "joints": []})",
       "rig.json:1:38: version: expected a whole number"},
      {"version as a string", R"({"format": "posekit-rig", "version": "1", "joints": []})",
       "rig.json:1:38: version: expected a number, found a string"},
      {"unknown top-level field", head + R"("joint": []})",
       "rig.json:1:41: joint: unknown field; expected one of: format, version, name, units, up, joints, comment"},
      {"missing joints", head + R"("name": "x"})", "rig.json:1:1: missing field \"joints\""},
      {"joints not an array", head + R"("joints": {}})", "rig.json:1:51: joints: expected an array, found an object"},
      {"empty joints", head + R"("joints": []})", "rig.json:1:51: joints: no joints; a rig needs at least its root"},
      {"joint not an object", head + R"("joints": [42]})", "rig.json:1:52: joints[0]: expected an object, found a number"},
      {"name not a string", head + R"("name": ["human"], "joints": []})",
       "rig.json:1:49: name: expected a string, found an array"},
      {"unknown length unit", head + R"("units": {"length": "inch"}, "joints": []})",
       "rig.json:1:61: units.length: unknown length unit \"inch\"; expected m, cm or mm"},
      {"unknown angle unit", head + R"("units": {"angle": "grad"}, "joints": []})",
       "rig.json:1:60: units.angle: unknown angle unit \"grad\"; expected deg or rad"},
      {"unknown units field", head + R"("units": {"lenght": "cm"}, "joints": []})",
       "rig.json:1:51: units.lenght: unknown field; expected one of: length, angle"},
      {"units not an object", head + R"("units": "cm", "joints": []})",
       "rig.json:1:50: units: expected an object, found a string"},
      {"up z", head + R"("up": "z", "joints": []})", "rig.json:1:47: up: only \"y\" is supported (Y up)"},
      {"missing name", rigWithJoint(R"({"parent": "root", "type": "fixed"})"),
       "rig.json:3:3: joints[1]: missing field \"name\""},
      {"empty name", rigWithJoint(R"({"name": "", "parent": "root", "type": "fixed"})"),
       "rig.json:3:12: joints[1].name: empty name"},
      {"missing parent", rigWithJoint(R"({"name": "a", "type": "fixed"})"),
       "rig.json:3:3: joints[1]: missing field \"parent\""},
      {"parent of wrong type", rigWithJoint(R"({"name": "a", "parent": 7, "type": "fixed"})"),
       "rig.json:3:27: joints[1].parent: expected a joint name or null (for the root), found a number"},
      {"unknown parent (the issue's example)",
       rigWithJoint("{\"name\": \"spine\", \"parent\": \"root\", \"type\": \"fixed\"},\n"
                    "  {\"name\": \"chest\", \"parent\": \"spine\", \"type\": \"fixed\"},\n"
                    "  {\"name\": \"neck\", \"parent\": \"spine2\", \"type\": \"fixed\"}"),
       "rig.json:5:30: joints[3].parent: unknown joint \"spine2\""},
      {"two roots", rigWithJoint(R"({"name": "a", "parent": null, "type": "fixed"})"),
       "rig.json:3:27: joints[1].parent: a second root (\"root\" has no parent either); exactly one joint may "
       "have parent null"},
      {"cycle", rigWithJoint("{\"name\": \"a\", \"parent\": \"b\", \"type\": \"fixed\"},\n"
                             "  {\"name\": \"b\", \"parent\": \"a\", \"type\": \"fixed\"}"),
       "rig.json:3:27: joints[1].parent: the parents form a cycle: \"a\" -> \"b\" -> \"a\""},
      {"self parent", rigWithJoint(R"({"name": "a", "parent": "a", "type": "fixed"})"),
       "rig.json:3:27: joints[1].parent: the parents form a cycle: \"a\" -> \"a\""},
      {"duplicate names", rigWithJoint(R"({"name": "root", "parent": "root", "type": "fixed"})"),
       "rig.json:3:12: joints[1].name: duplicate name \"root\" (joint 0 has it too)"},
      {"missing type", rigWithJoint(R"({"name": "a", "parent": "root"})"),
       "rig.json:3:3: joints[1]: missing field \"type\""},
      {"unknown joint type", rigWithJoint(R"({"name": "a", "parent": "root", "type": "hinge"})"),
       "rig.json:3:43: joints[1].type: unknown joint type \"hinge\"; expected one of fixed, revolute, prismatic, "
       "spherical, free"},
      {"unknown Euler order", rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "order": "XXY"})"),
       "rig.json:3:65: joints[1].order: unknown Euler order \"XXY\"; expected one of XYZ, XZY, YXZ, YZX, ZXY, ZYX"},
      {"lower-case Euler order",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"rotation": [1, 2, 3], "order": "xyz"}})"),
       "rig.json:3:95: joints[1].offset.order: unknown Euler order \"xyz\"; expected one of XYZ, XZY, YXZ, YZX, ZXY, "
       "ZYX"},
      {"order on a revolute joint",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "order": "XYZ", "axis": [1, 0, 0]})"),
       "rig.json:3:64: joints[1].order: only spherical and free joints have an Euler order"},
      {"axis on a spherical joint",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "axis": [0, 0, 1]})"),
       "rig.json:3:64: joints[1].axis: only revolute and prismatic joints have an axis"},
      {"revolute without axis", rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute"})"),
       "rig.json:3:3: joints[1]: missing field \"axis\""},
      {"zero axis", rigWithJoint(R"({"name": "a", "parent": "root", "type": "prismatic", "axis": [0, 0, 0]})"),
       "rig.json:3:64: joints[1].axis: zero-length axis"},
      {"axis with 2 numbers", rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": [0, 1]})"),
       "rig.json:3:63: joints[1].axis: expected an array of 3 numbers, found an array of 2"},
      {"axis as a string", rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": "x"})"),
       "rig.json:3:63: joints[1].axis: expected an array of 3 numbers, found a string"},
      {"number as a string",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"translation": ["1.0", 0, 0]}})"),
       "rig.json:3:79: joints[1].offset.translation[0]: expected a number, found a string"},
      {"boolean in a rotation",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"rotation": [0, true, 0]}})"),
       "rig.json:3:79: joints[1].offset.rotation[1]: expected a number, found a boolean"},
      {"number too large for a float",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"translation": [0, 0, 1e39]}})"),
       "rig.json:3:85: joints[1].offset.translation[2]: number too large"},
      {"NaN literal",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"translation": [NaN, 0, 0]}})"),
       "rig.json:3:79: invalid JSON: invalid literal; last read: '\"translation\": [N'"},
      {"Infinity literal",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"rotation": [0, -Infinity, 0]}})"),
       "rig.json:3:80: invalid JSON: invalid number; expected digit after '-'; last read: '-I'"},
      {"unknown field ofset points at the key",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "ofset": {"translation": [1, 0, 0]}})"),
       "rig.json:3:52: joints[1].ofset: unknown field; expected one of: name, parent, type, order, axis, offset, "
       "dofs, proxy, mimic, swing, twist, comment"},
      {"unknown offset field",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"position": [1, 0, 0]}})"),
       "rig.json:3:63: joints[1].offset.position: unknown field; expected one of: translation, rotation, order"},
      {"dofs not an array",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": [1, 0, 0], "dofs": {"angle": 1}})"),
       "rig.json:3:82: joints[1].dofs: expected an array, found an object"},
      {"dof without a name",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": [1, 0, 0], "dofs": [{"min": 1}]})"),
       "rig.json:3:83: joints[1].dofs[0]: missing field \"name\""},
      {"DOF name not of the joint type",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": [1, 0, 0], "dofs": [{"name": "rx"}]})"),
       "rig.json:3:92: joints[1].dofs[0].name: a revolute joint has no DOF \"rx\"; it has angle"},
      {"DOF on a fixed joint",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "dofs": [{"name": "angle"}]})"),
       "rig.json:3:70: joints[1].dofs[0].name: a fixed joint has no DOF \"angle\"; it has none"},
      {"DOF name not of a free joint",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "free", "dofs": [{"name": "angle"}]})"),
       "rig.json:3:69: joints[1].dofs[0].name: a free joint has no DOF \"angle\"; it has tx, ty, tz, rx, ry, rz"},
      {"DOF listed twice",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "dofs": [{"name": "ry"}, {"name": "ry", "max": 5}]})"),
       "rig.json:3:90: joints[1].dofs[1].name: DOF \"ry\" is listed twice"},
      {"unknown dof field",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "dofs": [{"name": "ry", "maximum": 5}]})"),
       "rig.json:3:80: joints[1].dofs[0].maximum: unknown field; expected one of: name, min, max, default"},
      {"min > max",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": [1, 0, 0],
                       "dofs": [{"name": "angle", "min": 120, "max": 50}]})"),
       "rig.json:4:33: joints[1].dofs[0]: min 120 deg is above max 50 deg"},
      {"min > max on a length",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "prismatic", "axis": [1, 0, 0],
                       "dofs": [{"name": "distance", "min": 0.5, "max": -0.5}]})"),
       "rig.json:4:33: joints[1].dofs[0]: min 0.5 m is above max -0.5 m"},
      {"default outside limits",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "dofs": [
                         {"name": "rx"},
                         {"name": "rz", "min": 10, "max": 20, "default": 30}]})"),
       "rig.json:5:26: joints[1].dofs[1]: default 30 deg is outside [10 deg, 20 deg]"},
      {"proxy without size",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "proxy": {"center": [0, 0, 0]}})"),
       "rig.json:3:61: joints[1].proxy: missing field \"size\""},
      {"proxy with negative size",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "proxy": {"center": [0, 0, 0], "size": [1, -1, 1]}})"),
       "rig.json:3:61: joints[1].proxy: negative size"},
      {"swing on a revolute joint",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "revolute", "axis": [1, 0, 0], "swing": {"limits": [10, 10]}})"),
       "rig.json:3:83: joints[1].swing: only spherical joints have swing-twist limits"},
      {"twist without swing",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "twist": [-10, 10]})"),
       "rig.json:3:65: joints[1].twist: needs \"swing\" too (its axis is the twist axis; \"limits\": [180, 180] for no cone)"},
      {"swing without limits",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0]}})"),
       "rig.json:3:65: joints[1].swing: missing field \"limits\""},
      {"unknown swing field",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"limit": [10, 10]}})"),
       "rig.json:3:66: joints[1].swing.limit: unknown field; expected one of: axis, limits"},
      {"three swing half-angles",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [10, 20, 30]}})"),
       "rig.json:3:95: joints[1].swing.limits: expected 2 half-angles [a, b] or 4 [+a, -a, +b, -b], found 3 values"},
      {"swing half-angle above 180",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [10, 20, 190, 30]}})"),
       "rig.json:3:95: joints[1].swing.limits: half-angle 190 deg is outside [0, 180] deg"},
      {"negative swing half-angle",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [-5, 20]}})"),
       "rig.json:3:95: joints[1].swing.limits: half-angle -5 deg is outside [0, 180] deg"},
      {"zero swing axis",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 0, 0], "limits": [10, 20]}})"),
       "rig.json:3:74: joints[1].swing.axis: zero-length axis"},
      {"swing without axis or child",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"limits": [10, 20]}})"),
       "rig.json:3:65: joints[1].swing: no axis given and no child to point it at"},
      {"twist min above max",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [10, 20]}, "twist": [60, -30]})"),
       "rig.json:3:115: joints[1].twist: min 60 deg is above max -30 deg"},
      {"twist beyond 180",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [10, 20]}, "twist": [-200, 10]})"),
       "rig.json:3:115: joints[1].twist: [-200 deg, 10 deg] is outside [-180, 180] deg"},
      {"twist of three values",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [10, 20]}, "twist": [1, 2, 3]})"),
       "rig.json:3:115: joints[1].twist: expected [min, max], found 3 values"},
      {"twist not an array",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "swing": {"axis": [0, 1, 0], "limits": [10, 20]}, "twist": 30})"),
       "rig.json:3:115: joints[1].twist: expected an array, found a number"},
      {"per-angle min with swing",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "dofs": [{"name": "rx", "min": -10}], "swing": {"axis": [0, 1, 0], "limits": [10, 20]}})"),
       "rig.json:3:65: joints[1].dofs[0]: a joint with swing-twist limits takes no min or max on its angles (only a default)"},
      {"default outside the cone",
       rigWithJoint(R"({"name": "a", "parent": "root", "type": "spherical", "dofs": [{"name": "rx", "default": 50}], "swing": {"axis": [0, 1, 0], "limits": [10, 20]}})"),
       "rig.json:3:106: joints[1].swing: the default orientation is outside the swing cone or twist range"},
      {"deeply nested garbage, unclosed", std::string(100000, '['),
       "rig.json:1:100001: invalid JSON: unexpected end of input; expected '[', '{', or a literal"},
      {"deeply nested garbage, closed", std::string(100000, '[') + std::string(100000, ']'),
       "rig.json:1:1: expected an object, found an array"},
      {"deeply nested joints", head + R"("joints": )" + std::string(100000, '[') + std::string(100000, ']') + "}",
       "rig.json:1:52: joints[0]: expected an object, found an array"},
  };
  for (const Row& row : rows) {
    CAPTURE(row.name);
    const auto result = io::readRig(row.text, "rig.json");
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().toString() == row.message);
    CHECK(result.warnings().empty());
  }
}

TEST_CASE("io: a rig with a 100000-entry translation is rejected quickly") {
  std::string numbers = "0";
  for (int i = 1; i < 100000; ++i) numbers += ", 0";
  const std::string text = rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "offset": {"translation": [)" +
                                        numbers + "]}}");
  const auto start = std::chrono::steady_clock::now();
  const auto result = io::readRig(text, "rig.json");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().toString() ==
        "rig.json:3:78: joints[1].offset.translation: expected an array of 3 numbers, found an array of 100000");
  CHECK(seconds < 2.0);  // about 10 ms; generous for a loaded machine, fails only on quadratic work
}

TEST_CASE("io: garbage nested 100000 deep in a comment is skipped without recursion trouble") {
  const std::string text = rigWithJoint(R"({"name": "a", "parent": "root", "type": "fixed", "comment": )" +
                                        std::string(100000, '[') + std::string(100000, ']') + "}");
  const auto result = io::readRig(text, "rig.json");
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  CHECK(result.value().jointCount() == 2);
}

TEST_CASE("io: rig round trip keeps every field of human.json and robot_arm.json") {
  for (const std::string& path : {kHumanRig, kRobotArmRig}) {
    CAPTURE(path);
    const auto loaded = io::loadRigFile(path);
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? std::string() : loaded.error().toString()));
    const std::string written = io::writeRig(loaded.value());
    const auto reread = io::readRig(written, "written.json");
    REQUIRE_MESSAGE(reread.ok(), (reread.ok() ? std::string() : reread.error().toString()));
    checkSameSkeleton(loaded.value(), reread.value());
  }
}

TEST_CASE("io: rig round trip is exact for cm/rad, every Euler order and odd floats") {
  const Skeleton original = readOk(kOddRig);
  // First make sure the fixture reads as intended.
  REQUIRE(original.jointCount() == 9);
  CHECK(toString(original.joint(0).order) == toString(EulerOrder::ZYX));
  CHECK(original.joint(0).offset.translation.x == relative(0.001));  // 0.1 cm
  CHECK(original.joint(0).offset.translation.y == relative(1e-9));   // 1e-7 cm
  CHECK(original.joint(0).offset.rotation.z == 1.23456f);  // radians as written
  CHECK(original.joint(0).limits[0].defaultValue == relative(1e-9));
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (int i = 0; i < 6; ++i) {
    CAPTURE(i);
    CHECK(std::string(toString(original.joint(i).offset.order)) == orders[i]);
  }

  const std::string written = io::writeRig(original);
  const Skeleton reread = readOk(written);
  checkSameSkeleton(original, reread);
}

TEST_CASE("io: writeRig output of a read rig is stable") {
  for (const std::string& text : {writtenFromFile(kHumanRig), writtenFromFile(kRobotArmRig), io::writeRig(readOk(kOddRig))}) {
    const std::string again = io::writeRig(readOk(text));
    CHECK(again == text);
  }
}

TEST_CASE("io: writeRig writes metres and degrees with the shortest exact numbers") {
  const std::string written = io::writeRig(readOk(R"({"format": "posekit-rig", "version": 1, "name": "w",
    "units": {"length": "cm", "angle": "rad"},
    "joints": [{"name": "root", "parent": null, "type": "revolute", "axis": [0, 0, 1],
                "offset": {"translation": [10, 0, 95]},
                "dofs": [{"name": "angle", "min": -1.5707963267948966, "max": 3.141592653589793}]}]})"));
  CHECK(written.find(R"("format": "posekit-rig")") != std::string::npos);
  CHECK(written.find(R"("units": {"length": "m", "angle": "deg"})") != std::string::npos);
  CHECK(written.find(R"("translation": [0.1, 0, 0.95])") != std::string::npos);
  CHECK(written.find(R"({"name": "angle", "min": -90, "max": 180, "default": 0})") != std::string::npos);
}

TEST_CASE("io: rig swing and twist read in degrees, two half-angles stand for four, the axis defaults to the bone") {
  const Skeleton rig = readOk(R"({"format": "posekit-rig", "version": 1, "joints": [
    {"name": "root", "parent": null, "type": "fixed"},
    {"name": "hip", "parent": "root", "type": "spherical", "swing": {"limits": [70, 40]}, "twist": [-30, 60]},
    {"name": "knee", "parent": "hip", "type": "fixed", "offset": {"translation": [0, -0.5, 0]}},
    {"name": "shoulder", "parent": "root", "type": "spherical", "swing": {"axis": [2, 0, 0], "limits": [60, 135, 100, 95]}},
    {"name": "ball", "parent": "root", "type": "spherical"}]})");
  const JointDesc& hip = jointNamed(rig, "hip");
  REQUIRE(hip.swingTwist.has_value());
  CHECK(hip.swingTwist->twistAxis == glm::vec3(0, -1, 0));  // toward knee
  CHECK(hip.swingTwist->halfAngles == std::array<float, 4>{deg(70), deg(70), deg(40), deg(40)});
  CHECK(hip.swingTwist->twistMin == deg(-30));
  CHECK(hip.swingTwist->twistMax == deg(60));
  // The angles themselves stay unlimited.
  for (int p = 0; p < 3; ++p) CHECK_FALSE(hip.limits[p].isLimited());
  const JointDesc& shoulder = jointNamed(rig, "shoulder");
  REQUIRE(shoulder.swingTwist.has_value());
  CHECK(shoulder.swingTwist->twistAxis == glm::vec3(1, 0, 0));  // normalized
  CHECK(shoulder.swingTwist->halfAngles == std::array<float, 4>{deg(60), deg(135), deg(100), deg(95)});
  CHECK(shoulder.swingTwist->twistMin == deg(-180));  // no twist given: unlimited
  CHECK(shoulder.swingTwist->twistMax == deg(180));
  CHECK_FALSE(jointNamed(rig, "ball").swingTwist.has_value());

  // Written: the resolved axis, two half-angles when the pairs match, four otherwise; read back the same.
  const std::string written = io::writeRig(rig);
  CHECK(written.find(R"("swing": {"axis": [0, -1, 0], "limits": [70, 40]},)") != std::string::npos);
  CHECK(written.find(R"("twist": [-30, 60])") != std::string::npos);
  CHECK(written.find(R"("limits": [60, 135, 100, 95])") != std::string::npos);
  checkSameSkeleton(rig, readOk(written));
}
