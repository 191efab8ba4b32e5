// Mimic joints: a revolute or prismatic joint that follows another one (URDF's <mimic>), checked
// by the builder, applied leaders first by clampToLimits, and kept by rig files.

#include <algorithm>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "posekit/io/gltf_export.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

JointSpec follower(const char* name, const char* parent, JointType type, const char* leader, float multiplier,
                   float offset) {
  JointSpec s = spec(name, parent, type);
  s.mimic = MimicSpec{leader, multiplier, offset};
  return s;
}

// A gripper: a slide, a finger following it (x -1, +0.01 m), and a knuckle following the finger.
Skeleton gripper() {
  return test::build({spec("palm", std::nullopt, JointType::Fixed),
                      follower("knuckle", "palm", JointType::Revolute, "finger", 2.0f, 0.1f),
                      follower("finger", "palm", JointType::Prismatic, "slide", -1.0f, 0.01f),
                      spec("slide", "palm", JointType::Prismatic)},
                     "gripper");
}

}  // namespace

TEST_CASE("mimic: followers take multiplier x leader + offset, leaders first, then their own limits") {
  const Skeleton s = gripper();
  REQUIRE(s.mimicOrder().size() == 2);
  const int slide = s.joint(*s.findJoint("slide")).firstParam;
  const int finger = s.joint(*s.findJoint("finger")).firstParam;
  const int knuckle = s.joint(*s.findJoint("knuckle")).firstParam;
  Pose pose = defaultPose(s);
  pose.params[static_cast<std::size_t>(slide)] = 0.03f;
  pose.params[static_cast<std::size_t>(finger)] = 5.0f;  // whatever it was set to
  clampToLimits(s, pose);
  CHECK(pose.params[static_cast<std::size_t>(finger)] == doctest::Approx(-0.02));          // -1 x 0.03 + 0.01
  CHECK(pose.params[static_cast<std::size_t>(knuckle)] == doctest::Approx(2 * -0.02 + 0.1));  // from the new finger
}

TEST_CASE("mimic: clampToLimits clamps each leader, sets its followers from it, then clamps the followers") {
  // slide in [0, 0.02] m; finger = -slide + 0.01, in [-0.015, 0.005] m; knuckle = 2 x finger + 0.1,
  // in [0.09, 0.115] rad (default 0.1). Expected values worked by hand from those numbers.
  JointSpec slide = spec("slide", "palm", JointType::Prismatic);
  slide.limits[0] = ParamLimit{0.0f, 0.02f, 0.0f};
  JointSpec finger = follower("finger", "palm", JointType::Prismatic, "slide", -1.0f, 0.01f);
  finger.limits[0] = ParamLimit{-0.015f, 0.005f, 0.0f};
  JointSpec knuckle = follower("knuckle", "palm", JointType::Revolute, "finger", 2.0f, 0.1f);
  knuckle.limits[0] = ParamLimit{0.09f, 0.115f, 0.1f};
  const Skeleton s = test::build({spec("palm", std::nullopt, JointType::Fixed), knuckle, finger, slide}, "gripper");
  const auto at = [&](const char* name) { return static_cast<std::size_t>(s.joint(*s.findJoint(name)).firstParam); };

  const struct { const char* name; float slide, slideOut, fingerOut, knuckleOut; } kRows[] = {
      // slide clamped to 0.02; finger -0.01 (in range); knuckle 0.08, raised to its min 0.09
      {"leader above its max", 0.05f, 0.02f, -0.01f, 0.09f},
      // slide clamped to 0; finger 0.01, lowered to its max 0.005; knuckle from that: 0.11 (in range)
      {"leader below its min", -0.01f, 0.0f, 0.005f, 0.11f},
      // slide in range; finger -0.005; knuckle 0.09
      {"leader in range", 0.015f, 0.015f, -0.005f, 0.09f},
      // a NaN leader takes its default 0, then as "below its min"
      {"leader NaN", NAN, 0.0f, 0.005f, 0.11f},
  };
  for (const auto& row : kRows) {
    INFO(row.name);
    Pose pose = defaultPose(s);
    pose.params[at("slide")] = row.slide;
    pose.params[at("finger")] = 1.0f;    // whatever the followers were set to
    pose.params[at("knuckle")] = -3.0f;
    clampToLimits(s, pose);
    CHECK(pose.params[at("slide")] == doctest::Approx(row.slideOut));
    CHECK(pose.params[at("finger")] == doctest::Approx(row.fingerOut));
    CHECK(pose.params[at("knuckle")] == doctest::Approx(row.knuckleOut));
    CHECK(withinLimits(s, pose));
  }
}

TEST_CASE("mimic: the builder refuses unknown leaders, multi-DOF joints on either side, loops and NaN") {
  const auto refuses = [](std::vector<JointSpec> specs, const std::string& detail) {
    SkeletonBuilder builder("bad");
    for (auto& s : specs) builder.addJoint(s);
    try {
      (void)builder.build();
      FAIL("built: " << detail);
    } catch (const SkeletonError& e) {
      CHECK(e.field() == "mimic");
      CHECK(e.detail() == detail);
    }
  };
  refuses({spec("a", std::nullopt, JointType::Fixed), follower("b", "a", JointType::Revolute, "nope", 1, 0)},
          "unknown joint \"nope\"");
  refuses({spec("a", std::nullopt, JointType::Spherical), follower("b", "a", JointType::Revolute, "a", 1, 0)},
          "the leader \"a\" is not revolute or prismatic");
  refuses({spec("a", std::nullopt, JointType::Revolute), follower("b", "a", JointType::Spherical, "a", 1, 0)},
          "only revolute and prismatic joints can mimic another");
  refuses({spec("r", std::nullopt, JointType::Fixed), follower("a", "r", JointType::Revolute, "b", 1, 0),
           follower("b", "r", JointType::Revolute, "a", 1, 0)},
          "the mimics form a loop through \"b\"");
  refuses({spec("a", std::nullopt, JointType::Revolute), follower("b", "a", JointType::Revolute, "b", 1, 0)},
          "the mimics form a loop through \"b\"");
  refuses({spec("a", std::nullopt, JointType::Revolute), follower("b", "a", JointType::Revolute, "a", NAN, 0)},
          "not a finite number");
}

TEST_CASE("mimic: rig files keep it, the offset in degrees or metres; a bad leader names the field") {
  const Skeleton s = gripper();
  const std::string text = io::writeRig(s);
  CHECK(text.find(R"("mimic": {"joint": "slide", "multiplier": -1, "offset": 0.01})") != std::string::npos);
  const auto back = io::readRig(text, "gripper.json");
  REQUIRE(back.ok());
  CHECK(io::writeRig(back.value()) == text);
  const JointDesc& knuckle = back.value().joint(*back.value().findJoint("knuckle"));
  REQUIRE(knuckle.mimic.has_value());
  CHECK(knuckle.mimic->offset == doctest::Approx(0.1));  // 5.7295... degrees in the file

  const std::string bad = R"({"format": "posekit-rig", "version": 1, "name": "x", "joints": [
    {"name": "a", "parent": null, "type": "revolute", "axis": [0, 0, 1]},
    {"name": "b", "parent": "a", "type": "revolute", "axis": [0, 0, 1], "mimic": {"joint": "zz"}}]})";
  const auto refused = io::readRig(bad, "x.json");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().toString() == "x.json:3:82: joints[1].mimic: unknown joint \"zz\"");  // at the mimic object
}

TEST_CASE("mimic: a glTF export animates a follower whose leader is keyed") {
  const Skeleton s = gripper();
  Animation animation(s, 24.0, 0.0, 10.0);
  const int slide = s.joint(*s.findJoint("slide")).firstParam;
  animation.setCurve(slide, Curve({Key{0.0, 0.0f, Interpolation::Linear, {}, {}}, Key{10.0, 0.04f, Interpolation::Linear, {}, {}}}));
  const auto doc = nlohmann::json::parse(io::writeGltf(s, defaultPose(s), &animation, "g.bin").json);
  std::vector<int> targets;
  for (const auto& channel : doc["animations"][0]["channels"]) targets.push_back(channel["target"]["node"].get<int>());
  // Nodes are joints in skeleton order; the finger and the knuckle follow the slide.
  for (const char* name : {"slide", "finger", "knuckle"}) {
    CAPTURE(name);
    CHECK(std::count(targets.begin(), targets.end(), *s.findJoint(name)) == 1);
  }
  CHECK(std::count(targets.begin(), targets.end(), *s.findJoint("palm")) == 0);
}

TEST_CASE("mimic: clampEdited sets a follower when its leader changed, not otherwise") {
  const Skeleton s = gripper();
  const auto at = [&](const char* name) { return static_cast<std::size_t>(s.joint(*s.findJoint(name)).firstParam); };
  const std::vector<float> before = defaultPose(s).params;
  std::vector<float> untouched = before;
  untouched[at("finger")] = before[at("finger")];  // nothing changed: nothing follows
  untouched[at("knuckle")] = 0.5f;                 // but the knuckle's own change makes it follow the finger
  clampEdited(s, before, untouched);
  CHECK(untouched[at("knuckle")] == doctest::Approx(2 * before[at("finger")] + 0.1));
  std::vector<float> moved = before;
  moved[at("slide")] = 0.03f;
  clampEdited(s, before, moved);
  CHECK(moved[at("finger")] == doctest::Approx(-0.02));
  CHECK(moved[at("knuckle")] == doctest::Approx(2 * -0.02 + 0.1));
}
