// Pose files ("posekit-pose" v1) against the bundled human rig and small inline rigs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"

using namespace posekit;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kRobotArmRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/robot_arm.json";

float deg(double degrees) { return static_cast<float>(degrees * std::numbers::pi / 180.0); }

Skeleton loadRig(const std::string& path) {
  const auto rig = io::loadRigFile(path);
  if (!rig.ok()) FAIL("cannot load " << path << ": " << rig.error().toString());
  return rig.value();
}

const Skeleton& human() {
  static const Skeleton skeleton = loadRig(kHumanRig);
  return skeleton;
}

Skeleton readRigText(const std::string& text) {
  const auto rig = io::readRig(text, "rig.json");
  if (!rig.ok()) FAIL("readRig failed: " << rig.error().toString());
  return rig.value();
}

// The pose index of joint.dof, looked up by name.
int param(const Skeleton& skeleton, const char* joint, const char* dof) {
  const auto j = skeleton.findJoint(joint);
  REQUIRE_MESSAGE(j.has_value(), "no joint " << joint);
  const auto p = skeleton.findParam(*j, dof);
  REQUIRE_MESSAGE(p.has_value(), "no DOF " << joint << "." << dof);
  return *p;
}

// A human pose whose values object holds a good elbow_l line 2 and `line` on line 3 (from column 3).
std::string poseWithLine(const std::string& line) {
  return "{\"format\": \"posekit-pose\", \"version\": 1, \"rig\": \"human\", \"values\": {\n"
         "  \"elbow_l\": {\"angle\": 10},\n"
         "  " + line + "\n"
         "}}\n";
}

}  // namespace

TEST_CASE("io: pose values are read by joint and DOF name, in degrees and metres") {
  const auto result = io::readPose(R"({"format": "posekit-pose", "version": 1, "rig": "human", "values": {
    "hips": {"tx": 0.1, "ty": -0.25, "rz": 90},
    "elbow_l": {"angle": 33.3},
    "jaw": {"tz": 0.005}
  }})", "pose.json", human());
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  CHECK(result.warnings().empty());
  const Pose& pose = result.value();
  REQUIRE(static_cast<int>(pose.params.size()) == human().paramCount());
  const int tx = param(human(), "hips", "tx");
  const int ty = param(human(), "hips", "ty");
  const int rz = param(human(), "hips", "rz");
  const int elbow = param(human(), "elbow_l", "angle");
  const int jaw = param(human(), "jaw", "tz");
  CHECK(pose.params[tx] == 0.1f);
  CHECK(pose.params[ty] == -0.25f);
  CHECK(pose.params[rz] == doctest::Approx(std::numbers::pi / 2).epsilon(1e-7));
  CHECK(pose.params[elbow] == doctest::Approx(33.3 * std::numbers::pi / 180).epsilon(1e-7));
  CHECK(pose.params[jaw] == 0.005f);
  // Everything else keeps the human rig's defaults, which are all 0 in the file.
  for (int p = 0; p < human().paramCount(); ++p) {
    if (p == tx || p == ty || p == rz || p == elbow || p == jaw) continue;
    CAPTURE(p);
    CHECK(pose.params[p] == 0.0f);
  }
}

TEST_CASE("io: pose DOFs not in the file take the rig's defaults") {
  const Skeleton rig = readRigText(R"({"format": "posekit-rig", "version": 1, "name": "d", "joints": [
    {"name": "root", "parent": null, "type": "spherical",
     "dofs": [{"name": "rx", "min": -90, "max": 90, "default": 30}, {"name": "rz", "min": 5, "max": 10}]},
    {"name": "slide", "parent": "root", "type": "prismatic", "axis": [0, 1, 0],
     "dofs": [{"name": "distance", "min": -1, "max": 1, "default": 0.25}]}
  ]})");
  for (const char* text : {R"({"format": "posekit-pose", "version": 1, "values": {"root": {"ry": 12}}})",
                           R"({"format": "posekit-pose", "version": 1, "rig": "d", "values": {"root": {"ry": 12}}})"}) {
    CAPTURE(text);
    const auto result = io::readPose(text, "pose.json", rig);
    REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
    CHECK(result.warnings().empty());
    const Pose& pose = result.value();
    REQUIRE(pose.params.size() == 4u);
    CHECK(pose.params[0] == deg(30));
    CHECK(pose.params[1] == deg(12));
    CHECK(pose.params[2] == deg(5));  // no default: the in-range value nearest 0
    CHECK(pose.params[3] == 0.25f);
  }
  const auto empty = io::readPose(R"({"format": "posekit-pose", "version": 1, "values": {}})", "pose.json", rig);
  REQUIRE(empty.ok());
  CHECK(empty.value() == defaultPose(rig));
}

TEST_CASE("io: a bundled pose file loads against the human rig") {
  const std::string path = std::string(POSEKIT_SOURCE_DIR) + "/assets/poses/reaching.json";
  const auto result = io::loadPoseFile(path, human());
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  CHECK(result.warnings().empty());
  // "upper_arm_r": { "rx": 10, "ry": 33, "rz": -55 }, "elbow_r": { "angle": 8 }
  const Pose& pose = result.value();
  CHECK(pose.params[param(human(), "upper_arm_r", "rx")] == deg(10));
  CHECK(pose.params[param(human(), "upper_arm_r", "ry")] == deg(33));
  CHECK(pose.params[param(human(), "upper_arm_r", "rz")] == deg(-55));
  CHECK(pose.params[param(human(), "elbow_r", "angle")] == deg(8));
  CHECK(pose.params[param(human(), "hips", "ty")] == 0.0f);
}

TEST_CASE("io: pose values outside the limits are clamped with a warning naming the field") {
  const auto result = io::readPose("{\"format\": \"posekit-pose\", \"version\": 1, \"rig\": \"human\", \"values\": {\n"
                                   "  \"elbow_l\": {\"angle\": 200},\n"
                                   "  \"knee_r\": {\"angle\": -12.5},\n"
                                   "  \"hips\": {\"ty\": 7, \"tx\": -5}\n"
                                   "}}\n",
                                   "pose.json", human());
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  const Pose& pose = result.value();
  // human.json: elbow_l angle 0..150, knee_r angle 0..150, hips ty -2..3, hips tx -5..5.
  CHECK(pose.params[param(human(), "elbow_l", "angle")] == deg(150));
  CHECK(pose.params[param(human(), "knee_r", "angle")] == 0.0f);
  CHECK(pose.params[param(human(), "hips", "ty")] == 3.0f);
  CHECK(pose.params[param(human(), "hips", "tx")] == -5.0f);  // exactly the minimum: no warning
  std::vector<std::string> warnings = result.warnings();
  std::sort(warnings.begin(), warnings.end());
  const std::vector<std::string> expected = {
      "pose.json:2:24: values.elbow_l.angle: 200 deg is above the maximum 150 deg; clamped",
      "pose.json:3:23: values.knee_r.angle: -12.5 deg is below the minimum 0 deg; clamped",
      "pose.json:4:18: values.hips.ty: 7 m is above the maximum 3 m; clamped",
  };
  std::vector<std::string> sortedExpected = expected;
  std::sort(sortedExpected.begin(), sortedExpected.end());
  CHECK(warnings == sortedExpected);
}

TEST_CASE("io: a pose for another rig name is a warning, not an error") {
  const auto result = io::readPose(
      R"({"format": "posekit-pose", "version": 1, "rig": "robot", "values": {"elbow_l": {"angle": 45}}})",
      "pose.json", human());
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  REQUIRE(result.warnings().size() == 1);
  CHECK(result.warnings()[0] == "pose.json:1:49: rig: pose is for rig \"robot\", applied to rig \"human\"");
  CHECK(result.value().params[param(human(), "elbow_l", "angle")] == deg(45));
}

TEST_CASE("io: malformed poses give one error with file, line, column and field") {
  struct Row {
    const char* name;
    std::string text;
    std::string message;
  };
  const std::vector<Row> rows = {
      {"empty file", "", "pose.json:1:1: invalid JSON: unexpected end of input; expected '[', '{', or a literal"},
      {"truncated", R"({"format": "posekit-pose", "version": 1, "values": {"knee_l": {"angle": 5)",
       "pose.json:1:74: invalid JSON: syntax error while parsing object - unexpected end of input; expected '}'"},
      {"not an object", "[]", "pose.json:1:1: expected an object, found an array"},
      {"rig file given as a pose", R"({"format": "posekit-rig", "version": 1, "values": {}})",
       "pose.json:1:12: format: expected \"posekit-pose\", found \"posekit-rig\""},
      {"version 2", R"({"format": "posekit-pose", "version": 2, "values": {}})",
       "pose.json:1:39: version: unsupported version 2; this posekit reads version 1"},
      {"missing values", R"({"format": "posekit-pose", "version": 1})", "pose.json:1:1: missing field \"values\""},
      {"values an array", R"({"format": "posekit-pose", "version": 1, "values": []})",
       "pose.json:1:52: values: expected an object, found an array"},
      {"unknown top-level field", R"({"format": "posekit-pose", "version": 1, "valuse": {}})",
       "pose.json:1:42: valuse: unknown field; expected one of: format, version, rig, partial, values, comment"},
      {"partial not a boolean", R"({"format": "posekit-pose", "version": 1, "partial": "yes", "values": {}})",
       "pose.json:1:53: partial: expected true or false, found a string"},
      {"rig not a string", R"({"format": "posekit-pose", "version": 1, "rig": 5, "values": {}})",
       "pose.json:1:49: rig: expected a string, found a number"},
      {"unknown joint", poseWithLine(R"("elbow_x": {"angle": 1})"),
       "pose.json:3:3: values.elbow_x: unknown joint \"elbow_x\""},
      {"unknown DOF", poseWithLine(R"("knee_l": {"angle": 5, "rx": 1})"),
       "pose.json:3:26: values.knee_l.rx: joint \"knee_l\" (revolute) has no DOF \"rx\"; it has angle"},
      {"DOF on a fixed joint", poseWithLine(R"("head_end": {"rx": 1})"),
       "pose.json:3:16: values.head_end.rx: joint \"head_end\" (fixed) has no DOF \"rx\"; it has none"},
      {"DOF of a spherical joint misspelt", poseWithLine(R"("neck": {"rX": 1})"),
       "pose.json:3:12: values.neck.rX: joint \"neck\" (spherical) has no DOF \"rX\"; it has rx, ry, rz"},
      {"joint values not an object", poseWithLine(R"("knee_l": 5)"),
       "pose.json:3:13: values.knee_l: expected an object of DOF values, found a number"},
      {"value as a string", poseWithLine(R"("knee_l": {"angle": "5"})"),
       "pose.json:3:23: values.knee_l.angle: expected a number, found a string"},
      {"value null", poseWithLine(R"("knee_l": {"angle": null})"),
       "pose.json:3:23: values.knee_l.angle: expected a number, found null"},
      {"value an array", poseWithLine(R"("hips": {"tx": [1, 2, 3]})"),
       "pose.json:3:18: values.hips.tx: expected a number, found an array"},
      {"NaN literal", poseWithLine(R"("knee_l": {"angle": NaN})"),
       "pose.json:3:23: invalid JSON: invalid literal; last read: '\"angle\": N'"},
  };
  for (const Row& row : rows) {
    CAPTURE(row.name);
    const auto result = io::readPose(row.text, "pose.json", human());
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().toString() == row.message);
  }
}

TEST_CASE("io: pose of the human rig for the robot arm fails on the first unknown joint") {
  const auto result = io::readPose(R"({"format": "posekit-pose", "version": 1, "rig": "human", "values": {
  "spine": {"rx": 8}
}})", "pose.json", loadRig(kRobotArmRig));
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().toString() == "pose.json:2:3: values.spine: unknown joint \"spine\"");
}

TEST_CASE("io: pose round trip gives identical floats") {
  const Skeleton& rig = human();
  Pose pose = defaultPose(rig);
  // Every DOF somewhere odd inside its limits.
  const double fractions[] = {0.1, 0.333, 0.77, 0.5, 0.9001, 0.0123, 1.0 / 3.0};
  for (int p = 0; p < rig.paramCount(); ++p) {
    const ParamLimit& limit = rig.paramLimit(p);
    const double f = fractions[p % 7];
    pose.params[p] = static_cast<float>(limit.min + (static_cast<double>(limit.max) - limit.min) * f);
    // The hips' and shoulders' angles are unlimited (swing-twist joints): small odd values, well
    // inside their cones.
    if (!limit.isLimited()) pose.params[p] = static_cast<float>(0.2 * f - 0.05);
  }
  pose.params[param(rig, "elbow_l", "angle")] = deg(33.3);
  pose.params[param(rig, "hips", "tx")] = 0.1f;
  pose.params[param(rig, "hips", "rx")] = deg(-0.1);
  pose.params[param(rig, "jaw", "ty")] = 1e-7f;
  REQUIRE(withinLimits(rig, pose));

  const std::string written = io::writePose(rig, pose);
  CHECK(written.find(R"("elbow_l": {"angle": 33.3})") != std::string::npos);
  CHECK(written.find(R"("tx": 0.1,)") != std::string::npos);
  CHECK(written.find(R"("rx": -0.1,)") != std::string::npos);
  CHECK(written.find(R"("ty": 1e-07,)") != std::string::npos);

  const auto reread = io::readPose(written, "written.json", rig);
  REQUIRE_MESSAGE(reread.ok(), (reread.ok() ? std::string() : reread.error().toString()));
  CHECK(reread.warnings().empty());
  REQUIRE(reread.value().params.size() == pose.params.size());
  for (int p = 0; p < rig.paramCount(); ++p) {
    CAPTURE(p);
    CHECK(reread.value().params[p] == pose.params[p]);
  }

  // Every DOF is written, joint by joint; the rig is named.
  const auto json = nlohmann::json::parse(written);
  CHECK(json["format"] == "posekit-pose");
  CHECK(json["version"] == 1);
  CHECK(json["rig"] == "human");
  std::size_t dofs = 0;
  for (const auto& [joint, values] : json["values"].items()) dofs += values.size();
  CHECK(dofs == static_cast<std::size_t>(rig.paramCount()));
}

TEST_CASE("io: pose round trip is exact for unlimited DOFs with extreme floats") {
  const Skeleton rig = readRigText(R"({"format": "posekit-rig", "version": 1, "name": "u", "joints": [
    {"name": "root", "parent": null, "type": "free"},
    {"name": "hinge", "parent": "root", "type": "revolute", "axis": [0, 0, 1]},
    {"name": "slide", "parent": "hinge", "type": "prismatic", "axis": [0, 1, 0]}
  ]})");
  const std::vector<float> values = {3.0e38f, -1e-30f, 123.456f, 1e-7f, -0.1f, 1e-40f, 100.0f, -3.3e-5f};
  Pose pose = defaultPose(rig);
  REQUIRE(pose.params.size() == values.size());
  pose.params = values;
  const auto reread = io::readPose(io::writePose(rig, pose), "written.json", rig);
  REQUIRE_MESSAGE(reread.ok(), (reread.ok() ? std::string() : reread.error().toString()));
  for (std::size_t p = 0; p < values.size(); ++p) {
    CAPTURE(p);
    CHECK(reread.value().params[p] == values[p]);
  }
}

TEST_CASE("io: pose file units convert degrees and metres") {
  CHECK(io::paramToFileUnits(ParamKind::Angle, deg(90)) == 90.0);
  CHECK(io::paramToFileUnits(ParamKind::Angle, deg(33.3)) == 33.3);
  CHECK(io::paramToFileUnits(ParamKind::Length, 0.1f) == 0.1);
  CHECK(io::paramToFileUnits(ParamKind::Length, -2.5f) == -2.5);
  CHECK(io::paramFromFileUnits(ParamKind::Angle, 180.0) == static_cast<float>(std::numbers::pi));
  CHECK(io::paramFromFileUnits(ParamKind::Length, 0.1) == 0.1f);
}
