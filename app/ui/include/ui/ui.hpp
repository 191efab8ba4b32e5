#pragma once
// The ImGui layer: panels drawn from the session and the view, issuing their commands. It holds
// only per-widget state (UiState); the top layer owns the window, the renderer and the loop, and
// hands the UI what it needs (asset folders, the GL description) here.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "editor/app_files.hpp"
#include "editor/gizmo.hpp"
#include "editor/modal_transform.hpp"
#include "editor/pose_library.hpp"
#include "editor/session.hpp"
#include "editor/view.hpp"
#include "posekit/io/lint.hpp"
#include "ui/file_dialog.hpp"
#include "ui/key_presses.hpp"

namespace posekit::ui {

// Box select in the viewport: B arms it, the next left drag draws the box (viewport pixels), the
// release selects the joints whose origins it holds (ctrl or shift at the press or the release: adds them).
struct BoxSelect {
  bool armed = false;
  bool active = false;
  bool adding = false;  // ctrl or shift was held at the press
  float startX = 0.0f, startY = 0.0f;
};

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
  // The key menu's "Reduce keys" tolerance for sampled curves.
  float reduceDegrees = 0.1f;
  float reduceMillimetres = 1.0f;
};

// What a drag in the curve view holds: the selected keys, a Bezier handle of the one selected
// key, or a selection box.
enum class CurveDrag { None, Keys, InHandle, OutHandle, Box };

// The curve view: the joint whose DOFs it shows, the DOFs hidden by their checkbox, the value
// range (fitted to the shown curves until a middle drag moves it; Home fits it again), and the
// selected keys across curves.
struct CurveViewState {
  std::optional<JointIndex> joint;
  std::vector<int> hidden;  // params
  std::optional<bool> normalize;  // every curve scaled to the same height; unset: when degrees and metres mix
  bool normalized = false;        // as last drawn
  bool fitValues = true;
  float v0 = -1.0f, v1 = 1.0f;  // shown values (degrees / metres, or 0..1 normalized)
  std::vector<editor::KeyRef> selection;
  CurveDrag drag = CurveDrag::None;
  float pressX = 0, pressY = 0;  // where the drag began (window pixels)
  double dragFrames = 0.0;       // the key drag's offset as last shown: frames and shown value
  float dragValue = 0.0f;
  std::optional<std::pair<float, float>> panValues;  // v0, v1 as a middle-drag pan found them
};

// The time axis's own mouse state (the axis itself is the view's): a ruler scrub or a middle-drag
// pan under way, the playback range the axis last framed, the playhead's frame at the last
// frame (a jump is followed), and whether the mouse is over the timeline and over the curve view
// (Home then frames the time axis or the curves, not the figure).
struct TimelineState {
  bool scrubbing = false;
  bool panning = false;
  float panFrom = 0, panFromY = 0;                  // the pan's press and the frames shown then
  std::pair<double, double> panFrames{0.0, 0.0};
  bool panOverCurves = false;                       // it began over the curve view (values pan too)
  std::optional<std::pair<double, double>> framedRange;
  std::optional<double> lastFrame;
  bool hovered = false;
  bool curvesHovered = false;
};

// A pose's thumbnail as the Poses panel shows it.
struct Thumbnail {
  unsigned texture = 0;  // a GL texture name for ImGui::Image; 0 while there is none
  bool pending = false;  // being made (again, when the pose file or the rig changed)
  std::string error;     // the pose file did not load: its FILE:LINE:COL message
};

// Thumbnails made by the top layer with the window's own GL context, a few per frame so the UI
// never stalls; the panel asks for the ones it shows, which queues those not made yet.
class ThumbnailSource {
 public:
  virtual ~ThumbnailSource() = default;
  // `pose`'s thumbnail, cached in the folder `cache`.
  virtual const Thumbnail& thumbnail(const std::filesystem::path& pose, const std::filesystem::path& cache) = 0;
};

// The Poses panel (pose_library_panel.cpp): the library, its thumbnails, and its fields.
struct PoseLibraryState {
  editor::PoseLibrary library;         // set up by the top layer
  ThumbnailSource* thumbnails = nullptr;  // the top layer's; null: names only
  bool show = false;                   // View > Pose library (kept in settings.ini)
  std::array<char, 128> filter{};
  float blend = 1.0f;                  // the blend slider: how far a click takes the pose in
  bool mirrored = false;               // apply mirrored (left <-> right)
  std::array<char, 128> name{};        // the Save and Rename name field
  bool saveSelection = false;          // save the selected joints' part only
  bool askOverwrite = false;           // Save found the name taken and asks
  std::optional<std::size_t> renaming; // the entry whose Rename popup is open
  std::optional<std::size_t> deleting; // the entry whose Delete asks first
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
  BoxSelect boxSelect;
  // A ctrl press on a box, held but not yet moved past the click slop: released there it toggles
  // the joint in the selection; moved, it becomes an IK drag grabbed where it was pressed.
  struct CtrlPress {
    glm::vec2 cursor;  // viewport pixels
    JointIndex joint;
  };
  std::optional<CtrlPress> ctrlPress;
  bool showSelectionSets = false;  // View > Selection sets
  std::array<char, 64> selectionSetName{};  // the Selection sets panel's name field
  std::optional<std::size_t> renamingSet;   // the set whose name is being edited
  std::array<char, 64> renameBuffer{};
  editor::GizmoDrag gizmoDrag;               // a drag of one of the gizmo's handles
  std::optional<std::size_t> hoveredHandle;  // the gizmo handle under the cursor
  scene::Overlay gizmoOverlay;               // its drawing, reused frame after frame
  editor::ModalTransform modalTransform;    // R or G under way
  bool ikTool = false;                      // a plain left drag on a box is an IK drag (T)
  bool resolveKeysOnOrderChange = true;     // the joint panel's "re-solve keys" for an Euler order change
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
  TimelineState timeline;
  // The joint panel's Breakdown section (breakdown_panel.cpp): the sliders' values in percent,
  // the scope (every joint, or the selection), and an Esc that cancelled the slider's drag
  // while the mouse is still down.
  struct BreakdownState {
    float percent = 50.0f;
    float pushRelaxPercent = 100.0f;
    bool allJoints = false;
    bool cancelled = false;
    float startPercent = 0.0f;  // the held slider's value when the drag began
  } breakdown;
  bool showShortcuts = false;
  bool showAbout = false;
  PoseLibraryState poses;  // the Poses panel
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
