// Animation files ("posekit-anim" v1) against the bundled human rig: what a good file becomes, what
// a bad one is told, and that writing and reading back loses nothing.
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/anim_json.hpp"
#include "posekit/io/rig_json.hpp"

using namespace posekit;
namespace fs = std::filesystem;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";

// Degrees in the file to the float the animation holds.
float deg(double degrees) { return static_cast<float>(degrees * std::numbers::pi / 180.0); }

const Skeleton& human() {
  static const Skeleton skeleton = [] {
    auto rig = io::loadRigFile(kHumanRig);
    if (!rig.ok()) FAIL("cannot load " << kHumanRig << ": " << rig.error().toString());
    return std::move(rig).value();
  }();
  return skeleton;
}

int param(const char* joint, const char* dof) {
  const auto j = human().findJoint(joint);
  REQUIRE_MESSAGE(j.has_value(), "no joint " << joint);
  const auto p = human().findParam(*j, dof);
  REQUIRE_MESSAGE(p.has_value(), "no DOF " << joint << "." << dof);
  return *p;
}

Animation readOk(const std::string& text) {
  const auto result = io::readAnimation(text, "anim.json", human());
  if (!result.ok()) FAIL("readAnimation failed: " << result.error().toString());
  CHECK(result.warnings().empty());
  return result.value();
}

// An animation whose second channel (file line 3, from column 3) is `channel`.
std::string animationWithChannel(const std::string& channel) {
  return "{\"format\": \"posekit-anim\", \"version\": 1, \"fps\": 30, \"start\": 0, \"end\": 48, \"channels\": [\n"
         "  {\"joint\": \"knee_l\", \"dof\": \"angle\", \"keys\": [{\"frame\": 0, \"value\": 0}]},\n"
         "  " + channel + "\n"
         "]}\n";
}

// An animation with `fields` (file line 2, from column 3) before an empty channel list.
std::string animationWithFields(const std::string& fields) {
  return "{\"format\": \"posekit-anim\", \"version\": 1,\n"
         "  " + fields + ",\n"
         "  \"channels\": []}\n";
}

constexpr const char* kExample = R"({ "format": "posekit-anim", "version": 1, "rig": "human", "fps": 30, "start": 0, "end": 48,
  "rotation_interpolation": {"upper_arm_l": "quaternion"},
  "channels": [
    {"joint": "knee_l", "dof": "angle", "keys": [
      {"frame": 0, "value": 0, "interp": "linear"},
      {"frame": 24, "value": 60, "interp": "cubic"},
      {"frame": 48, "value": 0}]},
    {"joint": "hips", "dof": "ty", "extrapolation": "cycle", "keys": [
      {"frame": 12.5, "value": -0.25, "interp": "bezier", "out": [4, 0.1]},
      {"frame": 2, "value": 0.5, "interp": "step"},
      {"frame": 30, "value": 0, "in": [-6, -0.05]}]},
    {"joint": "upper_arm_l", "dof": "rz", "keys": [
      {"frame": 0, "value": 0, "in": [-1, 10], "out": [2, -20]}]}
  ] })";

}  // namespace

TEST_CASE("io: anim file values are read in degrees and metres, keys sorted, defaults filled in") {
  const Animation animation = readOk(kExample);
  CHECK(animation.fps() == 30.0);
  CHECK(animation.start() == 0.0);
  CHECK(animation.end() == 48.0);
  REQUIRE(animation.channels().size() == 3);

  const Curve* knee = animation.curve(param("knee_l", "angle"));
  REQUIRE(knee != nullptr);
  CHECK((knee->extrapolation() == Extrapolation::Hold));
  REQUIRE(knee->keys().size() == 3);
  CHECK(knee->keys()[0] == Key{0, 0, Interpolation::Linear, {}, {}});
  CHECK(knee->keys()[1] == Key{24, deg(60), Interpolation::Cubic, {}, {}});
  CHECK(knee->keys()[2] == Key{48, 0, Interpolation::Linear, {}, {}});  // interp defaults to linear
  CHECK(knee->evaluate(12) == deg(30));

  const Curve* hips = animation.curve(param("hips", "ty"));
  REQUIRE(hips != nullptr);
  CHECK((hips->extrapolation() == Extrapolation::Cycle));
  REQUIRE(hips->keys().size() == 3);
  CHECK(hips->keys()[0] == Key{2, 0.5f, Interpolation::Step, {}, {}});  // sorted by frame
  CHECK(hips->keys()[1] == Key{12.5, -0.25f, Interpolation::Bezier, {}, {4, 0.1f}});  // metres: unscaled
  CHECK(hips->keys()[2] == Key{30, 0, Interpolation::Linear, {-6, -0.05f}, {}});

  const Curve* arm = animation.curve(param("upper_arm_l", "rz"));
  REQUIRE(arm != nullptr);
  CHECK(arm->keys()[0].in == Handle{-1, deg(10)});  // value offsets in degrees
  CHECK(arm->keys()[0].out == Handle{2, deg(-20)});

  CHECK((animation.rotationInterpolation(*human().findJoint("upper_arm_l")) == RotationInterpolation::Quaternion));
  CHECK((animation.rotationInterpolation(*human().findJoint("upper_arm_r")) == RotationInterpolation::Euler));
  CHECK((animation.rotationInterpolation(*human().findJoint("hips")) == RotationInterpolation::Euler));

  // Minimal file: no rig, no rotation modes, no channels.
  const Animation empty = readOk(R"({"format": "posekit-anim", "version": 1, "fps": 24, "start": -5.5, "end": -5.5, "channels": []})");
  CHECK(empty.fps() == 24.0);
  CHECK(empty.start() == -5.5);
  CHECK(empty.channels().empty());
}

TEST_CASE("io: anim write then read gives equal keys bit for bit, and the same text again") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Animation animation(human(), 29.97, -1.0 / 3.0, 1234.5678);
  for (const JointDesc& joint : human().joints()) {
    for (int p = 0; p < joint.paramCount(); ++p) {
      const int index = joint.firstParam + p;
      if (index % 4 == 3) continue;  // leave some DOFs unanimated
      std::vector<Key> keys;
      double frame = -2.0 + index / 7.0;
      for (int k = 0; k < 12; ++k) {
        const float scale = joint.paramKind(p) == ParamKind::Angle ? 3.0f : 0.7f;
        keys.push_back(Key{frame, unit(rng) * scale, kAllInterpolations[(index + k) % 4],
                           {-unit(rng) * unit(rng) * 3.0, unit(rng) * 0.01f},
                           {k % 3 == 0 ? 0.0 : 0.1 + k / 3.0, k % 3 == 0 ? 0.0f : unit(rng) * 1e-3f}});
        frame += 0.1 + (k % 5) * 1.7 + 1.0 / 3.0;
      }
      animation.setCurve(index, Curve(std::move(keys), index % 5 == 0 ? Extrapolation::Cycle : Extrapolation::Hold));
    }
  }
  animation.setRotationInterpolation(*human().findJoint("upper_arm_l"), RotationInterpolation::Quaternion);
  animation.setRotationInterpolation(*human().findJoint("hips"), RotationInterpolation::Quaternion);

  const std::string text = io::writeAnimation(human(), animation);
  const auto result = io::readAnimation(text, "written.json", human());
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  const Animation& back = result.value();
  CHECK(back.fps() == animation.fps());
  CHECK(back.start() == animation.start());
  CHECK(back.end() == animation.end());
  REQUIRE(back.channels().size() == animation.channels().size());
  for (std::size_t c = 0; c < back.channels().size(); ++c) {
    CAPTURE(c);
    CHECK(back.channels()[c].param == animation.channels()[c].param);
    CHECK((back.channels()[c].curve.extrapolation() == animation.channels()[c].curve.extrapolation()));
    const auto a = animation.channels()[c].curve.keys();
    const auto b = back.channels()[c].curve.keys();
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      CAPTURE(k);
      CHECK(b[k] == a[k]);
    }
  }
  CHECK(back == animation);
  CHECK(io::writeAnimation(human(), back) == text);
  // Defaults stay out of the file: hold extrapolation, linear interp and zero handles.
  CHECK(text.find("\"hold\"") == std::string::npos);
  CHECK(text.find("\"linear\"") == std::string::npos);
  CHECK(text.find("\"in\": [0, 0]") == std::string::npos);
}

TEST_CASE("io: anim files save and load; a missing one is an error naming it") {
  const fs::path path = fs::temp_directory_path() / ("posekit-anim-test-" + std::to_string(std::random_device()()) + ".json");
  const Animation animation = readOk(kExample);
  REQUIRE_FALSE(io::saveAnimationFile(path, human(), animation).has_value());
  const auto loaded = io::loadAnimationFile(path, human());
  fs::remove(path);
  REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? std::string() : loaded.error().toString()));
  CHECK(loaded.value() == animation);
  const auto missing = io::loadAnimationFile(path, human());
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().toString() == path.string() + ": cannot open: No such file or directory");
}

TEST_CASE("io: anim warnings: another rig's name, quaternion joints whose angles are keyed on different frames") {
  const auto result = io::readAnimation(R"({"format": "posekit-anim", "version": 1, "rig": "robot", "fps": 30, "start": 0, "end": 10,
  "rotation_interpolation": {"neck": "quaternion", "spine": "quaternion", "head": "euler"},
  "channels": [
    {"joint": "neck", "dof": "rx", "keys": [{"frame": 0, "value": 0}, {"frame": 10, "value": 5}]},
    {"joint": "neck", "dof": "rz", "keys": [{"frame": 0, "value": 0}, {"frame": 5, "value": 5}]},
    {"joint": "spine", "dof": "rx", "keys": [{"frame": 0, "value": 0}, {"frame": 10, "value": 5}]},
    {"joint": "spine", "dof": "ry", "keys": [{"frame": 10, "value": 1}, {"frame": 0, "value": 3}]}
  ]})", "anim.json", human());
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  REQUIRE(result.warnings().size() == 2);
  CHECK(result.warnings()[0] == "anim.json:1:49: rig: animation is for rig \"robot\", applied to rig \"human\"");
  CHECK(result.warnings()[1] == "anim.json:2:30: rotation_interpolation.neck: rx, ry and rz keys are on different "
                                "frames; slerping between the union of their key frames");
}

TEST_CASE("io: anim malformed files give one error with file, line, column and field") {
  struct Row {
    const char* name;
    std::string text;
    std::string message;
  };
  const std::vector<Row> rows = {
      {"empty file", "", "anim.json:1:1: invalid JSON: unexpected end of input; expected '[', '{', or a literal"},
      {"not an object", "[]", "anim.json:1:1: expected an object, found an array"},
      {"pose file given as an animation", R"({"format": "posekit-pose", "version": 1, "values": {}})",
       "anim.json:1:12: format: expected \"posekit-anim\", found \"posekit-pose\""},
      {"rig file given as an animation", R"({"format": "posekit-rig", "version": 1, "joints": []})",
       "anim.json:1:12: format: expected \"posekit-anim\", found \"posekit-rig\""},
      {"version 2", R"({"format": "posekit-anim", "version": 2})",
       "anim.json:1:39: version: unsupported version 2; this posekit reads version 1"},
      {"unknown top-level field", animationWithFields(R"("fps": 30, "start": 0, "end": 1, "length": 3)"),
       "anim.json:2:36: length: unknown field; expected one of: format, version, rig, fps, start, end, "
       "rotation_interpolation, channels, comment"},
      {"missing fps", animationWithFields(R"("start": 0, "end": 1)"), "anim.json:1:1: missing field \"fps\""},
      {"fps 0", animationWithFields(R"("fps": 0, "start": 0, "end": 1)"), "anim.json:2:10: fps: must be above 0, found 0"},
      {"fps negative", animationWithFields(R"("fps": -24, "start": 0, "end": 1)"),
       "anim.json:2:10: fps: must be above 0, found -24"},
      {"fps a string", animationWithFields(R"("fps": "30", "start": 0, "end": 1)"),
       "anim.json:2:10: fps: expected a number, found a string"},
      {"missing end", animationWithFields(R"("fps": 30, "start": 0)"), "anim.json:1:1: missing field \"end\""},
      {"end before start", animationWithFields(R"("fps": 30, "start": 20, "end": 10.5)"),
       "anim.json:2:34: end: 10.5 is before start 20"},
      {"missing channels", R"({"format": "posekit-anim", "version": 1, "fps": 30, "start": 0, "end": 1})",
       "anim.json:1:1: missing field \"channels\""},
      {"channels an object", R"({"format": "posekit-anim", "version": 1, "fps": 30, "start": 0, "end": 1, "channels": {}})",
       "anim.json:1:87: channels: expected an array, found an object"},
      {"rotation_interpolation an array", animationWithFields(R"("fps": 30, "start": 0, "end": 1, "rotation_interpolation": [])"),
       "anim.json:2:62: rotation_interpolation: expected an object of joint names, found an array"},
      {"rotation_interpolation for an unknown joint",
       animationWithFields(R"("fps": 30, "start": 0, "end": 1, "rotation_interpolation": {"shoulder_l": "quaternion"})"),
       "anim.json:2:63: rotation_interpolation.shoulder_l: unknown joint \"shoulder_l\""},
      {"rotation_interpolation misspelt",
       animationWithFields(R"("fps": 30, "start": 0, "end": 1, "rotation_interpolation": {"neck": "slerp"})"),
       "anim.json:2:71: rotation_interpolation.neck: unknown rotation interpolation \"slerp\"; expected euler or "
       "quaternion"},
      {"rotation_interpolation on a revolute joint",
       animationWithFields(R"("fps": 30, "start": 0, "end": 1, "rotation_interpolation": {"knee_l": "quaternion"})"),
       "anim.json:2:73: rotation_interpolation.knee_l: joint \"knee_l\" is revolute; only spherical and free "
       "joints have a rotation interpolation"},
      {"channel not an object", animationWithChannel("5"), "anim.json:3:3: channels[1]: expected an object, found a number"},
      {"channel unknown field", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "curve": [], "keys": []})"),
       "anim.json:3:39: channels[1].curve: unknown field; expected one of: joint, dof, extrapolation, keys, samples, sample_start, comment"},
      {"channel unknown joint", animationWithChannel(R"({"joint": "shin_l", "dof": "angle", "keys": []})"),
       "anim.json:3:13: channels[1].joint: unknown joint \"shin_l\""},
      {"channel missing dof", animationWithChannel(R"({"joint": "knee_r", "keys": []})"),
       "anim.json:3:3: channels[1]: missing field \"dof\""},
      {"channel unknown DOF", animationWithChannel(R"({"joint": "knee_r", "dof": "rx", "keys": []})"),
       "anim.json:3:30: channels[1].dof: joint \"knee_r\" (revolute) has no DOF \"rx\"; it has angle"},
      {"channel DOF on a fixed joint", animationWithChannel(R"({"joint": "head_end", "dof": "rx", "keys": []})"),
       "anim.json:3:32: channels[1].dof: joint \"head_end\" (fixed) has no DOF \"rx\"; it has none"},
      {"channel listed twice", animationWithChannel(R"({"joint": "knee_l", "dof": "angle", "keys": [{"frame": 1, "value": 2}]})"),
       "anim.json:3:3: channels[1]: knee_l.angle is already animated by channels[0]"},
      {"unknown extrapolation", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "extrapolation": "loop", "keys": []})"),
       "anim.json:3:56: channels[1].extrapolation: unknown extrapolation \"loop\"; expected one of hold, cycle"},
      {"missing keys", animationWithChannel(R"({"joint": "knee_r", "dof": "angle"})"),
       "anim.json:3:3: channels[1]: missing field \"keys\""},
      {"no keys", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": []})"),
       "anim.json:3:47: channels[1].keys: no keys; a channel needs at least one"},
      {"keys an object", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": {}})"),
       "anim.json:3:47: channels[1].keys: expected an array, found an object"},
      {"key missing frame", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"value": 1}]})"),
       "anim.json:3:48: channels[1].keys[0]: missing field \"frame\""},
      {"key missing value", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 1}]})"),
       "anim.json:3:48: channels[1].keys[0]: missing field \"value\""},
      {"key frame a string", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": "1", "value": 1}]})"),
       "anim.json:3:58: channels[1].keys[0].frame: expected a number, found a string"},
      {"key unknown field", animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 1, "value": 1, "ease": 1}]})"),
       "anim.json:3:73: channels[1].keys[0].ease: unknown field; expected one of: frame, value, interp, in, out"},
      {"unknown interpolation",
       animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 1, "value": 1, "interp": "smooth"}]})"),
       "anim.json:3:83: channels[1].keys[0].interp: unknown interpolation \"smooth\"; expected one of step, linear, "
       "cubic, bezier"},
      {"handle of three numbers",
       animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 1, "value": 1, "in": [1, 2, 3]}]})"),
       "anim.json:3:79: channels[1].keys[0].in: expected an array of 2 numbers (frame offset, value offset), found "
       "an array of 3"},
      {"handle a number",
       animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 1, "value": 1, "out": 4}]})"),
       "anim.json:3:80: channels[1].keys[0].out: expected an array of 2 numbers (frame offset, value offset), found "
       "a number"},
      {"handle value a string",
       animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 1, "value": 1, "out": [4, "x"]}]})"),
       "anim.json:3:84: channels[1].keys[0].out[1]: expected a number, found a string"},
      {"two keys on one frame",
       animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 24, "value": 1}, {"frame": 0, "value": 0}, {"frame": 48, "value": 0}, {"frame": 24, "value": 5}]})"),
       "anim.json:3:138: channels[1].keys[3].frame: keys[0] and keys[3] are both on frame 24"},
      {"two keys on one fractional frame",
       animationWithChannel(R"({"joint": "knee_r", "dof": "angle", "keys": [{"frame": 2.5, "value": 1}, {"frame": 2.50, "value": 0}]})"),
       "anim.json:3:86: channels[1].keys[1].frame: keys[0] and keys[1] are both on frame 2.5"},
  };
  for (const Row& row : rows) {
    CAPTURE(row.name);
    const auto result = io::readAnimation(row.text, "anim.json", human());
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().toString() == row.message);
  }
}

TEST_CASE("io: anim outline without a rig: counts, and the rig-free checks") {
  const auto outline = io::readAnimationOutline(R"({"format": "posekit-anim", "version": 1, "rig": "x", "fps": 12,
    "start": 2, "end": 9, "rotation_interpolation": {"anything": "quaternion"}, "channels": [
    {"joint": "a", "dof": "rx", "keys": [{"frame": 3, "value": 1}, {"frame": 1, "value": 2}]},
    {"joint": "b", "dof": "angle", "extrapolation": "cycle", "keys": [{"frame": 0, "value": 0}]},
    {"joint": "a", "dof": "ry", "keys": [{"frame": 0, "value": 0}]}]})", "o.json");
  REQUIRE(outline.ok());
  CHECK(outline.value().rig == "x");
  CHECK(outline.value().fps == 12.0);
  CHECK(outline.value().start == 2.0);
  CHECK(outline.value().end == 9.0);
  CHECK(outline.value().channelCount == 3);
  CHECK(outline.value().keyCount == 4);
  CHECK(outline.value().joints == std::vector<std::string>{"a", "b"});

  const struct {
    const char* text;
    const char* error;
  } rows[] = {
      {R"({"format": "posekit-rig", "version": 1})", "o.json:1:12: format: expected \"posekit-anim\", found \"posekit-rig\""},
      {R"({"format": "posekit-anim", "version": 1, "fps": 0, "start": 0, "end": 1, "channels": []})",
       "o.json:1:49: fps: must be above 0, found 0"},
      {R"({"format": "posekit-anim", "version": 1, "fps": 1, "start": 0, "end": 1, "channels": [
{"joint": "a", "dof": "rx", "keys": [{"frame": 0, "value": 0}]},
{"joint": "a", "dof": "rx", "keys": [{"frame": 0, "value": 0}]}]})",
       "o.json:3:1: channels[1]: a.rx is already animated by channels[0]"},
      {R"({"format": "posekit-anim", "version": 1, "fps": 1, "start": 0, "end": 1, "channels": [
{"joint": "a", "dof": "rx", "extrapolation": "bounce", "keys": [{"frame": 0, "value": 0}]}]})",
       "o.json:2:46: channels[0].extrapolation: unknown extrapolation \"bounce\"; expected one of "},
  };
  for (const auto& row : rows) {
    CAPTURE(row.text);
    const auto bad = io::readAnimationOutline(row.text, "o.json");
    REQUIRE_FALSE(bad.ok());
    CAPTURE(bad.error().toString());
    CHECK(bad.error().toString().starts_with(row.error));
  }
}
