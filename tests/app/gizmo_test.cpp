// The rotate gizmo without a window: ring axes checked against FK, rings a constant size on
// screen, picking, and the drag (the grabbed point follows the cursor, fine mode, snapping,
// limits, cancel and one undo step).

#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "editor/gizmo.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/conventions.hpp"

using namespace posekit;
using editor::GizmoRing;
using editor::RingDrag;
using editor::Session;

namespace {

Session humanSession() {
  const std::filesystem::path rig = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";
  auto figure = io::openFigureFile(rig);
  REQUIRE(figure.ok());
  return Session(editor::makeDocument(std::move(figure).value(), rig));
}

JointIndex jointNamed(const Session& session, const char* name) {
  const auto joint = session.skeleton().findJoint(name);
  REQUIRE(joint.has_value());
  return *joint;
}

editor::View frontView(const Session& session) {
  editor::View view;
  view.viewport = {0, 0, 800, 600};
  view.camera.applyPreset(scene::CameraPreset::ThreeQuarter);
  view.frame(session.skeleton(), session.fk().world);
  return view;
}

// The world rotation of `joint` after setting `param` to `value` (FK, not the gizmo's maths).
glm::mat3 worldRotationWith(Session& session, JointIndex joint, int param, float value) {
  Pose pose = session.editor().pose();
  pose.params[param] = value;
  FkBuffers fk(session.skeleton());
  computeForwardKinematics(session.skeleton(), pose, fk);
  return glm::mat3(fk.world[joint]);
}

glm::mat3 rotationAbout(const glm::vec3& axis, float angle) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), angle, axis));
}

void checkClose(const glm::mat3& a, const glm::mat3& b, float tolerance) {
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) CHECK(std::abs(a[c][r] - b[c][r]) < tolerance);
  }
}

}  // namespace

TEST_CASE("gizmo: each Euler ring turns the joint about its own world axis, for every order") {
  Session session = humanSession();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> angle(-1.2f, 1.2f);
  for (const char* name : {"upper_arm_l", "thigh_l", "hips"}) {  // spherical XYZ, spherical YZX, free
    CAPTURE(name);
    const JointIndex joint = jointNamed(session, name);
    const JointDesc& desc = session.skeleton().joint(joint);
    const int first = desc.eulerParam();
    Pose pose = session.editor().pose();
    for (int a = 0; a < 3; ++a) pose.params[first + a] = angle(rng);
    session.editor().applyPose(pose, "random");
    session.refresh();
    const editor::View view = frontView(session);
    const auto rings = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport);
    REQUIRE(rings.size() == 3);
    for (const GizmoRing& ring : rings) {
      CAPTURE(ring.axis);
      // Changing the ring's DOF by d turns the joint's world frame by d about the ring's normal.
      const float d = 0.3f;
      const float value = session.editor().pose().params[ring.param];
      const glm::mat3 before = worldRotationWith(session, joint, ring.param, value);
      const glm::mat3 after = worldRotationWith(session, joint, ring.param, value + d);
      checkClose(after, rotationAbout(ring.normal, d) * before, 1e-4f);
      CHECK(glm::length(ring.center - glm::vec3(session.fk().world[joint][3])) < 1e-6f);
    }
  }
}

TEST_CASE("gizmo: a revolute joint has one ring on its axis, a prismatic or fixed joint none") {
  Session session = humanSession();
  const JointIndex elbow = jointNamed(session, "elbow_l");
  const editor::View view = frontView(session);
  const auto rings = editor::gizmoRings(session.editor(), session.fk().world, elbow, view.camera, view.viewport);
  REQUIRE(rings.size() == 1);
  const int param = session.skeleton().joint(elbow).firstParam;
  checkClose(worldRotationWith(session, elbow, param, 0.4f), rotationAbout(rings[0].normal, 0.4f) * worldRotationWith(session, elbow, param, 0.0f), 1e-4f);
  CHECK(editor::gizmoRings(session.editor(), session.fk().world, jointNamed(session, "head_end"), view.camera, view.viewport).empty());
}

TEST_CASE("gizmo: rings are the same size on screen at any zoom") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "chest");
  for (float distance : {2.0f, 6.0f, 20.0f}) {
    CAPTURE(distance);
    editor::View view = frontView(session);
    view.camera.distance = distance;
    for (bool ortho : {false, true}) {
      view.camera.orthographic = ortho;
      const auto rings = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport);
      const glm::vec2 center = editor::projectToViewport(view.camera, view.viewport, rings[0].center);
      float widest = 0.0f;
      for (const GizmoRing& ring : rings) {
        for (const glm::vec2& p : editor::ringOnScreen(ring, view.camera, view.viewport)) widest = std::max(widest, glm::length(p - center));
      }
      CHECK(widest == doctest::Approx(editor::kGizmoRadiusPixels).epsilon(0.06));
    }
  }
}

TEST_CASE("gizmo: picking takes the ring under the cursor, and never a locked one") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "upper_arm_l");
  const editor::View view = frontView(session);
  auto rings = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport);
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto points = editor::ringOnScreen(rings[r], view.camera, view.viewport);
    // A point of this ring that no other ring passes near.
    for (const glm::vec2& p : points) {
      const auto picked = editor::pickRing(rings, view.camera, view.viewport, p);
      REQUIRE(picked.has_value());
      if (*picked == r) {
        session.editor().setLocked(rings[r].param, true);
        const auto locked = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport);
        CHECK_FALSE(locked[r].enabled);
        CHECK(editor::pickRing(locked, view.camera, view.viewport, p) != std::optional<std::size_t>(r));
        session.editor().setLocked(rings[r].param, false);
        break;
      }
    }
  }
  const glm::vec2 far = editor::projectToViewport(view.camera, view.viewport, rings[0].center) + glm::vec2(300, 0);
  CHECK_FALSE(editor::pickRing(rings, view.camera, view.viewport, far).has_value());
}

TEST_CASE("gizmo: the grabbed point of a ring follows the cursor") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "elbow_l");
  session.setDof("elbow_l.angle", 40.0);
  session.refresh();
  editor::View view = frontView(session);
  editor::look(view, session, scene::CameraView{std::nullopt, 30.0f, 55.0f, 3.0f});  // the elbow's ring seen open
  const auto rings = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport);
  REQUIRE(rings.size() == 1);
  const GizmoRing& ring = rings[0];
  const auto points = editor::ringOnScreen(ring, view.camera, view.viewport);
  // Grab the ring where it is widest on screen (seen face-on there), then move 10 px along it.
  const glm::vec2 center = editor::projectToViewport(view.camera, view.viewport, ring.center);
  std::size_t grab = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (glm::length(points[i] - center) > glm::length(points[grab] - center)) grab = i;
  }
  const glm::vec2 along = glm::normalize(points[grab + 1 == points.size() ? 1 : grab + 1] - points[grab]);
  RingDrag drag;
  drag.begin(session.editor(), ring, view.camera, view.viewport, points[grab]);
  const glm::vec2 cursor = points[grab] + 10.0f * along;
  drag.update(session.editor(), cursor, false, false);
  const float turned = session.editor().pose().params[ring.param] - drag.startValue();
  CHECK(std::abs(turned) > 0.05f);
  // The grabbed point, turned by that much about the ring's normal, lands near the cursor.
  const glm::vec3 u = glm::normalize(glm::cross(ring.normal, std::abs(ring.normal.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 v = glm::cross(ring.normal, u);
  const float t = static_cast<float>(2.0 * kPi) * static_cast<float>(grab) / static_cast<float>(points.size() - 1);
  const glm::vec3 grabbed = ring.center + ring.radius * (std::cos(t) * u + std::sin(t) * v);
  const glm::vec3 moved = ring.center + rotationAbout(ring.normal, turned) * (grabbed - ring.center);
  CHECK(glm::length(editor::projectToViewport(view.camera, view.viewport, moved) - cursor) < 2.5f);
  drag.commit(session.editor());
}

TEST_CASE("gizmo: fine mode turns a tenth as far, snapping rounds to 5 degrees, limits clamp") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "elbow_l");  // limits 0..150 degrees
  session.setDof("elbow_l.angle", 40.0);
  session.refresh();
  const editor::View view = frontView(session);
  const GizmoRing ring = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport)[0];
  const glm::vec2 at = editor::ringOnScreen(ring, view.camera, view.viewport)[8];
  const auto travel = [&](glm::vec2 delta, bool fine, bool snap) {
    RingDrag drag;
    drag.begin(session.editor(), ring, view.camera, view.viewport, at);
    drag.update(session.editor(), at + delta, fine, snap);
    const float turned = session.editor().pose().params[ring.param] - drag.startValue();
    drag.cancel(session.editor());
    return turned;
  };
  const glm::vec2 step(6.0f, 4.0f);
  const float full = travel(step, false, false);
  REQUIRE(std::abs(full) > 1e-3f);
  CHECK(travel(step, true, false) == doctest::Approx(full * 0.1f).epsilon(1e-3));
  RingDrag drag;
  drag.begin(session.editor(), ring, view.camera, view.viewport, at);
  drag.update(session.editor(), at + step, false, true);
  const float snapped = radiansToDegrees(session.editor().pose().params[ring.param]);
  CHECK(snapped / 5.0f == doctest::Approx(std::round(snapped / 5.0f)).epsilon(1e-4));
  drag.update(session.editor(), at + 1000.0f * step, false, false);  // far past a limit
  const float value = radiansToDegrees(session.editor().pose().params[ring.param]);
  CHECK((value == doctest::Approx(150.0f) || value == doctest::Approx(0.0f)));
  drag.cancel(session.editor());
}

TEST_CASE("gizmo: a drag is one undo step; cancel restores the values and records nothing") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "upper_arm_l");
  const editor::View view = frontView(session);
  const Pose before = session.editor().pose();
  const std::size_t depth = session.editor().undoDepth();
  const GizmoRing ring = editor::gizmoRings(session.editor(), session.fk().world, joint, view.camera, view.viewport)[0];
  const glm::vec2 at = editor::ringOnScreen(ring, view.camera, view.viewport)[5];
  RingDrag drag;
  drag.begin(session.editor(), ring, view.camera, view.viewport, at);
  for (int i = 1; i <= 5; ++i) drag.update(session.editor(), at + glm::vec2(4.0f * i, 3.0f * i), false, false);
  REQUIRE(session.editor().pose() != before);
  drag.cancel(session.editor());
  CHECK(session.editor().pose() == before);
  CHECK(session.editor().undoDepth() == depth);

  drag.begin(session.editor(), ring, view.camera, view.viewport, at);
  for (int i = 1; i <= 5; ++i) drag.update(session.editor(), at + glm::vec2(4.0f * i, 3.0f * i), false, false);
  const Pose dragged = session.editor().pose();
  drag.commit(session.editor());
  CHECK(session.editor().undoDepth() == depth + 1);
  // Only the ring's DOF changed.
  for (std::size_t p = 0; p < before.params.size(); ++p) {
    if (static_cast<int>(p) != ring.param) CHECK(dragged.params[p] == before.params[p]);
  }
  session.editor().undo();
  CHECK(session.editor().pose() == before);
}
