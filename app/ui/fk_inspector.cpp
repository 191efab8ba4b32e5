// The FK inspector (View > FK inspector): the selected joint's FK written out, as
// `posekit fk --explain` prints it (core's formatFkExplanation), copyable, with the check that the
// chain's product is the FK world matrix.

#include <string>

#include <imgui.h>

#include "posekit/fk/fk_explain.hpp"
#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

// Above this the chain and the FK kernel disagree by more than float rounding over a deep chain.
constexpr float kAgreement = 1e-5f;

}  // namespace

void drawFkInspector(Context& context) {
  if (!context.ui.showFkInspector) return;
  ImGui::SetNextWindowSize(ImVec2(900, 440), ImGuiCond_FirstUseEver);  // a matrix row fits
  if (!ImGui::Begin("FK inspector", &context.ui.showFkInspector)) {
    ImGui::End();
    return;
  }
  const editor::Editor& editor = context.session.editor();
  const auto selected = editor.selected();
  if (!selected) {
    ImGui::TextDisabled("Select a joint to see its FK chain.");
    ImGui::End();
    return;
  }
  const Skeleton& skeleton = editor.skeleton();
  const std::span<const float> params = editor.pose().params;
  const FkExplanation explanation = explainFk(skeleton, params, *selected);
  std::string text = formatFkExplanation(skeleton, params, explanation);
  if (ImGui::Button("Copy")) ImGui::SetClipboardText(text.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("or select text and press Ctrl+C");
  const float checkHeight = ImGui::GetFrameHeightWithSpacing();
  // Read-only: ImGui never writes into the buffer, so the string's own storage serves.
  ImGui::InputTextMultiline("##fk", text.data(), text.size() + 1, ImVec2(-1, -checkHeight),
                            ImGuiInputTextFlags_ReadOnly);
  const bool agrees = explanation.maxDifference <= kAgreement;
  ImGui::PushStyleColor(ImGuiCol_Text, agrees ? theme::kStatusOk : theme::kStatusError);
  ImGui::Text("Chain product %s the FK world matrix: max |difference| %.3g", agrees ? "equals" : "differs from",
              static_cast<double>(explanation.maxDifference));
  ImGui::PopStyleColor();
  ImGui::End();
}

}  // namespace posekit::ui
