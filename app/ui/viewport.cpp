#include <cmath>

#include <imgui.h>

#include "panels.hpp"
#include "posekit/geometry/ray_box.hpp"
#include "theme.hpp"

namespace posekit::ui {

void handleViewportInput(Context& context, float pixelRatio) {
  editor::View& view = context.view;
  ViewportDrag& drag = context.ui.viewportDrag;
  const ImGuiIO& io = ImGui::GetIO();
  const float mx = io.MousePos.x * pixelRatio, my = io.MousePos.y * pixelRatio;
  const editor::ViewportRect& vp = view.viewport;
  const bool overViewport = vp.contains(mx, my) && !io.WantCaptureMouse;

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
