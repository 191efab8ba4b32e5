// The editor with sampled curves (a float per frame, as BVH import makes them): key edits turn a
// sampled curve into keys in the same undo step, Convert / Reduce keys, undo snapshots sharing the
// sample buffers of unchanged curves, key frames without every frame, and the recovery file
// keeping sampled curves as samples.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "editor/app_files.hpp"
#include "editor/editor.hpp"
#include "posekit/io/anim_json.hpp"
#include "support/human_session.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

namespace {

constexpr int kFrames = 2000;

// Every DOF of the human a sampled sine over kFrames frames (radians or metres, small).
Animation sampledClip(const Skeleton& skeleton) {
  Animation animation(skeleton, 120.0, 0.0, kFrames - 1);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    std::vector<float> values(kFrames);
    const float centre = skeleton.paramLimit(p).defaultValue;
    for (int f = 0; f < kFrames; ++f) values[f] = centre + 0.05f * std::sin(0.01f * static_cast<float>(f) + 0.3f * static_cast<float>(p));
    animation.setCurve(p, Curve::sampled(0.0, std::move(values)));
  }
  return animation;
}

int param(const Skeleton& skeleton, const char* joint, const char* dof) {
  return *skeleton.findParam(*skeleton.findJoint(joint), dof);
}

}  // namespace

TEST_CASE("editor sampled: deleting a key of a sampled curve turns it into keys in the same undo step") {
  editor::Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  editor.replaceAnimation(sampledClip(skeleton), {}, "Import");
  const Animation imported = editor.animation();
  const int elbow = param(skeleton, "elbow_l", "angle");
  const std::size_t depth = editor.undoDepth();

  REQUIRE(editor.deleteKey(elbow, 100.0));
  CHECK(editor.undoDepth() == depth + 1);
  const Curve* edited = editor.animation().curve(elbow);
  REQUIRE(edited != nullptr);
  CHECK_FALSE(edited->isSampled());
  CHECK(edited->keyCount() == kFrames - 1);
  // The keys are the samples, Linear, without the deleted one.
  const Curve& before = *imported.curve(elbow);
  CHECK(edited->key(99) == before.key(99));
  CHECK(edited->key(100) == before.key(101));
  CHECK(edited->evaluate(100.0) == doctest::Approx(0.5 * (before.keyValue(99) + before.keyValue(101))).epsilon(1e-6));
  // Every other curve is the imported one, sharing its samples.
  for (const Channel& channel : editor.animation().channels()) {
    if (channel.param == elbow) continue;
    CHECK(channel.curve.sampleBuffer() == imported.curve(channel.param)->sampleBuffer());
  }
  editor.undo();
  CHECK(editor.animation() == imported);
  CHECK(editor.animation().curve(elbow)->sampleBuffer() == before.sampleBuffer());
}

TEST_CASE("editor sampled: undo steps share the sample buffers and count only what they hold anew") {
  editor::Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  Animation clip = sampledClip(skeleton);
  const std::size_t samples = static_cast<std::size_t>(skeleton.paramCount()) * kFrames;
  const std::size_t bytes0 = editor.undoBytes();
  editor.replaceAnimation(std::move(clip), {}, "Import");
  const std::size_t importBytes = editor.undoBytes() - bytes0;
  CHECK(importBytes >= samples * sizeof(float));  // the import's step holds the new samples
  const std::shared_ptr<const std::vector<float>> hipsTy =
      editor.animation().curve(param(skeleton, "hips", "ty"))->sampleBuffer();
  const long owners = hipsTy.use_count();
  // Ten edits of one curve each: no sample buffer copied, none counted again.
  for (int i = 0; i < 10; ++i) {
    editor.setFrame(10.0 * i + 0.5);  // between samples: a new key
    editor.keyJoint(*skeleton.findJoint("wrist_l"));
  }
  // Each step holds the wrist's three curves, now keyed, and no sample buffer: counting the
  // shared samples again would add samples * 4 bytes a step, more than the keys.
  const std::size_t keyedPerStep = 3 * (kFrames + 1) * (sizeof(Key) + sizeof(double) + sizeof(float));
  CHECK(keyedPerStep < samples * sizeof(float));
  CHECK(editor.undoBytes() - bytes0 - importBytes <= 10 * (keyedPerStep + 16384));
  CHECK(editor.animation().curve(param(skeleton, "hips", "ty"))->sampleBuffer() == hipsTy);
  CHECK(hipsTy.use_count() <= owners + 10);  // pointers shared by the snapshots, no copies
}

TEST_CASE("editor sampled: key frames give a sampled curve's ends, sampledRange its span") {
  editor::Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  editor.replaceAnimation(sampledClip(skeleton), {}, "Import");
  const JointIndex knee = *skeleton.findJoint("knee_l");
  CHECK(editor.keyFrames(knee) == std::vector<double>{0.0, kFrames - 1.0});
  CHECK(editor.keyFrames() == std::vector<double>{0.0, kFrames - 1.0});
  const auto range = editor.sampledRange(knee);
  REQUIRE(range.has_value());
  CHECK(range->first == 0.0);
  CHECK(range->second == kFrames - 1.0);
  // After a key edit the curve's keys are listed like any keyed curve's.
  editor.setFrame(5.5);
  editor.keyJoint(knee);
  CHECK(editor.keyFrames(knee).size() == kFrames + 1);
  CHECK_FALSE(editor.sampledRange(knee).has_value());
  CHECK(editor.sampledRange().has_value());  // the other joints are still sampled
}

TEST_CASE("editor sampled: Convert to keys and Reduce keys, each one undo step, on the given joints or all") {
  editor::Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  editor.replaceAnimation(sampledClip(skeleton), {}, "Import");
  const Animation imported = editor.animation();
  const JointIndex spine = *skeleton.findJoint("spine");
  const std::size_t depth = editor.undoDepth();

  const std::vector<JointIndex> one{spine};
  CHECK(editor.convertSampledCurves(one) == skeleton.joint(spine).paramCount());
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Convert to keys spine");
  const int rx = skeleton.joint(spine).eulerParam();
  CHECK_FALSE(editor.animation().curve(rx)->isSampled());
  CHECK(editor.animation().curve(rx)->keyCount() == kFrames);
  CHECK(editor.animation().curve(param(skeleton, "hips", "tx"))->isSampled());
  CHECK(editor.convertSampledCurves(one) == 0);  // nothing sampled left there: no step
  CHECK(editor.undoDepth() == depth + 1);
  const std::vector<JointIndex> two{*skeleton.findJoint("knee_l"), *skeleton.findJoint("knee_r")};
  CHECK(editor.convertSampledCurves(two) == 2);
  CHECK(editor.undoLabel() == "Convert to keys 2 joints");
  editor.undo();

  // Reduce the rest within 0.01 degree and 0.1 mm: far fewer keys, every frame within tolerance.
  const editor::Editor::KeyTolerance tolerance{static_cast<float>(0.01 * 3.14159265358979 / 180.0), 1e-4f};
  const int reduced = editor.convertSampledCurves({}, tolerance);
  CHECK(reduced == skeleton.paramCount() - skeleton.joint(spine).paramCount());
  CHECK(editor.undoDepth() == depth + 2);
  CHECK(editor.undoLabel() == "Reduce keys all joints");
  CHECK_FALSE(editor.sampledRange().has_value());
  std::size_t keys = 0;
  float worstAngle = 0.0f;
  for (const Channel& channel : editor.animation().channels()) {
    if (skeleton.jointOfParam(channel.param) == spine) continue;
    keys += channel.curve.keyCount();
    const Curve& original = *imported.curve(channel.param);
    const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(channel.param));
    const bool length = joint.paramKind(channel.param - joint.firstParam) == ParamKind::Length;
    for (int f = 0; f < kFrames; ++f) {
      const float error = std::abs(channel.curve.evaluate(f) - original.keyValue(static_cast<std::size_t>(f)));
      CHECK((error <= (length ? tolerance.length : tolerance.angle) + 1e-6f));
      if (!length) worstAngle = std::max(worstAngle, error);
    }
  }
  CHECK(keys < static_cast<std::size_t>(reduced) * kFrames / 10);
  CHECK(worstAngle > 0.0f);
  editor.undo();
  editor.undo();
  CHECK(editor.animation() == imported);
}

TEST_CASE("editor sampled: the recovery file keeps sampled curves as samples and restores them exactly") {
  test::TempDir dir;
  editor::Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  editor.replaceAnimation(sampledClip(skeleton), {}, "Import", false);
  editor.setFrame(3.5);
  editor.keyJoint(*skeleton.findJoint("wrist_l"));  // one joint keyed, the rest sampled
  REQUIRE(editor.animationDirty());
  const std::filesystem::path file = dir.path() / "recovery.txt";
  REQUIRE_FALSE(editor::writeRecovery(file, editor).has_value());
  const auto recovery = editor::readRecovery(file);
  REQUIRE(recovery.has_value());
  CHECK(recovery->animationJson.find("\"samples\": [") != std::string::npos);
  const auto animation = io::readAnimation(recovery->animationJson, "recovered", skeleton);
  REQUIRE(animation.ok());
  CHECK(animation.value() == editor.animation());
  CHECK(animation.value().curve(param(skeleton, "knee_l", "angle"))->isSampled());
  CHECK_FALSE(animation.value().curve(param(skeleton, "wrist_l", "rx"))->isSampled());
}
