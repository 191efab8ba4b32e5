// BVH import runs the Euler continuity filter by default: a clip whose angles jump and flip gets
// continuous curves, every joint keeping its orientation at every frame, and the real clips
// (continuous already) come through unchanged.

#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "posekit/animation/euler_tools.hpp"
#include "posekit/io/bvh.hpp"
#include "support/fixtures.hpp"
#include "support/spinning_bvh.hpp"

using namespace posekit;

namespace {

float largestRotationStep(const Skeleton& skeleton, const Animation& animation) {
  float worst = 0.0f;
  for (const Channel& channel : animation.channels()) {
    const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(channel.param));
    if (joint.paramKind(channel.param - joint.firstParam) != ParamKind::Angle) continue;
    const Curve& c = channel.curve;
    for (std::size_t k = 1; k < c.keyCount(); ++k) worst = std::max(worst, std::abs(c.keyValue(k) - c.keyValue(k - 1)));
  }
  return worst;
}

}  // namespace

TEST_CASE("bvh import: the Euler filter leaves the real clips as they are (they have no jumps)") {
  const std::string dir = std::string(POSEKIT_TEST_DATA_DIR) + "/real/bvh/";
  for (const char* clip : {"cmu_02_02_dazfriendly.bvh", "cmu_12_03.bvh", "makehuman_walk1.bvh"}) {
    CAPTURE(clip);
    io::BvhReadOptions rawOptions;
    rawOptions.eulerFilter = false;
    const auto raw = io::loadBvhFile(dir + clip, rawOptions);
    const auto filtered = io::loadBvhFile(dir + clip);
    REQUIRE(raw.ok());
    REQUIRE(filtered.ok());
    const Skeleton& skeleton = filtered.value().skeleton;
    const Animation& a = raw.value().animation;
    const Animation& b = filtered.value().animation;
    REQUIRE(a.channels().size() == b.channels().size());
    CHECK(largestRotationStep(skeleton, a) < test::kPiF);
    CHECK(largestRotationStep(skeleton, b) < test::kPiF);

    float worst = 0.0f;
    int keysDiffer = 0;
    for (std::size_t c = 0; c < a.channels().size(); ++c) {
      const Channel& ca = a.channels()[c];
      const Channel& cb = b.channels()[c];
      REQUIRE(ca.param == cb.param);
      REQUIRE(ca.curve.keyCount() == cb.curve.keyCount());  // BVH curves share frames: none added
      for (std::size_t k = 0; k < ca.curve.keyCount(); ++k) keysDiffer += ca.curve.keyValue(k) != cb.curve.keyValue(k);
    }
    for (double f = a.start(); f <= a.end(); f += 1.0) {
      const Pose pa = samplePose(skeleton, a, f);
      const Pose pb = samplePose(skeleton, b, f);
      for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
        const JointDesc& joint = skeleton.joint(j);
        if (joint.eulerParam() < 0 && joint.type != JointType::Revolute) continue;
        glm::mat3 ra, rb;
        if (joint.eulerParam() >= 0) {
          const int e = joint.eulerParam();
          ra = glm::mat3(test::referenceEuler(joint.order, {pa.params[e], pa.params[e + 1], pa.params[e + 2]}));
          rb = glm::mat3(test::referenceEuler(joint.order, {pb.params[e], pb.params[e + 1], pb.params[e + 2]}));
        } else {
          ra = glm::mat3(test::rotation(pa.params[joint.firstParam], joint.axis));
          rb = glm::mat3(test::rotation(pb.params[joint.firstParam], joint.axis));
        }
        worst = std::max(worst, test::maxDifference(ra, rb));
        // Positions are not touched.
        for (int p = 0; p < joint.paramCount(); ++p) {
          if (joint.paramKind(p) == ParamKind::Length) CHECK(pa.params[joint.firstParam + p] == pb.params[joint.firstParam + p]);
        }
      }
    }
    CHECK(worst < 1e-5f);
    CHECK(keysDiffer == 0);
  }
}

TEST_CASE("bvh import: a clip with whole-turn jumps and flipped frames reads as its smooth path") {
  const std::string text = test::spinningBvh();
  io::BvhReadOptions rawOptions;
  rawOptions.eulerFilter = false;
  const auto raw = io::readBvh(text, "spin.bvh", rawOptions);
  const auto filtered = io::readBvh(text, "spin.bvh");
  REQUIRE(raw.ok());
  REQUIRE(filtered.ok());
  const Skeleton& skeleton = filtered.value().skeleton;
  const Animation& a = raw.value().animation;
  const Animation& b = filtered.value().animation;
  CHECK(largestRotationStep(skeleton, a) > test::kPiF);
  CHECK(largestRotationStep(skeleton, b) < test::kPiF);
  const JointIndex joints[2] = {*skeleton.findJoint("Hips"), *skeleton.findJoint("Spine")};
  float worstPath = 0.0f, worstRotation = 0.0f;
  for (int f = 0; f < test::kSpinningFrames; ++f) {
    const Pose pa = samplePose(skeleton, a, f);
    const Pose pb = samplePose(skeleton, b, f);
    for (int j = 0; j < 2; ++j) {
      const JointDesc& joint = skeleton.joint(joints[j]);
      const int e = joint.eulerParam();
      const glm::vec3 va(pa.params[e], pa.params[e + 1], pa.params[e + 2]), vb(pb.params[e], pb.params[e + 1], pb.params[e + 2]);
      worstRotation = std::max(worstRotation, test::maxDifference(glm::mat3(test::referenceEuler(joint.order, va)),
                                                                  glm::mat3(test::referenceEuler(joint.order, vb))));
      for (int axis = 0; axis < 3; ++axis) {
        const float path = static_cast<float>(test::spinningAngle(j, axis, f) * test::kPiD / 180.0);
        worstPath = std::max(worstPath, std::abs(vb[axis] - path));
      }
    }
  }
  CHECK(worstRotation < 1e-5f);  // the orientation at every frame is the file's
  CHECK(worstPath < 1e-4f);      // and the angles are the path the clip was made from
}

TEST_CASE("bvh import: a joint turning past 180 degrees reads as one continuous curve") {
  const char* text =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
      " End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 4\nFrame Time: 0.1\n0 0 170\n0 0 179\n0 0 -175\n0 0 -160\n";
  const auto filtered = io::readBvh(text, "t.bvh");
  REQUIRE(filtered.ok());
  const Curve* y = filtered.value().animation.curve(1);
  REQUIRE(y != nullptr);
  CHECK(y->keyValue(2) == doctest::Approx(185.0 * test::kPiD / 180.0).epsilon(1e-5));
  CHECK(y->keyValue(3) == doctest::Approx(200.0 * test::kPiD / 180.0).epsilon(1e-5));
  io::BvhReadOptions raw;
  raw.eulerFilter = false;
  const auto unfiltered = io::readBvh(text, "t.bvh", raw);
  REQUIRE(unfiltered.ok());
  CHECK(unfiltered.value().animation.curve(1)->keyValue(2) == doctest::Approx(-175.0 * test::kPiD / 180.0).epsilon(1e-5));
}
