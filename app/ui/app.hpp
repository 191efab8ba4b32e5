#pragma once
// The posing window: opens a rig (and a pose), runs the frame loop until the user quits.

#include <filesystem>
#include <optional>

namespace posekit::ui {

struct AppOptions {
  std::filesystem::path rigPath;
  std::optional<std::filesystem::path> posePath;
  std::optional<std::filesystem::path> scriptPath;
};

// Returns the process exit code: 0, or 1 when a file or a script line failed.
int runApp(const AppOptions& options);

}  // namespace posekit::ui
