#include "ui/app_commands.hpp"

#include <cmath>

#include "posekit/geometry/bounds.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/interchange.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"

namespace posekit::ui {

void setStatus(AppState& state, std::string message, bool error) {
  state.statusMessage = std::move(message);
  state.statusIsError = error;
}

void requestQuit(AppState& state) {
  if (state.editor.dirty() || state.editor.animationDirty()) state.pending = PendingAction::Quit;
  else state.quit = true;
}

editor::Document makeDocument(io::ImportedFigure figure, const std::filesystem::path& path) {
  auto skeleton = std::make_shared<const Skeleton>(std::move(figure.skeleton));
  Pose pose = defaultPose(*skeleton);
  if (figure.animation) {
    sampleAnimation(*skeleton, *figure.animation, figure.animation->start(), pose.params);
    clampToLimits(*skeleton, pose);
  }
  return editor::Document{skeleton, path, std::move(pose), {}, std::move(figure.animation), {}};
}

bool openRig(AppState& state, const std::filesystem::path& path) {
  auto figure = io::openFigureFile(path, state.importOptions);
  if (!figure) {
    setStatus(state, figure.error().toString(), true);
    return false;
  }
  const std::vector<std::string> warnings = figure.warnings();
  state.rigImportOptions = state.importOptions;
  state.editor.replaceDocument(makeDocument(std::move(figure).value(), path));
  const Skeleton* skeleton = &state.editor.skeleton();
  state.fk = FkBuffers(*skeleton);
  state.hovered.reset();
  state.settings.addRecent(path);
  state.frameRequested = true;
  if (!warnings.empty()) {
    setStatus(state, "warning: " + warnings.front() +
                         (warnings.size() > 1 ? " (and " + std::to_string(warnings.size() - 1) + " more)" : ""),
              true);
  } else {
    setStatus(state, (io::importFormatOf(path) ? "Imported " : "Opened ") + path.string() + ": " +
                         std::to_string(skeleton->jointCount()) + " joints");
  }
  refresh(state);
  return true;
}

bool exportFigure(AppState& state, const std::filesystem::path& path) {
  const editor::Editor& editor = state.editor;
  const bool animated = !editor.animation().channels().empty();
  if (const auto error = io::exportFigure(path, editor.skeleton(), editor.pose(), animated ? &editor.animation() : nullptr)) {
    setStatus(state, *error, true);
    return false;
  }
  setStatus(state, "Exported " + std::string(animated ? "the animation" : "the pose") + " to " + path.string());
  return true;
}

bool saveRig(AppState& state, const std::filesystem::path& path) {
  if (const auto error = io::saveRigFile(path, state.editor.skeleton())) {
    setStatus(state, *error, true);
    return false;
  }
  setStatus(state, "Saved the rig to " + path.string());
  return true;
}

bool openPose(AppState& state, const std::filesystem::path& path) {
  auto pose = io::loadPoseFile(path, state.editor.skeleton());
  if (!pose) {
    setStatus(state, pose.error().toString(), true);
    return false;
  }
  state.editor.applyPose(pose.value(), "Open " + path.filename().string());
  state.editor.markSaved(path);
  state.settings.addRecent(path);
  setStatus(state, pose.warnings().empty() ? "Opened " + path.string() : "warning: " + pose.warnings().front(),
            !pose.warnings().empty());
  return true;
}

bool savePose(AppState& state, const std::filesystem::path& path) {
  if (const auto error = io::savePoseFile(path, state.editor.skeleton(), state.editor.pose())) {
    setStatus(state, *error, true);
    return false;
  }
  state.editor.markSaved(path);
  state.settings.addRecent(path);
  removeRecovery(state);
  setStatus(state, "Saved " + path.string());
  return true;
}

bool openAnimation(AppState& state, const std::filesystem::path& path) {
  auto animation = io::loadAnimationFile(path, state.editor.skeleton());
  if (!animation) {
    setStatus(state, animation.error().toString(), true);
    return false;
  }
  stop(state);
  state.editor.replaceAnimation(std::move(animation).value(), path, "Open " + path.filename().string());
  state.editor.setFrame(state.editor.animation().start());
  state.settings.addRecent(path);
  setStatus(state, animation.warnings().empty() ? "Opened " + path.string() : "warning: " + animation.warnings().front(),
            !animation.warnings().empty());
  return true;
}

bool saveAnimation(AppState& state, const std::filesystem::path& path) {
  if (const auto error = io::saveAnimationFile(path, state.editor.skeleton(), state.editor.animation())) {
    setStatus(state, *error, true);
    return false;
  }
  state.editor.markAnimationSaved(path);
  state.settings.addRecent(path);
  setStatus(state, "Saved " + path.string());
  return true;
}

void play(AppState& state) {
  const Animation& animation = state.editor.animation();
  if (state.editor.frame() >= animation.end()) state.editor.setFrame(animation.start());
  state.playing = true;
  state.playStartTime = std::chrono::steady_clock::now();
  state.playStartFrame = state.editor.frame();
}

void stop(AppState& state) {
  if (!state.playing) return;
  state.playing = false;
  state.editor.setFrame(std::round(state.editor.frame()));  // rest on a whole frame
}

bool advancePlayback(AppState& state) {
  if (!state.playing) return false;
  const Animation& animation = state.editor.animation();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - state.playStartTime).count();
  // Whole frames at the animation's rate, taken from the clock: a slow frame skips ahead.
  double frame = state.playStartFrame + std::floor(elapsed * animation.fps());
  const double length = animation.end() - animation.start();
  if (frame > animation.end()) {
    if (state.loop && length > 0) {
      frame = animation.start() + std::fmod(frame - animation.start(), length + 1.0);
    } else {
      frame = animation.end();
      state.playing = false;
    }
  }
  if (frame != state.editor.frame()) state.editor.setFrame(frame);
  return state.playing;
}

bool selectJoint(AppState& state, std::string_view name) {
  const auto joint = state.editor.skeleton().findJoint(name);
  if (!joint) {
    setStatus(state, "no joint named \"" + std::string(name) + "\"", true);
    return false;
  }
  state.editor.select(*joint);
  return true;
}

bool setDof(AppState& state, std::string_view jointDotDof, double value) {
  const std::size_t dot = jointDotDof.rfind('.');
  const Skeleton& skeleton = state.editor.skeleton();
  const auto joint = dot == std::string_view::npos ? std::nullopt : skeleton.findJoint(jointDotDof.substr(0, dot));
  if (!joint) {
    setStatus(state, "no joint for \"" + std::string(jointDotDof) + "\" (expected JOINT.DOF)", true);
    return false;
  }
  const auto param = skeleton.findParam(*joint, jointDotDof.substr(dot + 1));
  if (!param) {
    setStatus(state, "joint \"" + skeleton.joint(*joint).name + "\" has no DOF \"" +
                         std::string(jointDotDof.substr(dot + 1)) + "\"", true);
    return false;
  }
  const JointDesc& desc = skeleton.joint(*joint);
  state.editor.setParam(*param, io::paramFromFileUnits(desc.paramKind(*param - desc.firstParam), value));
  return true;
}

void frameAll(AppState& state) {
  refresh(state);
  const float aspect = static_cast<float>(state.viewport.width) / static_cast<float>(std::max(state.viewport.height, 1));
  state.camera.frame(proxyBounds(state.editor.skeleton(), state.fk.world), aspect);
}

void frameSelected(AppState& state) {
  if (!state.editor.selected()) return frameAll(state);
  refresh(state);
  const float aspect = static_cast<float>(state.viewport.width) / static_cast<float>(std::max(state.viewport.height, 1));
  state.camera.frame(proxyBounds(state.editor.skeleton(), state.fk.world, *state.editor.selected()), aspect);
}

void applyCameraPreset(AppState& state, render::CameraPreset preset) {
  state.camera.applyPreset(preset);
  frameAll(state);
}

void setTheme(AppState& state, bool light) {
  state.lightTheme = light;
  state.scene.palette = light ? render::lightPalette() : render::darkPalette();
}

void refresh(AppState& state) {
  if (state.editor.consumeChanged()) {
    computeForwardKinematics(state.editor.skeleton(), state.editor.pose(), state.fk);
    state.recoveryStale = state.editor.dirty() || state.editor.animationDirty();
  }
  state.scene.selected = state.editor.selected();
  state.scene.hovered = state.hovered;
  state.scene.axesJoint = state.localAxes ? state.editor.selected() : std::nullopt;
}

void maybeWriteRecovery(AppState& state, double intervalSeconds) {
  if (!state.recoveryStale || state.recoveryPath.empty()) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - state.lastRecoveryWrite).count() < intervalSeconds) return;
  state.lastRecoveryWrite = now;
  state.recoveryStale = false;
  const bool bvhRig = io::importFormatOf(state.editor.document().rigPath) == io::ImportFormat::Bvh;
  if (const auto error = editor::writeRecovery(state.recoveryPath, state.editor, bvhRig ? &state.rigImportOptions.bvh : nullptr)) {
    setStatus(state, *error, true);
  }
}

void removeRecovery(AppState& state) {
  std::error_code ec;
  if (!state.recoveryPath.empty()) std::filesystem::remove(state.recoveryPath, ec);
  state.recoveryStale = false;
}

}  // namespace posekit::ui
