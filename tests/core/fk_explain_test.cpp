// The FK inspector's chain (core's explainFk and its text): for every joint of the human rig at
// random poses, the factors multiply to the FK world matrix, and each factor matches glm-built
// reference maths (tests/support/fixtures.hpp), not posekit's own joint motion.
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/fk/fk_explain.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

Skeleton humanRig() {
  auto loaded = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json");
  REQUIRE(loaded.ok());
  return std::move(loaded).value();
}

// A pose with every DOF uniform within its limits (+-pi or +-1 m where unlimited).
std::vector<float> randomParams(const Skeleton& skeleton, std::mt19937& random) {
  std::vector<float> params(static_cast<std::size_t>(skeleton.paramCount()));
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    const float lo = std::isfinite(limit.min) ? limit.min : -3.0f;
    const float hi = std::isfinite(limit.max) ? limit.max : 3.0f;
    params[static_cast<std::size_t>(p)] = std::uniform_real_distribution<float>(lo, hi)(random);
  }
  return params;
}

glm::mat4 referenceLocal(const JointDesc& joint, std::span<const float> params) {
  return test::referenceRest(joint.offset) *
         test::referenceMotion(joint.type, joint.axis, joint.order,
                               params.subspan(static_cast<std::size_t>(joint.firstParam),
                                              static_cast<std::size_t>(joint.paramCount())));
}

}  // namespace

TEST_CASE("fk explain: every joint's chain multiplies to the FK world matrix at random poses") {
  const Skeleton skeleton = humanRig();
  FkBuffers fk(skeleton);
  std::mt19937 random(12);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<float> params = randomParams(skeleton, random);
    computeForwardKinematics(skeleton, params, fk);
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      CAPTURE(trial);
      CAPTURE(skeleton.joint(j).name);
      const FkExplanation e = explainFk(skeleton, params, j);
      const glm::mat4& world = fk.world[static_cast<std::size_t>(j)];
      // The factors, multiplied here.
      glm::mat4 product(1.0f);
      for (const FkFactor& f : e.chain) product = product * f.matrix;
      CHECK(test::maxDifference(product, world) < 1e-5f);
      CHECK(test::maxDifference(e.chainProduct, world) < 1e-5f);
      CHECK(test::maxDifference(e.world, world) == 0.0f);
      CHECK(e.maxDifference == doctest::Approx(test::maxDifference(e.chainProduct, world)));
      CHECK(e.maxDifference < 1e-5f);
      // T0, M(q) and L against glm-built references.
      const JointDesc& desc = skeleton.joint(j);
      CHECK(test::maxDifference(e.restOffset, test::referenceRest(desc.offset)) < 1e-6f);
      CHECK(test::maxDifference(e.local, referenceLocal(desc, params)) < 1e-5f);
      // The path: one L per ancestor, root first, each the reference local matrix; then T0.
      std::vector<JointIndex> path;
      for (JointIndex a = desc.parent; a != kNoParent; a = skeleton.joint(a).parent) path.insert(path.begin(), a);
      REQUIRE(e.chain.size() >= path.size() + 1);
      for (std::size_t k = 0; k < path.size(); ++k) {
        const JointDesc& a = skeleton.joint(path[k]);
        CHECK(e.chain[k].label == "L(" + a.name + ")");
        CHECK(test::maxDifference(e.chain[k].matrix, referenceLocal(a, params)) < 1e-5f);
      }
      CHECK(e.chain[path.size()].label == "T0(" + desc.name + ")");
      // M's factors multiply to the reference M(q).
      glm::mat4 motion(1.0f);
      for (std::size_t k = path.size() + 1; k < e.chain.size(); ++k) motion = motion * e.chain[k].matrix;
      CHECK(test::maxDifference(motion, e.motion) < 1e-5f);
      CHECK(test::maxDifference(motion, test::referenceMotion(desc.type, desc.axis, desc.order,
                                                              std::span<const float>(params).subspan(
                                                                  static_cast<std::size_t>(desc.firstParam),
                                                                  static_cast<std::size_t>(desc.paramCount())))) < 1e-5f);
    }
  }
}

TEST_CASE("fk explain: an XYZ joint's motion is written Rz * Ry * Rx with its angles in degrees") {
  const Skeleton skeleton = humanRig();
  const JointIndex elbow = *skeleton.findJoint("elbow_l");
  const JointIndex arm = *skeleton.findJoint("upper_arm_l");
  REQUIRE((skeleton.joint(arm).type == JointType::Spherical));
  REQUIRE((skeleton.joint(arm).order == EulerOrder::XYZ));
  std::vector<float> params = defaultPose(skeleton).params;
  const int first = skeleton.joint(arm).firstParam;
  params[static_cast<std::size_t>(first)] = test::kPiF / 6.0f;       // 30 deg
  params[static_cast<std::size_t>(first + 1)] = -test::kPiF / 18.0f;  // -10 deg
  params[static_cast<std::size_t>(first + 2)] = test::kPiF / 4.0f;    // 45 deg
  const FkExplanation e = explainFk(skeleton, params, arm);
  REQUIRE(e.chain.size() >= 3);
  const auto n = e.chain.size();
  CHECK(e.chain[n - 3].label == "Rz(45 deg)");
  CHECK(e.chain[n - 2].label == "Ry(-10 deg)");
  CHECK(e.chain[n - 1].label == "Rx(30 deg)");
  CHECK(test::maxDifference(e.chain[n - 3].matrix, test::rotation(test::kPiF / 4.0f, {0, 0, 1})) < 1e-6f);

  // The text names the whole path and prints one matrix line per factor.
  const std::string text = formatFkExplanation(skeleton, params, explainFk(skeleton, params, elbow));
  CHECK(text.find("joint elbow_l (revolute, axis (0, -1, 0)), parent upper_arm_l\n") == 0);
  CHECK(text.find("world = L(hips) \u00b7 L(spine) \u00b7 L(chest) \u00b7 L(clavicle_l) \u00b7 L(upper_arm_l) \u00b7 "
                  "T0(elbow_l) \u00b7 Rot((0, -1, 0), 0 deg)\n") != std::string::npos);
  CHECK(text.find("  L(upper_arm_l) = [[") != std::string::npos);
  CHECK(text.find("max |product - world (FK)| = ") != std::string::npos);
}

TEST_CASE("fk explain: a wrong joint or parameter count is the caller's bug") {
  const Skeleton skeleton = humanRig();
  const std::vector<float> params = defaultPose(skeleton).params;
  CHECK_THROWS_WITH(explainFk(skeleton, params, skeleton.jointCount()),
                    "explainFk: joint 27 is out of range (skeleton has 27 joints)");
  CHECK_THROWS_WITH(explainFk(skeleton, std::vector<float>(3), 0), "explainFk: params has 3 entries, skeleton has 62 parameters");
}
