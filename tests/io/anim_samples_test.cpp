// Sampled channels in animation files ("samples"): what they read as, written back bit for bit,
// errors naming the field, and BVH import making sampled curves that play as a key per frame did.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/anim_json.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/rig_json.hpp"

using namespace posekit;

namespace {

const Skeleton& human() {
  static const Skeleton skeleton = [] {
    auto rig = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json");
    if (!rig.ok()) FAIL("cannot load the human rig: " << rig.error().toString());
    return std::move(rig).value();
  }();
  return skeleton;
}

std::string withChannel(const std::string& channel) {
  return "{\"format\": \"posekit-anim\", \"version\": 1, \"fps\": 30, \"start\": 0, \"end\": 48, \"channels\": [\n"
         "  " + channel + "\n"
         "]}\n";
}

std::string readError(const std::string& text) {
  const auto result = io::readAnimation(text, "anim.json", human());
  return result.ok() ? "(read)" : result.error().toString();
}

}  // namespace

TEST_CASE("io: anim samples read as a sampled curve, in degrees and metres, from sample_start") {
  const auto result = io::readAnimation(withChannel(R"({"joint": "hips", "dof": "rx", "sample_start": 5, "samples": [0, 90, -45.5]},
  {"joint": "hips", "dof": "ty", "extrapolation": "cycle", "samples": [0.5, 1]})"), "anim.json", human());
  REQUIRE(result.ok());
  const Animation& a = result.value();
  const int rx = *human().findParam(*human().findJoint("hips"), "rx");
  const int ty = *human().findParam(*human().findJoint("hips"), "ty");
  const Curve* c = a.curve(rx);
  REQUIRE(c != nullptr);
  REQUIRE(c->isSampled());
  CHECK(c->firstFrame() == 5.0);
  CHECK(c->lastFrame() == 7.0);
  CHECK(c->keyValue(1) == static_cast<float>(90.0 * std::numbers::pi / 180.0));
  CHECK(c->keyValue(2) == static_cast<float>(-45.5 * std::numbers::pi / 180.0));
  REQUIRE(a.curve(ty)->isSampled());
  CHECK((a.curve(ty)->extrapolation() == Extrapolation::Cycle));
  CHECK(a.curve(ty)->evaluate(0.5) == 0.75f);
}

TEST_CASE("io: anim samples are written as samples and read back bit for bit, the text again the same") {
  Animation a(human(), 120.0, 0.0, 999.0);
  std::vector<float> angles(1000), lengths(1000);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    angles[i] = std::sin(0.013f * static_cast<float>(i)) * 1.7f + 1e-7f * static_cast<float>(i);
    lengths[i] = 0.9f + std::cos(0.007f * static_cast<float>(i)) * 0.031f;
  }
  const int rz = *human().findParam(*human().findJoint("spine"), "rz");
  const int ty = *human().findParam(*human().findJoint("hips"), "ty");
  a.setCurve(rz, Curve::sampled(0.0, angles));
  a.setCurve(ty, Curve::sampled(-3.0, lengths, Extrapolation::Cycle));
  const std::string text = io::writeAnimation(human(), a);
  CHECK(text.find("\"samples\": [") != std::string::npos);
  CHECK(text.find("\"sample_start\": -3") != std::string::npos);
  CHECK(text.find("\"keys\"") == std::string::npos);
  const auto back = io::readAnimation(text, "anim.json", human());
  REQUIRE(back.ok());
  CHECK(back.value() == a);  // sampled curves equal sample for sample (float ==)
  CHECK(io::writeAnimation(human(), back.value()) == text);
}

TEST_CASE("io: anim samples malformed: errors name the field") {
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "rx", "samples": []})")) ==
        "anim.json:2:45: channels[0].samples: no samples; a channel needs at least one");
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "rx", "samples": [1, 2, "3"]})")) ==
        "anim.json:2:52: channels[0].samples[2]: expected a number, found a string");
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "rx", "samples": 4})")) ==
        "anim.json:2:45: channels[0].samples: expected an array, found a number");
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "rx", "samples": [1], "keys": [{"frame": 0, "value": 0}]})")) ==
        "anim.json:2:45: channels[0].samples: a channel has \"keys\" or \"samples\", not both");
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "rx", "sample_start": 2, "keys": [{"frame": 0, "value": 0}]})")) ==
        "anim.json:2:50: channels[0].sample_start: only a channel with \"samples\" has a sample_start");
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "rx", "sample_start": "a", "samples": [1]})")) ==
        "anim.json:2:50: channels[0].sample_start: expected a number, found a string");
  CHECK(readError(withChannel(R"({"joint": "hips", "dof": "ty", "samples": [1, 1e300]})")) ==
        "anim.json:2:49: channels[0].samples[1]: is out of range for a float");
}

TEST_CASE("bvh import: every channel a sampled curve of the file's values, evaluating as a linear key per frame") {
  const std::string text =
      "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "  JOINT spine\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "    End Site\n    {\n      OFFSET 0 10 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.5\n"
      "1 2 3 10 20 30 -5 0 5\n"
      "2 4 6 20 40 60 -10 0 10\n"
      "3 6 9 30 60 90 -15 0 15\n";
  io::BvhReadOptions options;
  options.scale = 0.01;
  const auto figure = io::readBvh(text, "two.bvh", options);
  REQUIRE(figure.ok());
  const Animation& a = figure.value().animation;
  CHECK(a.fps() == 2.0);
  REQUIRE(a.channels().size() == 9);
  for (const Channel& channel : a.channels()) {
    CHECK(channel.curve.isSampled());
    CHECK(channel.curve.keyCount() == 3);
    CHECK(channel.curve.firstFrame() == 0.0);
  }
  const Skeleton& s = figure.value().skeleton;
  const int tx = *s.findParam(*s.findJoint("hips"), "tx");
  CHECK(a.curve(tx)->keyValue(2) == static_cast<float>(3.0 * 0.01));
  CHECK(a.curve(tx)->evaluate(1.5) == doctest::Approx(0.025).epsilon(1e-6));
  const JointDesc& spine = s.joint(*s.findJoint("spine"));
  // The values of the spine's angles at frame 1, whatever order the import gave its DOFs.
  std::vector<float> values;
  for (int p = 0; p < 3; ++p) values.push_back(a.curve(spine.eulerParam() + p)->keyValue(1));
  std::sort(values.begin(), values.end());
  CHECK(values[0] == static_cast<float>(-10.0 * std::numbers::pi / 180.0));
  CHECK(values[1] == 0.0f);
  CHECK(values[2] == static_cast<float>(10.0 * std::numbers::pi / 180.0));
}
