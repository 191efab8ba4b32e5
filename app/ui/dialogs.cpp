#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {
namespace {

using editor::PendingAction;
using editor::SaveStep;

// Goes on with a "save, then continue": where the pose or the animation has no file name yet,
// asks for one and saves under it. A cancelled dialog leaves everything open and unsaved. The
// dialog's callback runs in a later frame, so it holds the session and the UI state, which live
// as long as the window, not the frame's Context.
void followSaveStep(editor::Session& session, UiState& ui, SaveStep step) {
  if (step != SaveStep::NeedPosePath && step != SaveStep::NeedAnimationPath && step != SaveStep::NeedRigPath) return;
  const bool pose = step == SaveStep::NeedPosePath, rig = step == SaveStep::NeedRigPath;
  ui.dialog.open(FileDialog::Mode::Save, pose ? "Save pose as" : rig ? "Save rig as" : "Save animation as",
                 std::filesystem::current_path(), {".json"},
                 [&session, &ui](const std::filesystem::path& p) { followSaveStep(session, ui, session.saveAs(p)); },
                 session.skeleton().name() + (pose ? "-pose.json" : rig ? "-rig.json" : "-anim.json"));
}

void drawUnsavedPrompt(Context& context) {
  editor::Session& session = context.session;
  if (session.pending() == PendingAction::None) return;
  if (!ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const auto& doc = session.document();
  if (session.editor().dirty()) {
    ImGui::Text("The pose %s has unsaved changes.", doc.posePath.empty() ? "(untitled)" : doc.posePath.filename().string().c_str());
  }
  if (session.editor().animationDirty()) {
    ImGui::Text("The animation %s has unsaved changes.",
                doc.animationPath.empty() ? "(untitled)" : doc.animationPath.filename().string().c_str());
  }
  if (session.editor().rigDirty()) ImGui::Text("The rig has unsaved changes (Euler orders).");
  ImGui::TextUnformatted(session.pending() == PendingAction::Quit ? "Save them before quitting?"
                                                                  : "Save them before opening another file?");
  if (ImGui::Button("Save")) {
    ImGui::CloseCurrentPopup();
    // The waiting action runs once everything is written; a failed save or a cancelled
    // dialog leaves the document open.
    followSaveStep(session, context.ui, session.saveThenContinue());
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) {
    ImGui::CloseCurrentPopup();
    session.discardAndContinue();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    ImGui::CloseCurrentPopup();
    session.cancelPending();
  }
  ImGui::EndPopup();
}

void drawRecoveryOffer(Context& context) {
  UiState& ui = context.ui;
  if (!ui.offeredRecovery) return;
  if (!ImGui::IsPopupOpen("Recover unsaved pose")) ImGui::OpenPopup("Recover unsaved pose");
  if (!ImGui::BeginPopupModal("Recover unsaved pose", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("posekit did not close cleanly last time.");
  ImGui::Text("An unsaved pose for %s was kept.", ui.offeredRecovery->rigPath.filename().string().c_str());
  if (ImGui::Button("Restore it")) {
    context.session.restoreRecovery(*ui.offeredRecovery);
    ui.offeredRecovery.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard it")) {
    context.session.removeRecovery();
    ui.offeredRecovery.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawShortcuts(UiState& ui) {
  if (!ui.showShortcuts) return;
  ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Shortcuts", &ui.showShortcuts)) {
    const char* rows[][2] = {
        {"Left drag", "orbit"},          {"Middle drag, Shift+left drag", "pan"},
        {"Wheel", "zoom"},               {"Click a box", "select its joint (empty space clears)"},
        {"Home / F", "frame all / frame selected"},
        {"Shift+Home / Shift+F", "frame whole animation / follow the root"},
        {"Numpad 1 / 3 / 7 / 9", "front / right / top / three-quarter (Ctrl: opposite side)"},
        {"Numpad 5", "perspective / orthographic"},
        {"Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y", "undo, redo"},
        {"Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open pose / save / save as"},
        {"Ctrl+click a slider", "type a value"},
        {"Drag a gizmo handle", "turn or move the selection (Shift fine, Ctrl snap; Esc cancels)"},
        {"L", "gizmo rings: gimbal (Euler axes) / local (joint frame)"},
        {"R / G, then X / Y / Z", "rotate / move the selection; axis (again: world); type a value"},
        {"Enter, click / Esc, right-click", "confirm / cancel R or G (shift: fine, ctrl: snap)"},
        {"Ctrl+left drag a box", "IK: drag its chain (T: the IK tool, no Ctrl needed)"},
        {"Wheel, PgUp / PgDn in an IK drag", "lengthen / shorten the chain"},
        {"Esc or right-click in a drag", "cancel it"},
        {"O", "onion skin: ghosts before / after the playhead (View > Onion skin settings)"},
        {"P", "pin / unpin the selected joint (IK keeps it in place)"},
        {"Shift+E", "breakdown: 50 % between the keys around the playhead (Joint panel)"},
        {"M", "motion trails on / off (click a key dot: go to its frame)"},
        {"Ctrl+click a box or a row", "add to / take out of the selection (the last clicked is active)"},
        {"Shift+click a row", "select the rows from the active joint's to it"},
        {"B, then left drag", "box select the joints inside (Ctrl or Shift: add)"},
        {"K or I / Shift+K", "key the selected joints / every DOF"},
        {"Shift+S", "Selection sets panel"},
        {"Esc", "clear the selection"},  {"Ctrl+Q", "quit"},
    };
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (const auto& row : rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void drawAbout(UiState& ui) {
  if (!ui.showAbout) return;
  if (ImGui::Begin("About posekit", &ui.showAbout, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("posekit: pose figures with forward kinematics.");
    ImGui::Text("Dear ImGui %s", IMGUI_VERSION);
    ImGui::Text("OpenGL %s", ui.glDescription.c_str());
  }
  ImGui::End();
}

}  // namespace

void drawDialogs(Context& context) {
  context.ui.dialog.draw();
  drawUnsavedPrompt(context);
  drawRecoveryOffer(context);
  drawShortcuts(context.ui);
  drawAbout(context.ui);
}

}  // namespace posekit::ui
