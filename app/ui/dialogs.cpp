#include <functional>

#include <imgui.h>

#include "posekit/io/anim_json.hpp"
#include "posekit/io/pose_json.hpp"
#include "render/gl_loader.hpp"
#include "ui/app_commands.hpp"
#include "ui/panels.hpp"

namespace posekit::ui {
namespace {

// Carries out the action that waited for the user's answer.
void runPending(AppState& state) {
  const PendingAction action = state.pending;
  state.pending = PendingAction::None;
  switch (action) {
    case PendingAction::None: break;
    case PendingAction::Quit: state.quit = true; break;
    case PendingAction::OpenRig: openRig(state, state.pendingPath); break;
    case PendingAction::OpenPose: openPose(state, state.pendingPath); break;
    case PendingAction::OpenAnimation: openAnimation(state, state.pendingPath); break;
  }
}

// Saves whatever has unsaved changes (asking for a file name where there is none), then runs
// `then`. Stops without running it when a save fails or the user cancels a dialog.
void saveDirtyThen(AppState& state, FileDialog& dialog, std::function<void()> then) {
  const auto& doc = state.editor.document();
  if (state.editor.dirty()) {
    if (!doc.posePath.empty()) {
      if (savePose(state, doc.posePath)) saveDirtyThen(state, dialog, std::move(then));
      return;
    }
    dialog.open(FileDialog::Mode::Save, "Save pose as", std::filesystem::current_path(), {".json"},
                [&state, &dialog, then](const std::filesystem::path& p) {
                  if (savePose(state, p)) saveDirtyThen(state, dialog, then);
                },
                state.editor.skeleton().name() + "-pose.json");
    return;
  }
  if (state.editor.animationDirty()) {
    if (!doc.animPath.empty()) {
      if (saveAnimation(state, doc.animPath)) then();
      return;
    }
    dialog.open(FileDialog::Mode::Save, "Save animation as", std::filesystem::current_path(), {".json"},
                [&state, then](const std::filesystem::path& p) {
                  if (saveAnimation(state, p)) then();
                },
                state.editor.skeleton().name() + "-anim.json");
    return;
  }
  then();
}

void drawUnsavedPrompt(AppState& state, FileDialog& dialog) {
  if (state.pending == PendingAction::None) return;
  if (!ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const auto& doc = state.editor.document();
  if (state.editor.dirty()) {
    ImGui::Text("The pose %s has unsaved changes.", doc.posePath.empty() ? "(untitled)" : doc.posePath.filename().string().c_str());
  }
  if (state.editor.animationDirty()) {
    ImGui::Text("The animation %s has unsaved changes.",
                doc.animPath.empty() ? "(untitled)" : doc.animPath.filename().string().c_str());
  }
  ImGui::TextUnformatted(state.pending == PendingAction::Quit ? "Save them before quitting?" : "Save them before opening another file?");
  if (ImGui::Button("Save")) {
    ImGui::CloseCurrentPopup();
    // The waiting action runs once everything is written; a failed save or a cancelled
    // dialog leaves the document open.
    saveDirtyThen(state, dialog, [&state, action = state.pending, path = state.pendingPath] {
      state.pending = action;
      state.pendingPath = path;
      runPending(state);
    });
    state.pending = PendingAction::None;
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) {
    ImGui::CloseCurrentPopup();
    runPending(state);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    ImGui::CloseCurrentPopup();
    state.pending = PendingAction::None;
  }
  ImGui::EndPopup();
}

void drawRecoveryOffer(AppState& state) {
  if (!state.offeredRecovery) return;
  if (!ImGui::IsPopupOpen("Recover unsaved pose")) ImGui::OpenPopup("Recover unsaved pose");
  if (!ImGui::BeginPopupModal("Recover unsaved pose", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const editor::Recovery& recovery = *state.offeredRecovery;
  ImGui::TextUnformatted("posekit did not close cleanly last time.");
  ImGui::Text("An unsaved pose for %s was kept.", recovery.rigPath.filename().string().c_str());
  if (ImGui::Button("Restore it")) {
    if (recovery.bvh) state.importOptions.bvh = *recovery.bvh;  // the clip is read as it was
    if (openRig(state, recovery.rigPath)) {
      auto pose = io::readPose(recovery.poseJson, "recovered pose", state.editor.skeleton());
      if (pose) {
        if (!recovery.posePath.empty()) state.editor.markSaved(recovery.posePath);  // keeps the file name for Save
        state.editor.applyPose(pose.value(), "Recover pose");
        setStatus(state, "Restored the unsaved pose; save it to keep it");
      } else {
        setStatus(state, pose.error().toString(), true);
      }
      if (!recovery.animJson.empty()) {
        auto animation = io::readAnimation(recovery.animJson, "recovered animation", state.editor.skeleton());
        if (animation) {
          state.editor.replaceAnimation(std::move(animation).value(), recovery.animPath, "Recover animation", false);
          state.editor.setFrame(state.editor.animation().start());
          setStatus(state, "Restored the unsaved pose and animation; save them to keep them");
        } else {
          setStatus(state, animation.error().toString(), true);
        }
      }
    }
    state.offeredRecovery.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard it")) {
    removeRecovery(state);
    state.offeredRecovery.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawShortcuts(AppState& state) {
  if (!state.showShortcuts) return;
  ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Shortcuts", &state.showShortcuts)) {
    const char* rows[][2] = {
        {"Left drag", "orbit"},          {"Middle drag, Shift+left drag", "pan"},
        {"Wheel", "zoom"},               {"Click a box", "select its joint (empty space clears)"},
        {"Home / F", "frame all / frame selected"},
        {"Numpad 1 / 3 / 7 / 9", "front / right / top / three-quarter (Ctrl: opposite side)"},
        {"Numpad 5", "perspective / orthographic"},
        {"Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y", "undo, redo"},
        {"Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open pose / save / save as"},
        {"Ctrl+click a slider", "type a value"},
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

void drawAbout(AppState& state) {
  if (!state.showAbout) return;
  if (ImGui::Begin("About posekit", &state.showAbout, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("posekit: pose figures with forward kinematics.");
    ImGui::Text("Dear ImGui %s", IMGUI_VERSION);
    ImGui::Text("OpenGL %s", render::glDescription().c_str());
  }
  ImGui::End();
}

}  // namespace

void drawDialogs(AppState& state, FileDialog& dialog) {
  dialog.draw();
  drawUnsavedPrompt(state, dialog);
  drawRecoveryOffer(state);
  drawShortcuts(state);
  drawAbout(state);
}

}  // namespace posekit::ui
