// `posekit export` and `posekit import` as a user runs them: the JSON and CSV world exports agree
// with `posekit fk` frame by frame, BVH goes out and back in, and bad input gives exit 1 or 2.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

using json = nlohmann::json;
using posekit::cli::kExitBadFile;
using posekit::cli::kExitOk;
using posekit::cli::kExitUsage;

namespace {

const std::string kHuman = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kArm = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/robot_arm.json";
const std::string kWave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";
const std::string kWalk = std::string(POSEKIT_SOURCE_DIR) + "/assets/poses/walk-contact.json";

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

test::CliRun requireRun(const std::vector<std::string>& args) {
  const test::CliRun run = test::runCli(args);
  INFO(run.err);
  REQUIRE(run.code == kExitOk);
  return run;
}

}  // namespace

TEST_CASE("cli export: JSON has every frame from start to end, each exactly as posekit fk prints it") {
  test::TempDir dir;
  const std::string out = (dir / "wave.json").string();
  requireRun({"export", kHuman, "--anim", kWave, "--out", out});
  const json frames = json::parse(slurp(out))["frames"];
  const json animation = json::parse(slurp(kWave));
  const double start = animation["start"].get<double>(), end = animation["end"].get<double>(), fps = animation["fps"].get<double>();
  REQUIRE(frames.size() == static_cast<std::size_t>(end - start) + 1);
  for (std::size_t i : {std::size_t{0}, frames.size() / 3, frames.size() - 1}) {
    const double frame = start + static_cast<double>(i);
    CHECK(frames[i]["frame"].get<double>() == frame);
    CHECK(frames[i]["time"].get<double>() == doctest::Approx(frame / fps));
    std::ostringstream f;
    f << frame;
    const test::CliRun fk = requireRun({"fk", kHuman, "--anim", kWave, "--frame", f.str()});
    CHECK(frames[i]["joints"] == json::parse(fk.out)["joints"]);
  }
}

TEST_CASE("cli export: a pose is one frame 0; CSV rows carry position and a unit quaternion") {
  test::TempDir dir;
  const std::string jsonOut = (dir / "walk.json").string(), csvOut = (dir / "walk.csv").string();
  requireRun({"export", kHuman, "--pose", kWalk, "--out", jsonOut});
  requireRun({"export", kHuman, "--pose", kWalk, "--out", csvOut});
  const json frames = json::parse(slurp(jsonOut))["frames"];
  REQUIRE(frames.size() == 1);
  CHECK(frames[0]["frame"] == 0);
  const json joints = json::parse(requireRun({"fk", kHuman, "--pose", kWalk}).out)["joints"];
  CHECK(frames[0]["joints"] == joints);

  std::istringstream csv(slurp(csvOut));
  std::string line;
  std::getline(csv, line);
  CHECK(line == "frame,time,joint,x,y,z,qw,qx,qy,qz");
  std::size_t row = 0;
  while (std::getline(csv, line)) {
    REQUIRE(row < joints.size());
    std::vector<std::string> cells;
    std::stringstream cellStream(line);
    for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() == 10);
    CHECK(cells[0] == "0");
    CHECK(cells[2] == joints[row]["name"].get<std::string>());
    for (int k = 0; k < 3; ++k) CHECK(std::stod(cells[3 + k]) == doctest::Approx(joints[row]["position"][k].get<double>()));
    // The quaternion turned back into a matrix gives fk's rotation rows.
    const glm::quat q(std::stof(cells[6]), std::stof(cells[7]), std::stof(cells[8]), std::stof(cells[9]));
    CHECK(q.w >= 0.0f);
    CHECK(glm::length(q) == doctest::Approx(1.0).epsilon(1e-6));
    const glm::mat3 r = glm::mat3_cast(q);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) CHECK(r[j][i] == doctest::Approx(joints[row]["world"][i][j].get<double>()).epsilon(1e-5).scale(1.0));
    ++row;
  }
  CHECK(row == joints.size());
}

TEST_CASE("cli export then import: BVH of the robot arm comes back with the same world positions") {
  test::TempDir dir;
  const std::string bvh = (dir / "arm.bvh").string();
  const std::string rigOut = (dir / "arm.rig.json").string(), animationOut = (dir / "arm.anim.json").string();
  requireRun({"export", kArm, "--out", bvh});
  const test::CliRun imported = requireRun({"import", bvh, "--rig-out", rigOut, "--anim-out", animationOut});
  CHECK(imported.out.find("1 frames") != std::string::npos);
  const json before = json::parse(requireRun({"fk", kArm}).out)["joints"];
  const json after = json::parse(requireRun({"fk", rigOut, "--anim", animationOut, "--frame", "0"}).out)["joints"];
  for (const json& joint : before) {
    const json* match = nullptr;
    for (const json& other : after) {
      if (other["name"] == joint["name"]) match = &other;
    }
    REQUIRE_MESSAGE(match, joint["name"]);
    for (int k = 0; k < 3; ++k) CHECK((*match)["position"][k].get<double>() == doctest::Approx(joint["position"][k].get<double>()).epsilon(1e-5).scale(1.0));
  }
}

TEST_CASE("cli import: --scale multiplies lengths; a broken file is exit 1 naming its line; bad arguments exit 2") {
  test::TempDir dir;
  const std::string good = dir.write("two.bvh",
      "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
      " End Site\n {\n  OFFSET 0 100 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n");
  const std::string rigOut = (dir / "two.rig.json").string();
  requireRun({"import", good, "--rig-out", rigOut, "--scale", "0.01"});
  const json joints = json::parse(requireRun({"fk", rigOut}).out)["joints"];
  CHECK(joints[1]["position"][1].get<double>() == doctest::Approx(1.0));

  const std::string broken = dir.write("broken.bvh", "HIERARCHY\nROOT a\n{\n CHANNELS 0\n}\n");
  const test::CliRun bad = test::runCli({"import", broken, "--rig-out", (dir / "x.json").string()});
  CHECK(bad.code == kExitBadFile);
  CHECK(bad.err.find("broken.bvh:4:2: expected \"OFFSET\", found \"CHANNELS\"") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "x.json"));  // nothing written

  CHECK(test::runCli({"import", good}).code == kExitUsage);                                  // no --rig-out
  CHECK(test::runCli({"import", good, "--rig-out", rigOut, "--scale", "-1"}).code == kExitUsage);
  CHECK(test::runCli({"import", (dir / "a.obj").string(), "--rig-out", rigOut}).code == kExitUsage);
  CHECK(test::runCli({"export", kHuman, "--out", (dir / "a.obj").string()}).code == kExitUsage);
  CHECK(test::runCli({"export", kHuman, "--anim", kWave, "--set", "elbow_l.angle=10", "--out", (dir / "a.bvh").string()}).code == kExitUsage);
  CHECK(test::runCli({"export", kHuman}).code == kExitUsage);  // no --out
}

TEST_CASE("cli validate: BVH and URDF files are checked as import reads them") {
  const std::string data = POSEKIT_TEST_DATA_DIR;
  const test::CliRun animation = requireRun({"validate", data + "/real/bvh/makehuman_walk1.bvh"});
  // 75 joints and 16 End Sites; 75 x 3 rotation channels and the root's 3 positions.
  CHECK(animation.out == "ok: 91 joints, 228 DOFs, 14 frames\n");
  const test::CliRun robot = requireRun({"validate", data + "/real/urdf/panda.urdf"});
  CHECK(robot.out == "ok: 12 joints, 9 DOFs\n");
  CHECK(robot.err.find("is not loaded") != std::string::npos);  // its mesh visuals

  const test::CliRun bad = test::runCli({"validate", data + "/bvh/nan.bvh"});
  CHECK(bad.code == kExitBadFile);
  CHECK(bad.err.find("nan.bvh:20:7: ") != std::string::npos);
  CHECK(test::runCli({"validate", data + "/urdf/planar.urdf"}).code == kExitBadFile);
  CHECK(test::runCli({"validate", data + "/bvh/nan.bvh", "--rig", kHuman}).code == kExitUsage);
}

TEST_CASE("cli import: --scale auto picks centimetres for the DAZ clip, and reads it as --scale 0.01 does") {
  // The clip stands 152.686 units tall at rest (its OFFSETs summed by hand down the hierarchy).
  const std::string clip = std::string(POSEKIT_TEST_DATA_DIR) + "/real/bvh/cmu_02_02_dazfriendly.bvh";
  test::TempDir dir;
  const std::string autoRig = (dir / "auto.json").string(), cmRig = (dir / "cm.json").string();
  const test::CliRun automatic = requireRun({"import", clip, "--scale", "auto", "--rig-out", autoRig});
  CHECK(automatic.out == "scale 0.01: rest height 152.686 in the file, 1.52686 m imported\n"
                         "imported " + clip + ": 57 joints, 132 DOFs, 299 frames at 120 fps\n");
  requireRun({"import", clip, "--scale", "0.01", "--rig-out", cmRig});
  std::ifstream a(autoRig), b(cmRig);
  std::stringstream ta, tb;
  ta << a.rdbuf();
  tb << b.rdbuf();
  CHECK(ta.str() == tb.str());

  const test::CliRun bad = test::runCli({"import", clip, "--scale", "big", "--rig-out", autoRig});
  CHECK(bad.code == kExitUsage);
  CHECK(bad.err.starts_with("posekit import: --scale needs a number above 0 or auto, got big\n"));
}
