// The animation options of the command line: fk --anim at a frame or a time, sample, and their
// usage errors. assets/anims/wave.json is read in the test to know what the curves hold.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/fk_output.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using posekit::cli::kExitBadFile;
using posekit::cli::kExitOk;
using posekit::cli::kExitUsage;

namespace {

const std::string kHuman = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kWave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "posekit_anim_cli_test";
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("cli anim: fk at a key frame equals fk of the keyed values set by hand") {
  // wave.json at frame 12: upper_arm_l.rz and elbow_l.angle sit on keys (75, 40), upper_arm_r.rz
  // holds its only key (70), and spine.rz is halfway between two flat-tangent cubic keys 0 and -4,
  // where a Hermite segment with zero slopes is exactly at the midpoint, -2.
  const auto animated = test::runCli({"fk", kHuman, "--anim", kWave, "--frame", "12"});
  REQUIRE(animated.code == kExitOk);
  const auto byHand = test::runCli({"fk", kHuman, "--set", "upper_arm_l.rz=75", "--set", "elbow_l.angle=40",
                                     "--set", "upper_arm_r.rz=70", "--set", "spine.rz=-2"});
  REQUIRE(byHand.code == kExitOk);
  CHECK(test::worstWorldDifference(animated.out, byHand.out) < 1e-6);
}

TEST_CASE("cli anim: --time is seconds times the animation's fps") {
  const auto byFrame = test::runCli({"fk", kHuman, "--anim", kWave, "--frame", "18"});
  const auto byTime = test::runCli({"fk", kHuman, "--anim", kWave, "--time", "0.75"});  // 0.75 s x 24 fps
  REQUIRE(byFrame.code == kExitOk);
  REQUIRE(byTime.code == kExitOk);
  CHECK(byFrame.out == byTime.out);
  const auto other = test::runCli({"fk", kHuman, "--anim", kWave, "--frame", "6"});
  CHECK(test::worstWorldDifference(byFrame.out, other.out) > 0.05);  // the arm really moves between them
}

TEST_CASE("cli anim: sample writes the pose that fk --pose turns into the same transforms") {
  const fs::path pose = scratch("wave-15.json");
  fs::remove(pose);
  const auto sampled = test::runCli({"sample", kHuman, "--anim", kWave, "--frame", "15.5", "--out", pose.string()});
  REQUIRE(sampled.code == kExitOk);
  std::ifstream in(pose);
  const json written = json::parse(in);
  CHECK(written["format"] == "posekit-pose");
  CHECK(written["values"]["upper_arm_r"]["rz"] == 70);
  const auto viaPose = test::runCli({"fk", kHuman, "--pose", pose.string()});
  const auto direct = test::runCli({"fk", kHuman, "--anim", kWave, "--frame", "15.5"});
  REQUIRE(viaPose.code == kExitOk);
  CHECK(viaPose.out == direct.out);  // pose files are lossless, so the text is identical
}

TEST_CASE("cli anim: --set overrides the sampled value") {
  const auto r = test::runCli({"fk", kHuman, "--anim", kWave, "--frame", "12", "--set", "elbow_l.angle=0"});
  const auto byHand = test::runCli({"fk", kHuman, "--set", "upper_arm_l.rz=75", "--set", "elbow_l.angle=0",
                                     "--set", "upper_arm_r.rz=70", "--set", "spine.rz=-2"});
  REQUIRE(r.code == kExitOk);
  CHECK(test::worstWorldDifference(r.out, byHand.out) < 1e-6);
}

TEST_CASE("cli anim: wrong combinations exit 2 with the message") {
  const struct { const char* name; std::vector<std::string> args; const char* message; } rows[] = {
      {"anim without a frame", {"fk", kHuman, "--anim", kWave}, "posekit fk: --anim needs --frame N or --time SECONDS\n"},
      {"pose and anim", {"fk", kHuman, "--anim", kWave, "--pose", "p.json", "--frame", "1"},
       "posekit fk: --pose and --anim cannot be combined\n"},
      {"frame and time", {"fk", kHuman, "--anim", kWave, "--frame", "1", "--time", "1"},
       "posekit fk: --frame and --time cannot be combined\n"},
      {"frame without anim", {"fk", kHuman, "--frame", "3"}, "posekit fk: --frame and --time need --anim\n"},
      {"frame not a number", {"fk", kHuman, "--anim", kWave, "--frame", "ten"}, "posekit fk: --frame ten: expected a number\n"},
      {"sample without out", {"sample", kHuman, "--anim", kWave, "--frame", "1"}, "posekit sample: missing --out POSE.json\n"},
      {"sample without anim", {"sample", kHuman, "--out", "x.json"}, "posekit sample: missing --anim ANIM\n"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const auto r = test::runCli(row.args);
    CHECK(r.code == kExitUsage);
    CHECK(r.err.starts_with(row.message));
  }
}

TEST_CASE("cli anim: a malformed animation file exits 1 naming the file, line and field") {
  const fs::path bad = scratch("bad.json");
  std::ofstream(bad) << "{\"format\": \"posekit-anim\", \"version\": 1, \"fps\": 0, \"start\": 0, \"end\": 10, \"channels\": []}\n";
  const auto r = test::runCli({"fk", kHuman, "--anim", bad.string(), "--frame", "1"});
  CHECK(r.code == kExitBadFile);
  CHECK(r.err.starts_with(bad.string() + ":1:"));
  CHECK(r.err.find("fps") != std::string::npos);
}
