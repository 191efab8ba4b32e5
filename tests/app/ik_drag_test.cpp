// The IK drag without a window, on the bundled human rig: reaching a target (checked by FK, not
// the solver's own residual), the auto chain root and its lengthening and shortening, pins, locks,
// one undo step, cancel, auto-key, the grabbed point following a synthetic cursor, the chain's
// tint, and the script lines ik, pin and unpin run through the session.

#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include <doctest/doctest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "../support/human_session.hpp"
#include "editor/gizmo.hpp"
#include "editor/ik_drag.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/ray_box.hpp"
#include "scene/box_instances.hpp"
#include "script/script.hpp"

using namespace posekit;
using editor::IkDrag;
using editor::Session;
using test::humanSession;

namespace {

const std::filesystem::path kHumanRig = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";

JointIndex jointNamed(const Session& session, const char* name) {
  const auto joint = session.skeleton().findJoint(name);
  REQUIRE(joint.has_value());
  return *joint;
}

// Where `localPoint` of `joint` is in world space for `pose`, by FK.
glm::vec3 worldPoint(const Skeleton& skeleton, const Pose& pose, JointIndex joint, const glm::vec3& localPoint = glm::vec3(0)) {
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, pose, fk);
  return glm::vec3(fk.world[joint] * glm::vec4(localPoint, 1.0f));
}

// True when every parameter of `joint` has the same value in both poses.
bool jointUnchanged(const Skeleton& skeleton, const Pose& a, const Pose& b, JointIndex joint) {
  const JointDesc& desc = skeleton.joint(joint);
  for (int k = 0; k < desc.paramCount(); ++k) {
    if (a.params[desc.firstParam + k] != b.params[desc.firstParam + k]) return false;
  }
  return true;
}

editor::View frontView(const Session& session) {
  editor::View view;
  view.viewport = {0, 0, 800, 600};
  view.camera.applyPreset(scene::CameraPreset::Front);
  view.frame(session.skeleton(), session.fk().world);
  return view;
}

const glm::vec3 kHandPoint(0.03f, 0.01f, 0.0f);  // a point near the wrist, in its frame

}  // namespace

TEST_CASE("ik drag: the hand reaches the target with the arm from the auto chain root, the rest unchanged") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const Pose start = editor.pose();
  const glm::vec3 grabbed = worldPoint(skeleton, start, wrist, kHandPoint);
  // The arm hangs straight out along +x: a target nearer the shoulder, up and in front.
  const glm::vec3 target = grabbed + glm::vec3(-0.10f, 0.20f, 0.15f);

  IkDrag& drag = session.ikDrag();
  drag.begin(editor, wrist, kHandPoint);
  CHECK(drag.chainRoot() == jointNamed(session, "chest"));  // the nearest ancestor with two children
  CHECK(editor.selected() == wrist);
  drag.moveTo(editor, target);
  CHECK(drag.reached());
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), wrist, kHandPoint) - target) < 1e-4f);
  // Only the arm below the chest moved.
  for (const char* name : {"hips", "spine", "chest", "neck", "clavicle_r", "thigh_l"}) {
    CAPTURE(name);
    CHECK(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, name)));
  }
  CHECK_FALSE(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, "upper_arm_l")));
  // The chain to highlight: clavicle, upper arm, elbow, twist, wrist.
  int inChain = 0;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) inChain += drag.chain()[j];
  CHECK(inChain == 5);
  CHECK(drag.chain()[jointNamed(session, "clavicle_l")] == 1);
  CHECK(drag.chain()[jointNamed(session, "chest")] == 0);
  drag.commit(editor);
  CHECK_FALSE(drag.active(editor));
}

TEST_CASE("ik drag: lengthening the chain reaches further, shortening keeps the joints above still") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const Pose start = editor.pose();
  IkDrag& drag = session.ikDrag();
  drag.begin(editor, wrist, glm::vec3(0.0f));
  // Far down and in front of the figure: out of the arm's reach from the chest.
  const glm::vec3 target = worldPoint(skeleton, start, wrist) + glm::vec3(0.0f, -0.6f, 0.9f);
  drag.moveTo(editor, target);
  CHECK_FALSE(drag.reached());
  CHECK(drag.distance() > 0.05f);
  CHECK(drag.lengthen(editor));
  CHECK(drag.chainRoot() == jointNamed(session, "spine"));
  CHECK(drag.lengthen(editor));
  CHECK(drag.chainRoot() == jointNamed(session, "hips"));
  CHECK(drag.lengthen(editor));
  CHECK(drag.chainRoot() == kNoParent);  // the world: the hips move too
  CHECK_FALSE(drag.lengthen(editor));    // no further than the world
  CHECK(drag.reached());
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), wrist) - target) < 1e-4f);

  // Back to clavicle_l as the base: only the upper arm down moves, the rest is as it started.
  for (int i = 0; i < 4; ++i) CHECK(drag.shorten(editor));
  CHECK(drag.chainRoot() == jointNamed(session, "clavicle_l"));
  const glm::vec3 near = worldPoint(skeleton, start, wrist) + glm::vec3(-0.08f, 0.1f, 0.1f);
  drag.moveTo(editor, near);
  CHECK(drag.reached());
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), wrist) - near) < 1e-4f);
  for (const char* name : {"hips", "spine", "chest", "clavicle_l"}) {
    CAPTURE(name);
    CHECK(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, name)));
  }
  // Down to the wrist alone (its parent is the base); it cannot shorten further.
  while (drag.shorten(editor)) {
  }
  CHECK(drag.chainRoot() == jointNamed(session, "forearm_twist_l"));
  drag.cancel(editor);
  CHECK(editor.pose() == start);
}

TEST_CASE("ik drag: a pinned foot stays planted while the hips are dragged down and forward") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex hips = jointNamed(session, "hips");
  const JointIndex ankle = jointNamed(session, "ankle_l");
  editor.setPinned(ankle, true);
  CHECK(editor.pinned(ankle));
  const Pose start = editor.pose();
  const glm::vec3 ankleBefore = worldPoint(skeleton, start, ankle);
  const glm::vec3 target = worldPoint(skeleton, start, hips) + glm::vec3(0.05f, -0.15f, 0.08f);

  IkDrag& drag = session.ikDrag();
  drag.begin(editor, hips, glm::vec3(0.0f));
  CHECK(drag.chainRoot() == kNoParent);  // the hips have no parent: the whole body moves
  CHECK(drag.pinCount() == 1);
  drag.moveTo(editor, target);
  CHECK(drag.reached());
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), hips) - target) < 1e-4f);
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), ankle) - ankleBefore) < 1e-5f);
  CHECK_FALSE(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, "knee_l")));  // the leg bent
  // The hips translated only: the figure stays upright, the spine and the other leg as they were.
  const int hipsRotation = skeleton.joint(hips).eulerParam();
  for (int a = 0; a < 3; ++a) CHECK(editor.pose().params[hipsRotation + a] == start.params[hipsRotation + a]);
  for (const char* name : {"spine", "thigh_r", "knee_r"}) {
    CAPTURE(name);
    CHECK(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, name)));
  }
  // The unpinned foot went along with the hips.
  const JointIndex otherAnkle = jointNamed(session, "ankle_r");
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), otherAnkle) - worldPoint(skeleton, start, otherAnkle)) > 0.1f);
  drag.commit(editor);

  // Unpinned, the same drag carries the foot along.
  editor.undo();
  editor.setPinned(ankle, false);
  drag.begin(editor, hips, glm::vec3(0.0f));
  CHECK(drag.pinCount() == 0);
  drag.moveTo(editor, target);
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), ankle) - ankleBefore) > 0.1f);
  drag.cancel(editor);
}

TEST_CASE("ik drag: locked DOFs keep their values, the others still reach") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const JointDesc& upperArm = skeleton.joint(jointNamed(session, "upper_arm_l"));
  const JointDesc& clavicle = skeleton.joint(jointNamed(session, "clavicle_l"));
  editor.setLocked(upperArm.firstParam + 0, true);
  for (int k = 0; k < 3; ++k) editor.setLocked(clavicle.firstParam + k, true);
  const Pose start = editor.pose();
  const glm::vec3 target = worldPoint(skeleton, start, wrist) + glm::vec3(-0.1f, 0.1f, 0.12f);
  IkDrag& drag = session.ikDrag();
  drag.begin(editor, wrist, glm::vec3(0.0f));
  drag.moveTo(editor, target);
  CHECK(drag.reached());
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), wrist) - target) < 1e-4f);
  CHECK(editor.pose().params[upperArm.firstParam + 0] == start.params[upperArm.firstParam + 0]);
  CHECK_FALSE(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, "upper_arm_l")));  // its other DOFs moved
  CHECK(jointUnchanged(skeleton, start, editor.pose(), jointNamed(session, "clavicle_l")));
  drag.commit(editor);
}

TEST_CASE("ik drag: a drag is one undo step that restores the pose exactly; cancel leaves no step") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const Pose start = editor.pose();
  IkDrag& drag = session.ikDrag();

  drag.begin(editor, wrist, kHandPoint);
  for (int i = 1; i <= 10; ++i) {
    drag.moveTo(editor, worldPoint(skeleton, start, wrist, kHandPoint) + 0.02f * static_cast<float>(i) * glm::vec3(-1, 1, 1));
  }
  drag.cancel(editor);
  CHECK(editor.pose() == start);
  CHECK_FALSE(editor.canUndo());
  CHECK_FALSE(editor.dragging());

  drag.begin(editor, wrist, kHandPoint);
  for (int i = 1; i <= 10; ++i) {
    drag.moveTo(editor, worldPoint(skeleton, start, wrist, kHandPoint) + 0.02f * static_cast<float>(i) * glm::vec3(-1, 1, 1));
  }
  drag.commit(editor);
  const Pose solved = editor.pose();
  CHECK(solved != start);
  CHECK(editor.undoDepth() == 1);
  CHECK(editor.undoLabel() == "IK wrist_l");
  editor.undo();
  CHECK(editor.pose() == start);
  editor.redo();
  CHECK(editor.pose() == solved);
}

TEST_CASE("ik drag: with auto-key on, the drag keys exactly the DOFs it changed, at the playhead") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  editor.setAutoKey(true);
  editor.setFrame(12);
  const Pose start = editor.pose();
  IkDrag& drag = session.ikDrag();
  drag.begin(editor, wrist, glm::vec3(0.0f));
  drag.moveTo(editor, worldPoint(skeleton, start, wrist) + glm::vec3(-0.1f, 0.2f, 0.1f));
  CHECK(editor.animation().channels().empty());  // keyed once, when the drag ends
  drag.commit(editor);
  int changed = 0;
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    CAPTURE(editor::paramLabel(skeleton, p));
    const Curve* curve = editor.animation().curve(p);
    if (editor.pose().params[p] == start.params[p]) {
      CHECK(curve == nullptr);
      continue;
    }
    ++changed;
    REQUIRE(curve != nullptr);
    REQUIRE(curve->keys().size() == 1);
    CHECK(curve->keys()[0].frame == 12.0);
    CHECK(curve->keys()[0].value == editor.pose().params[p]);
  }
  CHECK(changed >= 4);  // several DOFs of the arm
  editor.undo();  // one step takes back the pose and the keys
  CHECK(editor.pose() == start);
  CHECK(editor.animation().channels().empty());
}

TEST_CASE("ik drag: the grabbed point on the box follows the cursor, and back at the start so is the pose") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const editor::View view = frontView(session);
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const Pose start = editor.pose();
  // The cursor over the middle of the wrist's box.
  const glm::vec3 boxCenter =
      glm::vec3(session.fk().world[wrist] * glm::vec4(skeleton.joint(wrist).proxy.jointFromBox().translation, 1.0f));
  const glm::vec2 grab = editor::projectToViewport(view.camera, view.viewport, boxCenter);

  IkDrag& drag = session.ikDrag();
  REQUIRE(drag.beginAtCursor(editor, view.camera, view.viewport, grab));
  CHECK(drag.joint() == wrist);
  // The grabbed point is on the box's surface under the cursor (the ray's first hit).
  const Ray ray = view.camera.rayThroughPixel(grab.x, grab.y, 800.0f, 600.0f);
  const auto hit = pickJoint(skeleton, session.fk().world, ray);
  REQUIRE(hit.has_value());
  const glm::vec3 surface = ray.origin + hit->t * ray.direction;
  CHECK(glm::length(worldPoint(skeleton, start, wrist, drag.localPoint()) - surface) < 1e-5f);

  for (const glm::vec2 offset : {glm::vec2(-15, -10), glm::vec2(-40, -35), glm::vec2(-60, 10), glm::vec2(-20, 30)}) {
    CAPTURE(offset.x);
    CAPTURE(offset.y);
    drag.update(editor, grab + offset);
    CHECK(drag.reached());
    const glm::vec3 point = worldPoint(skeleton, editor.pose(), wrist, drag.localPoint());
    const glm::vec2 onScreen = editor::projectToViewport(view.camera, view.viewport, point);
    // rayThroughPixel aims at the pixel's centre, half a pixel right and down of its corner.
    CHECK(glm::length(onScreen - (grab + offset + glm::vec2(0.5f))) < 0.05f);
    // On the plane through the grabbed point facing the camera.
    const glm::vec3 facing = glm::normalize(view.camera.target - view.camera.eye());
    CHECK(std::abs(glm::dot(point - surface, facing)) < 1e-4f);
  }
  // Back where it started, the pose settles back to the start pose within a few frames: no drift.
  for (int frame = 0; frame < 60; ++frame) drag.update(editor, grab);
  for (int p = 0; p < skeleton.paramCount(); ++p) CHECK(std::abs(editor.pose().params[p] - start.params[p]) < 1e-5f);
  drag.commit(editor);

  // Over empty space nothing starts.
  CHECK_FALSE(drag.beginAtCursor(editor, view.camera, view.viewport, glm::vec2(2, 2)));
  CHECK_FALSE(drag.active(editor));
}

TEST_CASE("ik drag: an undo in the middle of a drag ends it; pins clear when a rig opens") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  IkDrag& drag = session.ikDrag();
  drag.begin(editor, wrist, glm::vec3(0.0f));
  drag.moveTo(editor, glm::vec3(0.5f, 1.4f, 0.2f));
  editor.undo();  // the drag so far becomes a step, then is undone
  CHECK_FALSE(drag.active(editor));
  const Pose undone = editor.pose();
  drag.moveTo(editor, glm::vec3(0.4f, 1.3f, 0.2f));  // ignored
  CHECK(editor.pose() == undone);
  CHECK_FALSE(editor.dragging());

  editor.setPinned(jointNamed(session, "ankle_l"), true);
  CHECK(editor.anyPinned());
  REQUIRE(session.openRig(kHumanRig));
  CHECK_FALSE(editor.anyPinned());
}

TEST_CASE("ik drag: the chain's boxes are tinted, the selected one keeps the selection colour") {
  Session session = humanSession();
  const Skeleton& skeleton = session.skeleton();
  scene::SceneOptions options;
  const JointIndex elbow = jointNamed(session, "elbow_l");
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const JointIndex chest = jointNamed(session, "chest");
  options.highlighted.assign(static_cast<std::size_t>(skeleton.jointCount()), 0);
  options.highlighted[elbow] = 1;
  options.highlighted[wrist] = 1;
  options.selected = wrist;
  scene::BoxInstances boxes;
  boxes.addFigure(skeleton, session.fk().world, options);
  const auto colorOf = [&](JointIndex joint) {
    for (const scene::BoxInstance& box : boxes.boxes()) {
      if (box.sizeAndId.w == static_cast<float>(joint + 1)) return glm::vec3(box.color);
    }
    FAIL("no box for joint " << joint);
    return glm::vec3(0.0f);
  };
  const scene::Palette& palette = options.palette;
  CHECK(glm::length(colorOf(elbow) - glm::mix(palette.boxLeft, palette.chain, 0.7f)) < 1e-6f);
  CHECK(glm::length(colorOf(wrist) - palette.selected) < 1e-6f);
  CHECK(glm::length(colorOf(chest) - palette.boxCenter) < 1e-6f);
}

TEST_CASE("session ikTo: the joint's origin to a world point, one step; out of reach says so and fails") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const Pose start = editor.pose();
  const glm::vec3 target = worldPoint(skeleton, start, wrist) + glm::vec3(-0.1f, 0.2f, 0.15f);
  CHECK(session.ikTo("wrist_l", target));
  CHECK(glm::length(worldPoint(skeleton, editor.pose(), wrist) - target) < 1e-4f);
  CHECK_FALSE(session.status().error);
  CHECK(session.status().message.starts_with("IK wrist_l: reached ("));
  CHECK(editor.undoDepth() == 1);

  const Pose before = editor.pose();
  CHECK_FALSE(session.ikTo("wrist_l", glm::vec3(0.0f, 5.0f, 0.0f)));
  CHECK(session.status().error);
  CHECK(session.status().message.starts_with("IK wrist_l: not reached, "));
  CHECK(session.status().message.ends_with(" mm from the target (tolerance 0.01 mm); the closest pose found is applied"));
  CHECK(editor.pose() != before);  // reaching up as far as it goes
  CHECK(editor.undoDepth() == 2);

  CHECK_FALSE(session.ikTo("wrist", target));
  CHECK(session.status().message == "no joint named \"wrist\"");
  CHECK_FALSE(session.setPinned("ankle", true));
  CHECK(session.status().message == "no joint named \"ankle\"");
}

TEST_CASE("script: ik, pin and unpin parse with their arguments checked") {
  const auto good = script::parseScript("pin ankle_l\nik hips 0,0.8,0.1\nik wrist_l -0.5,1.2e0,.25\nunpin ankle_l\n", "ik.pkscript");
  REQUIRE(std::holds_alternative<script::Script>(good));
  CHECK(std::get<script::Script>(good).lines.size() == 4);

  const struct {
    const char* name;
    const char* text;
    const char* message;
  } kBad[] = {
      {"two numbers", "ik hips 0,0.8\n", "s.pkscript:1: ik: expected X,Y,Z in metres, found \"0,0.8\""},
      {"not a number", "ik hips 0,up,0\n", "s.pkscript:1: ik: expected X,Y,Z in metres, found \"0,up,0\""},
      {"spaces", "ik hips 0, 0.8, 0\n", "s.pkscript:1: ik takes 2 arguments, found 4"},
      {"no target", "ik hips\n", "s.pkscript:1: ik takes 2 arguments, found 1"},
      {"pin alone", "\npin\n", "s.pkscript:2: pin takes 1 argument, found 0"},
      {"unpin two", "unpin a b\n", "s.pkscript:1: unpin takes 1 argument, found 2"},
  };
  for (const auto& row : kBad) {
    CAPTURE(row.name);
    const auto result = script::parseScript(row.text, "s.pkscript");
    REQUIRE(std::holds_alternative<std::string>(result));
    CHECK(std::get<std::string>(result) == row.message);
  }
}

TEST_CASE("script: pin, ik and unpin run through the session") {
  Session session = humanSession();
  editor::View view = frontView(session);
  const Skeleton& skeleton = session.skeleton();
  const JointIndex ankle = jointNamed(session, "ankle_l");
  const JointIndex hips = jointNamed(session, "hips");
  const Pose start = session.editor().pose();
  const glm::vec3 ankleBefore = worldPoint(skeleton, start, ankle);
  const glm::vec3 hipsBefore = worldPoint(skeleton, start, hips);
  char ikLine[128];
  std::snprintf(ikLine, sizeof ikLine, "ik hips %.6f,%.6f,%.6f\n", static_cast<double>(hipsBefore.x),
                static_cast<double>(hipsBefore.y - 0.1f), static_cast<double>(hipsBefore.z + 0.05f));
  const std::string text = std::string("pin ankle_l\n") + ikLine + "unpin ankle_l\nik wrist_l 0,9,0\n";
  auto parsed = script::parseScript(text, "ik.pkscript");
  REQUIRE(std::holds_alternative<script::Script>(parsed));
  script::Runner runner(std::move(std::get<script::Script>(parsed)));
  const script::Host host{};

  CHECK_FALSE(runner.step(session, view, host).has_value());  // pin
  CHECK(session.editor().pinned(ankle));
  CHECK_FALSE(runner.step(session, view, host).has_value());  // ik hips
  const Pose& pose = session.editor().pose();
  CHECK(glm::length(worldPoint(skeleton, pose, hips) - (hipsBefore + glm::vec3(0.0f, -0.1f, 0.05f))) < 1e-4f);
  CHECK(glm::length(worldPoint(skeleton, pose, ankle) - ankleBefore) < 1e-5f);
  CHECK(session.editor().undoDepth() == 1);
  CHECK_FALSE(runner.step(session, view, host).has_value());  // unpin
  CHECK_FALSE(session.editor().pinned(ankle));
  const auto error = runner.step(session, view, host);  // out of reach
  REQUIRE(error.has_value());
  CHECK(error->starts_with("ik.pkscript:4: IK wrist_l: not reached, "));
  CHECK(runner.done());
}

TEST_CASE("ik drag: a slow sweep moves the arm smoothly, without jumps between frames") {
  Session session = humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const JointIndex wrist = jointNamed(session, "wrist_l");
  const glm::vec3 grabbed = worldPoint(skeleton, editor.pose(), wrist, kHandPoint);
  IkDrag& drag = session.ikDrag();
  drag.begin(editor, wrist, kHandPoint);
  Pose previous = editor.pose();
  float largest = 0.0f;
  // 2 mm steps along a curve 40 cm long, up and in front of the figure, and back.
  for (int i = 1; i <= 400; ++i) {
    const float s = static_cast<float>(i <= 200 ? i : 400 - i) * 0.002f;
    drag.moveTo(editor, grabbed + glm::vec3(-0.5f * s, 0.6f * s, 0.8f * s * (1.0f - s)));
    REQUIRE(drag.reached());
    for (int p = 0; p < skeleton.paramCount(); ++p) {
      largest = std::max(largest, std::abs(editor.pose().params[p] - previous.params[p]));
    }
    previous = editor.pose();
  }
  MESSAGE("largest change of a DOF between frames: " << largest << " rad");
  // Leaving the straight arm of the rest pose, and where a DOF meets its limit, a 2 mm step turns
  // the wrist by up to about 0.09 rad; a flip to another solution (as solving from the start pose
  // every frame did here) is 0.7 rad.
  CHECK(largest < 0.15f);
  drag.cancel(editor);
}

// The e2e pin case once failed in CI with the foot 56 mm off its pin and the knee straight: the
// mouse's moves reached the window in a few large steps, and from some step sequences the
// solver stalled at the straight knee (a singular limb: no turn shortens it to first order).
// Here the same drag as 1 to 12 equal steps (3 and 10 of them stalled before the fix).
TEST_CASE("ik drag: a pinned foot holds however many steps the hips' drag comes in (no stall at the straight knee)") {
  for (int steps = 1; steps <= 12; ++steps) {
    CAPTURE(steps);
    Session session = humanSession();
    editor::Editor& editor = session.editor();
    const Skeleton& skeleton = session.skeleton();
    const JointIndex hips = jointNamed(session, "hips");
    const JointIndex ankle = jointNamed(session, "ankle_l");
    const JointIndex knee = jointNamed(session, "knee_l");
    editor.setPinned(ankle, true);
    const Pose start = editor.pose();
    REQUIRE(start.params[skeleton.joint(knee).firstParam] == skeleton.paramLimit(skeleton.joint(knee).firstParam).min);
    const glm::vec3 ankleBefore = worldPoint(skeleton, start, ankle);
    // Grabbed 10 cm in front of the hips' origin, moved as the CI run moved it: right, down, back.
    const glm::vec3 grabbed = worldPoint(skeleton, start, hips) + glm::vec3(0.0f, 0.0f, 0.1f);
    const glm::vec3 offset(0.1119f, -0.0651f, -0.0358f);
    IkDrag& drag = session.ikDrag();
    drag.begin(editor, hips, glm::vec3(0.0f, 0.0f, 0.1f));
    for (int i = 1; i <= steps; ++i) drag.moveTo(editor, grabbed + offset * (static_cast<float>(i) / static_cast<float>(steps)));
    CHECK(drag.reached());
    CHECK(glm::length(worldPoint(skeleton, editor.pose(), ankle) - ankleBefore) < 1e-4f);
    CHECK(editor.pose().params[skeleton.joint(knee).firstParam] > 0.1f);  // the leg bent to keep it
    drag.commit(editor);
  }
}
