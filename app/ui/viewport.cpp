#include <algorithm>
#include <cmath>
#include <cstdio>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "editor/box_select.hpp"
#include "panels.hpp"
#include "posekit/geometry/ray_box.hpp"
#include "posekit/math/conventions.hpp"
#include "scene/limit_overlay.hpp"
#include "scene/overlay.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

ImU32 toImColor(const glm::vec4& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

// The gizmo's 2D drawing through ImGui's draw list, from viewport pixels to window coordinates.
void drawOverlay(ImDrawList* draw, const scene::Overlay& overlay, glm::vec2 origin, float pixelRatio) {
  std::vector<ImVec2> points;
  for (const scene::OverlayShape& shape : overlay.shapes()) {
    points.clear();
    for (const glm::vec2& p : overlay.points(shape)) points.emplace_back((p.x + origin.x) / pixelRatio, (p.y + origin.y) / pixelRatio);
    const int count = static_cast<int>(points.size());
    if (shape.kind == scene::OverlayShape::Kind::Polygon) {
      draw->AddConvexPolyFilled(points.data(), count, toImColor(shape.color));
    } else {
      draw->AddPolyline(points.data(), count, toImColor(shape.color),
                        shape.kind == scene::OverlayShape::Kind::ClosedPolyline ? ImDrawFlags_Closed : ImDrawFlags_None,
                        shape.width / pixelRatio);
    }
  }
}

// The viewport's tools in its top-left corner: the gizmo's mode and the IK tool; true while the
// cursor is over them.
bool drawViewportToolbar(editor::View& view, UiState& ui, float pixelRatio) {
  const ImVec2 corner(static_cast<float>(view.viewport.x) / pixelRatio + 8.0f, static_cast<float>(view.viewport.y) / pixelRatio + 8.0f);
  ImGui::SetNextWindowPos(corner);
  ImGui::SetNextWindowBgAlpha(0.55f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  bool hovered = false;
  if (ImGui::Begin("##gizmo mode", nullptr, flags)) {
    int mode = view.gizmoMode == scene::GizmoMode::Gimbal ? 0 : 1;
    if (ImGui::RadioButton("Gimbal", &mode, 0)) view.gizmoMode = scene::GizmoMode::Gimbal;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Rings on the joint's Euler axes: each ring turns one DOF (L toggles)");
    ImGui::SameLine();
    if (ImGui::RadioButton("Local", &mode, 1)) view.gizmoMode = scene::GizmoMode::Local;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Rings on the joint frame's x, y, z (L toggles)");
    ImGui::SameLine();
    ImGui::Checkbox("IK tool", &ui.ikTool);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A plain left drag on a box moves its chain by IK (T toggles; Ctrl+drag without it)");
    hovered = ImGui::IsWindowHovered();
  }
  ImGui::End();
  return hovered;
}

// The gizmo of the selected joint: its handles over the 3D view, a drag of one of them, and the
// values next to the cursor while dragging. Returns true while it has the mouse (a handle is
// hovered or dragged), so the camera leaves the click alone.
bool handleGizmo(Context& context, float pixelRatio, glm::vec2 cursor, bool overViewport) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  editor::View& view = context.view;
  UiState& ui = context.ui;
  const ImGuiIO& io = ImGui::GetIO();
  editor::GizmoDrag& drag = ui.gizmoDrag;
  ui.hoveredHandle.reset();
  if (!editor.selected()) {
    if (drag.active()) drag.cancel(editor);
    return false;
  }
  if (!drag.active() && !io.WantCaptureKeyboard && !io.WantTextInput && ui.keys.pressed(GLFW_KEY_L)) {
    view.gizmoMode = view.gizmoMode == scene::GizmoMode::Gimbal ? scene::GizmoMode::Local : scene::GizmoMode::Gimbal;
  }
  const scene::Gizmo gizmo = editor::editorGizmo(editor, session.fk().world, *editor.selected(), view.gizmoMode, view.camera,
                                                 view.viewport, editor::kGizmoRadiusPixels * pixelRatio);
  if (gizmo.empty()) {
    if (drag.active()) drag.cancel(editor);
    return false;
  }
  if (drag.active() && drag.joint() != gizmo.joint) drag.cancel(editor);  // the selection changed under it
  if (drag.active()) {
    if (ui.keys.pressed(GLFW_KEY_ESCAPE) || ImGui::IsMouseClicked(1)) {
      drag.cancel(editor);  // the values it started from, and no undo step
      ui.escapeTaken = true;
    } else if (ImGui::IsMouseReleased(0)) {
      drag.commit(editor);
    } else {
      drag.update(editor, cursor, io.KeyShift, io.KeyCtrl);
    }
  } else if (overViewport) {
    ui.hoveredHandle = scene::pickGizmoHandle(gizmo, view.camera, glm::vec2(view.viewport.width, view.viewport.height), cursor);
    // Ctrl (or the IK tool) over the inside of the rings drags the box there by IK: the trackball
    // fills that inside, but a snapped trackball means nothing and ctrl-drag is IK everywhere else.
    if (ui.hoveredHandle && gizmo.handles[*ui.hoveredHandle].kind == scene::GizmoHandleKind::Trackball &&
        (io.KeyCtrl || ui.ikTool)) {
      ui.hoveredHandle.reset();
    }
    if (ui.hoveredHandle && ImGui::IsMouseClicked(0)) {
      drag.begin(editor, session.fk().world, gizmo, *ui.hoveredHandle, view.camera, view.viewport, cursor);
    }
  }

  // Drawn over the figure (the panels' draw list is above the 3D view), from the pose before this
  // frame's drag step, as the boxes under it are.
  const std::optional<std::size_t> lit = drag.active() ? std::optional(drag.handleIndex()) : ui.hoveredHandle;
  scene::Overlay& overlay = ui.gizmoOverlay;
  overlay.clear();
  if (view.jointLimits) {
    scene::drawSwingTwistLimits(session.skeleton(), session.fk().world, *editor.selected(), view.camera,
                                glm::vec2(view.viewport.width, view.viewport.height), overlay);
  }
  scene::drawGizmo(gizmo, view.camera, glm::vec2(view.viewport.width, view.viewport.height), lit, overlay);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  drawOverlay(draw, overlay, glm::vec2(view.viewport.x, view.viewport.y), pixelRatio);
  if (drag.active()) {
    const std::string label = drag.readout(editor);
    draw->AddText(ImVec2(io.MousePos.x + 16, io.MousePos.y + 4), toImColor(scene::kGizmoActiveColor), label.c_str());
  }
  return drag.active() || ui.hoveredHandle.has_value();
}

// Box select: B arms it (the status bar says so), a left drag over the viewport draws the box,
// the release selects the joints whose origins lie in it (ctrl or shift held: adds them). Esc
// or a right-click disarms. True while it has the mouse.
bool handleBoxSelect(Context& context, float pixelRatio, glm::vec2 cursor, bool overViewport) {
  BoxSelect& box = context.ui.boxSelect;
  const ImGuiIO& io = ImGui::GetIO();
  editor::View& view = context.view;
  if (!io.WantCaptureKeyboard && !io.WantTextInput && context.ui.keys.pressed(GLFW_KEY_B, 0, kModCtrl | kModShift)) {
    box.armed = !box.armed || box.active;
    if (box.armed) context.session.setStatus("Box select: drag over the joints (ctrl or shift adds; Esc cancels)");
  }
  if (!box.armed && !box.active) return false;
  if (context.ui.keys.pressed(GLFW_KEY_ESCAPE) || ImGui::IsMouseClicked(1)) {
    box = BoxSelect{};
    context.ui.escapeTaken = true;
    return true;
  }
  if (!box.active) {
    if (!overViewport || !ImGui::IsMouseClicked(0)) return false;
    box.active = true;
    box.adding = io.KeyCtrl || io.KeyShift;
    box.startX = cursor.x;
    box.startY = cursor.y;
  }
  const glm::vec2 start(box.startX, box.startY);
  const auto toWindow = [&](glm::vec2 p) {
    return ImVec2((p.x + static_cast<float>(view.viewport.x)) / pixelRatio, (p.y + static_cast<float>(view.viewport.y)) / pixelRatio);
  };
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  draw->AddRectFilled(toWindow(glm::min(start, cursor)), toWindow(glm::max(start, cursor)), theme::kBoxSelectFill);
  draw->AddRect(toWindow(glm::min(start, cursor)), toWindow(glm::max(start, cursor)), theme::kBoxSelectEdge);
  if (ImGui::IsMouseReleased(0)) {
    editor::Session& session = context.session;
    session.refresh();
    const std::vector<JointIndex> inside = editor::jointsInViewportBox(session.fk().world, view.camera, view.viewport, start, cursor);
    editor::Editor& editor = session.editor();
    // Ctrl or shift adds, at the press or the release (ctrl may go up with the button).
    editor::applyBoxSelect(editor, inside, box.adding || io.KeyCtrl || io.KeyShift);
    session.setStatus("Box select: " + std::to_string(inside.size()) + " joint" + (inside.size() == 1 ? "" : "s") + ", " +
                      std::to_string(editor.selection().size()) + " selected");
    box = BoxSelect{};
  }
  return true;
}

}  // namespace

void handleViewportInput(Context& context, float pixelRatio) {
  editor::View& view = context.view;
  const bool overToolbar = drawViewportToolbar(view, context.ui, pixelRatio);
  if (handleModalTransform(context, pixelRatio)) return;  // R or G under way: it has the mouse and the keys
  ViewportDrag& drag = context.ui.viewportDrag;
  const ImGuiIO& io = ImGui::GetIO();
  const float mx = io.MousePos.x * pixelRatio, my = io.MousePos.y * pixelRatio;
  const editor::ViewportRect& vp = view.viewport;
  const bool overViewport = vp.contains(mx, my) && !io.WantCaptureMouse && !overToolbar;

  const glm::vec2 cursor(mx - vp.x, my - vp.y);
  if (handleBoxSelect(context, pixelRatio, cursor, overViewport && !drag.active)) return;
  const bool ikDragging = context.session.ikDrag().active(context.session.editor());
  if (handleGizmo(context, pixelRatio, cursor, overViewport && !drag.active && !ikDragging)) return;
  if (handleMotionTrailClick(context, cursor, overViewport && !drag.active && !ikDragging)) return;  // before picking a box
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
    // With ctrl it toggles the joint in the selection (and empty space keeps the selection).
    if (drag.button == 0 && !drag.moved) {
      editor::Editor& editor = context.session.editor();
      if (!io.KeyCtrl) editor.select(view.hovered);
      else if (view.hovered) editor.toggleSelect(*view.hovered);
    }
    drag.active = false;
  }
}

}  // namespace posekit::ui
