#include <algorithm>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {

static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL && kModAlt == GLFW_MOD_ALT &&
              kModSuper == GLFW_MOD_SUPER, "ui/key_presses.hpp's modifier bits are GLFW's");

void drawUi(Context& context, float contentScale, float pixelRatio) {
  const ImGuiIO& io = ImGui::GetIO();
  const Layout layout = computeLayout(io.DisplaySize.x, io.DisplaySize.y, contentScale, context.view.showKeys);
  // What the panels leave of the window is the 3D view, in framebuffer pixels.
  context.view.viewport = {
      static_cast<int>(layout.leftWidth * pixelRatio), static_cast<int>(layout.menuHeight * pixelRatio),
      std::max(1, static_cast<int>((io.DisplaySize.x - layout.leftWidth - layout.rightWidth) * pixelRatio)),
      std::max(1, static_cast<int>((io.DisplaySize.y - layout.menuHeight - layout.statusHeight - layout.timelineHeight) * pixelRatio))};
  context.ui.escapeTaken = false;
  context.view.hovered.reset();  // set again below by the viewport or a panel row under the mouse
  handleViewportInput(context, pixelRatio);
  drawIkOverlay(context, pixelRatio);
  drawMainMenu(context);
  drawHierarchyPanel(context, layout);
  drawJointPanel(context, layout);
  drawStatusBar(context, layout);
  drawTimelinePanel(context, layout);
  drawFkInspector(context);
  drawLintDialog(context);
  drawDialogs(context);
  if (context.ui.modalTransform.active()) return;  // its keys (numpad digits, X, Y, Z) are its own
  handleShortcuts(context);
  if (!context.ui.dialog.isOpen()) handleTimelineShortcuts(context);
}

void applyImGuiTheme(bool light) {
  if (light) ImGui::StyleColorsLight();
  else ImGui::StyleColorsDark();
}

}  // namespace posekit::ui
