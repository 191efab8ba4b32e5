// The Selection sets panel (View > Selection sets, shift+S): save the current selection under a
// name, click a set to select it again, rename (double-click or right-click) and delete; the
// built-in sets of the rig (arms, legs, spine, head from its mirror names) below.

#include <cstring>
#include <string>

#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {
namespace {

// "upper_arm_l, elbow_l, ... (7)": a set's joints for its tooltip.
std::string jointList(const editor::SelectionSet& set) {
  std::string text;
  for (std::size_t i = 0; i < set.joints.size() && i < 12; ++i) text += (i ? ", " : "") + set.joints[i];
  if (set.joints.size() > 12) text += ", ...";
  return text + " (" + std::to_string(set.joints.size()) + ")";
}

void copyName(std::array<char, 64>& buffer, const std::string& name) {
  buffer.fill('\0');
  std::strncpy(buffer.data(), name.c_str(), buffer.size() - 1);
}

}  // namespace

void drawSelectionSetsPanel(Context& context) {
  UiState& ui = context.ui;
  if (!ui.showSelectionSets) return;
  ImGui::SetNextWindowSize(ImVec2(260, 320), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Selection sets", &ui.showSelectionSets)) {
    ImGui::End();
    return;
  }
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Save selection").x - 3.0f * ImGui::GetStyle().ItemSpacing.x);
  const bool entered = ImGui::InputTextWithHint("##set name", "set name", ui.selectionSetName.data(), ui.selectionSetName.size(),
                                                ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  ImGui::BeginDisabled(editor.selection().empty());
  if ((ImGui::Button("Save selection") || entered) && session.saveSelectionSet(ui.selectionSetName.data())) {
    ui.selectionSetName.fill('\0');
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("Save the %d selected joints under this name (a set of that name is replaced)",
                      static_cast<int>(editor.selection().size()));
  }
  ImGui::Separator();
  const std::vector<editor::SelectionSet>& sets = session.selectionSets();
  if (sets.empty()) ImGui::TextDisabled("No sets saved for this rig.");
  std::optional<std::size_t> remove;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ui.renamingSet == i) {
      ImGui::SetNextItemWidth(-1);
      if (ImGui::IsWindowAppearing() || !ImGui::IsAnyItemActive()) ImGui::SetKeyboardFocusHere();
      if (ImGui::InputText("##rename", ui.renameBuffer.data(), ui.renameBuffer.size(),
                           ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
        if (session.renameSelectionSet(i, ui.renameBuffer.data())) ui.renamingSet.reset();
      }
      if (ImGui::IsItemDeactivated() && !ImGui::IsItemDeactivatedAfterEdit()) ui.renamingSet.reset();  // Esc or a click away
    } else {
      if (ImGui::Selectable(sets[i].name.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
        if (ImGui::IsMouseDoubleClicked(0)) {
          ui.renamingSet = i;
          copyName(ui.renameBuffer, sets[i].name);
        }
        session.selectSet(sets[i]);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nClick selects; double-click renames", jointList(sets[i]).c_str());
      if (ImGui::BeginPopupContextItem("set menu")) {
        if (ImGui::MenuItem("Select")) session.selectSet(sets[i]);
        if (ImGui::MenuItem("Rename")) {
          ui.renamingSet = i;
          copyName(ui.renameBuffer, sets[i].name);
        }
        if (ImGui::MenuItem("Save the selection here", nullptr, false, !editor.selection().empty())) {
          session.saveSelectionSet(sets[i].name);
        }
        if (ImGui::MenuItem("Delete")) remove = i;
        ImGui::EndPopup();
      }
    }
    ImGui::PopID();
  }
  if (remove) {
    session.deleteSelectionSet(*remove);
    ui.renamingSet.reset();
  }
  ImGui::Separator();
  ImGui::TextDisabled("Built-in (from the mirror names)");
  const std::vector<editor::SelectionSet>& builtin = session.builtinSets();
  if (builtin.empty()) ImGui::TextDisabled("none: no joint names with _l/_r, .L/.R or Left/Right");
  for (std::size_t i = 0; i < builtin.size(); ++i) {
    ImGui::PushID(static_cast<int>(1000 + i));
    if (ImGui::Selectable(builtin[i].name.c_str())) session.selectSet(builtin[i]);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", jointList(builtin[i]).c_str());
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace posekit::ui
