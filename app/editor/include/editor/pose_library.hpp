#pragma once
// The pose library behind the Poses panel: pose files in folders, each folder with the folder its
// thumbnails are cached in. The bundled assets/poses is read-only (its thumbnails go to
// CONFIG/thumbnails, so the install stays untouched); the user's CONFIG/poses takes saves,
// renames and deletes, with its thumbnails next to the poses in CONFIG/poses/.thumbnails. No
// ImGui, no GL: tested as it is.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::editor {

struct LibraryFolder {
  std::filesystem::path path;
  std::filesystem::path cache;  // where its thumbnails are cached
  bool writable = false;        // the user's folder: save, rename, delete
};

struct LibraryEntry {
  std::string name;  // the file's stem
  std::filesystem::path path;
  std::size_t folder = 0;  // index into PoseLibrary::folders()
};

// assets/poses (read-only, thumbnails in CONFIG/thumbnails), then CONFIG/poses (the user's).
std::vector<LibraryFolder> defaultLibraryFolders(const std::filesystem::path& bundledPoses,
                                                 const std::filesystem::path& configFolder);

class PoseLibrary {
 public:
  PoseLibrary() = default;
  explicit PoseLibrary(std::vector<LibraryFolder> folders);

  // Lists every *.json file of each folder again, folder by folder, by name within each. A folder
  // that does not exist lists nothing (the user's is made by the first save).
  void scan();
  const std::vector<LibraryFolder>& folders() const { return folders_; }
  const std::vector<LibraryEntry>& entries() const { return entries_; }
  // The entries whose name passes `filter` (as the hierarchy's: comma-separated case-insensitive
  // parts, "-part" leaves out), in order.
  std::vector<std::size_t> filtered(std::string_view filter) const;
  // The writable folder's index, if there is one.
  std::optional<std::size_t> userFolder() const;
  // The user folder's entry called `name`, if any.
  std::optional<std::size_t> findUserPose(std::string_view name) const;

  // Why `name` cannot be a pose's name (empty, too long, a path separator, a leading dot, a
  // control character), or nullopt when it can.
  static std::optional<std::string> checkName(std::string_view name);

  // Writes `pose` (only `joints`' values when given: a partial pose) as USER/NAME.json and scans
  // again. Refuses an existing name unless `overwrite` (the panel asks first). Returns the error.
  std::optional<std::string> save(std::string_view name, const Skeleton& skeleton, const Pose& pose,
                                  std::span<const JointIndex> joints = {}, bool overwrite = false);
  // Renames a user pose (its cached thumbnails go); refuses bundled poses and names in use.
  std::optional<std::string> rename(std::size_t entry, std::string_view newName);
  // Deletes a user pose and its cached thumbnails; refuses bundled poses.
  std::optional<std::string> remove(std::size_t entry);

 private:
  std::optional<std::string> checkUserEntry(std::size_t entry, std::string_view what) const;
  void removeThumbnails(const LibraryEntry& entry) const;

  std::vector<LibraryFolder> folders_;
  std::vector<LibraryEntry> entries_;
};

}  // namespace posekit::editor
