// `posekit ik`: targets from `posekit fk` of poses set by hand, checked again through `posekit fk`
// of the written pose; pins, orientation targets, exit codes 0 / 1 / 2 / 3.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using posekit::cli::kExitBadFile;
using posekit::cli::kExitOk;
using posekit::cli::kExitUsage;

namespace {

constexpr int kExitNotReached = 3;
const std::string kHuman = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "posekit_ik_cli_test";
  fs::create_directories(dir);
  fs::remove(dir / name);
  return (dir / name).string();
}

// `posekit fk` of the rig with `args` (--pose, --set), as JSON.
json fk(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"fk", kHuman};
  all.insert(all.end(), args.begin(), args.end());
  const auto run = test::runCli(all);
  REQUIRE(run.code == kExitOk);
  return json::parse(run.out);
}

const json& joint(const json& world, const std::string& name) {
  for (const json& j : world["joints"]) {
    if (j["name"] == name) return j;
  }
  FAIL("no joint " << name);
  return world;
}

double distance(const json& a, const json& b) {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) sum += std::pow(a["position"][k].get<double>() - b["position"][k].get<double>(), 2);
  return std::sqrt(sum);
}

std::string triple(const json& position) {
  return std::to_string(position[0].get<double>()) + "," + std::to_string(position[1].get<double>()) + "," +
         std::to_string(position[2].get<double>());
}

}  // namespace

TEST_CASE("cli ik: a hand target from a pose set by hand is reached, and the pose is written") {
  const json goal = fk({"--set", "upper_arm_l.rz=-40", "--set", "upper_arm_l.ry=-30", "--set", "elbow_l.angle=60"});
  const json& hand = joint(goal, "hand_tip_l");
  const std::string out = scratch("reach.json");
  const auto run = test::runCli({"ik", kHuman, "--target", "hand_tip_l=" + triple(hand["position"]), "--out", out});
  CHECK(run.code == kExitOk);
  CHECK(run.out.find("target hand_tip_l: distance 0.0000") == 0);
  CHECK(run.out.find(", reached\n") != std::string::npos);
  REQUIRE(fs::exists(out));
  const json solved = fk({"--pose", out});
  CHECK(distance(joint(solved, "hand_tip_l"), hand) < 1.5e-4);  // tolerance 1e-4, plus printed digits
  // Auto IK: the chain hangs from the chest, which keeps its place, as do the other arm and the legs.
  for (const char* still : {"chest", "hand_tip_r", "ankle_l"}) {
    CAPTURE(still);
    CHECK(distance(joint(solved, still), joint(goal, still)) < 1e-6);
  }
}

TEST_CASE("cli ik: --target-rotation reaches an orientation given as XYZ Euler degrees") {
  const json goal = fk({"--set", "upper_arm_l.rz=-30", "--set", "elbow_l.angle=45", "--set", "wrist_l.rz=20"});
  const json& hand = joint(goal, "hand_tip_l");
  // XYZ Euler angles of the goal's world rotation (R = Rz Ry Rx), decomposed here from fk's rows.
  const auto w = [&](int r, int c) { return hand["world"][r][c].get<double>(); };
  const double degrees = 180.0 / 3.14159265358979323846;
  const double ry = std::asin(-w(2, 0)), rx = std::atan2(w(2, 1), w(2, 2)), rz = std::atan2(w(1, 0), w(0, 0));
  const std::string rotation = std::to_string(rx * degrees) + "," + std::to_string(ry * degrees) + "," + std::to_string(rz * degrees);
  const std::string out = scratch("oriented.json");
  const auto run = test::runCli({"ik", kHuman, "--target", "hand_tip_l=" + triple(hand["position"]), "--target-rotation",
                                 "hand_tip_l=" + rotation, "--chain-root", "clavicle_l", "--out", out});
  CHECK(run.code == kExitOk);
  CHECK(run.out.find(" deg\n") != std::string::npos);
  const json solved = fk({"--pose", out});
  const json& reached = joint(solved, "hand_tip_l");
  CHECK(distance(reached, hand) < 1.5e-4);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) CHECK(reached["world"][r][c].get<double>() == doctest::Approx(w(r, c)).epsilon(1e-3).scale(1.0));
  }
  CHECK(distance(joint(solved, "upper_arm_l"), joint(goal, "upper_arm_l")) < 1e-6);  // the clavicle stayed
}

TEST_CASE("cli ik: pinned feet stay where they were while the hips move") {
  const json start = fk({"--set", "knee_l.angle=20", "--set", "knee_r.angle=20", "--set", "thigh_l.rx=-10", "--set", "thigh_r.rx=-10"});
  const json& hips = joint(start, "hips");
  const std::string target = std::to_string(hips["position"][0].get<double>() + 0.03) + "," +
                             std::to_string(hips["position"][1].get<double>() - 0.05) + "," +
                             std::to_string(hips["position"][2].get<double>());
  const std::string out = scratch("pinned.json");
  const auto run = test::runCli({"ik", kHuman, "--set", "knee_l.angle=20", "--set", "knee_r.angle=20", "--set", "thigh_l.rx=-10",
                                 "--set", "thigh_r.rx=-10", "--target", "hips=" + target, "--pin", "ankle_l", "--pin", "ankle_r",
                                 "--tolerance", "1e-5", "--out", out});
  CHECK(run.code == kExitOk);
  CHECK(run.out.find("pin ankle_l: distance") != std::string::npos);
  const json solved = fk({"--pose", out});
  CHECK(joint(solved, "hips")["position"][1].get<double>() == doctest::Approx(hips["position"][1].get<double>() - 0.05).epsilon(1e-4));
  CHECK(distance(joint(solved, "ankle_l"), joint(start, "ankle_l")) < 2e-5);
  CHECK(distance(joint(solved, "ankle_r"), joint(start, "ankle_r")) < 2e-5);
}

TEST_CASE("cli ik: an unreachable target exits 3 and still writes the closest pose") {
  const std::string out = scratch("unreachable.json");
  const auto run = test::runCli({"ik", kHuman, "--target", "hand_tip_l=1.2,2.4,0.8", "--out", out});
  CHECK(run.code == kExitNotReached);
  CHECK(run.out.find(", not reached\n") != std::string::npos);
  CHECK(run.err.find("not every target is within") != std::string::npos);
  REQUIRE(fs::exists(out));
  // The arm points at the target: shoulder, hand tip and target in a line (within 2 degrees).
  const json solved = fk({"--pose", out});
  const json& shoulder = joint(solved, "upper_arm_l")["position"];
  const json& hand = joint(solved, "hand_tip_l")["position"];
  const double target[3] = {1.2, 2.4, 0.8};
  double dot = 0.0, handLength = 0.0, targetLength = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double a = hand[k].get<double>() - shoulder[k].get<double>(), b = target[k] - shoulder[k].get<double>();
    dot += a * b;
    handLength += a * a;
    targetLength += b * b;
  }
  CHECK(std::acos(dot / std::sqrt(handLength * targetLength)) < 2.0 * 3.14159265358979323846 / 180.0);
}

TEST_CASE("cli ik: bad files and joint names exit 1, bad command lines exit 2") {
  const std::string out = scratch("bad.json");
  const struct { const char* name; std::vector<std::string> args; int code; const char* message; } kRows[] = {
      {"unknown target joint", {"ik", kHuman, "--target", "nope=0,1,0", "--out", out}, kExitBadFile, "no joint 'nope'"},
      {"unknown pin", {"ik", kHuman, "--target", "hand_tip_l=0,1,0", "--pin", "nope", "--out", out}, kExitBadFile, "no joint 'nope'"},
      {"unknown chain root", {"ik", kHuman, "--target", "hand_tip_l=0,1,0", "--chain-root", "nope", "--out", out}, kExitBadFile,
       "no joint 'nope'"},
      {"missing rig file", {"ik", "/nonexistent/rig.json", "--target", "hips=0,1,0", "--out", out}, kExitBadFile, "rig.json"},
      {"no target", {"ik", kHuman, "--out", out}, kExitUsage, "missing --target"},
      {"no --out", {"ik", kHuman, "--target", "hips=0,1,0"}, kExitUsage, "missing --out"},
      {"two numbers", {"ik", kHuman, "--target", "hips=0,1", "--out", out}, kExitUsage, "--target wants JOINT=X,Y,Z"},
      {"four numbers", {"ik", kHuman, "--target", "hips=0,1,2,3", "--out", out}, kExitUsage, "--target wants JOINT=X,Y,Z"},
      {"not a number", {"ik", kHuman, "--target", "hips=0,x,2", "--out", out}, kExitUsage, "--target wants JOINT=X,Y,Z"},
      {"rotation without target", {"ik", kHuman, "--target", "hips=0,1,0", "--target-rotation", "head=0,0,0", "--out", out},
       kExitUsage, "--target-rotation for 'head' without a --target"},
      {"chain root not above", {"ik", kHuman, "--target", "hand_tip_l=0,1,0", "--chain-root", "thigh_l", "--out", out}, kExitUsage,
       "--chain-root 'thigh_l' is not 'hand_tip_l' or one of its ancestors"},
      {"bad tolerance", {"ik", kHuman, "--target", "hips=0,1,0", "--tolerance", "-1", "--out", out}, kExitUsage,
       "--tolerance wants a positive number"},
      {"bad iterations", {"ik", kHuman, "--target", "hips=0,1,0", "--max-iterations", "2.5", "--out", out}, kExitUsage,
       "--max-iterations wants a whole number"},
      {"unknown option", {"ik", kHuman, "--target", "hips=0,1,0", "--frobnicate", "--out", out}, kExitUsage,
       "unknown option --frobnicate"},
  };
  for (const auto& row : kRows) {
    CAPTURE(row.name);
    const auto run = test::runCli(row.args);
    CHECK(run.code == row.code);
    CHECK(run.err.find(row.message) != std::string::npos);
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("cli ik: --help describes the command and the main help lists it") {
  const auto help = test::runCli({"ik", "--help"});
  CHECK(help.code == kExitOk);
  CHECK(help.out.find("usage: posekit ik RIG") == 0);
  CHECK(help.out.find("3 not reached") != std::string::npos);
  CHECK(test::runCli({"help"}).out.find("  ik RIG") != std::string::npos);
}
