// The editor's state and commands (no UI): selection, edits and their undo steps, drags, locks,
// resets, the dirty flag, the clipboard and alternate Euler angles.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include "editor/editor.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/pose/pose.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using posekit::editor::Document;
using posekit::editor::Editor;
using test::spec;

namespace {

// root (free, unlimited); elbow_l and elbow_r (revolute, [0, 2.5], default 0.5); ball and ball2
// (spherical XYZ, unlimited); cup (spherical, every angle in [-1, 1]); slide (prismatic,
// [-0.1, 0.2], default 0.05).
Skeleton makeRig(std::string name = "small") {
  JointSpec cup = spec("cup", "root", JointType::Spherical, {0, 0.3f, 0});
  for (int p = 0; p < 3; ++p) cup.limits[p] = ParamLimit{-1.0f, 1.0f, 0.0f};
  return test::build({spec("root", std::nullopt, JointType::Free),
                      test::withLimit(spec("elbow_l", "root", JointType::Revolute, {0.2f, 0, 0}), 0, 0.0f, 2.5f, 0.5f),
                      test::withLimit(spec("elbow_r", "root", JointType::Revolute, {-0.2f, 0, 0}), 0, 0.0f, 2.5f, 0.5f),
                      spec("ball", "root", JointType::Spherical, {0, 0.1f, 0}),
                      spec("ball2", "ball", JointType::Spherical, {0, 0.1f, 0}), cup,
                      test::withLimit(spec("slide", "root", JointType::Prismatic, {0, 0, 0.1f}), 0, -0.1f, 0.2f, 0.05f)},
                     std::move(name));
}

Document makeDocument(Skeleton skeleton, std::filesystem::path rigPath = "rig.json") {
  auto shared = std::make_shared<const Skeleton>(std::move(skeleton));
  Pose pose = defaultPose(*shared);
  return Document{std::move(shared), std::move(rigPath), std::move(pose), {}, std::nullopt, {}};
}

Skeleton loadHuman() {
  auto result = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(result.ok());
  return std::move(result).value();
}

JointIndex joint(const Skeleton& skeleton, const char* name) {
  const auto j = skeleton.findJoint(name);
  REQUIRE(j);
  return *j;
}

int param(const Skeleton& skeleton, const char* jointName, const char* dof) {
  const auto p = skeleton.findParam(joint(skeleton, jointName), dof);
  REQUIRE(p);
  return *p;
}

std::vector<float> jointValues(const Editor& editor, const char* name) {
  const auto values = editor.pose().jointParams(editor.skeleton().joint(joint(editor.skeleton(), name)));
  return {values.begin(), values.end()};
}

float maxGap(const std::vector<glm::mat4>& a, const std::vector<glm::mat4>& b) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, test::maxDifference(a[i], b[i]));
  return worst;
}

}  // namespace

TEST_CASE("editor: select keeps a joint, and nullopt or an out-of-range index clears it") {
  Editor editor(makeDocument(makeRig()));
  CHECK_FALSE(editor.selected().has_value());
  editor.select(3);
  REQUIRE(editor.selected().has_value());
  CHECK(*editor.selected() == 3);
  editor.select(std::nullopt);
  CHECK_FALSE(editor.selected().has_value());
  editor.select(2);
  editor.select(editor.skeleton().jointCount());  // one past the end
  CHECK_FALSE(editor.selected().has_value());
  editor.select(2);
  editor.select(-1);
  CHECK_FALSE(editor.selected().has_value());
  // Selecting is not an edit.
  CHECK(editor.undoDepth() == 0);
}

TEST_CASE("editor: setParam clamps to the limits and is one undo step named Set JOINT.DOF") {
  Editor editor(makeDocument(makeRig()));
  const int elbow = param(editor.skeleton(), "elbow_l", "angle");
  editor.setParam(elbow, 3.0f);
  CHECK(editor.pose().params[elbow] == 2.5f);
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "Set elbow_l.angle");
  editor.setParam(elbow, -1.0f);
  CHECK(editor.pose().params[elbow] == 0.0f);
  CHECK(editor.undoDepth() == 2);
  const int ry = param(editor.skeleton(), "ball", "ry");
  editor.setParam(ry, 0.75f);
  CHECK(editor.pose().params[ry] == 0.75f);
  CHECK(editor.undoLabel() == "Set ball.ry");
  const int slide = param(editor.skeleton(), "slide", "distance");
  editor.setParam(slide, -4.0f);
  CHECK(editor.pose().params[slide] == -0.1f);
  CHECK(editor.undoLabel() == "Set slide.distance");
  CHECK(editor.undoDepth() == 4);
  // Nothing else moved.
  Pose expected = defaultPose(editor.skeleton());
  expected.params[elbow] = 0.0f;
  expected.params[ry] = 0.75f;
  expected.params[slide] = -0.1f;
  CHECK(editor.pose() == expected);

  // On the human rig the elbow stops at 150 degrees.
  Editor human(makeDocument(loadHuman()));
  const int humanElbow = param(human.skeleton(), "elbow_l", "angle");
  human.setParam(humanElbow, 3.0f);
  CHECK(human.pose().params[humanElbow] == doctest::Approx(degreesToRadians(150.0)).epsilon(1e-6));
  CHECK(human.undoLabel() == "Set elbow_l.angle");
  CHECK(human.undoDepth() == 1);
}

TEST_CASE("editor: an edit that changes nothing records nothing") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  const int elbow = param(skeleton, "elbow_l", "angle");
  editor.setParam(elbow, 0.5f);  // its default
  editor.resetAll();
  editor.resetJoint(joint(skeleton, "ball"));
  editor.resetParam(elbow);
  editor.applyPose(editor.pose(), "Apply");
  editor.beginDrag("Drag");
  editor.endDrag();
  CHECK(editor.undoDepth() == 0);
  CHECK_FALSE(editor.canUndo());
  CHECK(editor.undoLabel().empty());

  // Already at the limit: clamping makes it a no-op too, and it does not clear redo.
  editor.setParam(elbow, 2.5f);
  editor.setParam(param(skeleton, "ball", "rx"), 0.2f);
  editor.undo();
  REQUIRE(editor.canRedo());
  editor.setParam(elbow, 9.0f);
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.canRedo());
  CHECK(editor.redoLabel() == "Set ball.rx");
}

TEST_CASE("editor: undo and redo restore exact poses, and a new edit clears redo") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  std::vector<Pose> poses = {editor.pose()};
  const int params[] = {param(skeleton, "ball", "rx"), param(skeleton, "root", "ty"), param(skeleton, "cup", "rz"),
                        param(skeleton, "ball", "rx")};
  const float values[] = {0.123456789f, -1.75f, 0.333333f, 2.0e-7f};
  for (int k = 0; k < 4; ++k) {
    editor.setParam(params[k], values[k]);
    poses.push_back(editor.pose());
  }
  CHECK(poses[4].params[params[0]] == 2.0e-7f);
  for (int k = 3; k >= 0; --k) {
    editor.undo();
    CHECK(editor.pose() == poses[k]);
  }
  CHECK_FALSE(editor.canUndo());
  editor.undo();  // nothing left: no change
  CHECK(editor.pose() == poses[0]);
  for (int k = 1; k <= 4; ++k) {
    CHECK(editor.canRedo());
    editor.redo();
    CHECK(editor.pose() == poses[k]);
  }
  CHECK_FALSE(editor.canRedo());
  CHECK(editor.redoLabel().empty());

  editor.undo();
  editor.undo();
  CHECK(editor.redoLabel() == "Set cup.rz");
  editor.setParam(param(skeleton, "ball2", "ry"), 0.4f);
  CHECK_FALSE(editor.canRedo());
  CHECK(editor.redoLabel().empty());
  CHECK(editor.undoDepth() == 3);
  editor.undo();
  CHECK(editor.pose() == poses[2]);
}

TEST_CASE("editor: at least 200 undo steps survive, and beyond 500 the oldest drop") {
  Editor editor(makeDocument(makeRig()));
  const int tx = param(editor.skeleton(), "root", "tx");
  const auto valueOf = [](int k) { return 0.001f * static_cast<float>(k); };  // edit k sets tx to this

  for (int k = 1; k <= 200; ++k) editor.setParam(tx, valueOf(k));
  CHECK(editor.undoDepth() == 200);
  for (int k = 199; k >= 0; --k) {
    editor.undo();
    if (k % 50 == 0) CHECK(editor.pose().params[tx] == valueOf(k));
  }
  CHECK(editor.pose() == defaultPose(editor.skeleton()));
  CHECK_FALSE(editor.canUndo());

  Editor full(makeDocument(makeRig()));
  for (int k = 1; k <= 600; ++k) full.setParam(tx, valueOf(k));
  CHECK(full.undoDepth() == Editor::kUndoLimit);
  CHECK(Editor::kUndoLimit == 500);
  for (std::size_t k = 0; k < Editor::kUndoLimit; ++k) full.undo();
  CHECK_FALSE(full.canUndo());
  // Steps 1..100 were dropped: undoing everything lands on the pose after edit 100.
  CHECK(full.pose().params[tx] == valueOf(100));
  // A drag's step counts against the same limit.
  for (int k = 1; k <= 600; ++k) full.setParam(tx, valueOf(k));
  full.dragParam(tx, 5.0f);
  full.endDrag();
  CHECK(full.undoDepth() == Editor::kUndoLimit);
}

TEST_CASE("editor: a slider drag is one undo step") {
  Editor editor(makeDocument(makeRig()));
  const int rx = param(editor.skeleton(), "ball", "rx");
  const Pose before = editor.pose();
  editor.beginDrag("Drag ball.rx");
  CHECK(editor.dragging());
  for (const float value : {0.1f, 0.2f, 0.35f, 0.3f}) {
    editor.dragParam(rx, value);
    CHECK(editor.pose().params[rx] == value);  // the pose follows the drag at once
  }
  CHECK(editor.undoDepth() == 0);  // nothing recorded until the drag ends
  editor.endDrag();
  CHECK_FALSE(editor.dragging());
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "Drag ball.rx");
  const Pose after = editor.pose();
  CHECK(after.params[rx] == 0.3f);
  editor.undo();
  CHECK(editor.pose() == before);
  editor.redo();
  CHECK(editor.pose() == after);

  // A drag clamps like setParam.
  const int elbow = param(editor.skeleton(), "elbow_l", "angle");
  editor.beginDrag("Drag elbow");
  editor.dragParam(elbow, 7.0f);
  CHECK(editor.pose().params[elbow] == 2.5f);
  editor.endDrag();
  CHECK(editor.undoDepth() == 2);
}

TEST_CASE("editor: dragParam without beginDrag starts a drag named after the parameter") {
  Editor editor(makeDocument(makeRig()));
  const int rz = param(editor.skeleton(), "cup", "rz");
  editor.dragParam(rz, 0.5f);
  CHECK(editor.dragging());
  editor.dragParam(rz, 0.6f);
  editor.endDrag();
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "Set cup.rz");
  editor.undo();
  CHECK(editor.pose() == defaultPose(editor.skeleton()));
}

TEST_CASE("editor: beginDrag during a drag does nothing") {
  Editor editor(makeDocument(makeRig()));
  const int rx = param(editor.skeleton(), "ball", "rx");
  const Pose start = editor.pose();
  editor.beginDrag("First");
  editor.dragParam(rx, 0.4f);
  editor.beginDrag("Second");  // must neither rename the drag nor move its starting pose
  editor.dragParam(rx, 0.8f);
  editor.endDrag();
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "First");
  editor.undo();
  CHECK(editor.pose() == start);
  // The UI's other order on a drag's first frame: dragParam, then beginDrag.
  editor.dragParam(rx, 0.1f);
  editor.beginDrag("Late");
  editor.dragParam(rx, 0.2f);
  editor.endDrag();
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "Set ball.rx");
}

TEST_CASE("editor: a drag back to its start records nothing, and undo during a drag ends and undoes it") {
  Editor editor(makeDocument(makeRig()));
  const int rx = param(editor.skeleton(), "ball", "rx");
  editor.beginDrag("Drag");
  editor.dragParam(rx, 0.4f);
  editor.dragParam(rx, 0.0f);
  editor.endDrag();
  CHECK(editor.undoDepth() == 0);
  editor.endDrag();  // no drag: nothing
  CHECK(editor.undoDepth() == 0);

  editor.beginDrag("Drag");
  editor.dragParam(rx, 0.4f);
  editor.undo();
  CHECK_FALSE(editor.dragging());
  CHECK(editor.pose() == defaultPose(editor.skeleton()));
  CHECK(editor.redoLabel() == "Drag");
}

TEST_CASE("editor: locked parameters keep their value through every edit") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  const int rx = param(skeleton, "ball", "rx");
  const int ry = param(skeleton, "ball", "ry");
  editor.setParam(rx, 0.3f);
  editor.setParam(ry, 0.6f);
  editor.setLocked(rx, true);
  CHECK(editor.locked(rx));
  CHECK_FALSE(editor.locked(ry));
  const std::size_t depth = editor.undoDepth();

  editor.setParam(rx, -0.9f);
  CHECK(editor.pose().params[rx] == 0.3f);
  CHECK(editor.undoDepth() == depth);
  editor.dragParam(rx, -0.5f);
  editor.endDrag();
  CHECK(editor.pose().params[rx] == 0.3f);
  CHECK(editor.undoDepth() == depth);
  editor.resetParam(rx);
  editor.resetJoint(joint(skeleton, "ball"));  // ry resets, rx stays
  CHECK(editor.pose().params[rx] == 0.3f);
  CHECK(editor.pose().params[ry] == 0.0f);
  editor.setParam(ry, 0.6f);
  editor.resetAll();
  CHECK(editor.pose().params[rx] == 0.3f);
  CHECK(editor.pose().params[ry] == 0.0f);
  Pose other = defaultPose(skeleton);
  other.params[rx] = -0.7f;
  other.params[ry] = 0.2f;
  editor.applyPose(other, "Preset");
  CHECK(editor.pose().params[rx] == 0.3f);
  CHECK(editor.pose().params[ry] == 0.2f);
  editor.setLocked(rx, false);
  editor.setParam(rx, -0.9f);
  CHECK(editor.pose().params[rx] == -0.9f);

  // Mirror on the human rig: a locked right-side value stays, the unlocked ones follow the left.
  Editor human(makeDocument(loadHuman()));
  const Skeleton& h = human.skeleton();
  human.setParam(param(h, "upper_arm_l", "ry"), 0.5f);
  human.setParam(param(h, "upper_arm_l", "rz"), 0.4f);
  human.setParam(param(h, "upper_arm_r", "rz"), 0.1f);
  human.setLocked(param(h, "upper_arm_r", "rz"), true);
  human.mirror(MirrorMode::LeftToRight);
  CHECK(human.pose().params[param(h, "upper_arm_r", "ry")] == doctest::Approx(-0.5f).epsilon(1e-5));
  CHECK(human.pose().params[param(h, "upper_arm_r", "rz")] == 0.1f);
}

TEST_CASE("editor: resetParam, resetJoint and resetAll restore the defaults") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  const int elbow = param(skeleton, "elbow_l", "angle");
  const int slide = param(skeleton, "slide", "distance");
  const int cupX = param(skeleton, "cup", "rx");
  const int cupZ = param(skeleton, "cup", "rz");
  editor.setParam(elbow, 2.0f);
  editor.setParam(slide, 0.15f);
  editor.setParam(cupX, 0.5f);
  editor.setParam(cupZ, -0.5f);
  editor.setParam(param(skeleton, "root", "ty"), 1.0f);

  editor.resetParam(elbow);
  CHECK(editor.pose().params[elbow] == 0.5f);  // the default, not zero
  CHECK(editor.undoLabel() == "Reset elbow_l.angle");
  CHECK(editor.pose().params[slide] == 0.15f);

  editor.resetJoint(joint(skeleton, "cup"));
  CHECK(jointValues(editor, "cup") == std::vector<float>{0.0f, 0.0f, 0.0f});
  CHECK(editor.undoLabel() == "Reset cup");
  CHECK(editor.pose().params[slide] == 0.15f);

  editor.resetAll();
  CHECK(editor.undoLabel() == "Reset pose");
  CHECK(editor.pose().params[slide] == 0.05f);
  CHECK(editor.pose() == defaultPose(skeleton));
  editor.undo();
  CHECK(editor.pose().params[slide] == 0.15f);
}

TEST_CASE("editor: dirty follows the last opened or saved pose") {
  Editor editor(makeDocument(makeRig()));
  const int rx = param(editor.skeleton(), "ball", "rx");
  CHECK_FALSE(editor.dirty());
  editor.setParam(rx, 0.2f);
  CHECK(editor.dirty());
  editor.undo();
  CHECK_FALSE(editor.dirty());
  editor.redo();
  CHECK(editor.dirty());
  editor.markSaved("poses/saved.json");
  CHECK_FALSE(editor.dirty());
  CHECK(editor.document().posePath == std::filesystem::path("poses/saved.json"));
  editor.undo();  // now differs from the saved pose
  CHECK(editor.dirty());
  editor.redo();
  CHECK_FALSE(editor.dirty());
  // Edits that end on the saved pose are clean again.
  editor.setParam(rx, 0.5f);
  editor.setParam(rx, 0.2f);
  CHECK_FALSE(editor.dirty());

  editor.setParam(rx, 0.9f);
  Document fresh = makeDocument(makeRig());
  fresh.pose.params[rx] = 0.7f;  // an opened pose is clean however far from the default
  editor.replaceDocument(std::move(fresh));
  CHECK_FALSE(editor.dirty());
  CHECK_FALSE(editor.canUndo());
  CHECK_FALSE(editor.selected().has_value());
}

TEST_CASE("editor: a joint's values paste onto a joint of the same type") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  CHECK_FALSE(editor.pasteJoint(joint(skeleton, "ball")));  // empty clipboard
  editor.setParam(param(skeleton, "ball", "rx"), 0.1f);
  editor.setParam(param(skeleton, "ball", "ry"), -1.4f);
  editor.setParam(param(skeleton, "ball", "rz"), 0.9f);
  editor.copyJoint(joint(skeleton, "ball"));
  const std::size_t depth = editor.undoDepth();
  CHECK(editor.pasteJoint(joint(skeleton, "ball2")));
  CHECK(jointValues(editor, "ball2") == std::vector<float>{0.1f, -1.4f, 0.9f});
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Paste ball2");
  // Onto a limited joint of the same type the values are clamped.
  CHECK(editor.pasteJoint(joint(skeleton, "cup")));
  CHECK(jointValues(editor, "cup") == std::vector<float>{0.1f, -1.0f, 0.9f});
  // Revolute to revolute.
  editor.setParam(param(skeleton, "elbow_l", "angle"), 1.25f);
  editor.copyJoint(joint(skeleton, "elbow_l"));
  CHECK(editor.pasteJoint(joint(skeleton, "elbow_r")));
  CHECK(jointValues(editor, "elbow_r") == std::vector<float>{1.25f});
}

TEST_CASE("editor: pasting a spherical joint onto a revolute one returns false and changes nothing") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  editor.setParam(param(skeleton, "ball", "rx"), 0.3f);
  editor.copyJoint(joint(skeleton, "ball"));
  const Pose before = editor.pose();
  const std::size_t depth = editor.undoDepth();
  editor.consumeChanged();
  CHECK_FALSE(editor.pasteJoint(joint(skeleton, "elbow_l")));
  CHECK_FALSE(editor.pasteJoint(joint(skeleton, "slide")));  // prismatic: one value too, another type
  CHECK_FALSE(editor.pasteJoint(joint(skeleton, "root")));
  CHECK(editor.pose() == before);
  CHECK(editor.undoDepth() == depth);
  CHECK_FALSE(editor.consumeChanged());
}

TEST_CASE("editor: a whole pose pastes only onto the same rig") {
  Editor editor(makeDocument(makeRig("small")));
  CHECK_FALSE(editor.pastePose());  // nothing copied yet
  const int rx = param(editor.skeleton(), "ball", "rx");
  const int ty = param(editor.skeleton(), "root", "ty");
  editor.setParam(rx, 0.4f);
  editor.setParam(ty, -0.3f);
  const Pose copied = editor.pose();
  editor.copyPose();
  editor.resetAll();
  CHECK(editor.pastePose());
  CHECK(editor.pose() == copied);
  CHECK(editor.undoLabel() == "Paste pose");

  // Same joints and parameter count, another rig name: refused.
  editor.replaceDocument(makeDocument(makeRig("other")));
  CHECK_FALSE(editor.pastePose());
  CHECK(editor.pose() == defaultPose(editor.skeleton()));
  CHECK_FALSE(editor.canUndo());
  // Another rig with the same name but a different parameter count: refused.
  editor.replaceDocument(makeDocument(test::build({spec("root", std::nullopt, JointType::Spherical)}, "small")));
  CHECK_FALSE(editor.pastePose());
  // The same rig again: accepted.
  editor.replaceDocument(makeDocument(makeRig("small")));
  CHECK(editor.pastePose());
  CHECK(editor.pose() == copied);
}

TEST_CASE("editor: useAlternateEuler keeps the orientation with different angles") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  const glm::vec3 angles(0.3f, 0.4f, -0.5f);
  for (int a = 0; a < 3; ++a) editor.setParam(param(skeleton, "ball", a == 0 ? "rx" : a == 1 ? "ry" : "rz"), angles[a]);
  const std::size_t depth = editor.undoDepth();
  REQUIRE(editor.useAlternateEuler(joint(skeleton, "ball")));
  const std::vector<float> now = jointValues(editor, "ball");
  const glm::vec3 alternate(now[0], now[1], now[2]);
  CHECK(test::maxDifference(alternate, angles) > 1.0f);
  CHECK(test::maxDifference(test::referenceEuler(EulerOrder::XYZ, alternate),
                            test::referenceEuler(EulerOrder::XYZ, angles)) < 1e-5f);
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Alternate angles ball");
  // Twice gives the original angles back (within rounding).
  REQUIRE(editor.useAlternateEuler(joint(skeleton, "ball")));
  const std::vector<float> back = jointValues(editor, "ball");
  CHECK(test::maxDifference(glm::vec3(back[0], back[1], back[2]), angles) < 1e-5f);

  // The human rig's hips (free, XYZ, +-180 degrees): every world transform stays, tx..tz untouched.
  Editor human(makeDocument(loadHuman()));
  const Skeleton& h = human.skeleton();
  human.setParam(param(h, "hips", "tx"), 0.2f);
  human.setParam(param(h, "hips", "rx"), 0.7f);
  human.setParam(param(h, "hips", "ry"), -0.6f);
  human.setParam(param(h, "hips", "rz"), 1.1f);
  human.setParam(param(h, "upper_arm_l", "rz"), 0.8f);
  FkBuffers before(h), after(h);
  computeForwardKinematics(h, human.pose(), before);
  const std::vector<float> hipsBefore = jointValues(human, "hips");
  REQUIRE(human.useAlternateEuler(joint(h, "hips")));
  const std::vector<float> hipsAfter = jointValues(human, "hips");
  CHECK(std::vector<float>(hipsAfter.begin(), hipsAfter.begin() + 3) ==
        std::vector<float>(hipsBefore.begin(), hipsBefore.begin() + 3));
  CHECK(std::abs(hipsAfter[4] - hipsBefore[4]) > 1.0f);
  computeForwardKinematics(h, human.pose(), after);
  CHECK(maxGap(before.world, after.world) < 1e-5f);
}

TEST_CASE("editor: useAlternateEuler refuses revolute joints, locked angles and alternates outside the limits") {
  Editor editor(makeDocument(makeRig()));
  const Skeleton& skeleton = editor.skeleton();
  editor.setParam(param(skeleton, "elbow_l", "angle"), 1.0f);
  editor.setParam(param(skeleton, "cup", "rx"), 0.3f);  // cup's angles are all within [-1, 1]
  editor.setParam(param(skeleton, "ball", "rx"), 0.3f);
  const Pose before = editor.pose();
  const std::size_t depth = editor.undoDepth();
  CHECK_FALSE(editor.useAlternateEuler(joint(skeleton, "elbow_l")));
  CHECK_FALSE(editor.useAlternateEuler(joint(skeleton, "slide")));
  // cup's alternate would be (0.3 - pi, pi, pi): outside [-1, 1].
  CHECK_FALSE(editor.useAlternateEuler(joint(skeleton, "cup")));
  editor.setLocked(param(skeleton, "ball", "rz"), true);
  CHECK_FALSE(editor.useAlternateEuler(joint(skeleton, "ball")));
  CHECK(editor.pose() == before);
  CHECK(editor.undoDepth() == depth);

  // A joint limited to [-2.9, 2.9] on each angle: (2.5, 0.2, 2.5) has the alternate
  // (2.5 - pi, pi - 0.2, 2.5 - pi) = (-0.64, 2.94, -0.64), where only the middle angle is outside.
  JointSpec tight = spec("tight", std::nullopt, JointType::Spherical);
  for (int p = 0; p < 3; ++p) tight.limits[p] = ParamLimit{-2.9f, 2.9f, 0.0f};
  Editor limited(makeDocument(test::build({tight})));
  limited.setParam(0, 2.5f);
  limited.setParam(1, 0.2f);
  limited.setParam(2, 2.5f);
  const Pose limitedBefore = limited.pose();
  CHECK_FALSE(limited.useAlternateEuler(0));
  CHECK(limited.pose() == limitedBefore);
  // With the middle angle at 0.3 the alternate (-0.64, 2.84, -0.64) fits.
  limited.setParam(1, 0.3f);
  CHECK(limited.useAlternateEuler(0));
  CHECK(limited.pose().params[1] == doctest::Approx(kPi - 0.3).epsilon(1e-5));
  CHECK(limited.pose().params[0] == doctest::Approx(2.5 - kPi).epsilon(1e-5));
}

TEST_CASE("editor: consumeChanged reports each change once") {
  Editor editor(makeDocument(makeRig()));
  const int rx = param(editor.skeleton(), "ball", "rx");
  CHECK(editor.consumeChanged());  // a new document is a change
  CHECK_FALSE(editor.consumeChanged());
  editor.setParam(rx, 0.2f);
  CHECK(editor.consumeChanged());
  CHECK_FALSE(editor.consumeChanged());
  editor.setParam(rx, 0.2f);  // no-op
  CHECK_FALSE(editor.consumeChanged());
  editor.select(1);
  CHECK(editor.consumeChanged());
  editor.select(1);  // same selection
  CHECK_FALSE(editor.consumeChanged());
  editor.copyPose();
  editor.copyJoint(1);
  editor.setLocked(rx, true);
  editor.setLocked(rx, false);
  CHECK_FALSE(editor.consumeChanged());
  editor.dragParam(rx, 0.3f);
  CHECK(editor.consumeChanged());
  editor.endDrag();
  editor.undo();
  CHECK(editor.consumeChanged());
  editor.redo();
  CHECK(editor.consumeChanged());
  editor.replaceDocument(makeDocument(makeRig()));
  CHECK(editor.consumeChanged());
}

TEST_CASE("editor: mirror is one undo step named after its mode") {
  Editor editor(makeDocument(loadHuman()));
  const Skeleton& h = editor.skeleton();
  const int left = param(h, "upper_arm_l", "rz");
  const int right = param(h, "upper_arm_r", "rz");
  editor.setParam(left, 0.6f);
  editor.mirror(MirrorMode::LeftToRight);
  CHECK(editor.undoLabel() == "Mirror left to right");
  CHECK(editor.pose().params[right] == doctest::Approx(-0.6f).epsilon(1e-5));
  editor.setParam(right, -0.2f);
  editor.mirror(MirrorMode::RightToLeft);
  CHECK(editor.undoLabel() == "Mirror right to left");
  CHECK(editor.pose().params[left] == doctest::Approx(0.2f).epsilon(1e-5));
  editor.setParam(left, 0.9f);
  const std::size_t depth = editor.undoDepth();
  editor.mirror(MirrorMode::Flip);
  CHECK(editor.undoLabel() == "Flip pose");
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.pose().params[right] == doctest::Approx(-0.9f).epsilon(1e-5));
  CHECK(editor.pose().params[left] == doctest::Approx(0.2f).epsilon(1e-5));
  editor.undo();
  CHECK(editor.pose().params[left] == 0.9f);
  CHECK(editor.pose().params[right] == -0.2f);
}

TEST_CASE("editor: a document without a skeleton or with a pose of the wrong size is refused") {
  Document noSkeleton{nullptr, "rig.json", Pose{}, {}, std::nullopt, {}};
  CHECK_THROWS_AS(Editor(std::move(noSkeleton)), std::invalid_argument);
  Document wrongSize = makeDocument(makeRig());
  wrongSize.pose.params.pop_back();
  CHECK_THROWS_AS(Editor(std::move(wrongSize)), std::invalid_argument);
  Editor editor(makeDocument(makeRig()));
  CHECK_THROWS_AS(editor.applyPose(Pose{{1.0f, 2.0f}}, "Bad"), std::invalid_argument);
  CHECK(editor.undoDepth() == 0);
  // Unlimited values pass through untouched, even huge ones.
  editor.setParam(param(editor.skeleton(), "root", "tx"), 1e6f);
  CHECK(editor.pose().params[param(editor.skeleton(), "root", "tx")] == 1e6f);
  CHECK(editor::paramLabel(editor.skeleton(), param(editor.skeleton(), "root", "rz")) == "root.rz");
}
