// The Poses panel (View > Pose library): the pose library's thumbnails in a grid. Click applies a
// pose, shift-click applies it to the selected joints only; the blend slider takes it in partway
// and "Mirrored" applies it left <-> right. Save the pose (or the selection's part) under a name;
// a user pose's right-click menu renames or deletes it (deleting asks first).

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <imgui.h>

#include "posekit/io/pose_json.hpp"
#include "panels.hpp"

namespace posekit::ui {
namespace {

void setName(PoseLibraryState& state, const std::string& name) {
  state.name.fill('\0');
  std::copy_n(name.begin(), std::min(name.size(), state.name.size() - 1), state.name.begin());
}

// The selected joints (empty when none).
std::vector<JointIndex> selectedJoints(const editor::Editor& editor) {
  return {editor.selection().begin(), editor.selection().end()};
}

void applyEntry(Context& context, const editor::LibraryEntry& entry, bool selectionOnly) {
  PoseLibraryState& state = context.ui.poses;
  editor::Editor& editor = context.session.editor();
  std::vector<JointIndex> listed;
  auto pose = io::loadPoseFile(entry.path, editor.skeleton(), &listed);
  if (!pose) {
    context.session.setStatus(pose.error().toString(), true);
    return;
  }
  const std::vector<JointIndex> only = selectionOnly ? selectedJoints(editor) : std::vector<JointIndex>{};
  if (selectionOnly && only.empty()) {
    context.session.setStatus("Shift-click applies a pose to the selected joints: select one first", true);
    return;
  }
  std::string label = "Pose " + entry.name;
  if (state.blend < 1.0f) label += " " + std::to_string(static_cast<int>(state.blend * 100.0f + 0.5f)) + "%";
  if (state.mirrored) label += " mirrored";
  if (selectionOnly) label += " on the selection";
  if (!editor.applyPoseBlend(pose.value(), listed, only, state.blend, state.mirrored, label)) {
    context.session.setStatus("\"" + entry.name + "\" changes nothing here" +
                                  (selectionOnly ? " (not a joint it holds, or locked)" : ""),
                              false);
  } else if (!pose.warnings().empty()) {
    context.session.setStatus(pose.warnings().front(), true);
  }
}

void drawSaveRow(Context& context) {
  PoseLibraryState& state = context.ui.poses;
  editor::Editor& editor = context.session.editor();
  if (ImGui::Button("Save pose...")) {
    setName(state, "");
    state.askOverwrite = false;
    ImGui::OpenPopup("Save to library");
  }
  if (!ImGui::BeginPopup("Save to library")) return;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 14.0f);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool entered = ImGui::InputTextWithHint("##name", "name", state.name.data(), state.name.size(),
                                                ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::IsItemEdited()) state.askOverwrite = false;
  const auto selection = selectedJoints(editor);
  ImGui::BeginDisabled(selection.empty());
  ImGui::Checkbox("Selected joints only", &state.saveSelection);
  ImGui::EndDisabled();
  const std::string name(state.name.data());
  const auto save = [&](bool overwrite) {
    const std::vector<JointIndex> joints = state.saveSelection ? selection : std::vector<JointIndex>{};
    if (const auto error = state.library.save(name, editor.skeleton(), editor.pose(), joints, overwrite)) {
      if (!overwrite && state.library.findUserPose(name)) {
        state.askOverwrite = true;  // never overwrite without asking
        return;
      }
      context.session.setStatus(*error, true);
    } else {
      context.session.setStatus("Saved pose \"" + name + "\" to the library");
    }
    ImGui::CloseCurrentPopup();
  };
  if (state.askOverwrite) {
    ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "\"%s\" exists. Replace it?", name.c_str());
    if (ImGui::Button("Replace")) save(true);
    ImGui::SameLine();
    if (ImGui::Button("Keep it")) state.askOverwrite = false;
  } else {
    const auto why = editor::PoseLibrary::checkName(name);
    ImGui::BeginDisabled(why.has_value());
    if (ImGui::Button("Save") || (!why && entered)) save(false);
    ImGui::EndDisabled();
    if (why && !name.empty()) ImGui::TextDisabled("%s", why->c_str());
  }
  ImGui::EndPopup();
}

// The right-click menu of a tile, and the rename and delete popups it opens.
void drawTileMenu(Context& context, std::size_t index) {
  PoseLibraryState& state = context.ui.poses;
  const editor::LibraryEntry& entry = state.library.entries()[index];
  const bool writable = state.library.folders()[entry.folder].writable;
  if (ImGui::BeginPopupContextItem("tile menu")) {
    ImGui::TextDisabled("%s", entry.path.string().c_str());
    if (ImGui::MenuItem("Apply")) applyEntry(context, entry, false);
    if (ImGui::MenuItem("Apply to the selected joints")) applyEntry(context, entry, true);
    ImGui::Separator();
    if (ImGui::MenuItem("Rename...", nullptr, false, writable)) {
      state.renaming = index;
      setName(state, entry.name);
    }
    if (ImGui::MenuItem("Delete...", nullptr, false, writable)) state.deleting = index;
    if (!writable) ImGui::TextDisabled("bundled: read-only");
    ImGui::EndPopup();
  }
}

void drawRenameAndDelete(Context& context) {
  PoseLibraryState& state = context.ui.poses;
  const auto& entries = state.library.entries();
  if (state.renaming && *state.renaming < entries.size()) {
    if (!ImGui::IsPopupOpen("Rename pose")) ImGui::OpenPopup("Rename pose");
    if (ImGui::BeginPopupModal("Rename pose", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::Text("Rename \"%s\" to", entries[*state.renaming].name.c_str());
      if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
      const bool entered = ImGui::InputText("##rename", state.name.data(), state.name.size(), ImGuiInputTextFlags_EnterReturnsTrue);
      if (ImGui::Button("Rename") || entered) {
        if (const auto error = state.library.rename(*state.renaming, state.name.data())) context.session.setStatus(*error, true);
        state.renaming.reset();
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) {
        state.renaming.reset();
        ImGui::CloseCurrentPopup();
      }
      ImGui::EndPopup();
    }
  }
  if (state.deleting && *state.deleting < entries.size()) {
    if (!ImGui::IsPopupOpen("Delete pose")) ImGui::OpenPopup("Delete pose");
    if (ImGui::BeginPopupModal("Delete pose", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::Text("Delete \"%s\"? The file goes: this cannot be undone.", entries[*state.deleting].name.c_str());
      if (ImGui::Button("Delete")) {
        const std::string name = entries[*state.deleting].name;
        if (const auto error = state.library.remove(*state.deleting)) context.session.setStatus(*error, true);
        else context.session.setStatus("Deleted pose \"" + name + "\"");
        state.deleting.reset();
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) {
        state.deleting.reset();
        ImGui::CloseCurrentPopup();
      }
      ImGui::EndPopup();
    }
  }
}

}  // namespace

void drawPoseLibrary(Context& context) {
  PoseLibraryState& state = context.ui.poses;
  context.view.poseTiles.clear();
  if (!state.show) return;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(context.view.panelRects.viewport.x + em, context.view.panelRects.viewport.y + em),
                          ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(em * 30.0f, em * 32.0f), ImGuiCond_FirstUseEver);
  const bool wasShown = state.show;
  if (!ImGui::Begin("Poses", &state.show)) {
    ImGui::End();
    return;
  }
  if (ImGui::IsWindowAppearing() && wasShown) state.library.scan();
  ImGui::SetNextItemWidth(em * 10.0f);
  ImGui::InputTextWithHint("##poseFilter", "filter poses", state.filter.data(), state.filter.size());
  ImGui::SameLine();
  drawSaveRow(context);
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) state.library.scan();
  float percent = state.blend * 100.0f;
  ImGui::SetNextItemWidth(em * 12.0f);
  if (ImGui::SliderFloat("Blend", &percent, 0.0f, 100.0f, "%.0f%%", ImGuiSliderFlags_AlwaysClamp)) state.blend = percent / 100.0f;
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("How far a click takes the pose in: rotations by slerp from the current pose, the rest linearly");
  }
  ImGui::SameLine();
  ImGui::Checkbox("Mirrored", &state.mirrored);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Apply poses left <-> right, as seen in a mirror");
  ImGui::TextDisabled("Click: apply; shift-click: the selected joints only; right-click: more");
  ImGui::Separator();

  ImGui::BeginChild("tiles");
  const float tile = em * 7.0f;
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const int columns = std::max(1, static_cast<int>((ImGui::GetContentRegionAvail().x + spacing) / (tile + spacing)));
  const auto shown = state.library.filtered(state.filter.data());
  const auto& entries = state.library.entries();
  int column = 0;
  for (const std::size_t index : shown) {
    const editor::LibraryEntry& entry = entries[index];
    ImGui::PushID(static_cast<int>(index));
    if (column > 0) ImGui::SameLine();
    ImGui::BeginGroup();
    const ImVec2 corner = ImGui::GetCursorScreenPos();
    const Thumbnail* thumbnail =
        state.thumbnails ? &state.thumbnails->thumbnail(entry.path, state.library.folders()[entry.folder].cache) : nullptr;
    bool clicked = false;
    if (thumbnail && thumbnail->texture != 0) {
      clicked = ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(thumbnail->texture)),
                                   ImVec2(tile, tile), ImVec2(0, 0), ImVec2(1, 1), 0);
    } else {
      clicked = ImGui::Button(thumbnail && !thumbnail->error.empty() ? "!" : "...", ImVec2(tile, tile));
    }
    const bool hovered = ImGui::IsItemHovered();
    drawTileMenu(context, index);
    if (hovered) {
      if (thumbnail && !thumbnail->error.empty()) ImGui::SetTooltip("%s", thumbnail->error.c_str());
      else ImGui::SetTooltip("%s%s", entry.name.c_str(), state.library.folders()[entry.folder].writable ? "" : " (bundled)");
    }
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + tile);
    ImGui::TextUnformatted(entry.name.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndGroup();
    context.view.poseTiles.emplace_back(entry.name, editor::PanelRect{corner.x, corner.y, tile, tile});
    if (clicked) applyEntry(context, entry, ImGui::GetIO().KeyShift);
    ImGui::PopID();
    column = (column + 1) % columns;
  }
  if (shown.empty()) ImGui::TextDisabled(entries.empty() ? "No poses: save one with Save pose..." : "No pose matches the filter");
  ImGui::EndChild();
  drawRenameAndDelete(context);
  ImGui::End();
}

}  // namespace posekit::ui
