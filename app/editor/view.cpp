#include "editor/view.hpp"

#include "editor/editor.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/io/import_scale.hpp"
#include "scene/ground_grid.hpp"

#include <algorithm>
#include <cmath>

namespace posekit::editor {

void View::frame(const Skeleton& skeleton, std::span<const glm::mat4> world, std::optional<JointIndex> joint) {
  camera.frame(proxyBounds(skeleton, world, joint), viewport.aspect());
}

void View::setTheme(bool light) {
  lightTheme = light;
  scene.palette = light ? scene::lightPalette() : scene::darkPalette();
}

void View::sync(const Editor& editor) {
  scene.selected = editor.selected();
  scene.alsoSelected.assign(static_cast<std::size_t>(editor.skeleton().jointCount()), 0);
  for (JointIndex joint : editor.selection()) {
    if (joint != editor.selected()) scene.alsoSelected[static_cast<std::size_t>(joint)] = 1;
  }
  if (editor.selection().size() < 2) scene.alsoSelected.clear();
  scene.hovered = hovered;
  scene.axesJoint = localAxes ? editor.selected() : std::nullopt;
}

void frameAll(View& view, Session& session) {
  session.refresh();
  view.frame(session.skeleton(), session.fk().world);
}

void frameSelected(View& view, Session& session) {
  session.refresh();
  view.frame(session.skeleton(), session.fk().world, session.editor().selected());
}

void applyPreset(View& view, Session& session, scene::CameraPreset preset) {
  look(view, session, scene::CameraView{preset});
}

void look(View& view, Session& session, const scene::CameraView& camera) {
  session.refresh();
  view.camera.look(camera, proxyBounds(session.skeleton(), session.fk().world), view.viewport.aspect());
}

glm::vec3 rootPosition(const Session& session) {
  const auto& world = session.fk().world;
  return world.empty() ? glm::vec3(0.0f) : glm::vec3(world.front()[3]);
}

Bounds animationBounds(const Session& session) {
  const Editor& editor = session.editor();
  const Skeleton& skeleton = session.skeleton();
  const Animation& animation = editor.animation();
  if (animation.channels().empty()) return proxyBounds(skeleton, session.fk().world);
  FkBuffers fk(skeleton);
  std::optional<Bounds> all;
  const double start = std::ceil(animation.start());
  const double end = std::max(start, std::floor(animation.end()));
  for (double frame = start; frame <= end; frame += 1.0) {
    computeForwardKinematics(skeleton, editor.poseAt(frame), fk);
    const Bounds bounds = proxyBounds(skeleton, fk.world);
    if (!all) {
      all = bounds;
    } else {
      all->min = glm::min(all->min, bounds.min);
      all->max = glm::max(all->max, bounds.max);
    }
  }
  return *all;
}

void frameAnimation(View& view, Session& session) {
  session.refresh();
  view.camera.frame(animationBounds(session), view.viewport.aspect());
  setFollow(view, session, false);  // the whole path stays in view only while the camera stays put
}

void showNewFigure(View& view, Session& session) {
  session.refresh();
  view.camera.sceneSize = static_cast<float>(io::restHeight(session.skeleton()));
  frameAll(view, session);
  view.followedRoot.reset();
  trackFigure(view, session);
}

void trackFigure(View& view, const Session& session) {
  const glm::vec3 root = rootPosition(session);
  view.scene.gridLayout = scene::gridForFigure(view.camera.sceneSize, root.x, root.z);
  const double frame = session.editor().frame();
  // Only time moves the camera: an edit that moves the root (a drag of the hips) keeps the view,
  // so the dragged figure moves on the screen under the cursor as without follow.
  if (view.follow && view.followedRoot && frame != view.followedFrame) view.camera.target += root - *view.followedRoot;
  view.followedRoot = root;
  view.followedFrame = frame;
}

void setFollow(View& view, const Session& session, bool on) {
  view.follow = on;
  view.followedRoot = rootPosition(session);  // from here on: turning it on never jumps
  view.followedFrame = session.editor().frame();
}

}  // namespace posekit::editor
