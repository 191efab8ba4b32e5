// File > Lint: the document's problems (editor/lint_document.hpp), one row each, with "Go to"
// selecting the joint and moving the playhead to the frame.

#include <optional>
#include <string>

#include <imgui.h>

#include "editor/lint_document.hpp"
#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {

void runLint(Context& context) {
  context.ui.lintProblems = editor::lintDocument(context.session);
  context.ui.showLint = true;
}

void drawLintDialog(Context& context) {
  UiState& ui = context.ui;
  if (!ui.showLint) return;
  // Centred, so it does not open over the FK inspector's corner.
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + viewport->Size.x * 0.5f, viewport->Pos.y + viewport->Size.y * 0.5f),
                          ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(900, 300), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Lint", &ui.showLint)) {
    ImGui::End();
    return;
  }
  if (ImGui::Button("Lint again")) ui.lintProblems = editor::lintDocument(context.session);
  ImGui::SameLine();
  if (ui.lintProblems.empty()) {
    ImGui::TextColored(theme::kStatusOk, "No problems.");
  } else {
    ImGui::TextDisabled("%zu problem%s", ui.lintProblems.size(), ui.lintProblems.size() == 1 ? "" : "s");
  }
  ImGui::Separator();
  // A copy of the row's problem: going to it may lint nothing, but keeps the list as it is.
  std::optional<io::LintProblem> goTo;
  for (std::size_t i = 0; i < ui.lintProblems.size(); ++i) {
    const io::LintProblem& problem = ui.lintProblems[i];
    ImGui::PushID(static_cast<int>(i));
    const bool canGo = problem.joint != kNoParent || problem.frame.has_value();
    if (canGo && ImGui::SmallButton("Go to")) goTo = problem;
    if (!canGo) ImGui::Dummy(ImVec2(ImGui::CalcTextSize("Go to").x + 2 * ImGui::GetStyle().FramePadding.x, 0));
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text,
                          problem.severity == io::LintSeverity::Error ? theme::kStatusError : theme::kWarning);
    ImGui::TextUnformatted(problem.toString().c_str());
    ImGui::PopStyleColor();
    ImGui::PopID();
  }
  ImGui::End();
  if (goTo) editor::goToProblem(context.session, *goTo);
}

}  // namespace posekit::ui
