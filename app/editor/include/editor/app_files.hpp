#pragma once
// Where the app keeps its own files, and what is in them: settings (window size, theme, recent
// files, panel sizes) in an ini file under the user's config directory, and a recovery file with the unsaved
// pose, written while editing and removed on a clean exit.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "editor/editor.hpp"
#include "editor/panel_layout.hpp"
#include "editor/selection_sets.hpp"
#include "posekit/io/bvh.hpp"
#include "scene/onion_skin.hpp"

namespace posekit::editor {

// $POSEKIT_CONFIG_DIR, else $XDG_CONFIG_HOME/posekit, else ~/.config/posekit.
std::filesystem::path configDirectory();

// Puts `path` (made absolute) first in a recent-files list, newest first, at most
// Settings::kMaxRecent long.
void addRecentFile(std::vector<std::string>& files, const std::filesystem::path& path);

struct Settings {
  int windowWidth = 1600;
  int windowHeight = 900;
  bool lightTheme = false;
  bool grid = true;
  bool bones = false;
  bool localAxes = true;
  bool jointLimits = false;         // joint_limits: the selected joint's cone and twist arc shown
  bool follow = false;              // follow: View > Follow
  bool showKeys = false;            // keys: the dope sheet and curve view open
  bool selectionSetsPanel = false;  // selection_sets_panel: the Selection sets panel open
  bool autoImportScale = true;      // [import] auto_scale: Import > auto scale
  // [motion_trails]: motion_trails=, motion_trails_all=, motion_trails_whole=, motion_trails_frames=
  // (frames either side; absent: one second at the clip's fps)
  bool trails = false;
  bool trailsAllJoints = false;
  bool trailsWholeRange = false;
  std::optional<int> trailFrames;
  PanelLayout panels;  // the sizes dragged to (panel_hierarchy=, panel_joint_panel=, ...); unset ones default
  std::vector<std::string> recentFiles;  // newest first, at most kMaxRecent
  scene::OnionSkinSettings onionSkin;  // [onion_skin]: onion_skin=, onion_skin_before=, _after=, _spacing=, _step=
  // [pose_library]
  bool poseLibrary = false;    // pose_library_show: the Poses panel is open
  float poseBlend = 1.0f;      // pose_library_blend: its blend slider, 0..1
  // Named selection sets by rig path ([selection_sets]: selection_set=RIG<tab>NAME<tab>JOINT...).
  std::map<std::string, std::vector<SelectionSet>> selectionSets;

  static constexpr std::size_t kMaxRecent = 10;
  void addRecent(const std::filesystem::path& path) { addRecentFile(recentFiles, path); }
};

// Reads settings.ini; missing or unreadable entries keep their defaults.
Settings loadSettings(const std::filesystem::path& file);
std::optional<std::string> saveSettings(const std::filesystem::path& file, const Settings& settings);

// What a recovery file holds: enough to reopen the rig and restore the pose and the animation.
struct Recovery {
  std::filesystem::path rigPath;
  std::optional<io::BvhReadOptions> bvh;  // how the rig was imported, when it is a BVH clip
  std::filesystem::path posePath;  // may be empty
  std::string poseJson;            // a posekit-pose document
  std::filesystem::path animationPath;  // may be empty
  std::string animationJson;            // a posekit-anim document; empty when the animation was saved
  std::string rigJson;  // a posekit rig document when the rig changed since it was opened (Euler orders); else empty
  // The open rig's named selection sets (nullopt: a file written before they were kept).
  std::optional<std::vector<SelectionSet>> selectionSets;
};

// `bvh`: the options the rig was imported with, when the rig path is a BVH clip; `sets`: the
// rig's named selection sets, kept last in the file.
std::optional<std::string> writeRecovery(const std::filesystem::path& file, const Editor& editor,
                                         const io::BvhReadOptions* bvh = nullptr,
                                         const std::vector<SelectionSet>* sets = nullptr);
std::optional<Recovery> readRecovery(const std::filesystem::path& file);

}  // namespace posekit::editor
