// The R and G keys without a window: synthetic cursor positions, keys and typed text, checked
// against FK of the result (the joint's new world frame is the expected world turn or move), the
// screen (a moved origin lands under the cursor), the editor's undo history, limits and locks.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "editor/editor.hpp"
#include "editor/gizmo.hpp"
#include "editor/modal_transform.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/conventions.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using editor::AxisSpace;
using editor::ModalKind;
using editor::ModalTransform;
using test::maxDifference;
using test::spec;
using test::withAxis;
using test::withLimit;

namespace {

// base (fixed, at (0, 1, 0), turned off the world axes, so no rest frame below it is the
// identity); root (free on base, translations within [-1, 1]); ball (spherical XYZ on root,
// turned rest offset, unlimited); hinge (revolute about z on ball, within [-1, 1]); follower (a
// revolute mimic of hinge); slide (prismatic along x on root, within [-0.5, 0.5]); tip (fixed).
std::shared_ptr<const Skeleton> makeRig() {
  JointSpec base = spec("base", std::nullopt, JointType::Fixed, {0, 1, 0});
  base.offset.rotation = {0.3f, -0.5f, 0.2f};
  JointSpec root = spec("root", "base", JointType::Free, {0.1f, 0, 0});
  for (int i = 0; i < 3; ++i) root = withLimit(root, i, -1.0f, 1.0f);
  JointSpec ball = spec("ball", "root", JointType::Spherical, {0, 0.3f, 0});
  ball.offset.rotation = {0.2f, 0.1f, -0.3f};
  JointSpec follower = spec("follower", "ball", JointType::Revolute, {0.1f, 0.4f, 0});
  follower.mimic = MimicSpec{"hinge", 1.0f, 0.0f};
  return std::make_shared<const Skeleton>(test::build(
      {base, root, ball, withLimit(spec("hinge", "ball", JointType::Revolute, {0, 0.4f, 0}), 0, -1.0f, 1.0f), follower,
       withLimit(withAxis(spec("slide", "root", JointType::Prismatic, {0, 0, 0.2f}), {1, 0, 0}), 0, -0.5f, 0.5f),
       spec("tip", "hinge", JointType::Fixed, {0, 0.2f, 0})},
      "modal"));
}

glm::mat3 turn(float degrees, const glm::vec3& axis) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), degreesToRadians(degrees), glm::normalize(axis)));
}

// An editor on the rig, posed off zero, FK of its pose, and a camera looking at it.
struct Fixture {
  std::shared_ptr<const Skeleton> skeleton = makeRig();
  editor::Editor editor{editor::Document{skeleton, "rig.json", defaultPose(*skeleton), {}, std::nullopt, {}}};
  FkBuffers fk{*skeleton};
  scene::OrbitCamera camera;
  editor::ViewportRect viewport{0, 0, 800, 600};

  Fixture() {
    Pose pose = editor.pose();
    const auto set = [&](const char* joint, const char* dof, float value) {
      pose.params[static_cast<std::size_t>(*skeleton->findParam(index(joint), dof))] = value;
    };
    set("root", "tx", 0.05f);
    set("root", "rz", 0.3f);
    set("ball", "rx", 0.2f);
    set("ball", "ry", -0.3f);
    set("ball", "rz", 0.4f);
    set("hinge", "angle", 0.1f);
    editor.applyPose(pose, "start");
    camera.yaw = 0.4f;
    camera.pitch = 0.3f;
    camera.distance = 4.0f;
    camera.target = {0.0f, 1.3f, 0.0f};
    refresh();
  }
  JointIndex index(const char* name) const { return *skeleton->findJoint(name); }
  int param(const char* joint, const char* dof) const { return *skeleton->findParam(index(joint), dof); }
  float value(const char* joint, const char* dof) const { return editor.pose().params[static_cast<std::size_t>(param(joint, dof))]; }
  void refresh() { computeForwardKinematics(*skeleton, editor.pose(), fk); }
  glm::mat3 rotation(const char* joint) const { return glm::mat3(fk.world[index(joint)]); }
  glm::vec3 origin(const char* joint) const { return glm::vec3(fk.world[index(joint)][3]); }
  glm::vec2 screen(const glm::vec3& point) const { return editor::projectToViewport(camera, viewport, point); }
  glm::vec3 toViewer() const { return glm::normalize(camera.eye() - camera.target); }
  // A point `degrees` counter-clockwise (as the screen shows it) round `joint`'s origin, 120 pixels out.
  glm::vec2 around(const char* joint, float degrees) const {
    const float a = degreesToRadians(degrees);
    return screen(origin(joint)) + 120.0f * glm::vec2(std::cos(a), -std::sin(a));
  }
  void begin(ModalTransform& modal, ModalKind kind, const char* joint, glm::vec2 cursor) {
    const auto refused = modal.begin(kind, editor, fk.world, index(joint), camera, viewport, cursor);
    REQUIRE_FALSE(refused.has_value());
    REQUIRE(modal.active());
  }
  // Sweeps from `from` to `to` degrees round the joint in steps of at most 10 degrees.
  void sweep(ModalTransform& modal, const char* joint, float from, float to, bool fine = false, bool snap = false) {
    const int steps = static_cast<int>(std::ceil(std::abs(to - from) / 10.0f));
    for (int s = 1; s <= steps; ++s) {
      modal.update(editor, around(joint, from + (to - from) * static_cast<float>(s) / static_cast<float>(steps)), fine, snap);
    }
  }
};

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// The sign a turn about `axis` takes for a counter-clockwise sweep: positive when it points at the viewer.
float facing(const glm::vec3& axis, const glm::vec3& toViewer) { return glm::dot(axis, toViewer) < 0.0f ? -1.0f : 1.0f; }

}  // namespace

TEST_CASE("modal R: with no axis, the joint turns about the view axis by the angle the cursor sweeps") {
  Fixture f;
  f.camera.orthographic = true;  // so a turn about the view axis is exactly a turn on screen
  const glm::mat3 before = f.rotation("ball");
  const glm::vec3 origin = f.origin("ball");
  const glm::vec2 pivot = f.screen(origin);
  const glm::vec2 tipBefore = f.screen(f.origin("hinge")) - pivot;
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 10.0f));
  f.sweep(modal, "ball", 10.0f, 70.0f);
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(60.0f, f.toViewer()) * before) < 1e-4f);
  CHECK(maxDifference(f.origin("ball"), origin) < 1e-5f);
  // The child swings 60 degrees counter-clockwise round the joint on screen, with the cursor.
  const glm::vec2 tipAfter = f.screen(f.origin("hinge")) - pivot;
  const float swung = std::atan2(-tipAfter.y, tipAfter.x) - std::atan2(-tipBefore.y, tipBefore.x);
  CHECK(radiansToDegrees(std::remainder(swung, 2.0f * test::kPiF)) == doctest::Approx(60.0f).epsilon(1e-3));
  CHECK(firstLine(modal.label(f.editor)) == "Rotate about the view axis: 60.0\u00b0");
  // Round the pivot more than once: the turn keeps counting across the +-180 seam.
  f.sweep(modal, "ball", 70.0f, 250.0f);
  CHECK(firstLine(modal.label(f.editor)) == "Rotate about the view axis: 240.0\u00b0");
}

TEST_CASE("modal R: X turns about the joint's own X, X again about the world's, a third X about the view axis") {
  Fixture f;
  const glm::mat3 before = f.rotation("ball");
  const glm::vec3 localX = before[0];
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 0.0f));
  modal.setConstraint(0);
  CHECK(modal.space() == AxisSpace::Local);
  f.sweep(modal, "ball", 0.0f, 45.0f);
  f.refresh();
  const float localSign = facing(localX, f.toViewer());
  CHECK(maxDifference(f.rotation("ball"), turn(45.0f * localSign, localX) * before) < 1e-4f);
  CHECK(firstLine(modal.label(f.editor)) == (localSign > 0 ? "Rotate about local X: 45.0\u00b0" : "Rotate about local X: -45.0\u00b0"));

  modal.setConstraint(0);
  CHECK(modal.space() == AxisSpace::World);
  modal.update(f.editor, f.around("ball", 45.0f), false, false);
  f.refresh();
  const float worldSign = facing({1, 0, 0}, f.toViewer());
  CHECK(maxDifference(f.rotation("ball"), turn(45.0f * worldSign, {1, 0, 0}) * before) < 1e-4f);
  CHECK(firstLine(modal.label(f.editor)).starts_with("Rotate about world X: "));

  modal.setConstraint(0);
  CHECK(modal.space() == AxisSpace::None);
  modal.update(f.editor, f.around("ball", 45.0f), false, false);
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(45.0f, f.toViewer()) * before) < 1e-4f);

  // Another axis key starts again at the joint's own axis.
  modal.setConstraint(2);
  modal.setConstraint(1);
  CHECK(modal.space() == AxisSpace::Local);
  CHECK(modal.axis() == 1);
  CHECK_THROWS_WITH_AS(modal.setConstraint(3), "ModalTransform::setConstraint: axis 3 is not 0, 1 or 2 (X, Y, Z)",
                       std::invalid_argument);
}

TEST_CASE("modal R: a typed 30 turns exactly 30 degrees about the current axis, whatever the cursor does") {
  Fixture f;
  const glm::mat3 before = f.rotation("ball");
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 0.0f));
  modal.setConstraint(1);
  CHECK(modal.typeChar('3'));
  CHECK(modal.typeChar('0'));
  CHECK_FALSE(modal.typeChar('x'));  // the axis keys' characters are not numbers
  f.sweep(modal, "ball", 0.0f, -75.0f);
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(30.0f, before[1]) * before) < 2e-5f);
  CHECK(firstLine(modal.label(f.editor)) == "Rotate about local Y: 30|\u00b0");

  modal.backspace();
  CHECK(modal.typeChar('-'));  // flips the sign, wherever the text stands
  CHECK(modal.typed() == "-3");
  modal.update(f.editor, f.around("ball", -75.0f), false, true);  // snapping leaves typed values alone
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(-3.0f, before[1]) * before) < 2e-5f);

  // Without text the mouse's value is back.
  modal.backspace();
  modal.backspace();
  CHECK(modal.typed().empty());
  modal.update(f.editor, f.around("ball", -75.0f), false, false);
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(-75.0f * facing(before[1], f.toViewer()), before[1]) * before) < 1e-4f);
}

TEST_CASE("modal R: a revolute joint turns about its axis only, and says so when X, Y or Z is pressed") {
  Fixture f;
  const glm::vec3 axis = f.rotation("hinge")[2];  // the hinge turns about its own z
  const float start = f.value("hinge", "angle");
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "hinge", f.around("hinge", 20.0f));
  modal.setConstraint(0);
  CHECK(modal.space() == AxisSpace::None);
  f.sweep(modal, "hinge", 20.0f, 40.0f);
  CHECK(f.value("hinge", "angle") == doctest::Approx(start + degreesToRadians(20.0f) * facing(axis, f.toViewer())).epsilon(1e-4));
  CHECK(firstLine(modal.label(f.editor)).ends_with("  (X/Y/Z: a revolute joint turns about its axis only)"));
  CHECK(firstLine(modal.label(f.editor)).starts_with("Rotate hinge about its axis: "));
  // The second line: the DOF's value, as the joint panel shows it.
  char expected[64];
  std::snprintf(expected, sizeof expected, "hinge  angle %.1f\u00b0", static_cast<double>(radiansToDegrees(f.value("hinge", "angle"))));
  CHECK(modal.label(f.editor).substr(modal.label(f.editor).find('\n') + 1) == expected);
}

TEST_CASE("modal G: a free joint follows the cursor's ray on the view plane through its origin") {
  Fixture f;
  const glm::vec3 origin = f.origin("root");
  const glm::mat3 turned = f.rotation("root");
  const glm::vec2 pivot = f.screen(origin);
  ModalTransform modal;
  f.begin(modal, ModalKind::Move, "root", pivot);
  for (int s = 1; s <= 4; ++s) modal.update(f.editor, pivot + glm::vec2(30.0f, -20.0f) * static_cast<float>(s), false, false);
  f.refresh();
  const glm::vec3 moved = f.origin("root");
  CHECK(glm::length(f.screen(moved) - (pivot + glm::vec2(120.0f, -80.0f))) < 0.05f);  // under the cursor
  CHECK(std::abs(glm::dot(moved - origin, f.toViewer())) < 1e-5f);                    // at the same depth
  CHECK(glm::length(moved - origin) > 0.3f);
  CHECK(maxDifference(f.rotation("root"), turned) < 1e-6f);  // a move, not a turn
  CHECK(firstLine(modal.label(f.editor)).starts_with("Move in the view plane: "));
}

TEST_CASE("modal G: X moves only tx, along the joint's rest-frame X; X again along the world's X") {
  Fixture f;
  const Pose start = f.editor.pose();
  const glm::vec3 origin = f.origin("root");
  const glm::vec2 pivot = f.screen(origin);
  const glm::mat3 rest = glm::mat3(f.fk.world[f.index("base")]) * f.skeleton->joint(f.index("root")).parentFromRest.rotation;
  ModalTransform modal;
  f.begin(modal, ModalKind::Move, "root", pivot);
  modal.setConstraint(0);
  const glm::vec2 delta(60.0f, 10.0f);
  modal.update(f.editor, pivot + delta, false, false);
  f.refresh();
  const int tx = f.param("root", "tx");
  for (int p = 0; p < f.skeleton->paramCount(); ++p) {
    CAPTURE(p);
    if (p == tx) CHECK(f.editor.pose().params[p] != start.params[p]);
    else CHECK(f.editor.pose().params[p] == start.params[p]);
  }
  // Along the rest frame's X, by the cursor's travel projected on that axis's screen direction.
  const glm::vec3 moved = f.origin("root") - origin;
  CHECK(glm::length(glm::cross(glm::normalize(moved), rest[0])) < 1e-4f);
  const glm::vec2 way = glm::normalize(f.screen(origin + 0.05f * rest[0]) - pivot);
  CHECK(glm::length(f.screen(f.origin("root")) - (pivot + glm::dot(delta, way) * way)) < 0.25f);  // a line projects to a line: exact but for rounding
  const float distance = f.editor.pose().params[tx] - start.params[tx];
  char expected[64];
  std::snprintf(expected, sizeof expected, "Move along local X: %.3f m", static_cast<double>(distance));
  CHECK(firstLine(modal.label(f.editor)) == expected);

  modal.setConstraint(0);
  modal.update(f.editor, pivot + delta, false, false);
  f.refresh();
  const glm::vec3 worldMoved = f.origin("root") - origin;
  CHECK(std::abs(worldMoved.x) > 0.05f);
  CHECK(std::abs(worldMoved.y) < 1e-5f);
  CHECK(std::abs(worldMoved.z) < 1e-5f);
  CHECK(firstLine(modal.label(f.editor)).starts_with("Move along world X: "));
  // The rest frame is turned, so a world-axis move takes more than one of its DOFs.
  CHECK(f.value("root", "ty") != start.params[f.param("root", "ty")]);

  // A typed number with no axis goes along the joint's X, as in Blender.
  modal.setConstraint(0);
  CHECK(modal.space() == AxisSpace::None);
  for (char c : std::string("0.25")) modal.typeChar(c);
  modal.update(f.editor, pivot, false, false);
  CHECK(f.value("root", "tx") == start.params[tx] + 0.25f);
  CHECK(f.value("root", "ty") == start.params[f.param("root", "ty")]);
  CHECK(firstLine(modal.label(f.editor)) == "Move along local X: 0.25| m");
}

TEST_CASE("modal G: a prismatic joint slides along its axis by the cursor's travel along the axis on screen") {
  Fixture f;
  const Pose start = f.editor.pose();
  const glm::vec3 origin = f.origin("slide");
  const glm::vec2 pivot = f.screen(origin);
  const glm::vec3 axis = glm::mat3(f.fk.world[f.index("root")]) * glm::vec3(1, 0, 0);  // slide's rest offset is unturned
  ModalTransform modal;
  f.begin(modal, ModalKind::Move, "slide", pivot);
  modal.setConstraint(1);  // ignored: one axis only
  const glm::vec2 delta(-25.0f, 30.0f);
  modal.update(f.editor, pivot + delta, false, false);
  f.refresh();
  const glm::vec2 way = glm::normalize(f.screen(origin + 0.05f * axis) - pivot);
  CHECK(glm::length(f.screen(f.origin("slide")) - (pivot + glm::dot(delta, way) * way)) < 0.25f);  // a line projects to a line: exact but for rounding
  CHECK(glm::length(glm::cross(glm::normalize(f.origin("slide") - origin), axis)) < 1e-4f);
  const int slide = f.param("slide", "distance");
  for (int p = 0; p < f.skeleton->paramCount(); ++p) {
    if (p != slide) CHECK(f.editor.pose().params[p] == start.params[p]);
  }
  CHECK(firstLine(modal.label(f.editor)).starts_with("Move slide along its axis: "));
  CHECK(firstLine(modal.label(f.editor)).ends_with("  (X/Y/Z: a prismatic joint slides along its axis only)"));
  for (char c : std::string("-0.125")) modal.typeChar(c);
  modal.update(f.editor, pivot + delta, false, false);
  CHECK(f.value("slide", "distance") == -0.125f);
}

TEST_CASE("modal: ctrl snaps a turn to 5 degrees and a move to 1 cm") {
  Fixture f;
  const float start = f.value("hinge", "angle");
  const float sign = facing(f.rotation("hinge")[2], f.toViewer());
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "hinge", f.around("hinge", 0.0f));
  f.sweep(modal, "hinge", 0.0f, 32.0f, false, true);
  CHECK(f.value("hinge", "angle") == doctest::Approx(start + sign * degreesToRadians(30.0f)).epsilon(1e-5));
  f.sweep(modal, "hinge", 32.0f, 32.4f, false, true);  // still nearer 30 than 35
  CHECK(f.value("hinge", "angle") == doctest::Approx(start + sign * degreesToRadians(30.0f)).epsilon(1e-5));
  modal.confirm(f.editor);

  const glm::vec2 pivot = f.screen(f.origin("root"));
  const float tx = f.value("root", "tx");
  f.begin(modal, ModalKind::Move, "root", pivot);
  modal.setConstraint(0);
  modal.update(f.editor, pivot + glm::vec2(37.0f, 0.0f), false, false);
  const float free = f.value("root", "tx") - tx;
  modal.update(f.editor, pivot + glm::vec2(37.0f, 0.0f), false, true);
  const float snapped = f.value("root", "tx") - tx;
  CHECK(std::abs(snapped * 100.0f - std::round(snapped * 100.0f)) < 1e-3f);
  CHECK(std::abs(snapped - free) <= 0.005f + 1e-6f);
  CHECK(std::abs(snapped) >= 0.01f);
}

TEST_CASE("modal: shift counts a tenth of the motion since it went down, without a jump") {
  Fixture f;
  const glm::mat3 before = f.rotation("ball");
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 0.0f));
  f.sweep(modal, "ball", 0.0f, 10.0f);
  const Pose atShift = f.editor.pose();
  modal.update(f.editor, f.around("ball", 10.0f), true, false);  // shift goes down: nothing moves
  CHECK(f.editor.pose() == atShift);
  f.sweep(modal, "ball", 10.0f, 30.0f, true);  // 20 degrees of sweep count 2
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(12.0f, f.toViewer()) * before) < 1e-4f);
  const Pose atRelease = f.editor.pose();
  modal.update(f.editor, f.around("ball", 30.0f), false, false);  // shift comes up: nothing moves
  CHECK(f.editor.pose() == atRelease);
  f.sweep(modal, "ball", 30.0f, 40.0f);
  f.refresh();
  CHECK(maxDifference(f.rotation("ball"), turn(22.0f, f.toViewer()) * before) < 1e-4f);
  modal.cancel(f.editor);

  // G: 100 pixels, then 100 more with shift, put the origin 110 pixels along.
  const glm::vec2 pivot = f.screen(f.origin("root"));
  f.begin(modal, ModalKind::Move, "root", pivot);
  modal.update(f.editor, pivot + glm::vec2(100.0f, 0.0f), false, false);
  modal.update(f.editor, pivot + glm::vec2(200.0f, 0.0f), true, false);
  f.refresh();
  CHECK(glm::length(f.screen(f.origin("root")) - (pivot + glm::vec2(110.0f, 0.0f))) < 0.05f);
}

TEST_CASE("modal: cancel puts every value back exactly and records nothing; confirm is one undo step") {
  Fixture f;
  const Pose start = f.editor.pose();
  const std::size_t depth = f.editor.undoDepth();
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 0.0f));
  CHECK(f.editor.dragging());
  modal.setConstraint(2);
  f.sweep(modal, "ball", 0.0f, 80.0f);
  REQUIRE(f.editor.pose() != start);
  modal.cancel(f.editor);
  CHECK_FALSE(modal.active());
  CHECK_FALSE(f.editor.dragging());
  CHECK(f.editor.pose() == start);
  CHECK(f.editor.undoDepth() == depth);
  CHECK(modal.label(f.editor).empty());

  const glm::vec2 pivot = f.screen(f.origin("root"));
  f.begin(modal, ModalKind::Move, "root", pivot);
  for (int s = 1; s <= 5; ++s) modal.update(f.editor, pivot + glm::vec2(10.0f, 7.0f) * static_cast<float>(s), s % 2 == 0, s == 3);
  const Pose moved = f.editor.pose();
  REQUIRE(moved != start);
  modal.confirm(f.editor);
  CHECK_FALSE(f.editor.dragging());
  CHECK(f.editor.undoDepth() == depth + 1);
  CHECK(f.editor.undoLabel() == "Move root");
  f.editor.undo();
  CHECK(f.editor.pose() == start);
  f.editor.redo();
  CHECK(f.editor.pose() == moved);
}

TEST_CASE("modal: limits clamp, locked DOFs keep their values") {
  Fixture f;
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "hinge", f.around("hinge", 0.0f));
  for (char c : std::string("100")) modal.typeChar(c);
  modal.update(f.editor, f.around("hinge", 0.0f), false, false);
  CHECK(f.value("hinge", "angle") == 1.0f);
  modal.typeChar('-');
  modal.update(f.editor, f.around("hinge", 0.0f), false, false);
  CHECK(f.value("hinge", "angle") == -1.0f);
  modal.confirm(f.editor);

  f.begin(modal, ModalKind::Move, "root", f.screen(f.origin("root")));
  modal.setConstraint(1);
  for (char c : std::string("5")) modal.typeChar(c);
  modal.update(f.editor, f.screen(f.origin("root")), false, false);
  CHECK(f.value("root", "ty") == 1.0f);
  modal.cancel(f.editor);

  const Pose start = f.editor.pose();
  f.editor.setLocked(f.param("ball", "ry"), true);
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 0.0f));
  f.sweep(modal, "ball", 0.0f, 40.0f);
  CHECK(f.value("ball", "ry") == start.params[f.param("ball", "ry")]);
  CHECK(f.value("ball", "rx") != start.params[f.param("ball", "rx")]);
  CHECK(modal.label(f.editor).find("ry -17.2\u00b0 (locked)") != std::string::npos);
  modal.confirm(f.editor);

  f.editor.setLocked(f.param("root", "tx"), true);
  f.begin(modal, ModalKind::Move, "root", f.screen(f.origin("root")));
  modal.setConstraint(0);
  const Pose beforeMove = f.editor.pose();
  modal.update(f.editor, f.screen(f.origin("root")) + glm::vec2(80.0f, 0.0f), false, false);
  CHECK(f.editor.pose() == beforeMove);
  modal.cancel(f.editor);
}

TEST_CASE("modal: keys that cannot move the joint refuse with the reason and change nothing") {
  Fixture f;
  const Pose start = f.editor.pose();
  const struct {
    ModalKind kind;
    const char* joint;
    const char* message;
  } kRefused[] = {
      {ModalKind::Move, "ball", "G moves free and prismatic joints; 'ball' is spherical (R turns it); ctrl-drag a box for IK"},
      {ModalKind::Move, "hinge", "G moves free and prismatic joints; 'hinge' is revolute (R turns it); ctrl-drag a box for IK"},
      {ModalKind::Move, "tip", "G moves free and prismatic joints; 'tip' is fixed; ctrl-drag a box for IK"},
      {ModalKind::Rotate, "slide", "R turns revolute, spherical and free joints; 'slide' is prismatic (G moves it)"},
      {ModalKind::Rotate, "tip", "R turns revolute, spherical and free joints; 'tip' is fixed"},
      {ModalKind::Rotate, "follower", "'follower' follows 'hinge' (mimic): turn that joint instead"},
  };
  for (const auto& row : kRefused) {
    CAPTURE(row.joint);
    ModalTransform modal;
    const auto refused = modal.begin(row.kind, f.editor, f.fk.world, f.index(row.joint), f.camera, f.viewport, {400, 300});
    REQUIRE(refused.has_value());
    CHECK(*refused == row.message);
    CHECK_FALSE(modal.active());
    CHECK_FALSE(f.editor.dragging());
    modal.update(f.editor, {500, 200}, false, false);
    CHECK(f.editor.pose() == start);
  }
  f.editor.setLocked(f.param("hinge", "angle"), true);
  ModalTransform modal;
  CHECK(modal.begin(ModalKind::Rotate, f.editor, f.fk.world, f.index("hinge"), f.camera, f.viewport, {400, 300}) ==
        std::optional<std::string>("hinge.angle is locked"));
  for (const char* dof : {"tx", "ty", "tz"}) f.editor.setLocked(f.param("root", dof), true);
  CHECK(modal.begin(ModalKind::Move, f.editor, f.fk.world, f.index("root"), f.camera, f.viewport, {400, 300}) ==
        std::optional<std::string>("every translation DOF of 'root' is locked"));
  CHECK_THROWS_WITH_AS(modal.begin(ModalKind::Rotate, f.editor, f.fk.world, 99, f.camera, f.viewport, {400, 300}),
                       "ModalTransform::begin: joint 99 is out of range (7 joints)", std::invalid_argument);
}

TEST_CASE("modal: when something else ends the editor's drag (undo), the transform stops") {
  Fixture f;
  ModalTransform modal;
  f.begin(modal, ModalKind::Rotate, "ball", f.around("ball", 0.0f));
  f.sweep(modal, "ball", 0.0f, 20.0f);
  f.editor.undo();  // ends the drag as a step of its own, then undoes it
  modal.update(f.editor, f.around("ball", 40.0f), false, false);
  CHECK_FALSE(modal.active());
}
