#include <cmath>

#include <imgui.h>

#include "posekit/geometry/ray_box.hpp"
#include "ui/viewport.hpp"

namespace posekit::ui {

void handleViewportInput(AppState& state, ViewportDrag& drag, float pixelRatio) {
  const ImGuiIO& io = ImGui::GetIO();
  const float mx = io.MousePos.x * pixelRatio, my = io.MousePos.y * pixelRatio;
  const ViewportRect& vp = state.viewport;
  const bool overViewport = vp.contains(mx, my) && !io.WantCaptureMouse;

  // Hover: the box under the cursor, unless the camera is being dragged.
  if (overViewport && !(drag.active && drag.moved)) {
    const Ray ray = state.camera.rayThroughPixel(mx - vp.x, my - vp.y, static_cast<float>(vp.width), static_cast<float>(vp.height));
    const auto hit = pickJoint(state.editor.skeleton(), state.fk.world, ray);
    state.hovered = hit ? std::optional(hit->joint) : std::nullopt;
  }

  for (int button = 0; button < 3; ++button) {
    if (ImGui::IsMouseClicked(button) && overViewport) {
      drag.active = true;
      drag.button = button;
      drag.moved = false;
    }
  }
  if (!drag.active) {
    if (overViewport && io.MouseWheel != 0.0f) state.camera.zoom(std::pow(0.88f, io.MouseWheel));
    return;
  }

  const float dx = io.MouseDelta.x * pixelRatio, dy = io.MouseDelta.y * pixelRatio;
  if (ImGui::IsMouseDragging(drag.button, 3.0f)) drag.moved = true;
  if (drag.moved && (dx != 0.0f || dy != 0.0f)) {
    const bool pan = drag.button == 2 || (drag.button == 0 && io.KeyShift);
    if (pan) state.camera.pan(dx, dy, static_cast<float>(vp.height));
    else if (drag.button == 0) state.camera.orbit(-dx * 0.008f, dy * 0.008f);
  }
  if (ImGui::IsMouseReleased(drag.button)) {
    // A click that did not drag selects what is under it; on empty space it clears the selection.
    if (drag.button == 0 && !drag.moved) state.editor.select(state.hovered);
    drag.active = false;
  }
}

}  // namespace posekit::ui
