#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "posekit/math/conventions.hpp"
#include "ui/panels.hpp"

namespace posekit::ui {

bool dofSlider(AppState& state, int param, bool showJointName) {
  editor::Editor& editor = state.editor;
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(param));
  const int local = param - joint.firstParam;
  const bool angle = joint.paramKind(local) == ParamKind::Angle;
  const ParamLimit& limit = skeleton.paramLimit(param);

  // Sliders show degrees and metres. Unlimited ends get a range a hand can drag through.
  const float scale = angle ? static_cast<float>(180.0 / kPi) : 1.0f;
  const float lo = std::isfinite(limit.min) ? limit.min * scale : (angle ? -180.0f : -2.0f);
  const float hi = std::isfinite(limit.max) ? limit.max * scale : (angle ? 180.0f : 2.0f);
  float shown = editor.pose().params[param] * scale;

  ImGui::PushID(param);
  bool locked = editor.locked(param);

  char label[160];
  if (showJointName) std::snprintf(label, sizeof label, "%s.%s", joint.name.c_str(), std::string(joint.paramName(local)).c_str());
  else std::snprintf(label, sizeof label, "%s", std::string(joint.paramName(local)).c_str());

  bool changed = false;
  // A mimic joint follows its leader: shown, not edited.
  const bool follows = joint.mimic.has_value();
  ImGui::BeginDisabled(locked || follows);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float trailing = ImGui::CalcTextSize(label).x + ImGui::CalcTextSize("reset").x + ImGui::CalcTextSize("lock").x +
                         ImGui::GetFrameHeight() + style.ItemSpacing.x * 4 + style.FramePadding.x * 2;
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - trailing));
  if (ImGui::SliderFloat(label, &shown, lo, hi, angle ? "%.1f deg" : "%.3f m", ImGuiSliderFlags_AlwaysClamp)) {
    editor.dragParam(param, shown / scale);
    changed = true;
  }
  if (ImGui::IsItemActivated()) editor.beginDrag("Set " + editor::paramLabel(skeleton, param));
  if (ImGui::IsItemDeactivated()) editor.endDrag();
  if (follows && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("Follows %s: %g x its value %+g", skeleton.joint(joint.mimic->leader).name.c_str(),
                      static_cast<double>(joint.mimic->multiplier), static_cast<double>(joint.mimic->offset * scale));
  } else if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Drag, or ctrl+click to type a value");
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("reset")) {
    editor.resetParam(param);
    changed = true;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Checkbox("lock", &locked)) editor.setLocked(param, locked);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(locked ? "Locked: untick to edit" : "Lock this DOF against edits");
  ImGui::PopID();
  return changed;
}

}  // namespace posekit::ui
