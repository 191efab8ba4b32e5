#include <algorithm>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {

static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL && kModAlt == GLFW_MOD_ALT &&
              kModSuper == GLFW_MOD_SUPER, "ui/key_presses.hpp's modifier bits are GLFW's");

void drawUi(Context& context, float contentScale, float pixelRatio) {
  const ImGuiIO& io = ImGui::GetIO();
  const Layout layout = computeLayout(context.view.panels, io.DisplaySize.x, io.DisplaySize.y, contentScale, context.view.showKeys);
  context.view.panelRects = layout.rects;
  // The 3D view is what the panels and splitters leave, in framebuffer pixels.
  const editor::PanelRect& view = layout.rects.viewport;
  context.view.viewport = {static_cast<int>(view.x * pixelRatio), static_cast<int>(view.y * pixelRatio),
                           std::max(1, static_cast<int>(view.width * pixelRatio)),
                           std::max(1, static_cast<int>(view.height * pixelRatio))};
  context.ui.escapeTaken = false;
  context.view.hovered.reset();  // set again below by the viewport or a panel row under the mouse
  handleViewportInput(context, pixelRatio);
  drawIkOverlay(context, pixelRatio);
  drawMainMenu(context);
  drawHierarchyPanel(context, layout);
  drawJointPanel(context, layout);
  drawStatusBar(context, layout);
  drawTimelinePanel(context, layout);
  drawSplitters(context, layout);  // after the panels, so a press on a bar is the bar's
  drawFkInspector(context);
  drawPoseLibrary(context);
  drawSelectionSetsPanel(context);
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
