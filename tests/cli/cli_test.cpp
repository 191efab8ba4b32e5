// The posekit command line, run in-process. Expected positions come from the rig files' own
// offsets, read here with nlohmann, not from the readers under test.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "posekit/math/conventions.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kRobotArmRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/robot_arm.json";
const std::string kPoses = std::string(POSEKIT_SOURCE_DIR) + "/assets/poses/";
const std::string kData = std::string(POSEKIT_TEST_DATA_DIR) + "/";

constexpr const char* kFkUsage =
    "usage: posekit fk RIG [--pose POSE | --anim ANIM (--frame N | --time SECONDS)] [--set JOINT.DOF=VALUE ...]\n"
    "                  [--explain JOINT]\n";
constexpr const char* kValidateUsage = "usage: posekit validate FILE [--rig RIG]\n";
constexpr const char* kMainUsageLine =
    "usage: posekit [RIG] [--pose POSE] [--script FILE]   open the posing window (default: the human)\n";

using Run = test::CliRun;

Run run(const std::vector<std::string>& args) { return test::runCli(args); }

json readJson(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot open " << path);
  return json::parse(in);
}

// DOFs per joint type, as the file format defines them.
int dofsOfType(const std::string& type) {
  static const std::map<std::string, int> kDofs = {
      {"fixed", 0}, {"revolute", 1}, {"prismatic", 1}, {"spherical", 3}, {"free", 6}};
  const auto it = kDofs.find(type);
  REQUIRE_MESSAGE(it != kDofs.end(), "unexpected joint type " << type);
  return it->second;
}

const json& fileJoint(const json& rig, const std::string& name) {
  for (const json& j : rig["joints"]) {
    if (j["name"] == name) return j;
  }
  FAIL("no joint " << name << " in the file");
  return rig;  // not reached
}

glm::vec3 fileTranslation(const json& rig, const std::string& name) {
  const json& j = fileJoint(rig, name);
  if (!j.contains("offset") || !j["offset"].contains("translation")) return glm::vec3(0.0f);
  const json& t = j["offset"]["translation"];
  return {t[0].get<float>(), t[1].get<float>(), t[2].get<float>()};
}

// At rest, with no rest rotations anywhere, a joint sits at the sum of the offsets up its chain.
glm::vec3 restPosition(const json& rig, const std::string& name) {
  glm::vec3 sum(0.0f);
  for (const json* j = &fileJoint(rig, name);; j = &fileJoint(rig, (*j)["parent"].get<std::string>())) {
    sum += fileTranslation(rig, (*j)["name"].get<std::string>());
    if ((*j)["parent"].is_null()) break;
  }
  return sum;
}

glm::vec3 outputPosition(const json& fk, const std::string& name) {
  for (const json& j : fk["joints"]) {
    if (j["name"] == name) return {j["position"][0].get<float>(), j["position"][1].get<float>(), j["position"][2].get<float>()};
  }
  FAIL("no joint " << name << " in the fk output");
  return {};
}

json fkJson(const Run& r) {
  REQUIRE_MESSAGE(r.code == 0, r.err);
  return json::parse(r.out);
}

void checkNear(const glm::vec3& actual, const glm::vec3& expected) {
  CAPTURE(actual.x); CAPTURE(actual.y); CAPTURE(actual.z);
  CAPTURE(expected.x); CAPTURE(expected.y); CAPTURE(expected.z);
  CHECK(glm::length(actual - expected) < 1e-5f);
}

using test::TempDir;

}  // namespace

TEST_CASE("cli: fk on the human rig prints every joint, parents first, hips where the file puts it") {
  const json rig = readJson(kHumanRig);
  const Run r = run({"fk", kHumanRig});
  CHECK(r.err.empty());
  const json fk = fkJson(r);
  CHECK(r.out.find(R"({"name": "hips", "parent": null, "position": [0, 0.95, 0], )") != std::string::npos);

  REQUIRE(fk["joints"].size() == rig["joints"].size());
  std::vector<std::string> seen;
  for (const json& j : fk["joints"]) {
    const std::string name = j["name"];
    CAPTURE(name);
    if (seen.empty()) {
      CHECK(j["parent"].is_null());
    } else {
      REQUIRE(j["parent"].is_string());
      CHECK(std::find(seen.begin(), seen.end(), j["parent"].get<std::string>()) != seen.end());
      CHECK(j["parent"] == fileJoint(rig, name)["parent"]);
    }
    seen.push_back(name);
  }
  CHECK(seen.front() == "hips");

  // hips: "offset": { "translation": [0, 0.95, 0] }
  const glm::vec3 hips = fileTranslation(rig, "hips");
  CHECK(hips == glm::vec3(0.0f, 0.95f, 0.0f));
  CHECK(outputPosition(fk, "hips") == hips);

  // The human rig has no rest rotations, so at rest every joint is at the sum of its chain's
  // offsets and every world matrix has the identity rotation.
  REQUIRE(rig.dump().find("\"rotation\"") == std::string::npos);
  for (const json& j : fk["joints"]) {
    const std::string name = j["name"];
    CAPTURE(name);
    checkNear(outputPosition(fk, name), restPosition(rig, name));
    const json& w = j["world"];
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) CHECK(w[row][col].get<double>() == (row == col ? 1.0 : 0.0));
    CHECK(w[3] == json::array({0, 0, 0, 1}));
  }
}

TEST_CASE("cli: fk --set elbow_l.angle=90 swings the wrist as the rig's offsets say") {
  const json rig = readJson(kHumanRig);
  // elbow_l turns about (0, -1, 0); its children sit along its +x.
  REQUIRE(fileJoint(rig, "elbow_l")["axis"] == json::array({0, -1, 0}));
  REQUIRE(fileJoint(rig, "forearm_twist_l")["parent"] == "elbow_l");
  REQUIRE(fileJoint(rig, "wrist_l")["parent"] == "forearm_twist_l");
  const glm::vec3 toTwist = fileTranslation(rig, "forearm_twist_l");
  const glm::vec3 toWrist = fileTranslation(rig, "wrist_l");
  REQUIRE(toTwist.y == 0.0f);
  REQUIRE(toTwist.z == 0.0f);
  REQUIRE(toWrist.y == 0.0f);
  REQUIRE(toWrist.z == 0.0f);
  const glm::vec3 elbow = restPosition(rig, "elbow_l");
  const float forearm = toTwist.x + toWrist.x;

  const json rest = fkJson(run({"fk", kHumanRig}));
  checkNear(outputPosition(rest, "wrist_l"), elbow + glm::vec3(forearm, 0, 0));

  // 90 deg about -y is -90 deg about +y: +x turns to +z.
  const Run r = run({"fk", kHumanRig, "--set", "elbow_l.angle=90"});
  CHECK(r.err.empty());
  const json bent = fkJson(r);
  checkNear(outputPosition(bent, "elbow_l"), elbow);
  checkNear(outputPosition(bent, "forearm_twist_l"), elbow + glm::vec3(0, 0, toTwist.x));
  checkNear(outputPosition(bent, "wrist_l"), elbow + glm::vec3(0, 0, forearm));
  // The other arm does not move.
  checkNear(outputPosition(bent, "wrist_r"), restPosition(rig, "wrist_r"));
}

TEST_CASE("cli: fk --set outside the limits clamps, with a warning on err") {
  const json rig = readJson(kHumanRig);
  // elbow_l: { "name": "angle", "min": 0, "max": 150 }
  REQUIRE(fileJoint(rig, "elbow_l")["dofs"][0]["max"] == 150);
  const glm::vec3 elbow = restPosition(rig, "elbow_l");
  const float forearm = fileTranslation(rig, "forearm_twist_l").x + fileTranslation(rig, "wrist_l").x;

  const Run high = run({"fk", kHumanRig, "--set", "elbow_l.angle=200"});
  CHECK(high.err == "warning: --set elbow_l.angle=200: outside the limits, clamped to 150\n");
  // At 150 deg about -y, +x turns to (cos 150, 0, sin 150).
  const double a = degreesToRadians(150.0);
  checkNear(outputPosition(fkJson(high), "wrist_l"),
            elbow + forearm * glm::vec3(static_cast<float>(std::cos(a)), 0.0f, static_cast<float>(std::sin(a))));

  const Run low = run({"fk", kHumanRig, "--set", "elbow_l.angle=-5"});
  CHECK(low.err == "warning: --set elbow_l.angle=-5: outside the limits, clamped to 0\n");
  checkNear(outputPosition(fkJson(low), "wrist_l"), elbow + glm::vec3(forearm, 0, 0));

  const Run atLimit = run({"fk", kHumanRig, "--set", "elbow_l.angle=150"});
  CHECK(atLimit.err.empty());
  CHECK(atLimit.out == high.out);
}

TEST_CASE("cli: fk --set splits at the last dot, so joint names may contain dots") {
  TempDir dir;
  const std::string path = dir.write("dotted.json", R"({"format": "posekit-rig", "version": 1, "name": "dotted", "joints": [
    {"name": "upper.L", "parent": null, "type": "fixed"},
    {"name": "forearm.L", "parent": "upper.L", "type": "revolute", "axis": [0, 0, 1],
     "offset": {"translation": [1, 0, 0]}},
    {"name": "hand.L", "parent": "forearm.L", "type": "fixed", "offset": {"translation": [0.5, 0, 0]}}
  ]})");
  const Run r = run({"fk", path, "--set", "forearm.L.angle=90"});
  CHECK(r.err.empty());
  // 90 deg about +z: the hand's +x offset turns to +y.
  const json fk = fkJson(r);
  checkNear(outputPosition(fk, "forearm.L"), glm::vec3(1, 0, 0));
  checkNear(outputPosition(fk, "hand.L"), glm::vec3(1, 0.5f, 0));

  // Two --set of the same DOF: the last wins.
  const json twice = fkJson(run({"fk", path, "--set", "forearm.L.angle=45", "--set", "forearm.L.angle=-90"}));
  checkNear(outputPosition(twice, "hand.L"), glm::vec3(1, -0.5f, 0));
}

TEST_CASE("cli: fk --set applies after --pose") {
  const json rig = readJson(kHumanRig);
  // a-pose.json: "upper_arm_l": { "rz": -45 }, "upper_arm_r": { "rz": 45 }
  const std::string pose = kPoses + "a-pose.json";
  const json posed = fkJson(run({"fk", kHumanRig, "--pose", pose}));
  const glm::vec3 restElbowL = restPosition(rig, "elbow_l");
  const glm::vec3 restElbowR = restPosition(rig, "elbow_r");
  // The upper arm is 0.28 long; turned 45 deg about z its end moves by 0.28 * sqrt(2 - 2 cos 45).
  const float moved = 0.28f * std::sqrt(2.0f - 2.0f * std::cos(degreesToRadians(45.0f)));
  REQUIRE(fileTranslation(rig, "elbow_l") == glm::vec3(0.28f, 0, 0));
  CHECK(glm::length(outputPosition(posed, "elbow_l") - restElbowL) == doctest::Approx(moved).epsilon(1e-4));
  CHECK(glm::length(outputPosition(posed, "elbow_r") - restElbowR) == doctest::Approx(moved).epsilon(1e-4));

  const json overridden = fkJson(run({"fk", kHumanRig, "--pose", pose, "--set", "upper_arm_l.rz=0"}));
  checkNear(outputPosition(overridden, "elbow_l"), restElbowL);
  checkNear(outputPosition(overridden, "elbow_r"), outputPosition(posed, "elbow_r"));
}

TEST_CASE("cli: fk passes pose warnings to err and refuses a bad pose with exit 1") {
  const std::string clamped = kData + "pose_clamped.json";
  const Run warned = run({"fk", kHumanRig, "--pose", clamped});
  CHECK(warned.code == cli::kExitOk);
  CHECK(warned.err == "warning: " + clamped + ":6:27: values.elbow_l.angle: 170 deg is above the maximum 150 deg; clamped\n");
  CHECK(warned.out == run({"fk", kHumanRig, "--set", "elbow_l.angle=150"}).out);

  const std::string bad = kData + "pose_unknown_dof.json";
  const Run refused = run({"fk", kHumanRig, "--pose", bad});
  CHECK(refused.code == cli::kExitBadFile);
  CHECK(refused.out.empty());
  CHECK(refused.err == bad + ":7:30: values.knee_l.twist: joint \"knee_l\" (revolute) has no DOF \"twist\"; it has angle\n");

  const Run badRig = run({"fk", kData + "truncated.json"});
  CHECK(badRig.code == cli::kExitBadFile);
  CHECK(badRig.out.empty());
  CHECK(badRig.err == kData + "truncated.json:10:1: invalid JSON: syntax error while parsing object - unexpected end of input; expected '}'\n");
}

TEST_CASE("cli: bad --set forms exit 2 with the usage line") {
  const struct {
    const char* name;
    const char* set;
    const char* problem;
  } rows[] = {
      {"no '='", "elbow_l.angle", "expected JOINT.DOF=VALUE"},
      {"no dot", "elbow_l=5", "expected JOINT.DOF=VALUE"},
      {"nothing before the dot", ".angle=5", "expected JOINT.DOF=VALUE"},
      {"nothing after the dot", "elbow_l.=5", "expected JOINT.DOF=VALUE"},
      {"non-number", "elbow_l.angle=ninety", "expected JOINT.DOF=VALUE"},
      {"number with a unit", "elbow_l.angle=90deg", "expected JOINT.DOF=VALUE"},
      {"empty value", "elbow_l.angle=", "expected JOINT.DOF=VALUE"},
      {"two '='", "elbow_l.angle=1=2", "expected JOINT.DOF=VALUE"},
      {"unknown joint", "elbow.angle=5", "unknown joint \"elbow\""},
      {"unknown DOF", "elbow_l.rx=5", "joint \"elbow_l\" has no DOF \"rx\""},
      {"DOF of a fixed joint", "head_end.rx=5", "joint \"head_end\" has no DOF \"rx\""},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const Run r = run({"fk", kHumanRig, "--set", row.set});
    CHECK(r.code == cli::kExitUsage);
    CHECK(r.out.empty());
    CHECK(r.err == std::string("posekit fk: --set ") + row.set + ": " + row.problem + "\n" + kFkUsage);
  }
}

TEST_CASE("cli: unknown commands and options, missing arguments exit 2 with usage") {
  const struct {
    const char* name;
    std::vector<std::string> args;
    std::string err;
  } rows[] = {
      {"unknown command", {"frob"}, std::string("posekit unknown command frob\n") + kMainUsageLine},
      {"command spelt as an option", {"--fk"}, std::string("posekit unknown command --fk\n") + kMainUsageLine},
      {"unknown fk option", {"fk", kHumanRig, "--frob"}, std::string("posekit fk: unknown option --frob\n") + kFkUsage},
      {"unknown validate option", {"validate", kHumanRig, "--pose", "x.json"},
       std::string("posekit validate: unknown option --pose\n") + kValidateUsage},
      {"fk with two rigs", {"fk", kHumanRig, kRobotArmRig},
       "posekit fk: unexpected argument " + kRobotArmRig + "\n" + kFkUsage},
      {"validate with two files", {"validate", kHumanRig, kRobotArmRig},
       "posekit validate: unexpected argument " + kRobotArmRig + "\n" + kValidateUsage},
      {"missing RIG", {"fk"}, std::string("posekit fk: missing RIG\n") + kFkUsage},
      {"missing RIG with options", {"fk", "--set", "elbow_l.angle=1"}, std::string("posekit fk: missing RIG\n") + kFkUsage},
      {"missing FILE", {"validate"}, std::string("posekit validate: missing FILE\n") + kValidateUsage},
      {"--pose without a value", {"fk", kHumanRig, "--pose"}, std::string("posekit fk: --pose needs a value\n") + kFkUsage},
      {"--set without a value", {"fk", kHumanRig, "--set"}, std::string("posekit fk: --set needs a value\n") + kFkUsage},
      {"--rig without a value", {"validate", kHumanRig, "--rig"},
       std::string("posekit validate: --rig needs a value\n") + kValidateUsage},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const Run r = run(row.args);
    CHECK(r.code == cli::kExitUsage);
    CHECK(r.out.empty());
    if (row.err.ends_with(kMainUsageLine)) {  // the main usage goes on to list the commands
      CHECK(r.err.starts_with(row.err));
      CHECK(r.err.find("  fk RIG") != std::string::npos);
      CHECK(r.err.find("  validate FILE") != std::string::npos);
    } else {
      CHECK(r.err == row.err);
    }
  }

  const Run none = run({});
  CHECK(none.code == cli::kExitUsage);
  CHECK(none.out.empty());
  CHECK(none.err.starts_with(kMainUsageLine));
}

TEST_CASE("cli: --help on every command exits 0 and prints usage") {
  const struct {
    std::vector<std::string> args;
    const char* usage;
    const char* mentions;
  } rows[] = {
      {{"--help"}, kMainUsageLine, "validate FILE [--rig RIG]"},
      {{"-h"}, kMainUsageLine, "fk RIG"},
      {{"help"}, kMainUsageLine, "fk RIG"},
      {{"fk", "--help"}, kFkUsage, "The joint name may contain dots"},
      {{"fk", "-h"}, kFkUsage, "--pose POSE"},
      {{"fk", kHumanRig, "--set", "elbow_l.angle=1", "--help"}, kFkUsage, "--set JOINT.DOF=VALUE"},
      {{"validate", "--help"}, kValidateUsage, "--rig RIG"},
      {{"validate", kHumanRig, "-h"}, kValidateUsage, "posekit-rig, posekit-pose or posekit-anim"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.args.size());
    CAPTURE(row.args.back());
    const Run r = run(row.args);
    CHECK(r.code == cli::kExitOk);
    CHECK(r.err.empty());
    CHECK(r.out.starts_with(row.usage));
    CHECK(r.out.find(row.mentions) != std::string::npos);
  }
  const Run version = run({"--version"});
  CHECK(version.code == cli::kExitOk);
  CHECK(version.out.starts_with("posekit "));
}

TEST_CASE("cli: validate counts a rig's joints and DOFs") {
  for (const std::string& path : {kHumanRig, kRobotArmRig}) {
    CAPTURE(path);
    const json rig = readJson(path);
    int joints = 0;
    int dofs = 0;
    for (const json& j : rig["joints"]) {
      if (j.contains("name")) ++joints;
      dofs += dofsOfType(j["type"]);
    }
    const Run r = run({"validate", path});
    CHECK(r.code == cli::kExitOk);
    CHECK(r.err.empty());
    CHECK(r.out == "ok: " + std::to_string(joints) + " joints, " + std::to_string(dofs) + " DOFs\n");
  }
}

TEST_CASE("cli: validate checks a pose against its bundled rig, or the one given") {
  const json rig = readJson(kHumanRig);
  int dofs = 0;
  for (const json& j : rig["joints"]) dofs += dofsOfType(j["type"]);
  const std::string prefix = "ok: pose of " + std::to_string(dofs) + " DOFs for rig \"human\" (";
  for (const char* name : {"t-pose.json", "a-pose.json", "walk-contact.json", "sitting.json", "reaching.json"}) {
    CAPTURE(name);
    const Run bundled = run({"validate", kPoses + name});
    CHECK(bundled.code == cli::kExitOk);
    CHECK(bundled.err.empty());
    CHECK(bundled.out.starts_with(prefix));
    CHECK(bundled.out.ends_with("rigs/human.json)\n"));

    const Run given = run({"validate", kPoses + name, "--rig", kHumanRig});
    CHECK(given.code == cli::kExitOk);
    CHECK(given.out == prefix + kHumanRig + ")\n");
  }

  const std::string clamped = kData + "pose_clamped.json";
  const Run warned = run({"validate", clamped, "--rig", kHumanRig});
  CHECK(warned.code == cli::kExitOk);
  CHECK(warned.out == prefix + kHumanRig + ")\n");
  CHECK(warned.err == "warning: " + clamped + ":6:27: values.elbow_l.angle: 170 deg is above the maximum 150 deg; clamped\n");
}

TEST_CASE("cli: validate refuses each malformed file with exit 1 and one line naming file:line:col and field") {
  const struct {
    const char* file;
    const char* where;
  } rows[] = {
      {"truncated.json", ":10:1: invalid JSON: syntax error while parsing object - unexpected end of input; expected '}'"},
      {"rig_unknown_parent.json", ":9:33: joints[3].parent: unknown joint \"spine2\""},
      {"rig_min_above_max.json", ":14:9: joints[3].dofs[0]: min 120 deg is above max 50 deg"},
      {"pose_unknown_dof.json", ":7:30: values.knee_l.twist: joint \"knee_l\" (revolute) has no DOF \"twist\"; it has angle"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.file);
    const std::string path = kData + row.file;
    const Run r = run({"validate", path});
    CHECK(r.code == cli::kExitBadFile);
    CHECK(r.out.empty());
    CHECK(r.err == path + row.where + "\n");
  }
}

TEST_CASE("cli: validate of a human pose with --rig robot_arm fails on an unknown joint") {
  // Every joint reaching.json names is a human joint the robot arm lacks. Which one is reported
  // first is not pinned here (see the report: it is the alphabetically first, not the first in
  // the file); the line and column must be where that joint's key is in the file.
  const std::string pose = kPoses + "reaching.json";
  const Run r = run({"validate", pose, "--rig", kRobotArmRig});
  CHECK(r.code == cli::kExitBadFile);
  CHECK(r.out.empty());
  REQUIRE(r.err.starts_with(pose + ":"));
  REQUIRE(r.err.ends_with("\"\n"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const std::size_t quote = r.err.find("unknown joint \"");
  REQUIRE(quote != std::string::npos);
  const std::string joint = r.err.substr(quote + 15, r.err.size() - quote - 17);
  CAPTURE(joint);
  CHECK(readJson(pose)["values"].contains(joint));

  std::ifstream in(pose);
  std::string line;
  int lineNumber = 0;
  std::string where;
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::size_t column = line.find("\"" + joint + "\":");
    if (column != std::string::npos) where = ":" + std::to_string(lineNumber) + ":" + std::to_string(column + 1);
  }
  REQUIRE_FALSE(where.empty());
  CHECK(r.err == pose + where + ": values." + joint + ": unknown joint \"" + joint + "\"\n");
}

TEST_CASE("cli: validate of a pose without a usable rig asks for --rig") {
  TempDir dir;
  const std::string noRig = dir.write("norig.json", R"({"format": "posekit-pose", "version": 1, "values": {}})");
  const Run r1 = run({"validate", noRig});
  CHECK(r1.code == cli::kExitUsage);
  CHECK(r1.err == "posekit validate: " + noRig + ": the pose names no rig; give --rig RIG\n" + kValidateUsage);

  const std::string giraffe =
      dir.write("giraffe.json", R"({"format": "posekit-pose", "version": 1, "rig": "giraffe", "values": {}})");
  const Run r2 = run({"validate", giraffe});
  CHECK(r2.code == cli::kExitUsage);
  CHECK(r2.err == "posekit validate: " + giraffe + ": no bundled rig \"giraffe\"; give --rig RIG\n" + kValidateUsage);

  int armDofs = 0;
  const json arm = readJson(kRobotArmRig);
  for (const json& j : arm["joints"]) armDofs += dofsOfType(j["type"]);
  const Run r3 = run({"validate", noRig, "--rig", kRobotArmRig});
  CHECK(r3.code == cli::kExitOk);
  CHECK(r3.err.empty());
  CHECK(r3.out == "ok: pose of " + std::to_string(armDofs) + " DOFs for rig \"robot_arm\" (" + kRobotArmRig + ")\n");
}

TEST_CASE("cli: missing files and directories exit 1 naming the path") {
  TempDir dir;
  const std::string missing = (dir / "missing.json").string();
  const std::string message = missing + ": cannot open: No such file or directory\n";
  for (const std::vector<std::string>& args : {std::vector<std::string>{"validate", missing},
                                               std::vector<std::string>{"fk", missing},
                                               std::vector<std::string>{"fk", kHumanRig, "--pose", missing},
                                               std::vector<std::string>{"validate", kPoses + "t-pose.json", "--rig", missing}}) {
    CAPTURE(args[0]);
    const Run r = run(args);
    CHECK(r.code == cli::kExitBadFile);
    CHECK(r.out.empty());
    CHECK(r.err == message);
  }
  const Run directory = run({"validate", std::string(POSEKIT_TEST_DATA_DIR)});
  CHECK(directory.code == cli::kExitBadFile);
  CHECK(directory.err == std::string(POSEKIT_TEST_DATA_DIR) + ": cannot read: is a directory\n");
}

TEST_CASE("cli: validate checks an animation against its rig, or on its own without one") {
  // wave.json by hand: 4 channels (upper_arm_l.rz, elbow_l.angle, upper_arm_r.rz, spine.rz) on 4
  // joints with 4 + 7 + 1 + 3 keys, frames 0 to 48 at 24 fps, rig "human".
  const std::string wave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";
  const std::string summary = "ok: animation of 4 curves (15 keys) on 4 joints, frames 0 to 48 at 24 fps";
  TempDir dir;
  const std::string header = R"({"format": "posekit-anim", "version": 1, )";
  const std::string noRig = dir.write("norig.json", header + R"("fps": 30, "start": 0, "end": 10,
 "channels": [
  {"joint": "elbow_l", "dof": "angle", "keys": [{"frame": 10, "value": 20}, {"frame": 0, "value": 10}]},
  {"joint": "tail", "dof": "rz", "keys": [{"frame": 5, "value": 5}]}]})");
  const std::string tail = dir.write("tail.json", header + R"("rig": "human", "fps": 30, "start": 0, "end": 10,
 "channels": [
  {"joint": "elbow_l", "dof": "angle", "keys": [{"frame": 0, "value": 10}]},
  {"joint": "tail", "dof": "rz", "keys": [{"frame": 0, "value": 5}]}]})");
  const std::string giraffe = dir.write("giraffe.json", header + R"("rig": "giraffe", "fps": 25, "start": -5, "end": 7.5,
 "channels": [{"joint": "neck", "dof": "rx", "keys": [{"frame": 0, "value": 1}]}]})");
  const std::string twice = dir.write("twice.json", header + R"("fps": 30, "start": 0, "end": 10,
 "channels": [
  {"joint": "neck", "dof": "rx", "keys": [{"frame": 3, "value": 1},
    {"frame": 3, "value": 2}]}]})");
  const std::string tooFar = dir.write("toofar.json", header + R"("rig": "human", "fps": 30, "start": 0, "end": 10,
 "channels": [{"joint": "elbow_l", "dof": "angle", "keys": [{"frame": 2, "value": 170}, {"frame": 4, "value": -10}]}]})");
  const std::string unchecked = ", so joint and DOF names and key values are not checked (give --rig RIG)\n";

  const struct {
    const char* name;
    std::vector<std::string> args;
    int code;
    std::string out;
    std::string err;
  } rows[] = {
      {"good, --rig", {"validate", wave, "--rig", kHumanRig}, cli::kExitOk,
       summary + ", for rig \"human\" (" + kHumanRig + ")\n", ""},
      {"no rig named, no --rig: checked on its own", {"validate", noRig}, cli::kExitOk,
       "ok: animation of 2 curves (3 keys) on 2 joints, frames 0 to 10 at 30 fps; the animation names no rig" + unchecked, ""},
      {"no bundled rig, no --rig: checked on its own", {"validate", giraffe}, cli::kExitOk,
       "ok: animation of 1 curve (1 key) on 1 joint, frames -5 to 7.5 at 25 fps; no bundled rig \"giraffe\"" + unchecked, ""},
      {"two keys on one frame, no rig", {"validate", twice}, cli::kExitBadFile, "",
       twice + ":4:15: channels[0].keys[1].frame: keys[0] and keys[1] are both on frame 3\n"},
      {"joint the rig lacks, bundled rig", {"validate", tail}, cli::kExitBadFile, "",
       tail + ":4:13: channels[1].joint: unknown joint \"tail\"\n"},
      {"joint the rig lacks, --rig", {"validate", noRig, "--rig", kHumanRig}, cli::kExitBadFile, "",
       noRig + ":4:13: channels[1].joint: unknown joint \"tail\"\n"},
      {"keys past the limits warn, not clamped", {"validate", tooFar, "--rig", kHumanRig}, cli::kExitOk,
       "ok: animation of 1 curve (2 keys) on 1 joint, frames 0 to 10 at 30 fps, for rig \"human\" (" + kHumanRig + ")\n",
       "warning: " + tooFar + ": elbow_l.angle: the key on frame 2 is 170 deg, above the maximum 150 deg (animations are not clamped)\n"
       "warning: " + tooFar + ": elbow_l.angle: the key on frame 4 is -10 deg, below the minimum 0 deg (animations are not clamped)\n"},
      {"a rig where the animation goes", {"validate", kHumanRig, "--rig", kHumanRig}, cli::kExitBadFile, "",
       kHumanRig + ":2:13: format: expected \"posekit-anim\", found \"posekit-rig\"\n"},
      {"an animation where the rig goes", {"validate", wave, "--rig", wave}, cli::kExitBadFile, "",
       wave + ":2:13: format: expected \"posekit-rig\", found \"posekit-anim\"\n"},
      {"--rig without a value", {"validate", wave, "--rig"}, cli::kExitUsage, "",
       std::string("posekit validate: --rig needs a value\n") + kValidateUsage},
      {"--rig on a BVH file", {"validate", kData + "real/bvh/makehuman_walk1.bvh", "--rig", kHumanRig}, cli::kExitUsage, "",
       std::string("posekit validate: --rig applies to pose and animation files\n") + kValidateUsage},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const Run r = run(row.args);
    CHECK(r.code == row.code);
    CHECK(r.out == row.out);
    CHECK(r.err == row.err);
  }

  const Run bundled = run({"validate", wave});  // the rig the file names, from the bundled assets
  CHECK(bundled.code == cli::kExitOk);
  CHECK(bundled.err.empty());
  CHECK(bundled.out.starts_with(summary + ", for rig \"human\" ("));
  CHECK(bundled.out.ends_with("rigs/human.json)\n"));
}
