// Blender's R and G keys over the viewport: the keys, the mouse and typed characters fed to the
// session layer's ModalTransform, and its label and dashed line drawn next to the cursor.

#include <algorithm>
#include <cmath>
#include <string>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <glm/geometric.hpp>

#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

// A dashed line from `a` to `b` (window coordinates), as Blender draws from the pivot to the cursor.
void dashedLine(ImDrawList* draw, ImVec2 a, ImVec2 b, ImU32 color) {
  const glm::vec2 from(a.x, a.y), to(b.x, b.y);
  const float length = glm::length(to - from);
  if (length < 1.0f) return;
  const glm::vec2 way = (to - from) / length;
  constexpr float kDash = 6.0f, kGap = 4.0f;
  for (float t = 0.0f; t < length; t += kDash + kGap) {
    const glm::vec2 p = from + way * t, q = from + way * std::min(t + kDash, length);
    draw->AddLine(ImVec2(p.x, p.y), ImVec2(q.x, q.y), color, 1.5f);
  }
}

void drawModal(const Context& context, float pixelRatio) {
  const editor::ModalTransform& modal = context.ui.modalTransform;
  const editor::ViewportRect& vp = context.view.viewport;
  const ImGuiIO& io = ImGui::GetIO();
  // The line under the panels, with the figure; the label over them, so a cursor near the
  // viewport's edge does not hide it.
  const glm::vec2 pivot = modal.pivotOnScreen();
  dashedLine(ImGui::GetBackgroundDrawList(),
             ImVec2((pivot.x + static_cast<float>(vp.x)) / pixelRatio, (pivot.y + static_cast<float>(vp.y)) / pixelRatio),
             io.MousePos, theme::kHandleLine);
  const std::string label = modal.label(context.session.editor());
  const ImVec2 size = ImGui::CalcTextSize(label.c_str());
  ImVec2 at(io.MousePos.x + 16.0f, io.MousePos.y + 4.0f);
  const float right = static_cast<float>(vp.x + vp.width) / pixelRatio;
  if (at.x + size.x > right) at.x = std::max(static_cast<float>(vp.x) / pixelRatio, io.MousePos.x - 16.0f - size.x);
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  draw->AddRectFilled(ImVec2(at.x - 4.0f, at.y - 2.0f), ImVec2(at.x + size.x + 4.0f, at.y + size.y + 2.0f),
                      theme::kCursorLabelBackground, 3.0f);
  draw->AddText(at, theme::kCursorLabel, label.c_str());
}

}  // namespace

bool handleModalTransform(Context& context, float pixelRatio) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  const editor::View& view = context.view;
  UiState& ui = context.ui;
  editor::ModalTransform& modal = ui.modalTransform;
  const ImGuiIO& io = ImGui::GetIO();
  const editor::ViewportRect& vp = view.viewport;
  const float mx = io.MousePos.x * pixelRatio, my = io.MousePos.y * pixelRatio;
  const glm::vec2 cursor(mx - static_cast<float>(vp.x), my - static_cast<float>(vp.y));
  // The transform's keys: this frame's, or, in the frame R or G starts it, those after that key
  // (quick taps of R, X, 3, 0, Enter may all land between two frames).
  KeyPresses keys = ui.keys;
  bool startedNow = false;

  if (!modal.active()) {
    const bool overViewport = vp.contains(mx, my) && !io.WantCaptureMouse;
    if (!overViewport || io.WantTextInput || ui.dialog.isOpen() || ui.gizmoDrag.active() ||
        ui.viewportDrag.active || editor.dragging()) {
      return false;
    }
    const auto start = std::find_if(ui.keys.presses.begin(), ui.keys.presses.end(), [](const KeyPress& press) {
      return (press.key == GLFW_KEY_R || press.key == GLFW_KEY_G) && !press.repeat && !(press.mods & (kModCtrl | kModAlt));
    });
    if (start == ui.keys.presses.end()) return false;
    const bool rotate = start->key == GLFW_KEY_R;
    if (!editor.selected()) {
      session.setStatus(rotate ? "R turns the selected joint: click a box first" : "G moves the selected joint: click a box first");
      return false;
    }
    const auto refused = modal.begin(rotate ? editor::ModalKind::Rotate : editor::ModalKind::Move, editor,
                                     session.fk().world, *editor.selected(), view.camera, vp, cursor);
    if (refused) {
      session.setStatus(*refused);
      return false;
    }
    session.setStatus(rotate ? "Rotate: X / Y / Z for an axis (again: world), type degrees, Enter or click confirms, Esc cancels"
                             : "Move: X / Y / Z for an axis (again: world), type metres, Enter or click confirms, Esc cancels");
    keys.presses.assign(start + 1, ui.keys.presses.end());
    startedNow = true;  // this frame's clicks were not meant for it
  }

  if (editor.selected() != modal.joint()) {  // the selection changed under it (a script, an open)
    modal.cancel(editor);
    return false;
  }
  if (keys.pressed(GLFW_KEY_ESCAPE) || (!startedNow && ImGui::IsMouseClicked(1))) {
    modal.cancel(editor);  // every value back, and no undo step
    ui.escapeTaken = true;  // Esc ends the transform and keeps the selection
    session.setStatus({});
    return true;
  }
  if (keys.pressed(GLFW_KEY_X)) modal.setConstraint(0);
  if (keys.pressed(GLFW_KEY_Y)) modal.setConstraint(1);
  if (keys.pressed(GLFW_KEY_Z)) modal.setConstraint(2);
  for (int i = keys.count(GLFW_KEY_BACKSPACE, 0, 0, true); i > 0; --i) modal.backspace();
  for (const ImWchar c : io.InputQueueCharacters) {
    if (c < 128) modal.typeChar(static_cast<char>(c));  // the R or G itself is no number: ignored
  }
  modal.update(editor, cursor, io.KeyShift, io.KeyCtrl);
  if (!modal.active()) return false;  // something else ended the editor's drag
  if (keys.pressed(GLFW_KEY_ENTER) || keys.pressed(GLFW_KEY_KP_ENTER) || (!startedNow && ImGui::IsMouseClicked(0))) {
    modal.confirm(editor);
    session.setStatus({});
    return true;
  }
  drawModal(context, pixelRatio);
  return true;
}

}  // namespace posekit::ui
