// posekit fk --explain: the chain it prints, read back as text (labels and numbers), multiplies to
// the world matrix plain `posekit fk` prints for the same joint and pose. The product is taken
// here, in double, from the printed numbers.
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

using nlohmann::json;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kWave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";

using Matrix = std::array<std::array<double, 4>, 4>;  // rows

Matrix parseMatrix(const std::string& text) {
  const json rows = json::parse(text);  // "[[a, b, c, d], ...]" is JSON
  REQUIRE(rows.size() == 4);
  Matrix m{};
  for (int r = 0; r < 4; ++r) {
    REQUIRE(rows[r].size() == 4);
    for (int c = 0; c < 4; ++c) m[r][c] = rows[r][c].get<double>();
  }
  return m;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Checks the explanation of `joint` against `posekit fk` with the same pose options.
void checkExplain(const std::string& joint, const std::vector<std::string>& poseArgs) {
  CAPTURE(joint);
  std::vector<std::string> fkArgs = {"fk", kHumanRig};
  fkArgs.insert(fkArgs.end(), poseArgs.begin(), poseArgs.end());
  const auto fk = test::runCli(fkArgs);
  REQUIRE(fk.code == 0);
  const json joints = json::parse(fk.out)["joints"];
  std::vector<std::string> path;  // the joint's ancestors, root first, from fk's parent fields
  json world;
  for (std::string name = joint; !name.empty();) {
    bool found = false;
    for (const json& j : joints) {
      if (j["name"] != name) continue;
      if (name == joint) world = j["world"];
      else path.insert(path.begin(), name);
      name = j["parent"].is_null() ? "" : j["parent"].get<std::string>();
      found = true;
      break;
    }
    REQUIRE(found);
  }

  std::vector<std::string> args = fkArgs;
  args.insert(args.end(), {"--explain", joint});
  const auto r = test::runCli(args);
  REQUIRE(r.code == 0);
  CHECK(r.err == "");
  const auto text = lines(r.out);
  REQUIRE(text.size() > 10);
  CHECK(text[0].rfind("joint " + joint + " (", 0) == 0);

  // "world = L(root) · ... · T0(joint) · factors", then one "  LABEL = [[...]]" line per factor.
  std::size_t at = 0;
  while (at < text.size() && text[at].rfind("world = ", 0) != 0) ++at;
  REQUIRE(at < text.size());
  std::vector<std::string> labels;
  const std::string product = text[at].substr(8);
  for (std::size_t start = 0;;) {
    const std::size_t dot = product.find(" \u00b7 ", start);
    labels.push_back(product.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + std::string(" \u00b7 ").size();
  }
  REQUIRE(labels.size() >= path.size() + 1);
  for (std::size_t k = 0; k < path.size(); ++k) CHECK(labels[k] == "L(" + path[k] + ")");
  CHECK(labels[path.size()] == "T0(" + joint + ")");

  Matrix chain{};
  for (int d = 0; d < 4; ++d) chain[d][d] = 1.0;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const std::string& line = text[at + 1 + k];
    const std::string prefix = "  " + labels[k] + " = ";
    REQUIRE_MESSAGE(line.rfind(prefix, 0) == 0, line);
    chain = multiply(chain, parseMatrix(line.substr(prefix.size())));
  }
  for (int row = 0; row < 4; ++row)
    for (int c = 0; c < 4; ++c) CHECK(chain[row][c] == doctest::Approx(world[row][c].get<double>()).epsilon(1e-5).scale(1.0));

  // The printed world matrix is fk's, number for number.
  bool sawWorld = false;
  for (std::size_t k = 0; k + 1 < text.size(); ++k) {
    if (text[k] != "world (FK)") continue;
    sawWorld = true;
    const Matrix printed = parseMatrix(text[k + 1]);
    for (int row = 0; row < 4; ++row)
      for (int c = 0; c < 4; ++c) CHECK(printed[row][c] == world[row][c].get<double>());
  }
  CHECK(sawWorld);
  CHECK(text.back().rfind("max |product - world (FK)| = ", 0) == 0);
}

}  // namespace

TEST_CASE("fk --explain: the printed chain multiplies to fk's world matrix") {
  const std::vector<std::string> posed = {"--set", "hips.tx=0.3", "--set", "hips.ry=40", "--set", "hips.rx=-15",
                                          "--set", "spine.rz=12", "--set", "chest.rx=20", "--set", "clavicle_l.rz=15",
                                          "--set", "upper_arm_l.rx=30", "--set", "upper_arm_l.ry=-50", "--set",
                                          "upper_arm_l.rz=60", "--set", "elbow_l.angle=80", "--set", "wrist_l.rz=-40",
                                          "--set", "thigh_r.rx=-70", "--set", "knee_r.angle=90"};
  for (const char* joint : {"hips", "chest", "elbow_l", "hand_tip_l", "knee_r", "toe_r", "jaw"}) checkExplain(joint, posed);
  for (const char* joint : {"wrist_l", "upper_arm_r"}) checkExplain(joint, {"--anim", kWave, "--frame", "18"});
  checkExplain("head_end", {});
}

TEST_CASE("fk --explain: a joint the rig lacks is an exact error") {
  const auto r = test::runCli({"fk", kHumanRig, "--explain", "elbw_l"});
  CHECK(r.code == 2);
  CHECK(r.out == "");
  CHECK(r.err ==
        "posekit fk: --explain elbw_l: unknown joint \"elbw_l\" in rig \"human\"\n"
        "usage: posekit fk RIG [--pose POSE | --anim ANIM (--frame N | --time SECONDS)] [--set JOINT.DOF=VALUE ...]\n"
        "                  [--explain JOINT]\n");
  const auto missing = test::runCli({"fk", kHumanRig, "--explain"});
  CHECK(missing.code == 2);
  CHECK(missing.err.rfind("posekit fk: --explain needs a value\n", 0) == 0);
}
