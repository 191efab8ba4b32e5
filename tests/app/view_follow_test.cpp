// The view following a walking clip (View > Follow), framing every frame of the animation (View >
// Frame whole animation), and the grid and clipping planes sized to a newly opened figure.

#include <filesystem>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "editor/session.hpp"
#include "editor/view.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/interchange.hpp"
#include "support/human_session.hpp"

using namespace posekit;
using editor::Session;
using editor::View;
namespace fs = std::filesystem;

namespace {

// CMU subject 2, trial 2: a walk of about 4 m, in centimetres (auto scale reads it at 0.01).
const fs::path kWalk = POSEKIT_TEST_DATA_DIR "/real/bvh/cmu_02_02_dazfriendly.bvh";

Session walkSession(View& view) {
  Session session = test::humanSession();
  REQUIRE(session.openRig(kWalk));
  REQUIRE(session.consumeRigOpened());
  view.viewport = {0, 0, 800, 600};
  editor::showNewFigure(view, session);
  return session;
}

void goTo(Session& session, View& view, double frame) {
  session.goToFrame(frame);
  session.refresh();
  editor::trackFigure(view, session);
}

glm::vec3 clipOf(const View& view, const glm::vec3& world) {
  const glm::vec4 clip = view.camera.clipFromWorld(view.viewport.aspect()) * glm::vec4(world, 1.0f);
  return glm::vec3(clip) / clip.w;
}

bool inView(const View& view, const glm::vec3& world) {
  const glm::vec3 ndc = clipOf(view, world);
  return std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f && std::abs(ndc.z) < 1.0f;
}

}  // namespace

TEST_CASE("view: a new figure sizes the camera and the grid to its rest height") {
  View view;
  Session session = walkSession(view);
  CHECK(view.camera.sceneSize == doctest::Approx(1.52686f).epsilon(1e-3));
  CHECK(view.scene.gridLayout.major == 1.0f);
  const glm::vec3 root = editor::rootPosition(session);
  CHECK(view.scene.gridLayout.centerX == doctest::Approx(root.x));
  CHECK(view.scene.gridLayout.centerZ == doctest::Approx(root.z));
  // Read as metres, the same clip is 150 m tall: 100 m majors, clipping planes 90 times as far.
  session.setAutoImportScale(false);
  REQUIRE(session.openRig(kWalk));
  editor::showNewFigure(view, session);
  CHECK(view.camera.sceneSize == doctest::Approx(152.686f).epsilon(1e-3));
  CHECK(view.scene.gridLayout.major == doctest::Approx(100.0f));
  CHECK(inView(view, editor::rootPosition(session)));
}

TEST_CASE("view: follow moves the camera target with the root; orbit, zoom and pan still work") {
  View view;
  Session session = walkSession(view);
  goTo(session, view, 0);
  editor::setFollow(view, session, true);
  const glm::vec3 offset = view.camera.target - editor::rootPosition(session);
  const glm::vec3 start = editor::rootPosition(session);
  for (double frame = 10; frame <= 290; frame += 10) {
    goTo(session, view, frame);
    CAPTURE(frame);
    const glm::vec3 root = editor::rootPosition(session);
    CHECK(glm::length(view.camera.target - root - offset) < 1e-4f);
    CHECK(inView(view, root));
  }
  CHECK(glm::length(editor::rootPosition(session) - start) > 2.0f);  // it did walk away from the start

  // Orbit and zoom leave the target on the root; a pan shifts it, and that shift is kept.
  view.camera.orbit(0.5f, 0.2f);
  view.camera.zoom(0.5f);
  view.camera.pan(40.0f, 0.0f, 600.0f);
  const glm::vec3 panned = view.camera.target - editor::rootPosition(session);
  CHECK(glm::length(panned - offset) > 1e-3f);
  goTo(session, view, 100);
  CHECK(glm::length(view.camera.target - editor::rootPosition(session) - panned) < 1e-4f);

  // Off, the camera stays where it is while the figure walks.
  editor::setFollow(view, session, false);
  const glm::vec3 target = view.camera.target;
  goTo(session, view, 250);
  CHECK(view.camera.target == target);
}

TEST_CASE("view: with follow on, an edit that moves the root at one frame leaves the camera") {
  View view;
  Session session = walkSession(view);
  goTo(session, view, 40);
  editor::setFollow(view, session, true);
  const glm::vec3 target = view.camera.target;
  const auto tx = session.skeleton().findParam(0, "tx");
  REQUIRE(tx.has_value());
  const glm::vec3 before = editor::rootPosition(session);
  session.editor().setParam(*tx, session.editor().pose().params[*tx] + 0.5f);  // as a drag of the hips would
  session.refresh();
  editor::trackFigure(view, session);
  CHECK(glm::length(editor::rootPosition(session) - before) > 0.4f);
  CHECK(view.camera.target == target);
  // The playhead moving on follows again, from where the root now is.
  goTo(session, view, 41);
  CHECK(glm::length(view.camera.target - target) > 0.0f);
}

TEST_CASE("view: turning follow on does not move the camera") {
  View view;
  Session session = walkSession(view);
  goTo(session, view, 120);
  const glm::vec3 target = view.camera.target;
  editor::setFollow(view, session, true);
  editor::trackFigure(view, session);
  CHECK(view.camera.target == target);
}

TEST_CASE("view: the whole animation's bounds hold the root and the boxes at every frame of a walk") {
  View view;
  Session session = walkSession(view);
  const Bounds all = editor::animationBounds(session);
  const Animation& animation = session.editor().animation();
  REQUIRE(animation.end() - animation.start() > 200);
  FkBuffers fk(session.skeleton());
  for (double frame = animation.start(); frame <= animation.end(); frame += 1) {
    goTo(session, view, frame);
    const glm::vec3 root = editor::rootPosition(session);
    CAPTURE(frame);
    CHECK(glm::all(glm::greaterThanEqual(root, all.min)));
    CHECK(glm::all(glm::lessThanEqual(root, all.max)));
    const Bounds now = proxyBounds(session.skeleton(), session.fk().world);
    CHECK(glm::all(glm::greaterThanEqual(now.min, all.min - 1e-4f)));
    CHECK(glm::all(glm::lessThanEqual(now.max, all.max + 1e-4f)));
  }
  // The walk covers more ground than any one frame's boxes.
  goTo(session, view, animation.start());
  const Bounds first = proxyBounds(session.skeleton(), session.fk().world);
  CHECK(glm::length(all.max - all.min) > glm::length(first.max - first.min) + 2.0f);
}

TEST_CASE("view: framing the whole animation keeps the root in view at every frame, and turns follow off") {
  View view;
  Session session = walkSession(view);
  editor::setFollow(view, session, true);
  goTo(session, view, 150);
  editor::frameAnimation(view, session);
  CHECK_FALSE(view.follow);
  const Animation& animation = session.editor().animation();
  int seen = 0, frames = 0;
  for (double frame = animation.start(); frame <= animation.end(); frame += 1, ++frames) {
    goTo(session, view, frame);
    seen += inView(view, editor::rootPosition(session)) ? 1 : 0;
  }
  CHECK(seen == frames);
  // Framed on the first frame alone, the walk leaves the view.
  goTo(session, view, animation.start());
  editor::frameAll(view, session);
  seen = 0;
  for (double frame = animation.start(); frame <= animation.end(); frame += 1) {
    goTo(session, view, frame);
    seen += inView(view, editor::rootPosition(session)) ? 1 : 0;
  }
  CHECK(seen < frames);
}

TEST_CASE("view: with no keys, the whole animation is the pose as it stands") {
  Session session = test::humanSession();
  session.refresh();
  const Bounds all = editor::animationBounds(session);
  const Bounds now = proxyBounds(session.skeleton(), session.fk().world);
  CHECK(all.min == now.min);
  CHECK(all.max == now.max);
}
