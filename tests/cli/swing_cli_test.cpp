// The command line's --set on a swing-twist joint: clamped onto the cone as every other path
// (tests/app/swing_limit_paths_test.cpp), with a warning.
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/pose/pose.hpp"
#include "support/cli_run.hpp"

using namespace posekit;

TEST_CASE("swing cli: fk --set past thigh_l's cone lands where clampToLimits puts it, with a warning") {
  const std::string rigPath = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";
  const auto rig = io::loadRigFile(rigPath);
  REQUIRE(rig.ok());
  const Skeleton& skeleton = rig.value();
  const JointIndex thigh = *skeleton.findJoint("thigh_l");
  Pose expected = defaultPose(skeleton);
  expected.params[*skeleton.findParam(thigh, "rx")] = degreesToRadians(-150.0f);
  expected.params[*skeleton.findParam(thigh, "rz")] = degreesToRadians(20.0f);
  clampToLimits(skeleton, expected);
  FkBuffers fk(skeleton);
  const auto& world = fk.world;
  computeForwardKinematics(skeleton, expected, fk);

  const auto run = test::runCli({"fk", rigPath, "--set", "thigh_l.rx=-150", "--set", "thigh_l.rz=20"});
  REQUIRE(run.code == 0);
  CHECK(run.err.find("warning: --set thigh_l: outside the swing cone or twist range, clamped to rx=") == 0);
  const auto json = nlohmann::json::parse(run.out);
  const JointIndex knee = *skeleton.findJoint("knee_l");
  const auto& position = json["joints"][static_cast<std::size_t>(knee)]["position"];
  for (int k = 0; k < 3; ++k) CHECK(position[k].get<double>() == doctest::Approx(world[knee][3][k]).epsilon(1e-5).scale(1.0));
  // Inside the cone: no warning, values as given.
  const auto inside = test::runCli({"fk", rigPath, "--set", "thigh_l.rx=-90", "--set", "thigh_l.rz=20"});
  CHECK(inside.code == 0);
  CHECK(inside.err.empty());
}
