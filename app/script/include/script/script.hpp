#pragma once
// Scripted mode: `posekit --script FILE` runs one command a frame in the real window, through the
// same commands the UI issues. Lines:
//   open RIG | open-pose POSE | save-pose POSE | select JOINT | select-none
//   set JOINT.DOF VALUE (degrees or metres) | reset | reset-joint | undo | redo
//   mirror left-to-right|right-to-left|flip | camera PRESET|YAW,PITCH,DIST | frame
//   screenshot PNG | screenshot-viewport PNG | id-pass PNG | wait FRAMES | quit
//   frame N (the playhead; "frame" alone frames the camera) | key | key-all | delete-key FRAME
//   auto-key on|off | dope-sheet on|off | play | stop | open-anim ANIM | save-anim ANIM
//   export FILE.{bvh,gltf,glb,json,csv,png} (File > Export) | save-rig RIG
//   wait-file PATH [SECONDS] (frame after frame until PATH exists; 60 s unless SECONDS says)
//   probe JSON (where the window shows things: for tests that press the real mouse)
//   ik JOINT X,Y,Z (the joint's origin to a world point in metres, as an IK drag: auto chain root,
//   pins held; not reaching it within 1e-5 m fails the line, the closest pose applied)
//   pin JOINT | unpin JOINT
//   ignore-limits on|off | randomize SEED joint|subtree|all (the selection, its subtree, or all)
// "open" takes a BVH file too (File > Import).
// Blank lines and lines starting with # are skipped. Relative paths are relative to the
// working directory.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "editor/session.hpp"
#include "editor/view.hpp"

namespace posekit::script {

struct Line {
  int number = 0;
  std::string command;
  std::vector<std::string> args;
};

struct Script {
  std::string path;
  std::vector<Line> lines;
};

// The script, or "FILE:LINE: message" for the first line that is not a known command with the
// right number of arguments.
std::variant<Script, std::string> parseScript(std::string_view text, std::string_view displayName);

// The window's size in window (screen) pixels, and framebuffer pixels per window pixel.
struct WindowSize {
  int width = 0, height = 0;
  float pixelRatio = 1.0f;
};

// What only the window can do: read its framebuffer, render the view to a PNG, say its size.
// Each FileAction returns an error message, or nullopt.
struct Host {
  using FileAction = std::function<std::optional<std::string>(const std::string& path)>;
  FileAction screenshot;          // whole window
  FileAction screenshotViewport;  // the 3D view
  FileAction idPass;              // pick ids
  FileAction exportPng;           // File > Export > PNG
  std::function<WindowSize()> windowSize;  // for probe
};

class Runner {
 public:
  explicit Runner(Script script) : script_(std::move(script)) {}

  bool done() const { return next_ >= script_.lines.size() && waitFrames_ == 0 && !fileWait_; }
  // Runs the next line (or waits a frame). Returns "FILE:LINE: message" when the line failed.
  std::optional<std::string> step(editor::Session& session, editor::View& view, const Host& host);
  void waitFrames(int frames) { waitFrames_ = frames; }
  // Holds the next lines until `path` exists; after `seconds` the line fails.
  void waitForFile(std::string path, double seconds);

 private:
  struct FileWait {
    std::string path;
    double seconds = 0;
    std::chrono::steady_clock::time_point deadline;
    int line = 0;
  };

  Script script_;
  std::size_t next_ = 0;
  int waitFrames_ = 0;
  std::optional<FileWait> fileWait_;
};

}  // namespace posekit::script
