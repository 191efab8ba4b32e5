// The editor's animation commands: keys at the playhead, scrubbing, auto-key, deleting keys,
// range and rate, and their undo steps.

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>

#include "editor/editor.hpp"
#include "posekit/math/conventions.hpp"
#include "support/anim_rig.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using posekit::editor::Document;
using posekit::editor::Editor;
using test::spec;

namespace {

Editor makeEditor() { return test::makeAnimRigEditor(); }  // the elbow at 0 by default

constexpr int kElbow = test::kAnimElbow;
constexpr int kBallX = test::kAnimBallX;

}  // namespace

TEST_CASE("editor anim: a new document has an empty 24 fps animation from 0 to 48, playhead at 0") {
  const Editor editor = makeEditor();
  CHECK(editor.animation().fps() == 24.0);
  CHECK(editor.animation().start() == 0.0);
  CHECK(editor.animation().end() == 48.0);
  CHECK(editor.animation().channels().empty());
  CHECK(editor.frame() == 0.0);
  CHECK_FALSE(editor.animationDirty());
}

TEST_CASE("editor anim: keys at two frames make the playhead in between sample the cubic curve") {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.2f);
  editor.keyJoint(1);  // elbow
  editor.setFrame(24);
  editor.setParam(kElbow, 1.0f);
  editor.keyJoint(1);
  CHECK(editor.undoLabel() == "Key elbow at 24");
  REQUIRE(editor.animation().curve(kElbow) != nullptr);
  CHECK(editor.animation().curve(kElbow)->keys().size() == 2);
  // Two keys, flat tangents at both ends: the cubic passes through the midpoint halfway.
  editor.setFrame(12);
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.6f).epsilon(1e-6));
  editor.setFrame(0);
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.2f));
  CHECK(editor.keyFrames() == std::vector<double>{0.0, 24.0});
  CHECK(editor.keyFrames(1) == std::vector<double>{0.0, 24.0});
  CHECK(editor.keyFrames(2).empty());  // ball has no keys
  CHECK(editor.animationDirty());
}

TEST_CASE("editor anim: scrubbing moves only animated DOFs and is not an undo step") {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.5f);
  editor.keyJoint(1);
  editor.setParam(kBallX, 0.7f);  // not animated
  const std::size_t depth = editor.undoDepth();
  editor.setFrame(30);
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.5f));  // one key: held
  CHECK(editor.pose().params[kBallX] == doctest::Approx(0.7f));  // untouched
  CHECK(editor.undoDepth() == depth);
  CHECK(editor.frame() == 30.0);
}

TEST_CASE("editor anim: undo and redo of a key restore the animation and the pose") {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.4f);
  editor.keyJoint(1);
  const Animation keyed = editor.animation();
  editor.undo();
  CHECK(editor.animation().channels().empty());
  editor.redo();
  CHECK(editor.animation() == keyed);
}

TEST_CASE("editor anim: keying an existing key changes its value and keeps its interpolation") {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.4f);
  editor.keyJoint(1);
  editor.setParam(kElbow, 0.9f);
  editor.keyJoint(1);
  const Curve* curve = editor.animation().curve(kElbow);
  REQUIRE(curve != nullptr);
  REQUIRE(curve->keys().size() == 1);
  CHECK(curve->keys()[0].value == 0.9f);
  CHECK((curve->keys()[0].interp == Interpolation::Cubic));
}

TEST_CASE("editor anim: with auto-key an edit keys its DOF at the playhead in the same undo step") {
  Editor editor = makeEditor();
  editor.setAutoKey(true);
  editor.setFrame(10);
  editor.setParam(kElbow, 1.2f);
  REQUIRE(editor.animation().curve(kElbow) != nullptr);
  CHECK(editor.animation().curve(kElbow)->keys()[0].frame == 10.0);
  CHECK(editor.animation().curve(kBallX) == nullptr);  // only the edited DOF
  editor.undo();  // one step takes back value and key
  CHECK(editor.pose().params[kElbow] == 0.0f);
  CHECK(editor.animation().channels().empty());

  // A drag keys its end value once, when it ends.
  editor.beginDrag("Set elbow.angle");
  editor.dragParam(kElbow, 0.3f);
  editor.dragParam(kElbow, 0.6f);
  CHECK(editor.animation().channels().empty());
  editor.endDrag();
  REQUIRE(editor.animation().curve(kElbow) != nullptr);
  CHECK(editor.animation().curve(kElbow)->keys()[0].value == 0.6f);
}

TEST_CASE("editor anim: key all keys every DOF; delete removes one key and then the curve") {
  Editor editor = makeEditor();
  editor.setFrame(5);
  editor.keyAll();
  CHECK(editor.animation().channels().size() == 4);  // elbow + ball's three angles
  CHECK(editor.deleteKey(kElbow, 5.0));
  CHECK(editor.animation().curve(kElbow) == nullptr);
  CHECK(editor.undoLabel() == "Delete key elbow.angle at 5");
  CHECK_FALSE(editor.deleteKey(kElbow, 5.0));
  CHECK_FALSE(editor.deleteKey(kBallX, 6.0));
}

TEST_CASE("editor anim: frame rate and range are undo steps; saving clears the dirty flag") {
  Editor editor = makeEditor();
  editor.setFps(30);
  editor.setRange(10, 90);
  CHECK(editor.animation().fps() == 30.0);
  CHECK(editor.animation().start() == 10.0);
  CHECK(editor.animation().end() == 90.0);
  CHECK(editor.animationDirty());
  editor.setFps(-1);        // refused
  editor.setRange(50, 40);  // refused
  CHECK(editor.animation().fps() == 30.0);
  CHECK(editor.animation().end() == 90.0);
  editor.markAnimationSaved("walk.json");
  CHECK_FALSE(editor.animationDirty());
  CHECK(editor.document().animationPath == "walk.json");
  editor.undo();
  CHECK(editor.animation().start() == 0.0);
  CHECK(editor.animationDirty());
}

TEST_CASE("editor anim: an animation restored from recovery keeps its file name but stays unsaved") {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.4f);
  editor.keyJoint(1);
  const Animation keyed = editor.animation();
  Editor fresh = makeEditor();
  fresh.replaceAnimation(keyed, "wave.json", "Recover animation", false);
  CHECK(fresh.animation() == keyed);
  CHECK(fresh.document().animationPath == "wave.json");
  CHECK(fresh.animationDirty());
  fresh.replaceAnimation(keyed, "wave.json", "Open wave.json");
  CHECK_FALSE(fresh.animationDirty());
}

namespace {

// Keys elbow and ball at frames 0 and 10 (elbow 0.2 then 0.8).
Editor keyedEditor() {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.2f);
  editor.keyAll();
  editor.setFrame(10);
  editor.setParam(kElbow, 0.8f);
  editor.keyAll();
  return editor;
}

std::vector<double> framesOf(const Editor& editor, int param) {
  std::vector<double> frames;
  for (const Key& key : editor.animation().curve(param)->keys()) frames.push_back(key.frame);
  return frames;
}

}  // namespace

TEST_CASE("editor anim: moving a joint's key column moves only that joint's keys, as one step") {
  Editor editor = keyedEditor();
  CHECK(editor.moveKeys(1, 10, 20));  // elbow only
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 20});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0, 10});
  CHECK(editor.animation().curve(kElbow)->keys()[1].value == 0.8f);  // the key keeps its value
  editor.undo();
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 10});
  CHECK_FALSE(editor.moveKeys(1, 10, 0));  // frame 0 holds a key already
  CHECK_FALSE(editor.moveKeys(1, 5, 6));   // no key at 5
  CHECK(editor.moveKeys(std::nullopt, 0, 3));  // every DOF's column
  CHECK(framesOf(editor, kElbow) == std::vector<double>{3, 10});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{3, 10});
}

TEST_CASE("editor anim: a key column's interpolation and deletion, and copy then paste at another frame") {
  Editor editor = keyedEditor();
  CHECK(editor.setKeyInterpolation(1, 0, Interpolation::Step));
  CHECK((editor.animation().curve(kElbow)->keys()[0].interp == Interpolation::Step));
  CHECK((editor.animation().curve(kBallX)->keys()[0].interp == Interpolation::Cubic));
  editor.setFrame(5);
  CHECK(editor.pose().params[kElbow] == 0.2f);  // a step holds the first key's value

  CHECK(editor.copyKeys(1, 10));
  CHECK(editor.pasteKeys(30));
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 10, 30});
  CHECK(editor.animation().curve(kElbow)->keys()[2].value == 0.8f);
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0, 10});  // only the copied joint

  CHECK(editor.deleteKeys(std::nullopt, 10));
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 30});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0});
  CHECK_FALSE(editor.deleteKeys(std::nullopt, 10));
  CHECK_FALSE(editor.copyKeys(1, 17));  // nothing there
}

TEST_CASE("editor anim: setKey edits one key's value, frame, interpolation and handles as one step") {
  Editor editor = keyedEditor();
  Key key = editor.animation().curve(kElbow)->keys()[1];  // frame 10, 0.8
  key.value = 0.5f;
  key.frame = 14;
  key.interp = Interpolation::Bezier;
  key.out = Handle{2.0, 0.1f};
  CHECK(editor.setKey(kElbow, 1, key));
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 14});
  CHECK(editor.animation().curve(kElbow)->keys()[1] == key);
  CHECK(editor.undoLabel() == "Edit key elbow.angle at 14");
  key.frame = 0;  // onto the other key
  CHECK_FALSE(editor.setKey(kElbow, 1, key));
  CHECK_FALSE(editor.setKey(kElbow, 5, key));  // no such key
  editor.undo();
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 10});
  CHECK(editor.animation().curve(kElbow)->keys()[1].value == 0.8f);
}

TEST_CASE("editor anim: keys selected across curves are deleted together, as one step") {
  Editor editor = keyedEditor();  // elbow 0.2 at 0, 0.8 at 10; ball's DOFs at 0 and 10
  const std::size_t depth = editor.undoDepth();
  const std::vector<posekit::editor::KeyRef> keys{{kElbow, 10}, {kBallX, 0}, {kBallX, 10}, {kBallX + 1, 5}};  // the last is not there
  CHECK(editor.deleteCurveKeys(keys));
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Delete 3 keys");
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0});
  CHECK(editor.animation().curve(kBallX) == nullptr);  // both its keys gone: no curve
  CHECK(framesOf(editor, kBallX + 1) == std::vector<double>{0, 10});  // not selected: stays
  CHECK_FALSE(editor.deleteCurveKeys(std::vector<posekit::editor::KeyRef>{{kElbow, 7}}));  // nothing there
  CHECK(editor.undoDepth() == depth + 1);
  editor.undo();
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 10});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0, 10});
}

TEST_CASE("editor anim: keys selected across curves move together by frames and values, as one step") {
  Editor editor = keyedEditor();  // elbow 0.2 at 0, 0.8 at 10; ball's DOFs at 0 and 10
  const float ballX10 = editor.animation().curve(kBallX)->keys()[1].value;
  const std::size_t depth = editor.undoDepth();
  const std::vector<posekit::editor::KeyRef> keys{{kElbow, 10}, {kBallX, 10}};
  const std::vector<float> dvalues{-0.1f, 0.25f};
  CHECK(editor.moveCurveKeys(keys, 4.0, dvalues));
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Move 2 keys");
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 14});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0, 14});
  CHECK(framesOf(editor, kBallX + 1) == std::vector<double>{0, 10});  // not selected: stays
  CHECK(editor.animation().curve(kElbow)->keys()[1].value == doctest::Approx(0.7f));
  CHECK(editor.animation().curve(kElbow)->keys()[0].value == 0.2f);
  CHECK(editor.animation().curve(kBallX)->keys()[1].value == doctest::Approx(ballX10 + 0.25f));
  editor.setFrame(14);
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.7f));  // the pose follows at the playhead
  editor.undo();
  CHECK(framesOf(editor, kElbow) == std::vector<double>{0, 10});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0, 10});
  CHECK(editor.animation().curve(kElbow)->keys()[1].value == 0.8f);
  // A key named twice moves once; a fractional move is allowed.
  const std::vector<posekit::editor::KeyRef> twice{{kElbow, 0}, {kElbow, 0}};
  CHECK(editor.moveCurveKeys(twice, -2.5, std::vector<float>{0.0f, 0.0f}));
  CHECK(framesOf(editor, kElbow) == std::vector<double>{-2.5, 10});
  CHECK(editor.undoLabel() == "Move 2 keys");
}

TEST_CASE("editor anim: moving selected keys refuses collisions and missing keys, changing nothing") {
  Editor editor = keyedEditor();
  editor.setFrame(20);
  editor.setParam(kElbow, 1.0f);
  editor.keyJoint(1);  // elbow keys at 0, 10, 20
  const posekit::Animation before = editor.animation();
  const std::size_t depth = editor.undoDepth();
  using posekit::editor::KeyRef;
  const auto refuse = [&](std::vector<KeyRef> keys, double dframe) {
    CHECK_FALSE(editor.moveCurveKeys(keys, dframe, std::vector<float>(keys.size(), 0.1f)));
    CHECK(editor.animation() == before);
    CHECK(editor.undoDepth() == depth);
  };
  refuse({{kElbow, 0}}, 10.0);                 // onto the key at 10
  refuse({{kElbow, 0}, {kElbow, 10}}, 10.0);   // 10 lands on the unmoved 20
  refuse({{kElbow, 5}}, 1.0);                  // no key at 5
  refuse({{kElbow, 10}, {kBallX, 7}}, 1.0);    // one of them missing: the other does not move either
  refuse({{kElbow, 10}}, std::numeric_limits<double>::quiet_NaN());
  CHECK_FALSE(editor.moveCurveKeys(std::vector<KeyRef>{}, 1.0, std::vector<float>{}));
  CHECK_FALSE(editor.moveCurveKeys(std::vector<KeyRef>{{kElbow, 10}}, 0.0, std::vector<float>{0.0f}));  // no change
  CHECK_FALSE(editor.moveCurveKeys(std::vector<KeyRef>{{kElbow, 10}}, 0.0,
                                   std::vector<float>{std::numeric_limits<float>::infinity()}));
  CHECK_THROWS_AS(editor.moveCurveKeys(std::vector<KeyRef>{{kElbow, 10}}, 1.0, std::vector<float>{}), std::invalid_argument);
  CHECK(editor.animation() == before);
  // All three together by 10 frames: no collision, since each lands where none stays.
  CHECK(editor.moveCurveKeys(std::vector<KeyRef>{{kElbow, 0}, {kElbow, 10}, {kElbow, 20}}, 10.0, std::vector<float>(3, 0.0f)));
  CHECK(framesOf(editor, kElbow) == std::vector<double>{10, 20, 30});
}

TEST_CASE("editor anim: a DOF row's column edits touch only that DOF") {
  Editor editor = keyedEditor();  // ball's rx, ry, rz keyed at 0 and 10
  constexpr int kBallY = kBallX + 1;
  CHECK(editor.keyFrames(2, kBallY) == std::vector<double>{0, 10});
  CHECK(editor.moveKeys(2, 10, 15, kBallY));
  CHECK(framesOf(editor, kBallY) == std::vector<double>{0, 15});
  CHECK(framesOf(editor, kBallX) == std::vector<double>{0, 10});  // its sibling DOF stays
  CHECK(editor.setKeyInterpolation(2, 0, Interpolation::Linear, kBallY));
  CHECK((editor.animation().curve(kBallY)->keys()[0].interp == Interpolation::Linear));
  CHECK((editor.animation().curve(kBallX)->keys()[0].interp == Interpolation::Cubic));
  CHECK(editor.deleteKeys(2, 15, kBallY));
  CHECK(framesOf(editor, kBallY) == std::vector<double>{0});
  CHECK(editor.keyFrames(2) == std::vector<double>{0, 10});
}

TEST_CASE("editor anim: undo keeps one animation copy a step, and drops the oldest steps past its memory limit") {
  auto skeleton = std::make_shared<const Skeleton>(
      test::build({spec("root", std::nullopt, JointType::Fixed),
                   test::withLimit(spec("elbow", "root", JointType::Revolute, {0.3f, 0, 0}), 0, 0.0f, 2.5f, 0.0f)},
                  "clip-rig"));
  // An imported clip's shape: a key on every frame.
  Animation animation(*skeleton, 120.0, 0.0, 19999.0);
  std::vector<Key> keys;
  for (int f = 0; f < 20000; ++f) keys.push_back(Key{static_cast<double>(f), 0.001f * static_cast<float>(f % 1000), Interpolation::Linear, {}, {}});
  animation.setCurve(kElbow, Curve(std::move(keys)));
  Editor editor(Document{skeleton, "clip.bvh", defaultPose(*skeleton), {}, animation, {}});

  std::vector<Animation> states{editor.animation()};
  editor.setParam(kElbow, 0.5f);
  editor.keyJoint(1);
  states.push_back(editor.animation());
  const std::size_t oneCopy = editor.undoBytes();
  CHECK(oneCopy > 20000 * sizeof(Key));  // the step holds the keyed animation
  CHECK(oneCopy < 2 * 20000 * (sizeof(Key) + 12));  // and only one copy of it

  editor.setUndoMemoryLimit(3 * oneCopy + oneCopy / 2);
  for (int i = 1; i < 10; ++i) {
    editor.setFrame(100.0 * i);
    editor.setParam(kElbow, 0.1f * static_cast<float>(i) + 0.05f);  // a pose step: no animation copy
    states.push_back(editor.animation());
    editor.keyJoint(1);  // a key step: one copy
    states.push_back(editor.animation());
  }
  // 19 steps were made; the pose steps cost nothing, and three key steps fit the limit.
  const std::size_t depth = editor.undoDepth();
  CHECK(depth >= 5);
  CHECK(depth <= 7);
  CHECK(editor.undoBytes() <= 3 * oneCopy + oneCopy / 2);
  // What is kept still undoes exactly, newest first; then there is nothing more to undo.
  for (std::size_t d = 1; d <= depth; ++d) {
    editor.undo();
    CHECK(editor.animation() == states[states.size() - 1 - d]);
  }
  CHECK_FALSE(editor.canUndo());
  editor.redo();
  CHECK(editor.animation() == states[states.size() - depth]);
}

TEST_CASE("editor: a mimic joint follows its leader through every edit, and through undo") {
  JointSpec follower = spec("follower", "root", JointType::Revolute, {0, 0.1f, 0});
  follower.mimic = MimicSpec{"elbow", -0.5f, 0.2f};
  auto skeleton = std::make_shared<const Skeleton>(
      test::build({spec("root", std::nullopt, JointType::Fixed), spec("elbow", "root", JointType::Revolute, {0.3f, 0, 0}),
                   follower},
                  "mimic-rig"));
  Editor editor(Document{skeleton, "rig.json", defaultPose(*skeleton), {}, std::nullopt, {}});
  const int elbow = skeleton->joint(*skeleton->findJoint("elbow")).firstParam;
  const int follows = skeleton->joint(*skeleton->findJoint("follower")).firstParam;
  editor.setParam(elbow, 1.0f);
  CHECK(editor.pose().params[static_cast<std::size_t>(follows)] == doctest::Approx(-0.5 * 1.0 + 0.2));
  editor.setParam(follows, 3.0f);  // a follower cannot be set on its own
  CHECK(editor.pose().params[static_cast<std::size_t>(follows)] == doctest::Approx(-0.3));
  editor.setParam(elbow, 0.4f);
  editor.undo();
  CHECK(editor.pose().params[static_cast<std::size_t>(follows)] == doctest::Approx(-0.3));
}
