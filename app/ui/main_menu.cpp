#include <GLFW/glfw3.h>
#include <imgui.h>

#include "cli/cli.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/file_format.hpp"
#include "ui/app_commands.hpp"
#include "ui/panels.hpp"

namespace posekit::ui {
namespace {

std::filesystem::path folderOf(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::current_path();
}

// Opening another file asks first when what it replaces has unsaved changes: a rig replaces the
// pose and the animation, a pose the pose, an animation the animation.
void requestOpen(AppState& state, PendingAction action, const std::filesystem::path& path) {
  const editor::Editor& editor = state.editor;
  const bool losesWork = action == PendingAction::OpenRig    ? editor.dirty() || editor.animationDirty()
                         : action == PendingAction::OpenPose ? editor.dirty()
                                                             : editor.animationDirty();
  if (losesWork) {
    state.pending = action;
    state.pendingPath = path;
    return;
  }
  if (action == PendingAction::OpenRig) openRig(state, path);
  else if (action == PendingAction::OpenPose) openPose(state, path);
  else openAnimation(state, path);
}

// A recent file may be a rig or a pose: its format field says which.
void openRecent(AppState& state, const std::filesystem::path& path) {
  const auto text = io::readTextFile(path);
  if (!text) {
    setStatus(state, text.error().toString(), true);
    return;
  }
  const std::string format = io::sniffFormat(text.value()).format;
  requestOpen(state, format == "posekit-pose"   ? PendingAction::OpenPose
                     : format == "posekit-anim" ? PendingAction::OpenAnimation
                                                : PendingAction::OpenRig,
              path);
}

void openRigDialog(AppState& state, FileDialog& dialog) {
  dialog.open(FileDialog::Mode::Open, "Open rig", folderOf(state.editor.document().rigPath), {".json"},
              [&state](const std::filesystem::path& p) { requestOpen(state, PendingAction::OpenRig, p); });
}

void openPoseDialog(AppState& state, FileDialog& dialog) {
  const auto& doc = state.editor.document();
  dialog.open(FileDialog::Mode::Open, "Open pose", doc.posePath.empty() ? cli::assetDirectory() / "poses" : folderOf(doc.posePath),
              {".json"}, [&state](const std::filesystem::path& p) { requestOpen(state, PendingAction::OpenPose, p); });
}

void saveAsDialog(AppState& state, FileDialog& dialog) {
  const auto& doc = state.editor.document();
  const std::string suggested = doc.posePath.empty() ? state.editor.skeleton().name() + "-pose.json" : doc.posePath.filename().string();
  dialog.open(FileDialog::Mode::Save, "Save pose as", doc.posePath.empty() ? std::filesystem::current_path() : folderOf(doc.posePath),
              {".json"}, [&state](const std::filesystem::path& p) { savePose(state, p); }, suggested);
}

void save(AppState& state, FileDialog& dialog) {
  if (state.editor.document().posePath.empty()) saveAsDialog(state, dialog);
  else savePose(state, state.editor.document().posePath);
}

void openAnimationDialog(AppState& state, FileDialog& dialog) {
  const auto& doc = state.editor.document();
  dialog.open(FileDialog::Mode::Open, "Open animation",
              doc.animPath.empty() ? cli::assetDirectory() / "anims" : folderOf(doc.animPath), {".json"},
              [&state](const std::filesystem::path& p) { requestOpen(state, PendingAction::OpenAnimation, p); });
}

void saveAnimationAsDialog(AppState& state, FileDialog& dialog) {
  const auto& doc = state.editor.document();
  const std::string suggested = doc.animPath.empty() ? state.editor.skeleton().name() + "-anim.json" : doc.animPath.filename().string();
  dialog.open(FileDialog::Mode::Save, "Save animation as", doc.animPath.empty() ? std::filesystem::current_path() : folderOf(doc.animPath),
              {".json"}, [&state](const std::filesystem::path& p) { saveAnimation(state, p); }, suggested);
}

void saveAnimationOrAsk(AppState& state, FileDialog& dialog) {
  if (state.editor.document().animPath.empty()) saveAnimationAsDialog(state, dialog);
  else saveAnimation(state, state.editor.document().animPath);
}

void importDialog(AppState& state, FileDialog& dialog) {
  dialog.open(FileDialog::Mode::Open, "Import BVH or URDF", folderOf(state.editor.document().rigPath), {".bvh", ".urdf"},
              [&state](const std::filesystem::path& p) { requestOpen(state, PendingAction::OpenRig, p); });
}

// Where exports go first: beside the animation or pose the user saved, else the working folder.
std::filesystem::path exportFolder(const AppState& state) {
  const auto& doc = state.editor.document();
  if (!doc.animPath.empty()) return folderOf(doc.animPath);
  if (!doc.posePath.empty()) return folderOf(doc.posePath);
  return std::filesystem::current_path();
}

void exportDialog(AppState& state, FileDialog& dialog, const std::string& title, const std::string& extension) {
  dialog.open(FileDialog::Mode::Save, title, exportFolder(state), {extension},
              [&state, extension](const std::filesystem::path& p) {
                if (extension == ".png") state.pngExportPath = p;
                else exportFigure(state, p);
              },
              state.editor.skeleton().name() + extension);
}

void saveRigDialog(AppState& state, FileDialog& dialog) {
  const auto& doc = state.editor.document();
  const std::string suggested = doc.rigPath.extension() == ".json" ? doc.rigPath.filename().string()
                                                                   : doc.rigPath.stem().string() + ".json";
  dialog.open(FileDialog::Mode::Save, "Save rig as", folderOf(doc.rigPath), {".json"},
              [&state](const std::filesystem::path& p) { saveRig(state, p); }, suggested);
}

void screenshotDialog(AppState& state, FileDialog& dialog) {
  dialog.open(FileDialog::Mode::Save, "Save screenshot", std::filesystem::current_path(), {".png"},
              [&state](const std::filesystem::path& p) { state.screenshotPath = p; }, "posekit.png");
}

}  // namespace

void drawMainMenu(AppState& state, FileDialog& dialog) {
  editor::Editor& editor = state.editor;
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open rig...")) openRigDialog(state, dialog);
    if (ImGui::MenuItem("Open pose...", "Ctrl+O")) openPoseDialog(state, dialog);
    if (ImGui::MenuItem("Save pose", "Ctrl+S")) save(state, dialog);
    if (ImGui::MenuItem("Save pose as...", "Ctrl+Shift+S")) saveAsDialog(state, dialog);
    ImGui::Separator();
    if (ImGui::MenuItem("Open animation...")) openAnimationDialog(state, dialog);
    if (ImGui::MenuItem("Save animation", "Ctrl+Alt+S")) saveAnimationOrAsk(state, dialog);
    if (ImGui::MenuItem("Save animation as...")) saveAnimationAsDialog(state, dialog);
    ImGui::Separator();
    if (ImGui::BeginMenu("Import")) {
      if (ImGui::MenuItem("BVH clip or URDF robot...")) importDialog(state, dialog);
      ImGui::Separator();
      ImGui::TextDisabled("BVH options");
      double& scale = state.importOptions.bvh.scale;
      ImGui::SetNextItemWidth(120.0f * ImGui::GetIO().FontGlobalScale);
      if (ImGui::InputDouble("scale", &scale, 0.0, 0.0, "%.6g") && !(scale > 0.0)) scale = 1.0;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Multiplies lengths: 0.01 for a clip in centimetres");
      ImGui::Checkbox("positions replace OFFSET (Blender)", &state.importOptions.bvh.positionsReplaceOffset);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Export")) {
      const bool animated = !editor.animation().channels().empty();
      ImGui::TextDisabled(animated ? "the animation, every frame" : "the pose (no keys yet)");
      if (ImGui::MenuItem("BVH motion capture...")) exportDialog(state, dialog, "Export BVH", ".bvh");
      if (ImGui::MenuItem("glTF 2.0 (.gltf + .bin)...")) exportDialog(state, dialog, "Export glTF", ".gltf");
      if (ImGui::MenuItem("glTF 2.0 binary (.glb)...")) exportDialog(state, dialog, "Export GLB", ".glb");
      if (ImGui::MenuItem("JSON world transforms...")) exportDialog(state, dialog, "Export world transforms (JSON)", ".json");
      if (ImGui::MenuItem("CSV world transforms...")) exportDialog(state, dialog, "Export world transforms (CSV)", ".csv");
      ImGui::Separator();
      if (ImGui::MenuItem("PNG image of the view...")) exportDialog(state, dialog, "Export PNG", ".png");
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save rig as...")) saveRigDialog(state, dialog);
    ImGui::Separator();
    if (ImGui::BeginMenu("Recent files", !state.settings.recentFiles.empty())) {
      for (const std::string& path : state.settings.recentFiles) {
        if (ImGui::MenuItem(path.c_str())) openRecent(state, path);
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot...")) screenshotDialog(state, dialog);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(state);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undo = editor.canUndo() ? "Undo " + editor.undoLabel() : "Undo";
    const std::string redo = editor.canRedo() ? "Redo " + editor.redoLabel() : "Redo";
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, editor.canUndo())) editor.undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, editor.canRedo())) editor.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Reset pose")) editor.resetAll();
    if (ImGui::MenuItem("Reset joint", nullptr, false, editor.selected().has_value())) editor.resetJoint(*editor.selected());
    ImGui::Separator();
    if (ImGui::MenuItem("Mirror left to right")) editor.mirror(MirrorMode::LeftToRight);
    if (ImGui::MenuItem("Mirror right to left")) editor.mirror(MirrorMode::RightToLeft);
    if (ImGui::MenuItem("Flip pose")) editor.mirror(MirrorMode::Flip);
    ImGui::Separator();
    if (ImGui::MenuItem("Copy pose")) editor.copyPose();
    if (ImGui::MenuItem("Paste pose")) editor.pastePose();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Grid", nullptr, &state.scene.grid);
    if (ImGui::MenuItem("Bone lines", nullptr, &state.scene.bones)) state.scene.jointDots = state.scene.bones;
    ImGui::MenuItem("Local axes of the selection", nullptr, &state.localAxes);
    ImGui::MenuItem("Orthographic", "Numpad 5", &state.camera.orthographic);
    ImGui::Separator();
    if (ImGui::MenuItem("Front", "Numpad 1")) applyCameraPreset(state, render::CameraPreset::Front);
    if (ImGui::MenuItem("Back", "Ctrl+Numpad 1")) applyCameraPreset(state, render::CameraPreset::Back);
    if (ImGui::MenuItem("Right", "Numpad 3")) applyCameraPreset(state, render::CameraPreset::Right);
    if (ImGui::MenuItem("Left", "Ctrl+Numpad 3")) applyCameraPreset(state, render::CameraPreset::Left);
    if (ImGui::MenuItem("Top", "Numpad 7")) applyCameraPreset(state, render::CameraPreset::Top);
    if (ImGui::MenuItem("Three-quarter", "Numpad 9")) applyCameraPreset(state, render::CameraPreset::ThreeQuarter);
    ImGui::Separator();
    if (ImGui::MenuItem("Frame all", "Home")) frameAll(state);
    if (ImGui::MenuItem("Frame selected", "F")) frameSelected(state);
    ImGui::Separator();
    if (ImGui::MenuItem("Dark theme", nullptr, !state.lightTheme)) setTheme(state, false);
    if (ImGui::MenuItem("Light theme", nullptr, state.lightTheme)) setTheme(state, true);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts")) state.showShortcuts = true;
    if (ImGui::MenuItem("About posekit")) state.showAbout = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void handleShortcuts(AppState& state, FileDialog& dialog) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || dialog.isOpen()) return;
  editor::Editor& editor = state.editor;
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (ctrl && pressed(GLFW_KEY_Z)) shift ? editor.redo() : editor.undo();
  if (ctrl && pressed(GLFW_KEY_Y)) editor.redo();
  if (ctrl && io.KeyAlt && pressed(GLFW_KEY_S)) saveAnimationOrAsk(state, dialog);
  else if (ctrl && pressed(GLFW_KEY_S)) shift ? saveAsDialog(state, dialog) : save(state, dialog);
  if (ctrl && pressed(GLFW_KEY_O)) openPoseDialog(state, dialog);
  if (ctrl && pressed(GLFW_KEY_Q)) requestQuit(state);
  if (io.WantCaptureKeyboard) return;  // the rest are viewport keys
  if (pressed(GLFW_KEY_HOME)) frameAll(state);
  if (pressed(GLFW_KEY_F)) frameSelected(state);
  if (pressed(GLFW_KEY_KP_1)) applyCameraPreset(state, ctrl ? render::CameraPreset::Back : render::CameraPreset::Front);
  if (pressed(GLFW_KEY_KP_3)) applyCameraPreset(state, ctrl ? render::CameraPreset::Left : render::CameraPreset::Right);
  if (pressed(GLFW_KEY_KP_7)) applyCameraPreset(state, render::CameraPreset::Top);
  if (pressed(GLFW_KEY_KP_9)) applyCameraPreset(state, render::CameraPreset::ThreeQuarter);
  if (pressed(GLFW_KEY_KP_5)) state.camera.orthographic = !state.camera.orthographic;
  if (pressed(GLFW_KEY_ESCAPE)) editor.select(std::nullopt);
}

}  // namespace posekit::ui
