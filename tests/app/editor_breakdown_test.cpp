// The editor's breakdown and push / relax: one undo step each (slider drags too), Esc's cancel,
// locks, auto-key keying the blended joints at the playhead, and the reason when the playhead
// is not between two keys.

#include <memory>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "editor/editor.hpp"
#include "support/anim_rig.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using posekit::editor::Document;
using posekit::editor::Editor;
using test::spec;

namespace {

Editor makeEditor() { return test::makeAnimRigEditor(0.1f); }  // the elbow at 0.1 rad by default

constexpr JointIndex kElbowJoint = test::kAnimElbowJoint, kBallJoint = test::kAnimBallJoint;
constexpr int kElbow = test::kAnimElbow;
constexpr int kBallX = test::kAnimBallX;

// The elbow keyed 0.2 at frame 0 and 1.2 at frame 20, the ball's rz 0 and 0.8 there; playhead at 5.
Editor keyedEditor() {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 0.2f);
  editor.keyAll();
  editor.setFrame(20);
  editor.setParam(kElbow, 1.2f);
  editor.setParam(kBallX + 2, 0.8f);
  editor.keyAll();
  editor.setFrame(5);
  return editor;
}

const std::vector<JointIndex> kElbowOnly{kElbowJoint};

}  // namespace

TEST_CASE("editor breakdown: sets the joints to the blend of their keys, as one undo step") {
  Editor editor = keyedEditor();
  const Pose sampled = editor.pose();  // what the curves give at frame 5
  REQUIRE(editor.canBreakdown({}));
  CHECK(editor.breakdown(0.5f, kElbowOnly));
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.7f));
  CHECK(editor.pose().params[kBallX + 2] == sampled.params[kBallX + 2]);  // not in the scope
  CHECK(editor.undoLabel() == "Breakdown 50 % elbow");
  editor.undo();
  CHECK(editor.pose() == sampled);
  editor.redo();
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.7f));
  // Every joint: 0 % is the previous key, 100 % the next.
  CHECK(editor.breakdown(1.0f, {}));
  CHECK(editor.pose().params[kElbow] == 1.2f);
  CHECK(editor.pose().params[kBallX + 2] == 0.8f);
  CHECK(editor.undoLabel() == "Breakdown 100 % all joints");
  CHECK(editor.breakdown(0.0f, {}));
  CHECK(editor.pose().params[kElbow] == 0.2f);
  CHECK(editor.pose().params[kBallX + 2] == 0.0f);
  // The keys themselves are untouched without auto-key.
  CHECK(editor.animation().curve(kElbow)->keys().size() == 2);
}

TEST_CASE("editor breakdown: a slider drag is live, one undo step, and Esc puts the values back") {
  Editor editor = keyedEditor();
  const Pose sampled = editor.pose();
  const std::size_t depth = editor.undoDepth();
  editor.beginDrag("Breakdown");
  editor.dragBreakdown(0.25f, kElbowOnly);
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.45f));
  editor.dragBreakdown(1.5f, kElbowOnly);  // overshoot: 0.2 + 1.5 * 1.0
  CHECK(editor.pose().params[kElbow] == doctest::Approx(1.7f));
  editor.dragBreakdown(-0.5f, kElbowOnly);  // -0.3 is below the limit 0
  CHECK(editor.pose().params[kElbow] == 0.0f);
  editor.dragBreakdown(0.75f, kElbowOnly);
  editor.endDrag();
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Breakdown 75 % elbow");
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.95f));
  editor.undo();
  CHECK(editor.pose() == sampled);

  editor.dragBreakdown(0.9f, kElbowOnly);  // starts a drag by itself
  CHECK(editor.dragging());
  editor.cancelDrag();
  CHECK(editor.pose() == sampled);
  CHECK(editor.undoDepth() == depth);
}

TEST_CASE("editor breakdown: with auto-key the result keys at the playhead, every DOF of the blended joints") {
  Editor editor = keyedEditor();
  editor.setAutoKey(true);
  CHECK(editor.breakdown(0.5f, std::vector<JointIndex>{kBallJoint}));
  for (int a = 0; a < 3; ++a) {
    CAPTURE(a);
    const Curve* curve = editor.animation().curve(kBallX + a);
    REQUIRE(curve != nullptr);
    REQUIRE(curve->keys().size() == 3);
    CHECK(curve->keys()[1].frame == 5.0);
    CHECK(curve->keys()[1].value == editor.pose().params[kBallX + a]);  // rx, ry (0 both sides) keyed too
  }
  CHECK(editor.pose().params[kBallX + 2] == doctest::Approx(0.4f));
  CHECK(editor.animation().curve(kElbow)->keys().size() == 2);  // the elbow was not in the scope
  editor.undo();  // the keys go with the pose, one step
  CHECK(editor.animation().curve(kBallX + 2)->keys().size() == 2);

  // The new key at 5 is the one a breakdown there replaces: it blends 0 and 20 again.
  editor.redo();
  editor.setFrame(5);
  CHECK(editor.breakdown(1.0f, std::vector<JointIndex>{kBallJoint}));
  CHECK(editor.animation().curve(kBallX + 2)->keys().size() == 3);
  CHECK(editor.animation().curve(kBallX + 2)->keys()[1].value == 0.8f);

  // A drag keys once, at its end.
  editor.setFrame(10);
  editor.dragBreakdown(0.3f, kElbowOnly);
  editor.dragBreakdown(0.6f, kElbowOnly);
  CHECK(editor.animation().curve(kElbow)->keys().size() == 2);
  editor.endDrag();
  REQUIRE(editor.animation().curve(kElbow)->keys().size() == 3);
  CHECK(editor.animation().curve(kElbow)->keys()[1].frame == 10.0);
  CHECK(editor.animation().curve(kElbow)->keys()[1].value == doctest::Approx(0.2f + 0.6f * 1.0f));
}

TEST_CASE("editor breakdown: refused with the reason when the playhead is not between two keys, and locks hold") {
  Editor editor = keyedEditor();
  std::string why;
  editor.setFrame(25);
  CHECK_FALSE(editor.canBreakdown(kElbowOnly, &why));
  CHECK(why == "No key of elbow before and after frame 25: a breakdown blends the keys either side of the playhead");
  CHECK_FALSE(editor.breakdown(0.5f, kElbowOnly));
  editor.setFrame(0);
  CHECK_FALSE(editor.canBreakdown({}, &why));
  CHECK(why == "No key of any joint before and after frame 0: a breakdown blends the keys either side of the playhead");
  Editor fresh = makeEditor();
  CHECK_FALSE(fresh.canBreakdown({}));

  editor.setFrame(10);
  const float before = editor.pose().params[kElbow];
  editor.setLocked(kElbow, true);
  CHECK(editor.breakdown(1.0f, {}));  // the ball moves, the locked elbow stays
  CHECK(editor.pose().params[kElbow] == before);
  CHECK(editor.pose().params[kBallX + 2] == 0.8f);
}

TEST_CASE("editor push/relax: 1 changes nothing, 0 is the rest pose, one undo step") {
  Editor editor = makeEditor();
  editor.setParam(kElbow, 1.1f);
  editor.setParam(kBallX, 0.6f);
  const Pose posed = editor.pose();
  const std::size_t depth = editor.undoDepth();
  CHECK_FALSE(editor.pushRelax(1.0f, {}));
  CHECK(editor.pose() == posed);
  CHECK(editor.undoDepth() == depth);
  CHECK(editor.pushRelax(0.5f, kElbowOnly));
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.6f));  // halfway to the default 0.1
  CHECK(editor.pose().params[kBallX] == 0.6f);
  CHECK(editor.undoLabel() == "Relax 50 % elbow");
  editor.undo();
  CHECK(editor.pushRelax(1.5f, kElbowOnly));
  CHECK(editor.pose().params[kElbow] == doctest::Approx(1.6f));
  CHECK(editor.undoLabel() == "Push 150 % elbow");
  CHECK(editor.pushRelax(0.0f, {}));
  CHECK(editor.pose() == defaultPose(editor.skeleton()));
  // A drag from the values it started with, cancelled by Esc.
  editor.undo();
  const Pose pushed = editor.pose();
  editor.dragPushRelax(0.2f, {});
  editor.dragPushRelax(1.2f, {});
  CHECK(editor.pose().params[kElbow] == doctest::Approx(0.1f + 1.2f * 1.5f));
  editor.cancelDrag();
  CHECK(editor.pose() == pushed);
}

TEST_CASE("editor breakdown: with Ignore limits an overshoot keeps what it reaches") {
  Editor editor = keyedEditor();
  editor.setIgnoreLimits(true);
  CHECK(editor.breakdown(-0.5f, kElbowOnly));  // 0.2 - 0.5 * 1.0, below the limit 0
  CHECK(editor.pose().params[kElbow] == doctest::Approx(-0.3f));
  CHECK(editor.outOfLimits(kElbow));
  editor.setIgnoreLimits(false);
  // Limits on again: -0.2 is clamped to 0. (The same -0.3 would be no change, and the editor
  // clamps only what an edit changes.)
  CHECK(editor.breakdown(-0.4f, kElbowOnly));
  CHECK(editor.pose().params[kElbow] == 0.0f);
}
