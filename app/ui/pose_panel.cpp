#include <cstdint>
#include <random>
#include <string>

#include <imgui.h>

#include "posekit/io/pose_json.hpp"
#include "panels.hpp"

namespace posekit::ui {

void drawPosePanel(Context& context) {
  editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  ImGui::TextUnformatted("Pose");
  if (ImGui::Button("Reset all")) editor.resetAll();
  ImGui::SameLine();
  if (ImGui::Button("Mirror L>R")) editor.mirror(MirrorMode::LeftToRight);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Right side takes the mirrored left side");
  ImGui::SameLine();
  if (ImGui::Button("Mirror R>L")) editor.mirror(MirrorMode::RightToLeft);
  ImGui::SameLine();
  if (ImGui::Button("Flip")) editor.mirror(MirrorMode::Flip);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The whole pose as seen in a mirror");
  if (ImGui::Button("Copy pose")) editor.copyPose();
  ImGui::SameLine();
  if (ImGui::Button("Paste pose") && !editor.pastePose()) {
    context.session.setStatus("No pose of rig \"" + skeleton.name() + "\" to paste", true);
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##preset", "Preset...")) {
    for (const auto& path : context.ui.presets) {
      if (ImGui::Selectable(path.stem().string().c_str())) {
        auto pose = io::loadPoseFile(path, skeleton);
        if (pose) editor.applyPose(pose.value(), "Preset " + path.stem().string());
        else context.session.setStatus(pose.error().toString(), true);
      }
    }
    if (context.ui.presets.empty()) ImGui::TextDisabled("no presets in assets/poses");
    ImGui::EndCombo();
  }

  // Randomize: the seed is shown and editable, so a pose can be made again (or on the command
  // line: posekit randomize RIG --seed N).
  ImGui::TextUnformatted("Randomize");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  ImGui::InputScalar("##seed", ImGuiDataType_U32, &context.ui.randomSeed);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The seed: the same seed and scope give the same values, on any machine");
  ImGui::SameLine();
  if (ImGui::Button("New seed")) context.ui.randomSeed = static_cast<std::uint32_t>(std::random_device{}());
  const auto randomized = [&](bool changed) {
    if (!changed) context.session.setStatus("Randomize changed nothing (locked or fixed joints)", true);
  };
  const auto selection = editor.selected();
  ImGui::BeginDisabled(!selection);
  if (ImGui::Button("Joint")) randomized(editor.randomize(context.ui.randomSeed, selection, false));
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("The selected joint's DOFs, within their limits");
  ImGui::SameLine();
  if (ImGui::Button("Subtree")) randomized(editor.randomize(context.ui.randomSeed, selection, true));
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("The selected joint and every joint below it");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Figure")) randomized(editor.randomize(context.ui.randomSeed, std::nullopt, false));
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Every DOF within its limits (unlimited angles within +-180 deg; unlimited translations stay)");
  }
  ImGui::SameLine();
  bool ignore = editor.ignoreLimits();
  if (ImGui::Checkbox("Ignore limits", &ignore)) editor.setIgnoreLimits(ignore);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Sliders and drags may go past the limits; values outside them show in orange.\n"
                      "Off: edits clamp again (values already outside stay until edited).");
  }

  // The channel box: every joint's DOFs, one collapsible group per joint.
  ImGui::BeginChild("channels");
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    if (joint.paramCount() == 0) continue;
    const bool selected = editor.selected() == i;
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_SpanAvailWidth | (selected ? ImGuiTreeNodeFlags_Selected : 0);
    if (selected && context.ui.channelBoxOpened != i) {  // a new selection opens its group once
      ImGui::SetNextItemOpen(true);
      ImGui::SetScrollHereY();
      context.ui.channelBoxOpened = i;
    }
    const bool open = ImGui::TreeNodeEx(joint.name.c_str(), flags);
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) editor.select(i);
    if (ImGui::IsItemHovered()) context.view.hovered = i;
    if (open) {
      for (int p = 0; p < joint.paramCount(); ++p) dofSlider(context, joint.firstParam + p);
      ImGui::TreePop();
    }
  }
  ImGui::EndChild();
}

}  // namespace posekit::ui
