#include "editor/app_files.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "posekit/io/file.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/text/number_text.hpp"

namespace posekit::editor {
namespace {

constexpr std::string_view kAnimationSeparator = "--- animation ---";
constexpr std::string_view kRigSeparator = "--- rig ---";
constexpr std::string_view kSetsSeparator = "--- selection sets ---";
constexpr std::string_view kSetKey = "selection_set=";

// A value read from the file, or the default when it does not parse completely.
void readBool(const std::string& text, bool& out) {
  if (text == "1" || text == "true") out = true;
  else if (text == "0" || text == "false") out = false;
}

void readInt(const std::string& text, int lo, int hi, int& out) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc() && end == text.data() + text.size() && !text.empty()) out = std::clamp(value, lo, hi);
}

void readFloat(const std::string& text, float lo, float hi, float& out) {
  float value = 0.0f;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc() && end == text.data() + text.size() && !text.empty() && std::isfinite(value)) out = std::clamp(value, lo, hi);
}

// A panel size: a plain decimal number of unscaled window units; anything else keeps the default.
void readPanelSize(const std::string& text, Splitter splitter, PanelLayout& panels) {
  float value = 0.0f;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc() && end == text.data() + text.size() && !text.empty()) panels.setStored(splitter, value);
}

constexpr std::string_view kPanelPrefix = "panel_";
constexpr int kMaxTrailFrames = 100000;  // as the Motion trails menu's field clamps it

// The [onion_skin] section's keys; false when `key` is none of them.
bool readOnionSkin(const std::string& key, const std::string& value, scene::OnionSkinSettings& onion) {
  if (key == "onion_skin") readBool(value, onion.enabled);
  else if (key == "onion_skin_before") readInt(value, 0, scene::kMaxGhosts, onion.before);
  else if (key == "onion_skin_after") readInt(value, 0, scene::kMaxGhosts, onion.after);
  else if (key == "onion_skin_step") readInt(value, 1, scene::kMaxGhostStep, onion.step);
  else if (key == "onion_skin_spacing") onion.spacing = scene::parseGhostSpacing(value).value_or(onion.spacing);
  else return false;
  return true;
}

void writeOnionSkin(std::ostream& out, const scene::OnionSkinSettings& onion) {
  out << "[onion_skin]\nonion_skin=" << onion.enabled << "\nonion_skin_before=" << onion.before
      << "\nonion_skin_after=" << onion.after << "\nonion_skin_spacing=" << scene::toString(onion.spacing)
      << "\nonion_skin_step=" << onion.step << "\n";
}

}  // namespace

std::filesystem::path configDirectory() {
  if (const char* dir = std::getenv("POSEKIT_CONFIG_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "posekit";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".config" / "posekit";
  return std::filesystem::temp_directory_path() / "posekit";
}

void addRecentFile(std::vector<std::string>& files, const std::filesystem::path& path) {
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(path, ec).lexically_normal().string();
  std::erase(files, absolute);
  files.insert(files.begin(), absolute);
  if (files.size() > Settings::kMaxRecent) files.resize(Settings::kMaxRecent);
}

Settings loadSettings(const std::filesystem::path& file) {
  Settings settings;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t equals = line.find('=');
    if (line.empty() || line[0] == '#' || line[0] == '[' || equals == std::string::npos) continue;
    const std::string key = line.substr(0, equals);
    const std::string value = line.substr(equals + 1);
    if (key == "window_width") readInt(value, 320, 16384, settings.windowWidth);
    else if (key == "window_height") readInt(value, 240, 16384, settings.windowHeight);
    else if (key == "light_theme") readBool(value, settings.lightTheme);
    else if (key == "grid") readBool(value, settings.grid);
    else if (key == "bones") readBool(value, settings.bones);
    else if (key == "local_axes") readBool(value, settings.localAxes);
    else if (key == "joint_limits") readBool(value, settings.jointLimits);
    else if (key == "follow") readBool(value, settings.follow);
    else if (key == "keys") readBool(value, settings.showKeys);
    else if (key == "selection_sets_panel") readBool(value, settings.selectionSetsPanel);
    else if (key == "auto_scale") readBool(value, settings.autoImportScale);
    else if (key == "motion_trails") readBool(value, settings.trails);
    else if (key == "motion_trails_all") readBool(value, settings.trailsAllJoints);
    else if (key == "motion_trails_whole") readBool(value, settings.trailsWholeRange);
    else if (key == "motion_trails_frames") {
      int frames = -1;
      readInt(value, 0, kMaxTrailFrames, frames);
      if (frames >= 0) settings.trailFrames = frames;
    }
    else if (readOnionSkin(key, value, settings.onionSkin)) continue;
    else if (key == "pose_library_show") readBool(value, settings.poseLibrary);
    else if (key == "pose_library_blend") readFloat(value, 0.0f, 1.0f, settings.poseBlend);
    else if (key.starts_with(kPanelPrefix)) {
      for (Splitter splitter : kAllSplitters) {
        if (key.substr(kPanelPrefix.size()) == toString(splitter)) readPanelSize(value, splitter, settings.panels);
      }
    } else if (key + "=" == kSetKey) {
      // RIG<tab>NAME<tab>JOINT...: a line without a rig or a name is skipped.
      const std::size_t tab = value.find('\t');
      if (tab == 0 || tab == std::string::npos) continue;
      if (auto set = parseSelectionSet(std::string_view(value).substr(tab + 1))) {
        settings.selectionSets[value.substr(0, tab)].push_back(std::move(*set));
      }
    } else if (key == "recent" && !value.empty() && settings.recentFiles.size() < Settings::kMaxRecent) {
      settings.recentFiles.push_back(value);
    }
  }
  return settings;
}

std::optional<std::string> saveSettings(const std::filesystem::path& file, const Settings& settings) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ostringstream out;
  out << "# posekit settings, rewritten when posekit exits\n[window]\n"
      << "window_width=" << settings.windowWidth << "\nwindow_height=" << settings.windowHeight << "\n"
      << "[view]\nlight_theme=" << settings.lightTheme << "\ngrid=" << settings.grid << "\nbones=" << settings.bones
      << "\nlocal_axes=" << settings.localAxes << "\njoint_limits=" << settings.jointLimits << "\nfollow=" << settings.follow
      << "\nkeys=" << settings.showKeys << "\nselection_sets_panel=" << settings.selectionSetsPanel
      << "\n[import]\nauto_scale=" << settings.autoImportScale << "\n[motion_trails]\nmotion_trails=" << settings.trails
      << "\nmotion_trails_all=" << settings.trailsAllJoints << "\nmotion_trails_whole=" << settings.trailsWholeRange << "\n";
  if (settings.trailFrames) out << "motion_trails_frames=" << *settings.trailFrames << "\n";
  out << "[panels]\n";
  for (Splitter splitter : kAllSplitters) {
    if (const auto size = settings.panels.stored(splitter)) {
      out << kPanelPrefix << toString(splitter) << '=' << formatDouble(std::round(*size * 10.0f) / 10.0) << "\n";
    }
  }
  writeOnionSkin(out, settings.onionSkin);
  out << "[pose_library]\npose_library_show=" << settings.poseLibrary
      << "\npose_library_blend=" << formatDouble(std::round(settings.poseBlend * 1000.0f) / 1000.0) << "\n";
  out << "[recent]\n";
  for (const std::string& path : settings.recentFiles) out << "recent=" << path << "\n";
  if (!settings.selectionSets.empty()) out << "[selection_sets]\n";
  for (const auto& [rig, sets] : settings.selectionSets) {
    for (const SelectionSet& set : sets) out << kSetKey << rig << '\t' << formatSelectionSet(set) << "\n";
  }
  return io::writeTextFileAtomic(file, out.str());
}

std::optional<std::string> writeRecovery(const std::filesystem::path& file, const Editor& editor,
                                         const io::BvhReadOptions* bvh, const std::vector<SelectionSet>* sets) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ostringstream out;
  // The first lines name the files (rig=, then bvh= for an imported clip, then pose=); the rest
  // is the pose document itself.
  out << "rig=" << std::filesystem::absolute(editor.document().rigPath, ec).string() << "\n";
  if (bvh) {  // so the clip is imported again as it was: scale, Blender's position reading, the Euler filter
    out << "bvh=" << formatDouble(bvh->scale) << ' ' << (bvh->positionsReplaceOffset ? 1 : 0) << ' '
        << (bvh->eulerFilter ? 1 : 0) << "\n";
  }
  out << "pose=" << (editor.document().posePath.empty() ? std::string()
                                                         : std::filesystem::absolute(editor.document().posePath, ec).string())
      << "\n"
      << io::writePose(editor.skeleton(), editor.pose());
  // An animation with unsaved changes follows the pose, after a separator line.
  if (editor.animationDirty()) {
    out << kAnimationSeparator << "\n"
        << "anim="
        << (editor.document().animationPath.empty() ? std::string()
                                               : std::filesystem::absolute(editor.document().animationPath, ec).string())
        << "\n"
        << io::writeAnimation(editor.skeleton(), editor.animation());
  }
  // A rig changed since it was opened (Euler orders) comes last: the pose's angles are in its orders.
  if (editor.rigChanged()) out << kRigSeparator << "\n" << io::writeRig(editor.skeleton());
  // The named selection sets after everything else, one per line (none: the separator alone).
  if (sets) {
    out << kSetsSeparator << "\n";
    for (const SelectionSet& set : *sets) out << kSetKey << formatSelectionSet(set) << "\n";
  }
  return io::writeTextFileAtomic(file, out.str());
}

std::optional<Recovery> readRecovery(const std::filesystem::path& file) {
  auto text = io::readTextFile(file);
  if (!text) return std::nullopt;
  std::istringstream in(text.value());
  std::string rigLine, poseLine;
  if (!std::getline(in, rigLine) || !std::getline(in, poseLine)) return std::nullopt;
  std::optional<io::BvhReadOptions> bvh;
  if (poseLine.starts_with("bvh=")) {
    std::istringstream fields(poseLine.substr(4));
    io::BvhReadOptions options;
    int replace = 0;
    if (!(fields >> options.scale >> replace) || !(options.scale > 0.0) || !std::isfinite(options.scale)) return std::nullopt;
    options.positionsReplaceOffset = replace != 0;
    int filter = 1;  // files written before the Euler filter existed have two fields
    if (fields >> filter) options.eulerFilter = filter != 0;
    bvh = options;
    if (!std::getline(in, poseLine)) return std::nullopt;
  }
  if (!rigLine.starts_with("rig=") || !poseLine.starts_with("pose=")) return std::nullopt;
  Recovery recovery{rigLine.substr(4), bvh, poseLine.substr(5), {}, {}, {}, {}, {}};
  std::ostringstream rest;
  rest << in.rdbuf();
  recovery.poseJson = rest.str();
  if (const std::size_t separator = recovery.poseJson.find("\n" + std::string(kSetsSeparator) + "\n");
      separator != std::string::npos) {
    std::istringstream lines(recovery.poseJson.substr(separator + kSetsSeparator.size() + 2));
    recovery.poseJson.resize(separator + 1);
    std::vector<SelectionSet> sets;
    for (std::string line; std::getline(lines, line);) {
      if (!line.starts_with(kSetKey)) return std::nullopt;  // not a file this version wrote
      if (auto set = parseSelectionSet(std::string_view(line).substr(kSetKey.size()))) sets.push_back(std::move(*set));
    }
    recovery.selectionSets = std::move(sets);
  }
  if (const std::size_t separator = recovery.poseJson.find(std::string(kRigSeparator) + "\n");
      separator != std::string::npos) {
    recovery.rigJson = recovery.poseJson.substr(separator + kRigSeparator.size() + 1);
    recovery.poseJson.resize(separator);
  }
  if (const std::size_t separator = recovery.poseJson.find(std::string(kAnimationSeparator) + "\n");
      separator != std::string::npos) {
    std::string animation = recovery.poseJson.substr(separator + kAnimationSeparator.size() + 1);
    recovery.poseJson.resize(separator);
    const std::size_t lineEnd = animation.find('\n');
    if (!animation.starts_with("anim=") || lineEnd == std::string::npos) return std::nullopt;
    recovery.animationPath = animation.substr(5, lineEnd - 5);
    recovery.animationJson = animation.substr(lineEnd + 1);
  }
  if (recovery.rigPath.empty() || recovery.poseJson.find_first_not_of(" \t\r\n") == std::string::npos) return std::nullopt;
  return recovery;
}

}  // namespace posekit::editor
