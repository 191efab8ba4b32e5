// posekit reorder and posekit filter-euler: the figure does not move, and bad command lines get
// exact messages.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/fk_output.hpp"
#include "support/spinning_bvh.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using posekit::cli::kExitOk;
using posekit::cli::kExitUsage;

namespace {

const std::string kAssets = std::string(POSEKIT_SOURCE_DIR) + "/assets";
const std::string kHuman = kAssets + "/rigs/human.json";
const std::string kReaching = kAssets + "/poses/reaching.json";
const std::string kWave = kAssets + "/anims/wave.json";

std::string fk(const std::vector<std::string>& args) {
  std::vector<std::string> all{"fk"};
  all.insert(all.end(), args.begin(), args.end());
  const auto run = test::runCli(all);
  REQUIRE_MESSAGE(run.code == kExitOk, run.err);
  return run.out;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("cli reorder: every joint of the human to ZXY keeps the reaching pose and the rig's defaults") {
  test::TempDir dir;
  const std::string rig = (dir.path() / "rig.json").string(), pose = (dir.path() / "pose.json").string();
  const auto run = test::runCli({"reorder", kHuman, "--joint", "all", "--order", "ZXY", "--pose", kReaching,
                                 "--pose-out", pose, "--rig-out", rig});
  REQUIRE_MESSAGE(run.code == kExitOk, run.err);
  CHECK(run.out.starts_with("reordered 16 joints to ZXY: hips, spine, chest,"));
  const json written = json::parse(readFile(rig));  // a named document: the loop reads into it
  for (const auto& joint : written["joints"]) {
    if (joint.contains("order")) CHECK(joint["order"] == "ZXY");
  }
  CHECK(test::worstWorldDifference(fk({kHuman, "--pose", kReaching}), fk({rig, "--pose", pose})) < 1e-4);
  CHECK(test::worstWorldDifference(fk({kHuman}), fk({rig})) < 1e-4);
}

TEST_CASE("cli reorder: one joint with an animation keeps the figure at the joint's keys") {
  test::TempDir dir;
  const std::string rig = (dir.path() / "rig.json").string(), anim = (dir.path() / "anim.json").string();
  const auto run = test::runCli({"reorder", kHuman, "--joint", "upper_arm_l", "--order", "YZX", "--anim", kWave,
                                 "--anim-out", anim, "--rig-out", rig});
  REQUIRE_MESSAGE(run.code == kExitOk, run.err);
  CHECK(run.out == "reordered 1 joint to YZX: upper_arm_l\n");
  // upper_arm_l.rz is keyed on frames 0, 12, 36 and 48 (wave.json); the arm now has all three angles keyed there.
  int curves = 0;
  const json written = json::parse(readFile(anim));
  for (const auto& channel : written["channels"]) {
    if (channel["joint"] != "upper_arm_l") continue;
    ++curves;
    CHECK(channel["keys"].size() == 4);
  }
  CHECK(curves == 3);
  for (const char* frame : {"0", "12", "36", "48"}) {
    CAPTURE(frame);
    CHECK(test::worstWorldDifference(fk({kHuman, "--anim", kWave, "--frame", frame}), fk({rig, "--anim", anim, "--frame", frame})) < 1e-4);
  }
}

TEST_CASE("cli reorder and filter-euler: bad command lines") {
  test::TempDir dir;
  const std::string out = (dir.path() / "out.json").string();
  const struct {
    const char* name;
    std::vector<std::string> args;
    std::string message;
  } kBad[] = {
      {"no joint", {"reorder", kHuman, "--order", "ZXY", "--rig-out", out}, "posekit reorder: missing --joint JOINT|all"},
      {"unknown joint", {"reorder", kHuman, "--joint", "tail", "--order", "ZXY", "--rig-out", out},
       "posekit reorder: --joint tail: unknown joint \"tail\""},
      {"revolute joint", {"reorder", kHuman, "--joint", "elbow_l", "--order", "ZXY", "--rig-out", out},
       "posekit reorder: --joint elbow_l: a revolute joint; expected one of the spherical or free joints (they have an Euler order)"},
      {"bad order", {"reorder", kHuman, "--joint", "spine", "--order", "xyz", "--rig-out", out},
       "posekit reorder: --order xyz: expected XYZ, XZY, YXZ, YZX, ZXY or ZYX"},
      {"no order", {"reorder", kHuman, "--joint", "spine", "--rig-out", out}, "posekit reorder: missing --order ORDER"},
      {"no rig out", {"reorder", kHuman, "--joint", "spine", "--order", "ZXY"}, "posekit reorder: missing --rig-out RIG2.json"},
      {"pose without out", {"reorder", kHuman, "--joint", "spine", "--order", "ZXY", "--pose", kReaching, "--rig-out", out},
       "posekit reorder: --pose needs --pose-out POSE2.json"},
      {"anim out without anim", {"reorder", kHuman, "--joint", "spine", "--order", "ZXY", "--anim-out", out, "--rig-out", out},
       "posekit reorder: --anim-out needs --anim ANIM"},
      {"rig out is the rig", {"reorder", kHuman, "--joint", "spine", "--order", "ZXY", "--rig-out", kHuman},
       "posekit reorder: --rig-out " + kHuman + " is the input RIG; write to another file"},
      {"two outputs in one file",
       {"reorder", kHuman, "--joint", "spine", "--order", "ZXY", "--pose", kReaching, "--pose-out", out, "--rig-out", out},
       "posekit reorder: --rig-out and --pose-out name the same file " + out},
      {"filter without anim", {"filter-euler", kHuman, "--anim-out", out}, "posekit filter-euler: missing --anim ANIM"},
      {"filter without out", {"filter-euler", kHuman, "--anim", kWave}, "posekit filter-euler: missing --anim-out ANIM2.json"},
      {"filter in place", {"filter-euler", kHuman, "--anim", kWave, "--anim-out", kWave},
       "posekit filter-euler: --anim-out " + kWave + " is the input --anim; write to another file"},
      {"filter a fixed joint", {"filter-euler", kHuman, "--anim", kWave, "--anim-out", out, "--joint", "head_end"},
       "posekit filter-euler: --joint head_end: a fixed joint; expected one of the spherical, free or revolute joints (they "
       "have rotation curves)"},
  };
  const std::string waveBefore = readFile(kWave);
  for (const auto& row : kBad) {
    CAPTURE(row.name);
    const auto run = test::runCli(row.args);
    CHECK(run.code == kExitUsage);
    CHECK(run.err.substr(0, run.err.find('\n')) == row.message);
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(readFile(kWave) == waveBefore);
}

TEST_CASE("cli filter-euler: a raw BVH import gets continuous curves and the same figure at every frame") {
  test::TempDir dir;
  const std::string clip = (dir.path() / "spin.bvh").string();
  std::ofstream(clip) << test::spinningBvh();
  const std::string rig = (dir.path() / "rig.json").string(), raw = (dir.path() / "raw.json").string(),
                    filtered = (dir.path() / "filtered.json").string();
  const auto imported = test::runCli({"import", clip, "--rig-out", rig, "--anim-out", raw, "--no-euler-filter"});
  REQUIRE_MESSAGE(imported.code == kExitOk, imported.err);
  const auto run = test::runCli({"filter-euler", rig, "--anim", raw, "--anim-out", filtered});
  REQUIRE_MESSAGE(run.code == kExitOk, run.err);
  CHECK(run.out.starts_with("filtered " + raw + ": "));
  CHECK(run.out.find(": 0 keys") == std::string::npos);  // the raw clip has jumps to take out
  // Largest step between neighbouring keys of any rotation curve, in degrees.
  const auto largestStep = [](const std::string& path) {
    double worst = 0.0;
    const json document = json::parse(readFile(path));
    for (const auto& channel : document["channels"]) {
      const std::string dof = channel["dof"];
      if (dof != "rx" && dof != "ry" && dof != "rz" && dof != "angle") continue;
      std::vector<double> values;  // a BVH import's curves are sampled: "samples", no "keys"
      if (channel.contains("samples")) {
        for (const auto& v : channel["samples"]) values.push_back(v.get<double>());
      } else {
        for (const auto& key : channel["keys"]) values.push_back(key["value"].get<double>());
      }
      for (std::size_t k = 1; k < values.size(); ++k) worst = std::max(worst, std::abs(values[k] - values[k - 1]));
    }
    return worst;
  };
  CHECK(largestStep(raw) > 180.0);
  CHECK(largestStep(filtered) < 180.0);
  for (const char* frame : {"0", "3", "60", "101", "199"}) {
    CAPTURE(frame);
    CHECK(test::worstWorldDifference(fk({rig, "--anim", raw, "--frame", frame}), fk({rig, "--anim", filtered, "--frame", frame})) < 1e-3);
  }
}
