#pragma once
// The actions behind menus, shortcuts and script lines, free of ImGui and GLFW so the script
// runner and the UI share one path. Each reports failure in state.statusMessage and returns false,
// leaving the open document as it was.

#include <filesystem>

#include "posekit/io/interchange.hpp"
#include "render/camera.hpp"
#include "ui/app_state.hpp"

namespace posekit::ui {

// The document for a figure opened from `path`: at rest, or at an imported clip's first frame.
// The clip counts as saved: its file still holds it.
editor::Document makeDocument(io::ImportedFigure figure, const std::filesystem::path& path);

// A posekit rig, or a file to import (BVH: the rig and its motion; URDF: a robot).
bool openRig(AppState& state, const std::filesystem::path& path);
bool openPose(AppState& state, const std::filesystem::path& path);   // one undo step
bool savePose(AppState& state, const std::filesystem::path& path);   // atomic; marks saved

// Selects a joint by name; false (and a message) when the rig has no such joint.
bool openAnimation(AppState& state, const std::filesystem::path& path);  // one undo step
bool saveAnimation(AppState& state, const std::filesystem::path& path);
// Writes the rig as a posekit rig file (an imported one, say).
bool saveRig(AppState& state, const std::filesystem::path& path);
// Writes the animation (when it has keys; else the pose) in the format the extension names
// (io::exportFigure; PNG is the window's business: AppState::pngExportPath).
bool exportFigure(AppState& state, const std::filesystem::path& path);

// Playback: start from the current frame (or the start when at the end), stop, and advance the
// frame from the clock; returns true while playing.
void play(AppState& state);
void stop(AppState& state);
bool advancePlayback(AppState& state);

bool selectJoint(AppState& state, std::string_view name);
// Sets JOINT.DOF (split at the last dot) to `value` in degrees or metres, as one undo step.
bool setDof(AppState& state, std::string_view jointDotDof, double value);

void frameAll(AppState& state);
void frameSelected(AppState& state);
void applyCameraPreset(AppState& state, render::CameraPreset preset);
void setTheme(AppState& state, bool light);

// Runs FK and refreshes the renderer's options when the pose or the selection changed.
void refresh(AppState& state);

// Writes the recovery file when there are unsaved edits older than `interval` seconds.
void maybeWriteRecovery(AppState& state, double intervalSeconds);
void removeRecovery(AppState& state);

// Quits now, or asks first when the pose has unsaved changes.
void requestQuit(AppState& state);

void setStatus(AppState& state, std::string message, bool error = false);

}  // namespace posekit::ui
