#pragma once
// The panels of the window, each drawing one part from the Context and issuing its commands.
// None holds state of its own beyond UiState and what ImGui keeps (open tree nodes, text being typed).

#include <cstdint>

#include <imgui.h>

#include "ui/ui.hpp"

namespace posekit::ui {

struct Layout {
  float menuHeight = 0;
  float statusHeight = 0;
  editor::PanelRects rects;  // the panels, the 3D view and the splitters (window coordinates)
  editor::PanelMetrics metrics;
  float windowWidth = 0, windowHeight = 0;
};

// The panels' rects for a window of this size from the view's panel sizes (splitters.cpp).
Layout computeLayout(const editor::PanelLayout& panels, float windowWidth, float windowHeight, float scale, bool showKeys);
// The splitters between the panels: a thin bar each, lit under the mouse, with the resize
// cursor; a drag sets the panel's size in context.view.panels, a double-click restores its default.
void drawSplitters(Context& context, const Layout& layout);

void drawMainMenu(Context& context);
void drawHierarchyPanel(Context& context, const Layout& layout);
void drawJointPanel(Context& context, const Layout& layout);  // also holds the pose panel below it
void drawPosePanel(Context& context);
// The joint panel's Breakdown section: the breakdown slider (-50 % .. 150 %) with favour previous
// / 50 % / favour next buttons, and push / relax to rest, on the selection (or every joint).
void drawBreakdownPanel(Context& context);
void drawStatusBar(Context& context, const Layout& layout);
void drawTimelinePanel(Context& context, const Layout& layout);
// The ruler, the dope sheet and the curve view share the view's time axis: each leaves this much
// room for its labels at the left of the timeline window, so a frame sits at the same x in all
// three.
float timeGutterWidth();
void drawDopeSheet(Context& context, float height);
// Returns the draw list of its child window, the timeline's last part: the playhead goes there
// to run over all three.
ImDrawList* drawCurveView(Context& context);
void drawFkInspector(Context& context);  // View > FK inspector (fk_inspector.cpp)
void drawPoseLibrary(Context& context);  // View > Pose library: the Poses panel (pose_library_panel.cpp)
void drawSelectionSetsPanel(Context& context);  // View > Selection sets (selection_sets_panel.cpp)
void runLint(Context& context);         // File > Lint (lint_dialog.cpp): lints and shows the list
void drawLintDialog(Context& context);
// View > Onion skin and its settings, and its key O (onion_skin_menu.cpp).
void drawOnionSkinMenu(Context& context);
void handleOnionSkinKeys(Context& context);
void drawDialogs(Context& context);  // unsaved changes, recovery, help, about

// Keyboard shortcuts (undo, redo, save, open, camera keys); skipped while typing in a field.
void handleShortcuts(Context& context);
// Space plays and pauses, left/right step a frame (shift: first/last key), K or I keys the
// selection, shift+K every DOF; skipped while typing.
void handleTimelineShortcuts(Context& context);
// Orbit (left drag), pan (middle drag or shift+left), zoom (wheel), hover and click-to-select
// through the core's ray test against the proxy boxes. `pixelRatio` converts ImGui's window
// coordinates to framebuffer pixels.
void handleViewportInput(Context& context, float pixelRatio);
// View > Motion trails (motion_trails_ui.cpp): its menu items, M, and a click on a key dot, which
// moves the playhead to its frame (true when the click was taken).
void drawMotionTrailsMenu(Context& context);
void handleMotionTrailKeys(Context& context);
bool handleMotionTrailClick(Context& context, glm::vec2 cursor, bool overViewport);
// R and G over the viewport (Blender's modal rotate and move of the selected joint), drawn next
// to the cursor; true while one runs and on the frame it starts or ends, so nothing else takes the mouse.
bool handleModalTransform(Context& context, float pixelRatio);
// The IK drag under the mouse (ik_input.cpp): ctrl+left drag on a box, or a plain left drag in
// the IK tool, grabs the point under the cursor; wheel or PgUp/PgDn lengthen or shorten the
// chain; release commits, Esc or right-click cancels. True while it has the mouse. `cursor` is
// in viewport pixels.
bool handleIkInput(Context& context, glm::vec2 cursor, bool overViewport);
// T toggles the IK tool, P pins or unpins the selection; the chain's tint, the pin markers and
// the drag's label over the view.
void drawIkOverlay(Context& context, float pixelRatio);

// One DOF slider in degrees or metres, clamped to its limits, ctrl+click to type; a drag is one
// undo step.
void dofSlider(Context& context, int param);

// File dialogs the menu and the shortcuts share.
void openPoseDialog(Context& context);
void saveAnimationOrAsk(Context& context);
void savePoseOrAsk(Context& context);
void savePoseAsDialog(Context& context);


}  // namespace posekit::ui
