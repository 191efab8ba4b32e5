#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "panels.hpp"
#include "theme.hpp"
#include "posekit/math/conventions.hpp"

namespace posekit::ui {

void dofSlider(Context& context, int param) {
  editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(param));
  const int local = param - joint.firstParam;
  const bool angle = joint.paramKind(local) == ParamKind::Angle;
  const ParamLimit& limit = skeleton.paramLimit(param);

  // Sliders show degrees and metres. Unlimited ends get a range a hand can drag through.
  const float scale = angle ? radiansToDegrees(1.0f) : 1.0f;
  // With limits ignored, the range reaches past them (at least +-180 deg or +-2 m, and always
  // the current value) and typed values are not clamped.
  const float reach = angle ? 180.0f : 2.0f;
  const bool ignore = editor.ignoreLimits();
  float lo = std::isfinite(limit.min) ? limit.min * scale : -reach;
  float hi = std::isfinite(limit.max) ? limit.max * scale : reach;
  float shown = editor.pose().params[param] * scale;
  if (ignore) {
    lo = std::min({lo, -reach, std::isfinite(shown) ? shown : lo});
    hi = std::max({hi, reach, std::isfinite(shown) ? shown : hi});
  }
  const bool outside = editor.outOfLimits(param);

  ImGui::PushID(param);
  bool locked = editor.locked(param);
  const std::string label(joint.paramName(local));

  // A mimic joint follows its leader: shown, not edited.
  const bool follows = joint.mimic.has_value();
  ImGui::BeginDisabled(locked || follows);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float trailing = ImGui::CalcTextSize(label.c_str()).x + ImGui::CalcTextSize("reset").x + ImGui::CalcTextSize("lock").x +
                         ImGui::GetFrameHeight() + style.ItemSpacing.x * 4 + style.FramePadding.x * 2;
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - trailing));
  if (outside) {  // outside its limits (left there while they were ignored): the warning colour
    ImGui::PushStyleColor(ImGuiCol_FrameBg, theme::kOutOfLimitsFrame);
    ImGui::PushStyleColor(ImGuiCol_Text, theme::kWarning);
  }
  const bool edited = ImGui::SliderFloat(label.c_str(), &shown, lo, hi, angle ? "%.1f deg" : "%.3f m",
                                         ignore ? ImGuiSliderFlags_None : ImGuiSliderFlags_AlwaysClamp);
  if (outside) ImGui::PopStyleColor(2);
  // With several joints of this type selected, the same DOF of each moves by the same delta.
  if (edited) editor.dragSharedParam(param, shown / scale);
  if (ImGui::IsItemActivated()) editor.beginDrag(editor.sharedParamLabel(param));
  if (ImGui::IsItemDeactivated()) editor.endDrag();
  if (follows && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("Follows %s: %g x its value %+g", skeleton.joint(joint.mimic->leader).name.c_str(),
                      static_cast<double>(joint.mimic->multiplier), static_cast<double>(joint.mimic->offset * scale));
  } else if (outside && ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Outside its limits [%.1f, %.1f]: Ignore limits left it there; an edit with limits on clamps it",
                      static_cast<double>(limit.min * scale), static_cast<double>(limit.max * scale));
  } else if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Drag, or ctrl+click to type a value");
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("reset")) editor.resetParam(param);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Checkbox("lock", &locked)) editor.setLocked(param, locked);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip(locked ? "Locked: untick to edit" : "Lock this DOF against edits");
  ImGui::PopID();
}

}  // namespace posekit::ui
