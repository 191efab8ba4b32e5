#include <cmath>
#include <cstdio>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "posekit/geometry/ray_box.hpp"
#include "posekit/math/conventions.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

ImU32 ringColor(const editor::GizmoRing& ring, bool highlighted) {
  if (!ring.enabled) return theme::kRingDisabled;
  if (highlighted) return theme::kRingActive;
  return ring.axis == 0 ? theme::kRingX : ring.axis == 1 ? theme::kRingY : theme::kRingZ;
}

// The rotate gizmo of the selected joint: its rings over the 3D view, a drag of one of them, and
// the value next to the cursor while dragging. Returns true while it has the mouse (a ring is
// hovered or dragged), so the camera leaves the click alone.
bool handleGizmo(Context& context, float pixelRatio, glm::vec2 cursor, bool overViewport) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  editor::View& view = context.view;
  UiState& ui = context.ui;
  const ImGuiIO& io = ImGui::GetIO();
  editor::RingDrag& drag = ui.ringDrag;
  ui.hoveredRing.reset();
  if (!editor.selected()) {
    if (drag.active()) drag.cancel(editor);
    return false;
  }
  const auto rings = editor::gizmoRings(editor, session.fk().world, *editor.selected(), view.camera, view.viewport,
                                        editor::kGizmoRadiusPixels * pixelRatio);
  if (rings.empty()) return false;
  if (drag.active()) {
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) || ImGui::IsMouseClicked(1)) {
      drag.cancel(editor);  // the values it started from, and no undo step
      ui.escapeTaken = true;
    } else if (ImGui::IsMouseReleased(0)) {
      drag.commit(editor);
    } else {
      drag.update(editor, cursor, io.KeyShift, io.KeyCtrl);
    }
  } else if (overViewport) {
    ui.hoveredRing = editor::pickRing(rings, view.camera, view.viewport, cursor);
    if (ui.hoveredRing && ImGui::IsMouseClicked(0)) drag.begin(editor, rings[*ui.hoveredRing], view.camera, view.viewport, cursor);
  }

  // Drawn over the figure (the panels' draw list is above the 3D view), in window coordinates.
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const glm::vec2 origin(static_cast<float>(view.viewport.x), static_cast<float>(view.viewport.y));
  const auto toWindow = [&](glm::vec2 p) { return ImVec2((p.x + origin.x) / pixelRatio, (p.y + origin.y) / pixelRatio); };
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const bool highlighted = (drag.active() && drag.param() == rings[r].param) || (!drag.active() && ui.hoveredRing == r);
    std::vector<ImVec2> points;
    for (const glm::vec2& p : editor::ringOnScreen(rings[r], view.camera, view.viewport)) points.push_back(toWindow(p));
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), ringColor(rings[r], highlighted), ImDrawFlags_Closed,
                      highlighted ? 3.0f : 2.0f);
  }
  if (drag.active()) {
    char label[96];
    std::snprintf(label, sizeof label, "%s %.1f deg", editor::paramLabel(session.skeleton(), drag.param()).c_str(),
                  static_cast<double>(radiansToDegrees(editor.pose().params[drag.param()])));
    draw->AddText(ImVec2(io.MousePos.x + 16, io.MousePos.y + 4), theme::kRingActive, label);
  }
  return drag.active() || ui.hoveredRing.has_value();
}

}  // namespace

void handleViewportInput(Context& context, float pixelRatio) {
  editor::View& view = context.view;
  ViewportDrag& drag = context.ui.viewportDrag;
  const ImGuiIO& io = ImGui::GetIO();
  const float mx = io.MousePos.x * pixelRatio, my = io.MousePos.y * pixelRatio;
  const editor::ViewportRect& vp = view.viewport;
  const bool overViewport = vp.contains(mx, my) && !io.WantCaptureMouse;

  const glm::vec2 cursor(mx - vp.x, my - vp.y);
  const bool ikDragging = context.session.ikDrag().active(context.session.editor());
  if (handleGizmo(context, pixelRatio, cursor, overViewport && !drag.active && !ikDragging)) return;
  if (handleIkInput(context, cursor, overViewport && !drag.active)) return;

  // Hover: the box under the cursor, unless the camera is being dragged.
  if (overViewport && !(drag.active && drag.moved)) {
    const Ray ray = view.camera.rayThroughPixel(mx - vp.x, my - vp.y, static_cast<float>(vp.width), static_cast<float>(vp.height));
    const auto hit = pickJoint(context.session.skeleton(), context.session.fk().world, ray);
    view.hovered = hit ? std::optional(hit->joint) : std::nullopt;
  }

  for (int button = 0; button < 3; ++button) {
    if (ImGui::IsMouseClicked(button) && overViewport) {
      drag.active = true;
      drag.button = button;
      drag.moved = false;
    }
  }
  if (!drag.active) {
    if (overViewport && io.MouseWheel != 0.0f) view.camera.zoom(std::pow(theme::kZoomPerWheelStep, io.MouseWheel));
    return;
  }

  const float dx = io.MouseDelta.x * pixelRatio, dy = io.MouseDelta.y * pixelRatio;
  if (ImGui::IsMouseDragging(drag.button, theme::kClickSlopPixels)) drag.moved = true;
  if (drag.moved && (dx != 0.0f || dy != 0.0f)) {
    const bool pan = drag.button == 2 || (drag.button == 0 && io.KeyShift);
    if (pan) view.camera.pan(dx, dy, static_cast<float>(vp.height));
    else if (drag.button == 0) view.camera.orbit(-dx * theme::kOrbitRadiansPerPixel, dy * theme::kOrbitRadiansPerPixel);
  }
  if (ImGui::IsMouseReleased(drag.button)) {
    // A click that did not drag selects what is under it; on empty space it clears the selection.
    if (drag.button == 0 && !drag.moved) context.session.editor().select(view.hovered);
    drag.active = false;
  }
}

}  // namespace posekit::ui
