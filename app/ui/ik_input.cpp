// The IK drag and the pins in the window: the mouse and keys feed editor::IkDrag (the session's),
// and the viewport shows its chain (tinted boxes), the pins (markers) and the reach.

#include <cstdio>
#include <numeric>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "editor/gizmo.hpp"
#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

ImVec2 toWindow(const editor::View& view, float pixelRatio, glm::vec2 viewportPixel) {
  return ImVec2((viewportPixel.x + static_cast<float>(view.viewport.x)) / pixelRatio,
                (viewportPixel.y + static_cast<float>(view.viewport.y)) / pixelRatio);
}

// A pin: a head on a short needle standing on the joint's origin.
void drawPin(ImDrawList* draw, ImVec2 at, float scale) {
  const ImVec2 head(at.x, at.y - 14.0f * scale);
  draw->AddLine(at, head, theme::kPin, 2.0f * scale);
  draw->AddCircleFilled(head, 4.5f * scale, theme::kPin);
  draw->AddCircle(at, 3.0f * scale, theme::kPin, 0, 1.5f * scale);
}

}  // namespace

bool handleIkInput(Context& context, glm::vec2 cursor, bool overViewport) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  editor::IkDrag& drag = session.ikDrag();
  const ImGuiIO& io = ImGui::GetIO();
  if (drag.active(editor)) {
    if (context.ui.keys.pressed(GLFW_KEY_ESCAPE) || ImGui::IsMouseClicked(1)) {
      drag.cancel(editor);  // the pose it started from, and no undo step
      context.ui.escapeTaken = true;
    } else if (ImGui::IsMouseReleased(0)) {
      drag.commit(editor);
    } else {
      if (io.MouseWheel > 0.0f) drag.lengthen(editor);
      if (io.MouseWheel < 0.0f) drag.shorten(editor);
      for (int i = context.ui.keys.count(GLFW_KEY_PAGE_UP, 0, 0, true); i > 0; --i) drag.lengthen(editor);
      for (int i = context.ui.keys.count(GLFW_KEY_PAGE_DOWN, 0, 0, true); i > 0; --i) drag.shorten(editor);
      drag.update(editor, cursor);  // every frame: a still cursor lets the pose settle (see IkDrag::update)
    }
    return true;
  }
  if (auto& press = context.ui.ctrlPress) {
    // A ctrl press on a box waits, changing nothing, until it is a click or a drag.
    if (!ImGui::IsMouseDown(0)) {
      editor.toggleSelect(press->joint);
      press.reset();
    } else if (ImGui::IsMouseDragging(0, theme::kClickSlopPixels)) {
      const glm::vec2 grab = press->cursor;
      press.reset();
      if (drag.beginAtCursor(editor, context.view.camera, context.view.viewport, grab)) drag.update(editor, cursor);
    } else if (context.ui.keys.pressed(GLFW_KEY_ESCAPE)) {
      press.reset();
      context.ui.escapeTaken = true;
    }
    return true;
  }
  const bool wantsIk = io.KeyCtrl || context.ui.ikTool;
  if (!overViewport || !wantsIk || !ImGui::IsMouseClicked(0)) return false;
  // A click on empty space orbits as usual; on a box it grabs the point under the cursor.
  if (io.KeyCtrl) {
    const Ray ray = context.view.camera.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(context.view.viewport.width),
                                                        static_cast<float>(context.view.viewport.height));
    const auto hit = pickJoint(session.skeleton(), session.fk().world, ray);
    if (!hit) return false;
    context.ui.ctrlPress = UiState::CtrlPress{cursor, hit->joint};
    return true;
  }
  return drag.beginAtCursor(editor, context.view.camera, context.view.viewport, cursor);
}

void drawIkOverlay(Context& context, float pixelRatio) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  editor::View& view = context.view;
  const editor::IkDrag& drag = session.ikDrag();
  const ImGuiIO& io = ImGui::GetIO();
  const bool active = drag.active(editor);

  if (!io.WantTextInput && !io.WantCaptureKeyboard && !context.ui.dialog.isOpen()) {
    if (context.ui.keys.pressed(GLFW_KEY_T, 0, kModCtrl)) context.ui.ikTool = !context.ui.ikTool;
    if (context.ui.keys.pressed(GLFW_KEY_P, 0, kModCtrl) && editor.selected()) {
      editor.setPinned(*editor.selected(), !editor.pinned(*editor.selected()));
    }
  }

  if (active) view.scene.highlighted.assign(drag.chain().begin(), drag.chain().end());
  else view.scene.highlighted.clear();

  session.refresh();  // the markers stand where this frame's pose has the joints
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const Skeleton& skeleton = session.skeleton();
  const float scale = io.FontGlobalScale;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (!editor.pinned(j)) continue;
    const glm::vec3 origin(session.fk().world[j][3]);
    drawPin(draw, toWindow(view, pixelRatio, editor::projectToViewport(view.camera, view.viewport, origin)), scale);
  }
  if (!active) return;
  const int joints = std::accumulate(drag.chain().begin(), drag.chain().end(), 0);
  const std::string root = drag.chainRoot() == kNoParent ? "the world" : skeleton.joint(drag.chainRoot()).name;
  char label[160];
  if (drag.reached()) {
    std::snprintf(label, sizeof label, "IK %s: %d joint%s from %s", skeleton.joint(drag.joint()).name.c_str(), joints,
                  joints == 1 ? "" : "s", root.c_str());
  } else {
    std::snprintf(label, sizeof label, "IK %s: %d joint%s from %s, %.1f mm short", skeleton.joint(drag.joint()).name.c_str(),
                  joints, joints == 1 ? "" : "s", root.c_str(), static_cast<double>(drag.distance()) * 1000.0);
  }
  draw->AddText(ImVec2(io.MousePos.x + 16, io.MousePos.y + 4), drag.reached() ? theme::kChain : theme::kPin, label);
}

}  // namespace posekit::ui
