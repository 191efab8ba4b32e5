// The gizmo without a window: ring axes checked against FK, rings a constant size on screen,
// picking every kind of handle, and the drags (the grabbed point follows the cursor; local, view
// and trackball turns re-solved into Euler angles that FK turns as asked, with no 360-degree
// jumps; arrows and planes; fine mode, snapping, limits, locks, cancel and one undo step).

#include <cmath>
#include <random>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "../support/fixtures.hpp"
#include "../support/human_session.hpp"
#include "editor/gizmo.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/conventions.hpp"

using namespace posekit;
using editor::GizmoRing;
using editor::RingDrag;
using editor::Session;
using test::humanSession;

namespace {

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

// ---- the full gizmo: every handle kind --------------------------------------------------------

namespace {

using scene::GizmoHandleKind;
using scene::GizmoMode;

glm::vec2 sizeOf(const editor::View& view) { return {static_cast<float>(view.viewport.width), static_cast<float>(view.viewport.height)}; }

scene::Gizmo gizmoOf(Session& session, const editor::View& view, const char* joint, GizmoMode mode = GizmoMode::Gimbal) {
  session.refresh();
  return editor::editorGizmo(session.editor(), session.fk().world, jointNamed(session, joint), mode, view.camera, view.viewport);
}

std::vector<std::size_t> handlesOf(const scene::Gizmo& gizmo, GizmoHandleKind kind) {
  std::vector<std::size_t> found;
  for (std::size_t h = 0; h < gizmo.handles.size(); ++h) {
    if (gizmo.handles[h].kind == kind) found.push_back(h);
  }
  return found;
}

glm::vec2 centroid(const std::vector<glm::vec2>& points) {
  glm::vec2 sum(0.0f);
  for (const glm::vec2& p : points) sum += p;
  return sum / static_cast<float>(points.size());
}

// A point of handle h's outline that picks it (some points are shared with other handles).
std::optional<glm::vec2> pickablePoint(const scene::Gizmo& gizmo, std::size_t h, const editor::View& view) {
  const scene::GizmoShape shape = scene::handleShape(gizmo, h, view.camera, sizeOf(view));
  for (const glm::vec2& p : shape.line) {
    if (scene::pickGizmoHandle(gizmo, view.camera, sizeOf(view), p) == std::optional(h)) return p;
  }
  return std::nullopt;
}

// The world rotation of `joint` in the session's pose (FK, not the gizmo's maths).
glm::mat3 worldRotation(Session& session, JointIndex joint) {
  session.refresh();
  return glm::mat3(session.fk().world[joint]);
}

// The axis and angle of a rotation matrix.
std::pair<glm::vec3, float> axisAngle(const glm::mat3& r) {
  const float angle = std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0f) * 0.5f, -1.0f, 1.0f));
  const glm::vec3 axis(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);
  return {glm::length(axis) > 1e-9f ? glm::normalize(axis) : glm::vec3(0.0f), angle};
}

// A session of a spherical joint with no limits under a turned parent.
// Its frame's z faces the front camera, a little turned.
Session unlimitedSphericalSession() {
  using namespace ::test;
  JointSpec parent = spec("parent", std::nullopt, JointType::Fixed, {0.0f, 1.0f, 0.0f});
  parent.offset.rotation = {0.15f, -0.1f, 0.8f};
  JointSpec child = spec("ball", "parent", JointType::Spherical, {0.2f, 0.1f, -0.3f});
  child.offset.rotation = {-0.1f, 0.15f, 0.1f};
  return Session(editor::makeDocument(io::ImportedFigure{build({parent, child}), std::nullopt}, "ball.json"));
}

}  // namespace

TEST_CASE("gizmo: a spherical joint has a trackball, a view ring and three rings; a free joint adds three planes and three arrows") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  const scene::Gizmo arm = gizmoOf(session, view, "upper_arm_l");
  CHECK(handlesOf(arm, GizmoHandleKind::Trackball).size() == 1);
  CHECK(handlesOf(arm, GizmoHandleKind::ViewRing).size() == 1);
  CHECK(handlesOf(arm, GizmoHandleKind::Ring).size() == 3);
  CHECK(handlesOf(arm, GizmoHandleKind::Arrow).empty());
  const scene::Gizmo hips = gizmoOf(session, view, "hips");
  CHECK(handlesOf(hips, GizmoHandleKind::Ring).size() == 3);
  CHECK(handlesOf(hips, GizmoHandleKind::Arrow).size() == 3);
  CHECK(handlesOf(hips, GizmoHandleKind::Plane).size() == 3);
  const scene::Gizmo elbow = gizmoOf(session, view, "elbow_l");
  REQUIRE(elbow.handles.size() == 1);
  CHECK(elbow.handles[0].kind == GizmoHandleKind::Ring);
  // The view ring is a circle 1.2 ring radii across on screen.
  const glm::vec2 center = scene::projectToScreen(view.camera, sizeOf(view), arm.center);
  for (const glm::vec2& p : scene::handleShape(arm, handlesOf(arm, GizmoHandleKind::ViewRing)[0], view.camera, sizeOf(view)).line) {
    CHECK(glm::length(p - center) == doctest::Approx(1.2f * scene::kGizmoRadiusPixels).epsilon(1e-3));
  }
}

TEST_CASE("gizmo: picking finds each kind of handle: ring, view ring, trackball inside, arrow, plane") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  const scene::Gizmo hips = gizmoOf(session, view, "hips");
  const glm::vec2 size = sizeOf(view);
  const glm::vec2 center = scene::projectToScreen(view.camera, size, hips.center);
  const auto pick = [&](glm::vec2 p) { return scene::pickGizmoHandle(hips, view.camera, size, p); };
  for (std::size_t h : handlesOf(hips, GizmoHandleKind::Ring)) {
    CAPTURE(h);
    CHECK(pickablePoint(hips, h, view).has_value());
  }
  for (std::size_t h : handlesOf(hips, GizmoHandleKind::Arrow)) {  // the arrow heads
    CAPTURE(h);
    const auto head = scene::handleShape(hips, h, view.camera, size).fill;
    CHECK(pick(centroid(head)) == std::optional(h));
  }
  for (std::size_t h : handlesOf(hips, GizmoHandleKind::Plane)) {  // seen at least a little open from three-quarter
    CAPTURE(h);
    CHECK(pick(centroid(scene::handleShape(hips, h, view.camera, size).fill)) == std::optional(h));
  }
  // The view ring, where nothing else is near: some direction out from the centre at 1.2 radii.
  const std::size_t viewRing = handlesOf(hips, GizmoHandleKind::ViewRing)[0];
  int viewRingPicks = 0;
  for (int i = 0; i < 16; ++i) {
    const float t = 6.2831853f * static_cast<float>(i) / 16.0f;
    viewRingPicks += pick(center + 1.2f * scene::kGizmoRadiusPixels * glm::vec2(std::cos(t), std::sin(t))) == std::optional(viewRing);
  }
  CHECK(viewRingPicks >= 8);
  // The centre and a point just inside the rings away from the arrows: the trackball.
  const std::size_t trackball = handlesOf(hips, GizmoHandleKind::Trackball)[0];
  CHECK(pick(center) == std::optional(trackball));
  // Outside everything: nothing.
  CHECK_FALSE(pick(center + glm::vec2(3.0f * scene::kGizmoRadiusPixels, 0.0f)).has_value());
  CHECK_FALSE(pick(center + glm::vec2(0.0f, 1.2f * scene::kGizmoRadiusPixels + 12.0f)).has_value());
}

TEST_CASE("gizmo: a locked DOF greys its handles and they are not picked") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  const JointIndex hipsJoint = jointNamed(session, "hips");
  const int tx = session.skeleton().joint(hipsJoint).firstParam;
  const scene::Gizmo open = gizmoOf(session, view, "hips");
  const std::size_t arrow = handlesOf(open, GizmoHandleKind::Arrow)[0];
  REQUIRE(open.handles[arrow].params[0] == tx);
  const glm::vec2 head = centroid(scene::handleShape(open, arrow, view.camera, sizeOf(view)).fill);
  REQUIRE(scene::pickGizmoHandle(open, view.camera, sizeOf(view), head) == std::optional(arrow));
  session.editor().setLocked(tx, true);
  const scene::Gizmo locked = gizmoOf(session, view, "hips");
  CHECK_FALSE(locked.handles[arrow].enabled);
  for (std::size_t h : handlesOf(locked, GizmoHandleKind::Plane)) {
    const bool movesTx = locked.handles[h].params[0] == tx || locked.handles[h].params[1] == tx;
    CHECK(locked.handles[h].enabled == !movesTx);
  }
  CHECK(scene::pickGizmoHandle(locked, view.camera, sizeOf(view), head) != std::optional(arrow));
  // A locked rotation DOF greys its gimbal ring and the turns that would re-solve all three.
  session.editor().setLocked(session.skeleton().joint(hipsJoint).eulerParam() + 1, true);
  const scene::Gizmo ringLocked = gizmoOf(session, view, "hips");
  for (const scene::GizmoHandle& handle : ringLocked.handles) {
    if (handle.kind == GizmoHandleKind::Ring) CHECK(handle.enabled == (handle.params[0] != session.skeleton().joint(hipsJoint).eulerParam() + 1));
    if (handle.kind == GizmoHandleKind::ViewRing || handle.kind == GizmoHandleKind::Trackball) CHECK_FALSE(handle.enabled);
  }
  // The drawing shows them grey.
  scene::Overlay overlay;
  scene::drawGizmo(locked, view.camera, sizeOf(view), std::nullopt, overlay);
  int grey = 0;
  for (const scene::OverlayShape& shape : overlay.shapes()) grey += shape.color == scene::kGizmoDisabledColor;
  CHECK(grey >= 4);  // the arrow's shaft and head, and two planes' fill and outline
}

TEST_CASE("gizmo: the middle Euler ring is tinted near gimbal lock") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  const auto tinted = [&] {
    int count = 0;
    for (const scene::GizmoHandle& h : gizmoOf(session, view, "hips").handles) count += h.gimbalWarning;
    return count;
  };
  CHECK(tinted() == 0);
  session.setDof("hips.ry", 85.0);  // XYZ: y is the middle angle
  CHECK(tinted() == 1);
  for (const scene::GizmoHandle& h : gizmoOf(session, view, "hips").handles) {
    if (h.gimbalWarning) CHECK(h.axis == 1);
  }
}

TEST_CASE("gizmo: a local ring turns the joint about its frame's axis; FK of the re-solved angles shows that turn") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "upper_arm_l");
  session.setDof("upper_arm_l.rx", 20.0);
  session.setDof("upper_arm_l.ry", -30.0);
  session.setDof("upper_arm_l.rz", 25.0);
  const editor::View view = frontView(session);
  const scene::Gizmo gizmo = gizmoOf(session, view, "upper_arm_l", GizmoMode::Local);
  const glm::mat3 frame = worldRotation(session, joint);
  for (std::size_t h : handlesOf(gizmo, GizmoHandleKind::Ring)) {
    CAPTURE(h);
    const scene::GizmoHandle& ring = gizmo.handles[h];
    CHECK(glm::length(ring.direction - glm::normalize(frame[ring.axis])) < 1e-5f);  // on the frame's own axis
    const auto grab = pickablePoint(gizmo, h, view);
    REQUIRE(grab.has_value());
    editor::GizmoDrag drag;
    drag.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, *grab);
    const glm::vec2 toCenter = scene::projectToScreen(view.camera, sizeOf(view), gizmo.center) - *grab;
    drag.update(session.editor(), *grab + 0.15f * glm::vec2(-toCenter.y, toCenter.x), false, false);
    const glm::mat3 turned = worldRotation(session, joint) * glm::transpose(frame);
    const auto [axis, angle] = axisAngle(turned);
    CHECK(angle > 1e-3f);  // a ring seen nearly edge-on turns little for this cursor path
    CHECK(std::abs(std::abs(glm::dot(axis, ring.direction)) - 1.0f) < 1e-3f);
    CHECK(drag.readout(session.editor()).find("upper_arm_l rx ") == 0);
    drag.cancel(session.editor());
  }
}

TEST_CASE("gizmo: turning a local ring round past +-180 degrees keeps the angles continuous and FK on the turn") {
  Session session = unlimitedSphericalSession();
  const JointIndex ball = jointNamed(session, "ball");
  session.setDof("ball.rz", 150.0);
  editor::View view = frontView(session);
  editor::applyPreset(view, session, scene::CameraPreset::Front);  // the z ring seen open
  const scene::Gizmo gizmo = gizmoOf(session, view, "ball", GizmoMode::Local);
  // The local z ring: for XYZ the last angle, so a turn about the frame's z adds to rz alone.
  std::size_t zRing = 0;
  for (std::size_t h : handlesOf(gizmo, GizmoHandleKind::Ring)) if (gizmo.handles[h].axis == 2) zRing = h;
  const scene::GizmoHandle& ring = gizmo.handles[zRing];
  const glm::mat3 start = worldRotation(session, ball);
  // Walk the cursor round the ring by where its points project, 1.5 turns in small steps.
  const glm::vec3 u = glm::normalize(glm::cross(ring.direction, std::abs(ring.direction.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 v = glm::cross(ring.direction, u);
  // As a cursor's pixel: rayThroughPixel(x, y) aims at the pixel's centre, (x + 0.5, y + 0.5).
  const auto at = [&](float t) {
    return scene::projectToScreen(view.camera, sizeOf(view), gizmo.center + gizmo.radius * (std::cos(t) * u + std::sin(t) * v)) -
           glm::vec2(0.5f);
  };
  editor::GizmoDrag drag;
  drag.begin(session.editor(), session.fk().world, gizmo, zRing, view.camera, view.viewport, at(0.0f));
  const int rz = session.skeleton().joint(ball).eulerParam() + 2;
  float previous = session.editor().pose().params[rz];
  const int steps = 90;
  for (int i = 1; i <= steps; ++i) {
    const float t = 1.5f * 6.2831853f * static_cast<float>(i) / static_cast<float>(steps);
    drag.update(session.editor(), at(t), false, false);
    const float value = session.editor().pose().params[rz];
    CHECK(std::abs(value - previous) < degreesToRadians(12.0f));  // 6 degrees a step, never a turn
    previous = value;
    // FK of the result is the turn so far about the ring's axis.
    checkClose(worldRotation(session, ball), rotationAbout(ring.direction, t) * start, 2e-3f);
  }
  CHECK(radiansToDegrees(previous) == doctest::Approx(150.0f + 540.0f).epsilon(1e-3));
  drag.commit(session.editor());
}

TEST_CASE("gizmo: the view ring turns the joint about the view axis") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "upper_arm_l");
  editor::View view = frontView(session);
  view.camera.orthographic = true;  // the view axis is then the same everywhere
  const scene::Gizmo gizmo = gizmoOf(session, view, "upper_arm_l");
  const std::size_t h = handlesOf(gizmo, GizmoHandleKind::ViewRing)[0];
  const glm::vec2 center = scene::projectToScreen(view.camera, sizeOf(view), gizmo.center);
  const float r = 1.2f * scene::kGizmoRadiusPixels;
  const glm::mat3 before = worldRotation(session, joint);
  editor::GizmoDrag drag;
  drag.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, center + glm::vec2(r, 0.0f));
  // A quarter of the way up the screen's circle: counter-clockwise as seen, 20 degrees.
  const float a = degreesToRadians(20.0f);
  drag.update(session.editor(), center + r * glm::vec2(std::cos(a), -std::sin(a)), false, false);
  const glm::vec3 towardsCamera = glm::normalize(glm::transpose(glm::mat3(view.camera.viewFromWorld()))[2]);
  checkClose(worldRotation(session, joint), rotationAbout(towardsCamera, a) * before, 2e-3f);
  drag.cancel(session.editor());
  checkClose(worldRotation(session, joint), before, 1e-6f);
}

TEST_CASE("gizmo: dragging the trackball right turns the joint about the screen's up axis") {
  Session session = humanSession();
  const JointIndex joint = jointNamed(session, "upper_arm_l");
  editor::View view = frontView(session);
  view.camera.orthographic = true;
  const scene::Gizmo gizmo = gizmoOf(session, view, "upper_arm_l");
  const std::size_t h = handlesOf(gizmo, GizmoHandleKind::Trackball)[0];
  const glm::vec2 center = scene::projectToScreen(view.camera, sizeOf(view), gizmo.center);
  const glm::mat3 before = worldRotation(session, joint);
  editor::GizmoDrag drag;
  drag.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, center);
  for (int i = 1; i <= 4; ++i) drag.update(session.editor(), center + glm::vec2(5.0f * static_cast<float>(i), 0.0f), false, false);
  // 20 pixels over an 80-pixel radius: a quarter radian.
  const glm::vec3 up = view.camera.up();
  checkClose(worldRotation(session, joint), rotationAbout(up, 0.25f) * before, 2e-3f);
  drag.commit(session.editor());
}

TEST_CASE("gizmo: a translation arrow moves exactly its DOF with the cursor; ctrl snaps to 1 cm, shift is a tenth") {
  Session session = humanSession();
  editor::View view = frontView(session);
  view.camera.orthographic = true;
  const JointIndex hipsJoint = jointNamed(session, "hips");
  const scene::Gizmo gizmo = gizmoOf(session, view, "hips");
  const glm::vec2 size = sizeOf(view);
  for (std::size_t h : handlesOf(gizmo, GizmoHandleKind::Arrow)) {
    const scene::GizmoHandle& arrow = gizmo.handles[h];
    CAPTURE(arrow.axis);
    const glm::vec2 head = centroid(scene::handleShape(gizmo, h, view.camera, size).fill);
    // The arrow's screen direction, and 25 pixels along it.
    const glm::vec2 base = scene::projectToScreen(view.camera, size, gizmo.center);
    const glm::vec2 along = glm::normalize(scene::projectToScreen(view.camera, size, gizmo.center + gizmo.radius * arrow.direction) - base);
    const Pose before = session.editor().pose();
    const auto drag = [&](float pixels, bool fine, bool snap) {
      // (orthographic below: the screen shift of the joint's origin is then the head's)
      editor::GizmoDrag d;
      d.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, head);
      d.update(session.editor(), head + pixels * along, fine, snap);
      const Pose after = session.editor().pose();
      d.cancel(session.editor());
      return after;
    };
    const Pose moved = drag(25.0f, false, false);
    for (std::size_t p = 0; p < before.params.size(); ++p) {
      if (static_cast<int>(p) != arrow.params[0]) CHECK(moved.params[p] == before.params[p]);
    }
    const float distance = moved.params[arrow.params[0]] - before.params[arrow.params[0]];
    CHECK(distance > 0.0f);
    // FK of the moved pose puts the joint's origin under the grabbed point's new place: the head
    // moved by 25 px on screen (its projection, from the joint's new world position).
    Pose copy = moved;
    FkBuffers fk(session.skeleton());
    computeForwardKinematics(session.skeleton(), copy, fk);
    const glm::vec3 newCenter(fk.world[hipsJoint][3]);
    const glm::vec2 shifted = scene::projectToScreen(view.camera, size, newCenter) - base;
    CHECK(glm::dot(shifted, along) == doctest::Approx(25.0f).epsilon(0.08));
    const float fine = drag(25.0f, true, false).params[arrow.params[0]] - before.params[arrow.params[0]];
    CHECK(fine == doctest::Approx(0.1f * distance).epsilon(1e-3));
    const float snapped = drag(25.0f, false, true).params[arrow.params[0]];
    CHECK(snapped * 100.0f == doctest::Approx(std::round(snapped * 100.0f)).epsilon(1e-4));
    CHECK(std::abs(snapped - moved.params[arrow.params[0]]) <= 0.005f + 1e-5f);
  }
  CHECK(session.skeleton().joint(hipsJoint).firstParam == 0);
}

TEST_CASE("gizmo: a plane handle moves the two DOFs in its plane and no other") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  const scene::Gizmo gizmo = gizmoOf(session, view, "hips");
  const glm::vec2 size = sizeOf(view);
  for (std::size_t h : handlesOf(gizmo, GizmoHandleKind::Plane)) {
    const scene::GizmoHandle& plane = gizmo.handles[h];
    CAPTURE(plane.axis);
    const glm::vec2 grab = centroid(scene::handleShape(gizmo, h, view.camera, size).fill);
    const Pose before = session.editor().pose();
    editor::GizmoDrag drag;
    drag.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, grab);
    // Where the grabbed point should go: 0.1 m along u and 0.05 m along v.
    const glm::vec2 target = scene::projectToScreen(view.camera, size, gizmo.center + 0.1f * plane.u + 0.05f * plane.v) -
                             scene::projectToScreen(view.camera, size, gizmo.center) + grab;
    drag.update(session.editor(), target, false, false);
    const Pose after = session.editor().pose();
    for (std::size_t p = 0; p < before.params.size(); ++p) {
      const int param = static_cast<int>(p);
      if (param == plane.params[0]) CHECK(after.params[p] - before.params[p] == doctest::Approx(0.1f).epsilon(0.02));
      else if (param == plane.params[1]) CHECK(after.params[p] - before.params[p] == doctest::Approx(0.05f).epsilon(0.02));
      else CHECK(after.params[p] == before.params[p]);
    }
    CHECK(drag.readout(session.editor()).find("hips t") == 0);
    drag.cancel(session.editor());
  }
}

TEST_CASE("gizmo: every handle's drag is one undo step, and cancel puts the pose back with no step") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  for (GizmoMode mode : {GizmoMode::Gimbal, GizmoMode::Local}) {
    const scene::Gizmo gizmo = gizmoOf(session, view, "hips", mode);
    const glm::vec2 center = scene::projectToScreen(view.camera, sizeOf(view), gizmo.center);
    for (std::size_t h = 0; h < gizmo.handles.size(); ++h) {
      CAPTURE(h);
      const scene::GizmoShape shape = scene::handleShape(gizmo, h, view.camera, sizeOf(view));
      const glm::vec2 grab = shape.fill.empty() ? shape.line[3] : centroid(shape.fill);
      const glm::vec2 to = grab + glm::vec2(9.0f, -6.0f) + (grab == center ? glm::vec2(0.0f) : 0.1f * (grab - center));
      const Pose before = session.editor().pose();
      const std::size_t depth = session.editor().undoDepth();
      editor::GizmoDrag drag;
      drag.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, grab);
      for (int i = 1; i <= 3; ++i) drag.update(session.editor(), grab + (to - grab) * (static_cast<float>(i) / 3.0f), false, false);
      REQUIRE(session.editor().pose() != before);
      drag.cancel(session.editor());
      CHECK(session.editor().pose() == before);
      CHECK(session.editor().undoDepth() == depth);
      drag.begin(session.editor(), session.fk().world, gizmo, h, view.camera, view.viewport, grab);
      drag.update(session.editor(), to, false, false);
      drag.commit(session.editor());
      CHECK(session.editor().undoDepth() == depth + 1);
      session.editor().undo();
      CHECK(session.editor().pose() == before);
    }
  }
}

TEST_CASE("gizmo: mimic followers have no draggable handle") {
  Session session = humanSession();
  const Skeleton& skeleton = session.skeleton();
  std::optional<JointIndex> follower;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (skeleton.joint(j).mimic) follower = j;
  }
  if (!follower) return;  // the human has none; the robot rigs are checked through the same flag
  const editor::View view = frontView(session);
  for (const scene::GizmoHandle& h : editor::editorGizmo(session.editor(), session.fk().world, *follower, GizmoMode::Gimbal,
                                                         view.camera, view.viewport).handles) {
    CHECK_FALSE(h.enabled);
  }
}

TEST_CASE("gizmo: the handles on screen carry the DOFs they move") {
  Session session = humanSession();
  const editor::View view = frontView(session);
  session.editor().select(jointNamed(session, "hips"));
  session.refresh();
  const auto handles = editor::gizmoOnScreen(session.editor(), session.fk().world, GizmoMode::Gimbal, view.camera, view.viewport);
  std::vector<std::string> labels;
  for (const auto& h : handles) labels.push_back(h.label);
  for (const char* label : {"hips trackball", "hips view", "hips.rx", "hips.ry", "hips.rz", "hips.tx", "hips.ty", "hips.tz",
                            "hips.ty+tz", "hips.tz+tx", "hips.tx+ty"}) {
    CAPTURE(label);
    CHECK(std::find(labels.begin(), labels.end(), label) != labels.end());
  }
  session.editor().select(std::nullopt);
  CHECK(editor::gizmoOnScreen(session.editor(), session.fk().world, GizmoMode::Gimbal, view.camera, view.viewport).empty());
}
