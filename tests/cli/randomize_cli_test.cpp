// posekit randomize, run in-process. The rig is tests/core/randomize_test.cpp's without the mimic
// and the unlimited slide, written as a file, so the expected values are the same ones
// tests/tools/randomize_reference.py computes independently (seed 42, in parameter order).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/pose/pose.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

namespace {

const char* kRig = R"({"format": "posekit-rig", "version": 1, "name": "dice", "units": {"length": "m", "angle": "deg"}, "up": "y",
  "joints": [
    {"name": "hips", "parent": null, "type": "free"},
    {"name": "knee", "parent": "hips", "type": "revolute", "axis": [1, 0, 0], "dofs": [{"name": "angle", "min": -10, "max": 140, "default": 0}]},
    {"name": "slide", "parent": "knee", "type": "prismatic", "axis": [0, 1, 0], "dofs": [{"name": "distance", "min": 0, "max": 0.25, "default": 0}]},
    {"name": "shoulder", "parent": "hips", "type": "spherical", "order": "XYZ",
     "dofs": [{"name": "rx", "min": -90, "max": 90}, {"name": "ry", "min": -45, "max": 30}, {"name": "rz", "max": 60}]}
  ]})";

const char* kUsage = "usage: posekit randomize RIG --seed N [--joint JOINT [--subtree]] [--pose POSE] --pose-out POSE.json\n";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int param(const Skeleton& skeleton, const char* joint, int dof = 0) { return skeleton.joint(*skeleton.findJoint(joint)).firstParam + dof; }

}  // namespace

TEST_CASE("cli randomize: a seed writes the reference pose, and the same file twice") {
  test::TempDir dir;
  const std::string rigPath = dir.write("dice.json", kRig);
  const std::string out = (dir / "a.json").string(), again = (dir / "b.json").string();
  const auto r = test::runCli({"randomize", rigPath, "--seed", "42", "--pose-out", out});
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK(test::runCli({"randomize", rigPath, "--pose-out", again, "--seed", "42"}).code == 0);
  CHECK(readFile(out) == readFile(again));

  const auto rig = io::loadRigFile(rigPath);
  REQUIRE(rig.ok());
  const Skeleton& skeleton = rig.value();
  const auto pose = io::loadPoseFile(out, skeleton);
  REQUIRE(pose.ok());
  CHECK(pose.warnings().empty());
  const float expected[] = {-0.788287878f, 1.86323428f, 2.83192158f, 0.305698216f, 0.182998478f,
                            0.878675163f, -0.00175609475f, -0.641512573f};
  const int params[] = {param(skeleton, "hips", 3), param(skeleton, "hips", 4), param(skeleton, "hips", 5), param(skeleton, "knee"),
                        param(skeleton, "slide"),   param(skeleton, "shoulder", 0), param(skeleton, "shoulder", 1),
                        param(skeleton, "shoulder", 2)};
  for (int i = 0; i < 8; ++i) {
    CAPTURE(i);
    CHECK(pose.value().params[params[i]] == doctest::Approx(expected[i]).epsilon(1e-5));
  }
  for (int t = 0; t < 3; ++t) CHECK(pose.value().params[param(skeleton, "hips", t)] == 0.0f);  // unlimited: kept
}

TEST_CASE("cli randomize: --joint and --subtree change only their scope, over --pose") {
  test::TempDir dir;
  const std::string rigPath = dir.write("dice.json", kRig);
  const std::string start = dir.write("start.json", R"({"format": "posekit-pose", "version": 1, "rig": "dice", "values": {
    "hips": {"tx": 0.5, "rx": 10}, "knee": {"angle": 20}, "slide": {"distance": 0.1}, "shoulder": {"rx": 5, "ry": 6, "rz": 7}}})");
  const auto rig = io::loadRigFile(rigPath);
  REQUIRE(rig.ok());
  const Skeleton& skeleton = rig.value();
  const Pose before = io::loadPoseFile(start, skeleton).value();

  const std::string out = (dir / "knee.json").string();
  REQUIRE(test::runCli({"randomize", rigPath, "--seed", "42", "--joint", "knee", "--subtree", "--pose", start, "--pose-out", out}).code == 0);
  const Pose subtree = io::loadPoseFile(out, skeleton).value();
  // The first two draws of seed 42 (randomize_reference.py, "knee subtree").
  CHECK(subtree.params[param(skeleton, "knee")] == doctest::Approx(0.806010723f).epsilon(1e-5));
  CHECK(subtree.params[param(skeleton, "slide")] == doctest::Approx(0.199135736f).epsilon(1e-5));
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    if (p == param(skeleton, "knee") || p == param(skeleton, "slide")) continue;
    CAPTURE(p);
    CHECK(subtree.params[p] == doctest::Approx(before.params[p]).epsilon(1e-6));
  }

  REQUIRE(test::runCli({"randomize", rigPath, "--seed", "42", "--joint", "knee", "--pose", start, "--pose-out", out}).code == 0);
  const Pose one = io::loadPoseFile(out, skeleton).value();
  CHECK(one.params[param(skeleton, "knee")] == doctest::Approx(0.806010723f).epsilon(1e-5));
  CHECK(one.params[param(skeleton, "slide")] == doctest::Approx(0.1f));
}

TEST_CASE("cli randomize: bad command lines exit 2 with the usage, bad files exit 1") {
  test::TempDir dir;
  const std::string rigPath = dir.write("dice.json", kRig);
  const std::string out = (dir / "out.json").string();
  const struct {
    const char* name;
    std::vector<std::string> args;
    std::string message;
  } rows[] = {
      {"no seed", {"randomize", rigPath, "--pose-out", out}, "missing --seed N"},
      {"no output", {"randomize", rigPath, "--seed", "1"}, "missing --pose-out POSE.json"},
      {"no rig", {"randomize", "--seed", "1", "--pose-out", out}, "missing RIG"},
      {"negative seed", {"randomize", rigPath, "--seed", "-1", "--pose-out", out}, "--seed -1: expected a whole number from 0 to 4294967295"},
      {"seed too large", {"randomize", rigPath, "--seed", "4294967296", "--pose-out", out},
       "--seed 4294967296: expected a whole number from 0 to 4294967295"},
      {"seed with text", {"randomize", rigPath, "--seed", "12ab", "--pose-out", out}, "--seed 12ab: expected a whole number from 0 to 4294967295"},
      {"seed without value", {"randomize", rigPath, "--seed"}, "--seed needs a value"},
      {"subtree without joint", {"randomize", rigPath, "--seed", "1", "--subtree", "--pose-out", out}, "--subtree needs --joint JOINT"},
      {"unknown joint", {"randomize", rigPath, "--seed", "1", "--joint", "elbow", "--pose-out", out},
       "--joint elbow: unknown joint \"elbow\" in rig \"dice\""},
      {"unknown option", {"randomize", rigPath, "--seed", "1", "--frob", "--pose-out", out}, "unknown option --frob"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const auto r = test::runCli(row.args);
    CHECK(r.code == 2);
    CHECK(r.err == "posekit randomize: " + row.message + "\n" + kUsage);
  }
  const auto help = test::runCli({"randomize", "--help"});
  CHECK(help.code == 0);
  CHECK(help.out.starts_with(kUsage));
  CHECK(test::runCli({"--help"}).out.find("randomize RIG --seed N") != std::string::npos);

  const auto missing = test::runCli({"randomize", (dir / "none.json").string(), "--seed", "1", "--pose-out", out});
  CHECK(missing.code == 1);
  CHECK(missing.err.find("none.json") != std::string::npos);
}
