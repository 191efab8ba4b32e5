#include <algorithm>

#include <imgui.h>

#include "ui/panels.hpp"

namespace posekit::ui {

Layout computeLayout(float windowWidth, float windowHeight, float scale, bool dopeSheet) {
  Layout layout;
  layout.menuHeight = ImGui::GetFrameHeight();
  layout.statusHeight = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y;
  layout.leftWidth = std::min(270.0f * scale, 0.22f * windowWidth);
  layout.rightWidth = std::min(380.0f * scale, 0.34f * windowWidth);
  layout.timelineHeight = 2.0f * ImGui::GetFrameHeightWithSpacing() + 2.0f * ImGui::GetStyle().WindowPadding.y +
                          ImGui::GetFrameHeight();
  if (dopeSheet) layout.timelineHeight += std::min(0.3f * windowHeight, 220.0f * scale);
  return layout;
}

void drawStatusBar(AppState& state, const Layout& layout) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + viewport->Size.y - layout.statusHeight));
  ImGui::SetNextWindowSize(ImVec2(viewport->Size.x, layout.statusHeight));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(ImGui::GetStyle().WindowPadding.x, 2.0f));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const auto& doc = state.editor.document();
  const std::string poseName = doc.posePath.empty() ? "untitled pose" : doc.posePath.filename().string();
  ImGui::Text("%s%s  |  rig %s  |  %d joints, %d DOFs  |  %.1f ms", state.editor.dirty() ? "* " : "", poseName.c_str(),
              doc.rigPath.filename().string().c_str(), state.editor.skeleton().jointCount(),
              state.editor.skeleton().paramCount(), state.frameMilliseconds);
  if (!state.statusMessage.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(state.statusIsError ? ImVec4(1.0f, 0.45f, 0.35f, 1.0f) : ImVec4(0.6f, 0.85f, 0.6f, 1.0f), "  %s",
                       state.statusMessage.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace posekit::ui
