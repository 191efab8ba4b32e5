#include "editor/pose_library.hpp"

#include <algorithm>
#include <system_error>

#include "editor/hierarchy_rows.hpp"
#include "posekit/io/pose_json.hpp"
#include "scene/thumbnail.hpp"

namespace posekit::editor {
namespace {

constexpr std::size_t kMaxNameLength = 100;

}  // namespace

std::vector<LibraryFolder> defaultLibraryFolders(const std::filesystem::path& bundledPoses,
                                                 const std::filesystem::path& configFolder) {
  return {LibraryFolder{bundledPoses, configFolder / "thumbnails", false},
          LibraryFolder{configFolder / "poses", configFolder / "poses" / ".thumbnails", true}};
}

PoseLibrary::PoseLibrary(std::vector<LibraryFolder> folders) : folders_(std::move(folders)) { scan(); }

void PoseLibrary::scan() {
  entries_.clear();
  for (std::size_t f = 0; f < folders_.size(); ++f) {
    std::vector<LibraryEntry> found;
    std::error_code ec;
    for (const auto& file : std::filesystem::directory_iterator(folders_[f].path, ec)) {
      if (file.path().extension() != ".json" || !file.is_regular_file(ec)) continue;
      found.push_back({file.path().stem().string(), file.path(), f});
    }
    std::sort(found.begin(), found.end(), [](const LibraryEntry& a, const LibraryEntry& b) { return a.name < b.name; });
    entries_.insert(entries_.end(), found.begin(), found.end());
  }
}

std::vector<std::size_t> PoseLibrary::filtered(std::string_view filter) const {
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (nameMatchesFilter(entries_[i].name, filter)) shown.push_back(i);
  }
  return shown;
}

std::optional<std::size_t> PoseLibrary::userFolder() const {
  for (std::size_t f = 0; f < folders_.size(); ++f) {
    if (folders_[f].writable) return f;
  }
  return std::nullopt;
}

std::optional<std::size_t> PoseLibrary::findUserPose(std::string_view name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (folders_[entries_[i].folder].writable && entries_[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::string> PoseLibrary::checkName(std::string_view name) {
  if (name.empty()) return "a pose needs a name";
  if (name.size() > kMaxNameLength) return "a name of at most " + std::to_string(kMaxNameLength) + " characters";
  if (name.front() == '.') return "a name may not start with '.'";
  if (name.front() == ' ' || name.back() == ' ') return "a name may not start or end with a space";
  for (const char c : name) {
    if (c == '/' || c == '\\') return "a name may not hold '/' or '\\'";
    if (static_cast<unsigned char>(c) < 0x20) return "a name may not hold control characters";
  }
  return std::nullopt;
}

std::optional<std::string> PoseLibrary::save(std::string_view name, const Skeleton& skeleton, const Pose& pose,
                                             std::span<const JointIndex> joints, bool overwrite) {
  if (auto why = checkName(name)) return "Cannot save pose \"" + std::string(name) + "\": " + *why;
  // A partial pose of joints without DOFs (fixed ones only) would hold no values, and a pose file
  // with none reads back as a whole pose: applying it would reset the figure.
  if (!joints.empty() && std::none_of(joints.begin(), joints.end(), [&](JointIndex j) { return skeleton.joint(j).paramCount() > 0; })) {
    return "Cannot save pose \"" + std::string(name) + "\": none of the selected joints has a value to save (they are fixed)";
  }
  const auto user = userFolder();
  if (!user) return "No user pose folder to save into";
  const std::filesystem::path path = folders_[*user].path / (std::string(name) + ".json");
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(path, ec)) return "A pose called \"" + std::string(name) + "\" exists already";
  std::filesystem::create_directories(folders_[*user].path, ec);
  if (ec) return "Cannot make " + folders_[*user].path.string() + ": " + ec.message();
  if (auto error = io::savePoseFile(path, skeleton, pose, joints)) return error;
  scan();
  return std::nullopt;
}

std::optional<std::string> PoseLibrary::checkUserEntry(std::size_t entry, std::string_view what) const {
  if (entry >= entries_.size()) return std::string(what) + ": no such pose";
  if (!folders_[entries_[entry].folder].writable) {
    return std::string(what) + ": \"" + entries_[entry].name + "\" is a bundled pose (read-only); save a copy to change it";
  }
  return std::nullopt;
}

void PoseLibrary::removeThumbnails(const LibraryEntry& entry) const {
  scene::removeThumbnails(folders_[entry.folder].cache, entry.path);
}

std::optional<std::string> PoseLibrary::rename(std::size_t entry, std::string_view newName) {
  if (auto error = checkUserEntry(entry, "Rename")) return error;
  if (auto why = checkName(newName)) return "Cannot rename to \"" + std::string(newName) + "\": " + *why;
  const LibraryEntry old = entries_[entry];
  if (old.name == newName) return std::nullopt;
  const std::filesystem::path path = old.path.parent_path() / (std::string(newName) + ".json");
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return "A pose called \"" + std::string(newName) + "\" exists already";
  std::filesystem::rename(old.path, path, ec);
  if (ec) return "Cannot rename " + old.path.string() + ": " + ec.message();
  removeThumbnails(old);
  scan();
  return std::nullopt;
}

std::optional<std::string> PoseLibrary::remove(std::size_t entry) {
  if (auto error = checkUserEntry(entry, "Delete")) return error;
  const LibraryEntry old = entries_[entry];
  std::error_code ec;
  std::filesystem::remove(old.path, ec);
  if (ec) return "Cannot delete " + old.path.string() + ": " + ec.message();
  removeThumbnails(old);
  scan();
  return std::nullopt;
}

}  // namespace posekit::editor
