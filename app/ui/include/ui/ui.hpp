#pragma once
// The ImGui layer: panels drawn from the session and the view, issuing their commands. It holds
// only per-widget state (UiState); the top layer owns the window, the renderer and the loop, and
// hands the UI what it needs (asset folders, the GL description) here.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "editor/app_files.hpp"
#include "editor/gizmo.hpp"
#include "editor/modal_transform.hpp"
#include "editor/session.hpp"
#include "editor/view.hpp"
#include "posekit/io/lint.hpp"
#include "ui/file_dialog.hpp"
#include "ui/key_presses.hpp"

namespace posekit::ui {

// A mouse button held over the 3D viewport.
struct ViewportDrag {
  bool active = false;  // a button went down over the viewport and is still held
  int button = 0;
  bool moved = false;   // it travelled far enough to be a drag, not a click
};

// The dope sheet's selected key column (a joint's row, a DOF's row, or the summary row when
// joint is nullopt), whether it is being dragged, and the joint rows opened into DOF rows.
struct DopeSheetState {
  struct Column {
    std::optional<JointIndex> joint;
    std::optional<int> param;  // set on a DOF row
    double frame = 0.0;
  };
  std::optional<Column> selection;
  bool dragging = false;
  std::vector<JointIndex> expanded;
};

// What a drag in the curve view holds.
enum class CurveDrag { None, Key, InHandle, OutHandle };

struct CurveViewState {
  std::optional<int> param;  // the DOF shown
  std::optional<std::size_t> key;
  CurveDrag drag = CurveDrag::None;
};

struct UiState {
  // Given by the top layer.
  std::filesystem::path posesFolder;  // where Open pose starts, and the presets
  std::filesystem::path animsFolder;  // where Open animation starts
  std::vector<std::filesystem::path> presets;
  std::string glDescription;  // for Help > About
  double frameMilliseconds = 0.0;
  std::optional<editor::Recovery> offeredRecovery;  // shown once at start after a crash
  KeyPresses keys;  // the keys that went down since the last frame (every shortcut reads these)

  // Asked of the top layer, which clears them once done.
  std::filesystem::path screenshotPath;  // the window, at the end of the next frame
  std::filesystem::path pngExportPath;   // the 3D view rendered without the panels

  // The widgets' own state.
  FileDialog dialog;
  ViewportDrag viewportDrag;
  editor::GizmoDrag gizmoDrag;               // a drag of one of the gizmo's handles
  std::optional<std::size_t> hoveredHandle;  // the gizmo handle under the cursor
  scene::Overlay gizmoOverlay;               // its drawing, reused frame after frame
  editor::ModalTransform modalTransform;    // R or G under way
  bool ikTool = false;                      // a plain left drag on a box is an IK drag (T)
  bool escapeTaken = false;                 // this frame's Esc cancelled a drag (and clears nothing else)
  std::array<char, 128> hierarchyFilter{};
  bool hierarchyList = false;                     // the flat, filtered list instead of the tree
  std::vector<JointIndex> hierarchyCollapsed;     // tree nodes closed by their arrow
  std::optional<editor::Splitter> splitterDrag;   // the splitter held by the mouse
  float splitterDragStart = 0.0f;                 // its panel's size when the drag began
  std::optional<JointIndex> hierarchyScrolledTo;  // the selection the hierarchy last scrolled to
  std::optional<JointIndex> channelBoxOpened;     // the selection whose pose-panel group was last opened
  DopeSheetState dopeSheet;
  CurveViewState curveView;
  std::uint32_t randomSeed = 1;  // the pose panel's Randomize seed
  bool showFkInspector = false;  // View > FK inspector
  bool showLint = false;  // File > Lint
  std::vector<io::LintProblem> lintProblems;  // what it found
  bool showShortcuts = false;
  bool showAbout = false;
};

// What every panel draws from and acts on.
struct Context {
  editor::Session& session;
  editor::View& view;
  UiState& ui;
};

// One frame of the UI: the menus, the panels, the dialogs, the shortcuts and the mouse over the
// viewport; sets view.viewport to the space left for the 3D view. `contentScale` is the display's
// DPI scale, `pixelRatio` framebuffer pixels per window coordinate.
void drawUi(Context& context, float contentScale, float pixelRatio);

// The panels' colours for the view's theme.
void applyImGuiTheme(bool light);

}  // namespace posekit::ui
