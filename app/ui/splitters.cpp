#include <string>

#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {
namespace {

bool vertical(editor::Splitter splitter) {  // a bar running top to bottom, dragged sideways
  return splitter == editor::Splitter::Hierarchy || splitter == editor::Splitter::JointPanel;
}

// Which way the mouse moves the panel's size: the hierarchy grows to the right, the others
// grow away from their edge (the joint panel to the left, the timeline and keys upwards).
float sizeFromDrag(editor::Splitter splitter, ImVec2 delta) {
  switch (splitter) {
    case editor::Splitter::Hierarchy: return delta.x;
    case editor::Splitter::JointPanel: return -delta.x;
    case editor::Splitter::Timeline:
    case editor::Splitter::Keys: return -delta.y;
  }
  return 0.0f;
}

}  // namespace

Layout computeLayout(const editor::PanelLayout& panels, float windowWidth, float windowHeight, float scale, bool showKeys) {
  Layout layout;
  layout.menuHeight = ImGui::GetFrameHeight();
  layout.statusHeight = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y;
  layout.windowWidth = windowWidth;
  layout.windowHeight = windowHeight;
  layout.metrics.scale = scale > 0.0f ? scale : 1.0f;
  layout.metrics.menuHeight = layout.menuHeight;
  layout.metrics.statusHeight = layout.statusHeight;
  // The timeline's title bar, its row of buttons and the scrubber, with the window's padding.
  layout.metrics.timelineMinHeight = 2.0f * ImGui::GetFrameHeightWithSpacing() + 2.0f * ImGui::GetStyle().WindowPadding.y +
                                     ImGui::GetFrameHeight();
  layout.metrics.showKeys = showKeys;
  layout.rects = panels.resolve(windowWidth, windowHeight, layout.metrics);
  return layout;
}

void drawSplitters(Context& context, const Layout& layout) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  for (editor::Splitter splitter : editor::kAllSplitters) {
    const editor::PanelRect& r = layout.rects.splitter(splitter);
    if (r.width <= 0.0f || r.height <= 0.0f) continue;
    const std::string name = "##splitter_" + std::string(editor::toString(splitter));
    ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + r.x, viewport->Pos.y + r.y));
    ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    ImGui::Begin(name.c_str(), nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImGui::PopStyleVar(3);
    ImGui::InvisibleButton("bar", ImVec2(r.width, r.height));
    const bool hovered = ImGui::IsItemHovered();
    const bool held = ImGui::IsItemActive();
    if (hovered || held) ImGui::SetMouseCursor(vertical(splitter) ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
    editor::PanelLayout& panels = context.view.panels;
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      panels.reset(splitter);
      context.ui.splitterDrag.reset();
    } else if (ImGui::IsItemActivated()) {
      context.ui.splitterDrag = splitter;
      context.ui.splitterDragStart = editor::PanelLayout::size(splitter, layout.rects);
    } else if (held && context.ui.splitterDrag == splitter) {
      // From the size at the press plus the whole drag, so clamping on the way loses nothing.
      const float wanted = context.ui.splitterDragStart + sizeFromDrag(splitter, ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f));
      panels.setSize(splitter, wanted, layout.windowWidth, layout.windowHeight, layout.metrics);
    }
    if (!held && context.ui.splitterDrag == splitter) context.ui.splitterDrag.reset();
    // The bar: a thin line in the middle, the full width lit under the mouse.
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    if (hovered || held) {
      draw->AddRectFilled(lo, hi, ImGui::GetColorU32(held ? ImGuiCol_SeparatorActive : ImGuiCol_SeparatorHovered));
    } else if (vertical(splitter)) {
      const float x = (lo.x + hi.x) * 0.5f;
      draw->AddLine(ImVec2(x, lo.y), ImVec2(x, hi.y), ImGui::GetColorU32(ImGuiCol_Separator));
    } else {
      const float y = (lo.y + hi.y) * 0.5f;
      draw->AddLine(ImVec2(lo.x, y), ImVec2(hi.x, y), ImGui::GetColorU32(ImGuiCol_Separator));
    }
    ImGui::End();
  }
}

}  // namespace posekit::ui
