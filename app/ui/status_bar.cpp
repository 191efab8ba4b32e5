#include <imgui.h>

#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {

void drawStatusBar(Context& context, const Layout& layout) {
  const editor::Session& session = context.session;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + viewport->Size.y - layout.statusHeight));
  ImGui::SetNextWindowSize(ImVec2(viewport->Size.x, layout.statusHeight));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(ImGui::GetStyle().WindowPadding.x, 2.0f));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const auto& doc = session.document();
  const std::string poseName = doc.posePath.empty() ? "untitled pose" : doc.posePath.filename().string();
  ImGui::Text("%s%s  |  rig %s  |  %d joints, %d DOFs  |  %.1f ms", session.editor().dirty() ? "* " : "", poseName.c_str(),
              doc.rigPath.filename().string().c_str(), session.skeleton().jointCount(), session.skeleton().paramCount(),
              context.ui.frameMilliseconds);
  if (context.ui.ikTool) {
    ImGui::SameLine();
    ImGui::TextColored(theme::kRowSelected, "  IK tool (T)");
  }
  if (const editor::Status& status = session.status(); !status.message.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(status.error ? theme::kStatusError : theme::kStatusOk, "  %s", status.message.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace posekit::ui
