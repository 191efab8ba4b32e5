#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {
namespace {

using editor::PendingAction;

std::filesystem::path folderOf(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::current_path();
}

void openRigDialog(Context& context) {
  editor::Session& session = context.session;
  context.ui.dialog.open(FileDialog::Mode::Open, "Open rig", folderOf(session.document().rigPath), {".json"},
                         [&session](const std::filesystem::path& p) { session.requestOpen(PendingAction::OpenRig, p); });
}

void openAnimationDialog(Context& context) {
  editor::Session& session = context.session;
  const auto& doc = session.document();
  context.ui.dialog.open(FileDialog::Mode::Open, "Open animation", doc.animationPath.empty() ? context.ui.animsFolder : folderOf(doc.animationPath),
                         {".json"},
                         [&session](const std::filesystem::path& p) { session.requestOpen(PendingAction::OpenAnimation, p); });
}

void saveAnimationAsDialog(Context& context) {
  editor::Session& session = context.session;
  const auto& doc = session.document();
  const std::string suggested = doc.animationPath.empty() ? session.skeleton().name() + "-anim.json" : doc.animationPath.filename().string();
  context.ui.dialog.open(FileDialog::Mode::Save, "Save animation as",
                         doc.animationPath.empty() ? std::filesystem::current_path() : folderOf(doc.animationPath), {".json"},
                         [&session](const std::filesystem::path& p) { session.saveAnimation(p); }, suggested);
}

void importDialog(Context& context) {
  editor::Session& session = context.session;
  context.ui.dialog.open(FileDialog::Mode::Open, "Import BVH or URDF", folderOf(session.document().rigPath), {".bvh", ".urdf"},
                         [&session](const std::filesystem::path& p) { session.requestOpen(PendingAction::OpenRig, p); });
}

// Where exports go first: beside the animation or pose the user saved, else the working folder.
std::filesystem::path exportFolder(const editor::Document& doc) {
  if (!doc.animationPath.empty()) return folderOf(doc.animationPath);
  if (!doc.posePath.empty()) return folderOf(doc.posePath);
  return std::filesystem::current_path();
}

void exportDialog(Context& context, const std::string& title, const std::string& extension) {
  editor::Session& session = context.session;
  UiState& ui = context.ui;
  ui.dialog.open(FileDialog::Mode::Save, title, exportFolder(session.document()), {extension},
                 [&session, &ui, extension](const std::filesystem::path& p) {
                   if (extension == ".png") ui.pngExportPath = p;
                   else session.exportFile(p);
                 },
                 session.skeleton().name() + extension);
}

void saveRigDialog(Context& context) {
  editor::Session& session = context.session;
  const auto& doc = session.document();
  const std::string suggested = doc.rigPath.extension() == ".json" ? doc.rigPath.filename().string()
                                                                   : doc.rigPath.stem().string() + ".json";
  context.ui.dialog.open(FileDialog::Mode::Save, "Save rig as", folderOf(doc.rigPath), {".json"},
                         [&session](const std::filesystem::path& p) { session.saveRig(p); }, suggested);
}

void screenshotDialog(Context& context) {
  UiState& ui = context.ui;
  ui.dialog.open(FileDialog::Mode::Save, "Save screenshot", std::filesystem::current_path(), {".png"},
                 [&ui](const std::filesystem::path& p) { ui.screenshotPath = p; }, "posekit.png");
}

void drawFileMenu(Context& context) {
  editor::Session& session = context.session;
  if (ImGui::MenuItem("Open rig...")) openRigDialog(context);
  if (ImGui::MenuItem("Open pose...", "Ctrl+O")) openPoseDialog(context);
  if (ImGui::MenuItem("Save pose", "Ctrl+S")) savePoseOrAsk(context);
  if (ImGui::MenuItem("Save pose as...", "Ctrl+Shift+S")) savePoseAsDialog(context);
  ImGui::Separator();
  if (ImGui::MenuItem("Open animation...")) openAnimationDialog(context);
  if (ImGui::MenuItem("Save animation", "Ctrl+Alt+S")) saveAnimationOrAsk(context);
  if (ImGui::MenuItem("Save animation as...")) saveAnimationAsDialog(context);
  ImGui::Separator();
  if (ImGui::BeginMenu("Import")) {
    if (ImGui::MenuItem("BVH clip or URDF robot...")) importDialog(context);
    ImGui::Separator();
    ImGui::TextDisabled("BVH options");
    bool autoScale = session.autoImportScale();
    if (ImGui::Checkbox("auto scale", &autoScale)) session.setAutoImportScale(autoScale);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("Measures the figure: one outside 0.3-3 m is scaled to about 1.7 m\n"
                        "(0.01 for centimetres, 0.0254 for inches, 0.001 for millimetres)");
    }
    ImGui::BeginDisabled(autoScale);
    double& scale = session.importOptions().bvh.scale;
    ImGui::SetNextItemWidth(120.0f * ImGui::GetIO().FontGlobalScale);
    if (ImGui::InputDouble("scale", &scale, 0.0, 0.0, "%.6g") && !(scale > 0.0)) scale = 1.0;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Multiplies lengths: 0.01 for a clip in centimetres");
    ImGui::EndDisabled();
    ImGui::Checkbox("positions replace OFFSET (Blender)", &session.importOptions().bvh.positionsReplaceOffset);
    ImGui::Checkbox("Euler continuity filter", &session.importOptions().bvh.eulerFilter);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Takes whole-turn jumps and flips out of the rotation curves (same pose at every frame)");
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Lint...")) runLint(context);
  if (ImGui::BeginMenu("Export")) {
    const bool animated = !session.editor().animation().channels().empty();
    ImGui::TextDisabled(animated ? "the animation, every frame" : "the pose (no keys yet)");
    if (ImGui::MenuItem("BVH motion capture...")) exportDialog(context, "Export BVH", ".bvh");
    if (ImGui::MenuItem("glTF 2.0 (.gltf + .bin)...")) exportDialog(context, "Export glTF", ".gltf");
    if (ImGui::MenuItem("glTF 2.0 binary (.glb)...")) exportDialog(context, "Export GLB", ".glb");
    if (ImGui::MenuItem("JSON world transforms...")) exportDialog(context, "Export world transforms (JSON)", ".json");
    if (ImGui::MenuItem("CSV world transforms...")) exportDialog(context, "Export world transforms (CSV)", ".csv");
    ImGui::Separator();
    if (ImGui::MenuItem("PNG image of the view...")) exportDialog(context, "Export PNG", ".png");
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save rig as...")) saveRigDialog(context);
  ImGui::Separator();
  if (ImGui::BeginMenu("Recent files", !session.recentFiles().empty())) {
    const std::vector<std::string> recent = session.recentFiles();  // opening one reorders the list
    for (const std::string& path : recent) {
      if (ImGui::MenuItem(path.c_str())) session.requestOpenRecent(path);
    }
    ImGui::EndMenu();
  }
  ImGui::Separator();
  if (ImGui::MenuItem("Screenshot...")) screenshotDialog(context);
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) session.requestQuit();
}

void drawEditMenu(editor::Editor& editor) {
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
}

void drawViewMenu(Context& context) {
  editor::View& view = context.view;
  editor::Session& session = context.session;
  using scene::CameraPreset;
  ImGui::MenuItem("Grid", nullptr, &view.scene.grid);
  if (ImGui::MenuItem("Bone lines", nullptr, &view.scene.bones)) view.scene.jointDots = view.scene.bones;
  ImGui::MenuItem("Local axes of the selection", nullptr, &view.localAxes);
  ImGui::MenuItem("Joint limits of the selection (swing cone, twist arc)", nullptr, &view.jointLimits);
  drawMotionTrailsMenu(context);
  bool localGizmo = view.gizmoMode == scene::GizmoMode::Local;
  if (ImGui::MenuItem("Gizmo rings on the joint frame (local)", "L", &localGizmo)) {
    view.gizmoMode = localGizmo ? scene::GizmoMode::Local : scene::GizmoMode::Gimbal;
  }
  ImGui::MenuItem("Orthographic", "Numpad 5", &view.camera.orthographic);
  ImGui::MenuItem("FK inspector", nullptr, &context.ui.showFkInspector);
  ImGui::MenuItem("Pose library", nullptr, &context.ui.poses.show);  // the Poses panel
  ImGui::Separator();
  drawOnionSkinMenu(context);
  ImGui::MenuItem("Selection sets", "Shift+S", &context.ui.showSelectionSets);
  ImGui::Separator();
  if (ImGui::MenuItem("Front", "Numpad 1")) applyPreset(view, session, CameraPreset::Front);
  if (ImGui::MenuItem("Back", "Ctrl+Numpad 1")) applyPreset(view, session, CameraPreset::Back);
  if (ImGui::MenuItem("Right", "Numpad 3")) applyPreset(view, session, CameraPreset::Right);
  if (ImGui::MenuItem("Left", "Ctrl+Numpad 3")) applyPreset(view, session, CameraPreset::Left);
  if (ImGui::MenuItem("Top", "Numpad 7")) applyPreset(view, session, CameraPreset::Top);
  if (ImGui::MenuItem("Three-quarter", "Numpad 9")) applyPreset(view, session, CameraPreset::ThreeQuarter);
  ImGui::Separator();
  if (ImGui::MenuItem("Frame all", "Home")) frameAll(view, session);
  if (ImGui::MenuItem("Frame selected", "F")) frameSelected(view, session);
  if (ImGui::MenuItem("Frame whole animation", "Shift+Home")) frameAnimation(view, session);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Frames every frame of the animation at once (and turns Follow off)");
  bool follow = view.follow;
  if (ImGui::MenuItem("Follow", "Shift+F", &follow)) setFollow(view, session, follow);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The camera moves with the figure's root (a walking clip stays in view)");
  ImGui::Separator();
  if (ImGui::MenuItem("Dark theme", nullptr, !view.lightTheme)) view.setTheme(false);
  if (ImGui::MenuItem("Light theme", nullptr, view.lightTheme)) view.setTheme(true);
}

}  // namespace

void openPoseDialog(Context& context) {
  editor::Session& session = context.session;
  const auto& doc = session.document();
  context.ui.dialog.open(FileDialog::Mode::Open, "Open pose", doc.posePath.empty() ? context.ui.posesFolder : folderOf(doc.posePath),
                         {".json"}, [&session](const std::filesystem::path& p) { session.requestOpen(PendingAction::OpenPose, p); });
}

void savePoseAsDialog(Context& context) {
  editor::Session& session = context.session;
  const auto& doc = session.document();
  const std::string suggested = doc.posePath.empty() ? session.skeleton().name() + "-pose.json" : doc.posePath.filename().string();
  context.ui.dialog.open(FileDialog::Mode::Save, "Save pose as",
                         doc.posePath.empty() ? std::filesystem::current_path() : folderOf(doc.posePath), {".json"},
                         [&session](const std::filesystem::path& p) { session.savePose(p); }, suggested);
}

void savePoseOrAsk(Context& context) {
  if (context.session.document().posePath.empty()) savePoseAsDialog(context);
  else context.session.savePose(context.session.document().posePath);
}

void saveAnimationOrAsk(Context& context) {
  if (context.session.document().animationPath.empty()) saveAnimationAsDialog(context);
  else context.session.saveAnimation(context.session.document().animationPath);
}

void drawMainMenu(Context& context) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    drawFileMenu(context);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    drawEditMenu(context.session.editor());
    ImGui::Separator();
    ImGui::MenuItem("IK drag tool", "T", &context.ui.ikTool);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A left drag on a box moves its chain by IK (ctrl+drag does so always)");
    editor::Editor& editor = context.session.editor();
    bool ignoreLimits = editor.ignoreLimits();
    if (ImGui::MenuItem("Ignore limits", nullptr, &ignoreLimits)) editor.setIgnoreLimits(ignoreLimits);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Sliders and drags may go past the DOFs' limits (shown in orange)");
    const auto selected = editor.selected();
    if (ImGui::MenuItem("Pin selected joint", "P", selected && editor.pinned(*selected), selected.has_value())) {
      editor.setPinned(*selected, !editor.pinned(*selected));
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    drawViewMenu(context);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts")) context.ui.showShortcuts = true;
    if (ImGui::MenuItem("About posekit")) context.ui.showAbout = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void handleShortcuts(Context& context) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || context.ui.dialog.isOpen()) return;
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  editor::View& view = context.view;
  using scene::CameraPreset;
  const KeyPresses& keys = context.ui.keys;  // with the modifiers held as each key went down
  for (const KeyPress& press : keys.presses) {  // each press one step, in order
    if (press.repeat || !(press.mods & kModCtrl)) continue;
    if (press.key == GLFW_KEY_Z) (press.mods & kModShift) ? editor.redo() : editor.undo();
    if (press.key == GLFW_KEY_Y) editor.redo();
  }
  if (keys.pressed(GLFW_KEY_S, kModCtrl | kModAlt)) saveAnimationOrAsk(context);
  else if (keys.pressed(GLFW_KEY_S, kModCtrl | kModShift, kModAlt)) savePoseAsDialog(context);
  else if (keys.pressed(GLFW_KEY_S, kModCtrl, kModShift | kModAlt)) savePoseOrAsk(context);
  if (keys.pressed(GLFW_KEY_O, kModCtrl)) openPoseDialog(context);
  if (keys.pressed(GLFW_KEY_Q, kModCtrl)) session.requestQuit();
  if (io.WantCaptureKeyboard) return;  // the rest are viewport keys
  handleMotionTrailKeys(context);
  const auto pressed = [&keys](int key) { return keys.pressed(key); };
  if (keys.pressed(GLFW_KEY_HOME, 0, kModShift) && !context.ui.timeline.hovered) frameAll(view, session);  // over the timeline: its own
  if (keys.pressed(GLFW_KEY_HOME, kModShift)) frameAnimation(view, session);
  if (keys.pressed(GLFW_KEY_F, 0, kModShift)) frameSelected(view, session);
  if (keys.count(GLFW_KEY_F, kModShift) % 2 == 1) setFollow(view, session, !view.follow);
  if (keys.pressed(GLFW_KEY_KP_1, 0, kModCtrl)) applyPreset(view, session, CameraPreset::Front);
  if (keys.pressed(GLFW_KEY_KP_1, kModCtrl)) applyPreset(view, session, CameraPreset::Back);
  if (keys.pressed(GLFW_KEY_KP_3, 0, kModCtrl)) applyPreset(view, session, CameraPreset::Right);
  if (keys.pressed(GLFW_KEY_KP_3, kModCtrl)) applyPreset(view, session, CameraPreset::Left);
  if (pressed(GLFW_KEY_KP_7)) applyPreset(view, session, CameraPreset::Top);
  if (pressed(GLFW_KEY_KP_9)) applyPreset(view, session, CameraPreset::ThreeQuarter);
  if (keys.count(GLFW_KEY_KP_5) % 2 == 1) view.camera.orthographic = !view.camera.orthographic;
  handleOnionSkinKeys(context);
  if (pressed(GLFW_KEY_ESCAPE) && !context.ui.escapeTaken) editor.select(std::nullopt);
  // Multi-select (selection_sets_panel.cpp): shift+S shows or hides the Selection sets panel.
  if (keys.count(GLFW_KEY_S, kModShift, kModCtrl | kModAlt) % 2 == 1) context.ui.showSelectionSets = !context.ui.showSelectionSets;
}

}  // namespace posekit::ui
