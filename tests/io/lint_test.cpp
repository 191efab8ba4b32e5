// io::lintPose on values in memory (the app's path): non-finite values are errors and take their
// defaults for the checks that need FK, so nothing else is reported on their account.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/lint.hpp"
#include "posekit/io/rig_json.hpp"

using namespace posekit;

namespace {

std::vector<std::string> lines(const std::vector<io::LintProblem>& problems) {
  std::vector<std::string> out;
  for (const io::LintProblem& p : problems) out.push_back(p.toString());
  return out;
}

}  // namespace

TEST_CASE("lint: a pose in memory with NaN and infinity") {
  auto rig = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json");
  REQUIRE(rig.ok());
  const Skeleton& skeleton = rig.value();
  Pose pose = defaultPose(skeleton);
  CHECK(io::lintPose(skeleton, pose).empty());
  pose.params[static_cast<std::size_t>(*skeleton.findParam(*skeleton.findJoint("elbow_l"), "angle"))] = std::nanf("");
  pose.params[static_cast<std::size_t>(*skeleton.findParam(*skeleton.findJoint("hips"), "ty"))] =
      -std::numeric_limits<float>::infinity();
  const auto problems = io::lintPose(skeleton, pose);
  CHECK(lines(problems) == std::vector<std::string>{"hips.ty: error: -inf is not a finite number",
                                                    "elbow_l.angle: error: nan is not a finite number"});
  CHECK(io::hasErrors(problems));
  CHECK(problems[1].joint == *skeleton.findJoint("elbow_l"));
  CHECK_FALSE(problems[1].frame.has_value());
  CHECK_THROWS_WITH(io::lintPose(skeleton, Pose{{1.0f}}), "lintPose: pose has 1 values, skeleton has 62 parameters");
}
