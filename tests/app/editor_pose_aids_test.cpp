// The editor's pose aids: Randomize (one undo step, its scope, locks), Ignore limits (edits past
// the limits while on, clamped as before while off, values left outside shown by outOfLimits).

#include <cmath>
#include <limits>
#include <memory>

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "editor/editor.hpp"
#include "editor/manipulate.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/pose/randomize.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using posekit::editor::Document;
using posekit::editor::Editor;
using test::spec;

namespace {

// root (free, unlimited) > arm (revolute [0, 2], default 0.5) > hand (spherical, every angle in
// [-1, 1]) > finger (revolute [-0.5, 0.5], mimic 0.5 x arm); root > leg (revolute [-1, 1]).
Skeleton makeRig() {
  JointSpec hand = spec("hand", "arm", JointType::Spherical, {0, 0.3f, 0});
  for (int p = 0; p < 3; ++p) hand.limits[p] = ParamLimit{-1.0f, 1.0f, 0.0f};
  JointSpec finger = test::withLimit(spec("finger", "hand", JointType::Revolute, {0, 0.1f, 0}), 0, -0.5f, 0.5f);
  finger.mimic = MimicSpec{"arm", 0.5f, 0.0f};
  return test::build({spec("root", std::nullopt, JointType::Free),
                      test::withLimit(spec("arm", "root", JointType::Revolute, {0.2f, 0, 0}), 0, 0.0f, 2.0f, 0.5f), hand, finger,
                      test::withLimit(spec("leg", "root", JointType::Revolute, {0, -0.2f, 0}), 0, -1.0f, 1.0f)});
}

Editor makeEditor() {
  auto skeleton = std::make_shared<const Skeleton>(makeRig());
  Pose pose = defaultPose(*skeleton);
  return Editor(Document{skeleton, "rig.json", std::move(pose), {}, std::nullopt, {}});
}

JointIndex joint(const Editor& editor, const char* name) { return *editor.skeleton().findJoint(name); }
int param(const Editor& editor, const char* name, int dof = 0) { return editor.skeleton().joint(joint(editor, name)).firstParam + dof; }

}  // namespace

TEST_CASE("editor: randomize a subtree is one undo step named after scope and seed; undo restores") {
  Editor editor = makeEditor();
  const Pose start = editor.pose();
  REQUIRE(editor.randomize(42, joint(editor, "arm"), true));
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "Randomize arm and below (seed 42)");
  // The same values as the core sampler gives for that scope (checked against an independent
  // reference in tests/core/randomize_test.cpp), and nothing outside the subtree moves.
  Pose expected = start;
  randomizePose(editor.skeleton(), 42, randomizeScope(editor.skeleton(), joint(editor, "arm"), true), expected);
  CHECK(editor.pose() == expected);
  CHECK(editor.pose().params[param(editor, "leg")] == start.params[param(editor, "leg")]);
  for (int t = 0; t < 6; ++t) CHECK(editor.pose().params[t] == start.params[t]);
  CHECK(editor.pose().params[param(editor, "hand", 1)] != start.params[param(editor, "hand", 1)]);
  CHECK(withinLimits(editor.skeleton(), editor.pose()));
  CHECK(editor.pose().params[param(editor, "finger")] == doctest::Approx(0.5f * editor.pose().params[param(editor, "arm")]));

  editor.undo();
  CHECK(editor.pose() == start);
  editor.redo();
  CHECK(editor.pose() == expected);

  // The same seed from the same start gives the same pose again.
  editor.undo();
  REQUIRE(editor.randomize(42, joint(editor, "arm"), true));
  CHECK(editor.pose() == expected);
}

TEST_CASE("editor: randomize one joint or the figure; locks keep values without shifting the draws") {
  Editor editor = makeEditor();
  REQUIRE(editor.randomize(7, joint(editor, "hand"), false));
  CHECK(editor.undoLabel() == "Randomize hand (seed 7)");
  CHECK(editor.pose().params[param(editor, "arm")] == 0.5f);

  Editor locked = makeEditor();
  Editor free = makeEditor();
  locked.setLocked(param(locked, "arm"), true);
  REQUIRE(locked.randomize(9, std::nullopt, false));
  REQUIRE(free.randomize(9, std::nullopt, false));
  CHECK(locked.undoLabel() == "Randomize all (seed 9)");
  CHECK(locked.pose().params[param(locked, "arm")] == 0.5f);
  for (int p = 0; p < locked.skeleton().paramCount(); ++p) {
    if (p == param(locked, "arm") || p == param(locked, "finger")) continue;
    CAPTURE(p);
    CHECK(locked.pose().params[p] == free.pose().params[p]);
  }

  // A fixed-only or fully locked scope changes nothing and records nothing.
  Editor none = makeEditor();
  none.setLocked(param(none, "leg"), true);
  const Pose before = none.pose();
  CHECK_FALSE(none.randomize(3, joint(none, "leg"), false));
  for (int p = 0; p < none.skeleton().paramCount(); ++p) {
    CAPTURE(p);
    CHECK(none.pose().params[p] == before.params[p]);
  }
  CHECK(none.undoDepth() == 0);
}

TEST_CASE("editor: with ignore limits on, edits and drags keep values past the limits") {
  Editor editor = makeEditor();
  const int arm = param(editor, "arm"), leg = param(editor, "leg");
  CHECK_FALSE(editor.ignoreLimits());
  editor.setParam(arm, 3.0f);
  CHECK(editor.pose().params[arm] == 2.0f);  // off: clamped as always
  CHECK_FALSE(editor.outOfLimits(arm));

  editor.setIgnoreLimits(true);
  editor.setParam(arm, 3.0f);
  CHECK(editor.pose().params[arm] == 3.0f);
  CHECK(editor.outOfLimits(arm));
  CHECK(editor.jointOutOfLimits(joint(editor, "arm")));
  CHECK_FALSE(editor.jointOutOfLimits(joint(editor, "leg")));
  // The mimic finger follows, unclamped (1.5 is past its 0.5).
  CHECK(editor.pose().params[param(editor, "finger")] == doctest::Approx(1.5f));
  CHECK(editor.outOfLimits(param(editor, "finger")));

  // A drag (a slider's, or the gizmo's whole-pose drag) too; a NaN still becomes the default.
  editor.dragParam(leg, -4.0f);
  editor.endDrag();
  CHECK(editor.pose().params[leg] == -4.0f);
  Pose next = editor.pose();
  next.params[param(editor, "hand", 2)] = 2.5f;
  editor.dragPose(next);
  editor.endDrag();
  CHECK(editor.pose().params[param(editor, "hand", 2)] == 2.5f);
  CHECK(editor.jointOutOfLimits(joint(editor, "hand")));
  editor.setParam(leg, std::numeric_limits<float>::quiet_NaN());
  CHECK(editor.pose().params[leg] == 0.0f);

  // Randomize stays within limits even with them ignored.
  editor.setIgnoreLimits(true);
  REQUIRE(editor.randomize(5, joint(editor, "leg"), false));
  CHECK(std::abs(editor.pose().params[leg]) <= 1.0f);
}

TEST_CASE("editor: turning ignore limits off keeps values left outside until they are edited") {
  Editor editor = makeEditor();
  const int arm = param(editor, "arm"), leg = param(editor, "leg"), handY = param(editor, "hand", 1);
  editor.setIgnoreLimits(true);
  editor.setParam(arm, 3.0f);
  editor.setParam(handY, -1.5f);
  editor.setIgnoreLimits(false);
  CHECK(editor.pose().params[arm] == 3.0f);
  CHECK(editor.outOfLimits(arm));

  // An edit of another DOF clamps only that one.
  editor.setParam(leg, 5.0f);
  CHECK(editor.pose().params[leg] == 1.0f);
  CHECK(editor.pose().params[arm] == 3.0f);
  CHECK(editor.pose().params[handY] == -1.5f);
  CHECK(editor.pose().params[param(editor, "finger")] == doctest::Approx(1.5f));
  Pose next = editor.pose();
  next.params[param(editor, "hand", 0)] = 0.25f;
  editor.dragPose(next);
  editor.endDrag();
  CHECK(editor.pose().params[handY] == -1.5f);
  CHECK(editor.pose().params[param(editor, "hand", 0)] == 0.25f);

  // Editing it clamps it, and its mimic follows the clamped value.
  editor.setParam(arm, 2.5f);
  CHECK(editor.pose().params[arm] == 2.0f);
  CHECK_FALSE(editor.outOfLimits(arm));
  CHECK(editor.pose().params[param(editor, "finger")] == doctest::Approx(0.5f));
  // A joint reset brings the hand back inside; nothing is outside any more.
  editor.resetJoint(joint(editor, "hand"));
  for (int p = 0; p < editor.skeleton().paramCount(); ++p) CHECK_FALSE(editor.outOfLimits(p));

  // Undo puts the out-of-limit values back exactly.
  while (editor.canUndo()) editor.undo();
  editor.redo();
  CHECK(editor.pose().params[arm] == 3.0f);

  // A new document starts with limits on.
  editor.setIgnoreLimits(true);
  editor.replaceDocument(Document{std::make_shared<const Skeleton>(makeRig()), "rig.json", defaultPose(makeRig()), {}, std::nullopt, {}});
  CHECK_FALSE(editor.ignoreLimits());
}

TEST_CASE("editor: the gizmo's and R's rotation reach past the limits only when asked") {
  Editor editor = makeEditor();
  const Skeleton& skeleton = editor.skeleton();
  FkBuffers buffers(skeleton);
  computeForwardKinematics(skeleton, editor.pose(), buffers);
  const int arm = param(editor, "arm");
  // A 2 rad turn about the arm's own axis (z; the root at rest, so its rest frame is the world's)
  // from 0.5: 2.5, past its maximum 2.
  const glm::mat3 turn(glm::rotate(glm::mat4(1.0f), 2.0f, glm::vec3(0, 0, 1)));
  const Pose clamped = editor::rotateJoint(skeleton, buffers.world, editor.pose(), joint(editor, "arm"), turn);
  const Pose free = editor::rotateJoint(skeleton, buffers.world, editor.pose(), joint(editor, "arm"), turn, false);
  CHECK(clamped.params[arm] == doctest::Approx(2.0f));
  CHECK(free.params[arm] == doctest::Approx(2.5f));
  // Through the editor's drag: kept with limits ignored, clamped again with them on.
  editor.setIgnoreLimits(true);
  editor.dragPose(free);
  editor.endDrag();
  CHECK(editor.pose().params[arm] == doctest::Approx(2.5f));
  CHECK(editor.outOfLimits(arm));
  const Pose translated = editor::translateJoint(skeleton, buffers.world, editor.pose(), joint(editor, "root"), {9, 0, 0}, false);
  CHECK(translated.params[0] == doctest::Approx(9.0f));  // the root is unlimited: the same either way
}

TEST_CASE("editor: scrubbing keeps an unanimated DOF left outside its limits, and clamps keyed values unless ignored") {
  Editor editor = makeEditor();
  const int arm = param(editor, "arm"), leg = param(editor, "leg");
  editor.setIgnoreLimits(true);
  editor.setParam(arm, 3.0f);  // outside [0, 2], not animated
  editor.setAutoKey(true);
  editor.setFrame(0);
  editor.setParam(leg, 1.5f);  // outside [-1, 1], keyed at 0 and 10
  editor.setFrame(10);
  editor.setParam(leg, 1.8f);
  editor.setAutoKey(false);
  editor.setIgnoreLimits(false);

  editor.setFrame(5);
  CHECK(editor.pose().params[arm] == 3.0f);  // left alone by the curves: kept
  CHECK(editor.pose().params[leg] == 1.0f);  // sampled: clamped with limits on
  editor.setIgnoreLimits(true);
  editor.setFrame(6);
  CHECK(editor.pose().params[leg] > 1.5f);  // ignored: the curve between its keys as it is
  CHECK(editor.pose().params[leg] < 1.8f);
  CHECK(editor.pose().params[arm] == 3.0f);
}
