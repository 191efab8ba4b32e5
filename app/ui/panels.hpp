#pragma once
// The ImGui layer: each function draws one part of the window from AppState and issues editor
// commands. None of them holds state of its own beyond what ImGui keeps (open tree nodes, text
// being typed).

#include "ui/app_state.hpp"
#include "ui/file_dialog.hpp"

namespace posekit::ui {

struct Layout {
  float menuHeight = 0;
  float statusHeight = 0;
  float leftWidth = 0;
  float rightWidth = 0;
  float timelineHeight = 0;  // under the viewport
};

// The sidebars' widths and the viewport rectangle for a window of this size (window coordinates).
Layout computeLayout(float windowWidth, float windowHeight, float scale, bool dopeSheet);

void drawMainMenu(AppState& state, FileDialog& dialog);
void drawHierarchyPanel(AppState& state, const Layout& layout);
void drawJointPanel(AppState& state, const Layout& layout);  // also holds the pose panel below it
void drawPosePanel(AppState& state);
void drawStatusBar(AppState& state, const Layout& layout);
void drawTimelinePanel(AppState& state, const Layout& layout);
// Space plays and pauses, left/right step a frame (shift: first/last key), K or I keys the
// selection, shift+K every DOF; skipped while typing.
void handleTimelineShortcuts(AppState& state);
void drawDialogs(AppState& state, FileDialog& dialog);  // unsaved changes, recovery, help, about

// Keyboard shortcuts (undo, redo, save, open, camera keys); skipped while typing in a field.
void handleShortcuts(AppState& state, FileDialog& dialog);

// One DOF slider in degrees or metres, clamped to its limits, ctrl+click to type; a drag is one
// undo step. Returns true when it changed the pose.
bool dofSlider(AppState& state, int param, bool showJointName);

}  // namespace posekit::ui
