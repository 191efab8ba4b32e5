#pragma once
// The top layer: the posing window's frame loop. It owns the window, the renderer, the session,
// the view and the UI's state, and runs one frame at a time: input, the panels, playback, the 3D
// view, the panels over it, the script's next line, the swap.

#include <filesystem>
#include <memory>
#include <optional>

namespace posekit::app {

struct AppOptions {
  std::filesystem::path assetFolder;  // rigs/, poses/, anims/
  std::filesystem::path rigPath;
  std::optional<std::filesystem::path> posePath;
  std::optional<std::filesystem::path> scriptPath;
};

class App {
 public:
  App();
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // Opens the files and the window. Returns an exit code when it cannot start (a bad file: 1,
  // with the message on stderr); throws std::runtime_error when there is no display or no GL.
  std::optional<int> init(const AppOptions& options);
  // One turn of the loop: waits for input (or not, while something moves), then draws a frame
  // when anything may have changed. False once the user (or the script) has quit.
  bool frame();
  // Saves the settings, removes the recovery file; returns the exit code (1 when a script line failed).
  int shutdown();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// init, frame until done, shutdown.
int runApp(const AppOptions& options);

}  // namespace posekit::app
