#include "editor/view.hpp"

#include "editor/editor.hpp"
#include "editor/session.hpp"
#include "posekit/geometry/bounds.hpp"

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

}  // namespace posekit::editor
