#pragma once
// Everything the window shows and the commands act on. Panels get AppState&; nothing is static.

#include <array>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/app_files.hpp"
#include "editor/editor.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/interchange.hpp"
#include "render/camera.hpp"
#include "render/scene_style.hpp"

namespace posekit::ui {

// The 3D viewport's place in the window's framebuffer, in pixels from the top-left corner.
struct ViewportRect {
  int x = 0, y = 0, width = 1, height = 1;
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};

// A file action that waits for the user to confirm discarding unsaved changes.
enum class PendingAction { None, Quit, OpenRig, OpenPose, OpenAnimation };

struct AppState {
  explicit AppState(editor::Document document) : editor(std::move(document)), fk(editor.skeleton()) {}

  editor::Editor editor;
  FkBuffers fk;  // resized when a rig opens
  render::OrbitCamera camera;
  render::SceneOptions scene;  // grid, bones, selection and hover for the renderer
  bool localAxes = true;       // show the selected joint's axes
  bool lightTheme = false;
  std::optional<JointIndex> hovered;
  ViewportRect viewport;
  std::array<char, 128> hierarchyFilter{};  // the hierarchy panel's name filter
  std::optional<JointIndex> channelBoxOpened;     // the selection whose pose-panel group was last opened
  std::optional<JointIndex> hierarchyScrolledTo;  // the selection the hierarchy last scrolled to

  editor::Settings settings;
  std::filesystem::path settingsPath;
  std::filesystem::path recoveryPath;
  std::chrono::steady_clock::time_point lastRecoveryWrite = std::chrono::steady_clock::now();
  bool recoveryStale = false;  // edits since the recovery file was last written

  std::vector<std::filesystem::path> presets;  // assets/poses/*.json
  std::string statusMessage;
  bool statusIsError = false;
  double frameMilliseconds = 0.0;

  std::filesystem::path screenshotPath;  // taken at the end of the next frame, then cleared
  std::filesystem::path pngExportPath;   // the 3D view rendered into it in the next frame
  bool showShortcuts = false;
  bool showAbout = false;

  // Playback: while playing, the frame follows the clock at the animation's fps (frames that take
  // too long are skipped, not slowed down).
  bool playing = false;
  bool loop = true;
  std::chrono::steady_clock::time_point playStartTime;
  double playStartFrame = 0.0;

  // The dope sheet under the timeline: shown or not, the selected key column (a joint's row, or
  // the summary row when joint is nullopt) and a drag of it in progress.
  bool dopeSheet = false;
  struct DopeKey {
    std::optional<JointIndex> joint;
    std::optional<int> param;  // set on a DOF row
    double frame = 0.0;
  };
  std::optional<DopeKey> dopeSelection;
  bool dopeDragging = false;
  std::vector<JointIndex> dopeExpanded;  // joints whose rows are opened into one row per DOF
  // The curve view: the DOF shown, its selected key, and what is being dragged (0 nothing,
  // 1 the key, 2 its in-handle, 3 its out-handle).
  std::optional<int> curveParam;
  std::optional<std::size_t> curveKey;
  int curveDrag = 0;

  // What File > Import applies to BVH clips (scale, Blender's reading of position channels); set
  // in the Import menu and kept for the session.
  io::ImportOptions importOptions;
  io::ImportOptions rigImportOptions;  // what the open rig was imported with (recovery reuses them)

  PendingAction pending = PendingAction::None;
  std::filesystem::path pendingPath;
  bool quit = false;             // leave the frame loop
  bool frameRequested = false;   // frame the camera on the figure next frame (after a rig opens)
  std::optional<editor::Recovery> offeredRecovery;  // shown once at start after a crash
};

}  // namespace posekit::ui
