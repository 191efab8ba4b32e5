#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "posekit/math/conventions.hpp"
#include "posekit/joint/swing_twist.hpp"
#include "posekit/math/euler.hpp"
#include "scene/gizmo.hpp"
#include "theme.hpp"
#include "panels.hpp"

namespace posekit::ui {
namespace {

constexpr float kGimbalWarning = scene::kGimbalWarningRadians;  // the hierarchy's gimbal meter turns orange there too

void drawGimbalWarning(Context& context, JointIndex index) {
  editor::Editor& editor = context.session.editor();
  const JointDesc& joint = editor.skeleton().joint(index);
  const int first = joint.eulerParam();
  const auto& params = editor.pose().params;
  const glm::vec3 angles(params[first], params[first + 1], params[first + 2]);
  const float distance = gimbalLockDistance(joint.order, angles);
  if (distance >= kGimbalWarning) return;
  ImGui::PushStyleColor(ImGuiCol_Text, theme::kWarning);
  ImGui::TextWrapped("Near gimbal lock: the middle angle (%c) is %.1f deg from +-90, so the first and last "
                     "axes almost coincide.",
                     "XYZ"[eulerAxis(joint.order, 1)], radiansToDegrees(distance));
  ImGui::PopStyleColor();
  if (ImGui::Button("Use the alternate angles")) {
    if (!editor.useAlternateEuler(index)) {
      context.session.setStatus("The alternate angles of " + joint.name + " lie outside its limits", true);
    }
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Same orientation, other Euler solution: first and last +180, middle 180 - middle");
  }
}

// A swing-twist joint's place in its limits: how far out in its cone the bone points and where
// the twist lies in its range, each as a bar (orange on the boundary, where the clamp holds it).
void drawSwingTwistReadout(const editor::Editor& editor, const JointDesc& joint) {
  const SwingTwistLimit& limit = *joint.swingTwist;
  const int first = joint.eulerParam();
  const auto& params = editor.pose().params;
  const glm::vec3 euler(params[first], params[first + 1], params[first + 2]);
  const SwingTwistAngles angles = decomposeSwingTwist(limit, eulerToQuat(joint.order, euler));
  const float fraction = swingConeFraction(limit, angles);
  const float span = limit.twistMax - limit.twistMin;
  const float twistAt = span > 0.0f ? (angles.twist - limit.twistMin) / span : 1.0f;
  const float width = ImGui::GetFontSize() * 9;
  const auto bar = [&](float value, bool boundary, const char* overlay) {
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, boundary ? theme::kWarning : ImGui::GetStyleColorVec4(ImGuiCol_SliderGrab));
    ImGui::ProgressBar(std::clamp(value, 0.0f, 1.0f), ImVec2(width, 0), overlay);
    ImGui::PopStyleColor();
  };
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%.0f %% of the cone", static_cast<double>(std::min(fraction, 9.99f) * 100.0f));
  bar(fraction, fraction > 0.999f, overlay);
  ImGui::SameLine();
  ImGui::Text("swing %.1f deg", static_cast<double>(radiansToDegrees(std::hypot(angles.a, angles.b))));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("How far the bone points from its rest direction, and how much of its cone that uses");
  std::snprintf(overlay, sizeof overlay, "%.0f .. %.0f deg", static_cast<double>(radiansToDegrees(limit.twistMin)),
                static_cast<double>(radiansToDegrees(limit.twistMax)));
  bar(twistAt, twistAt < 0.001f || twistAt > 0.999f, overlay);
  ImGui::SameLine();
  ImGui::Text("twist %.1f deg", static_cast<double>(radiansToDegrees(angles.twist)));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The turn about the bone, in its twist range");
}

// The Euler order of a spherical or free joint: a new one keeps the orientation (the pose's
// angles re-solved, and the keys with "re-solve keys"), as one undo step.
void drawEulerOrder(Context& context, JointIndex index) {
  editor::Editor& editor = context.session.editor();
  const JointDesc& joint = editor.skeleton().joint(index);
  const std::string current(toString(joint.order));
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5);
  if (ImGui::BeginCombo("Euler order", current.c_str())) {
    for (EulerOrder order : kAllEulerOrders) {
      const std::string name(toString(order));
      if (ImGui::Selectable(name.c_str(), order == joint.order) && order != joint.order) {
        std::string why;
        if (!editor.setEulerOrder(index, order, context.ui.resolveKeysOnOrderChange, &why)) {
          context.session.setStatus(why, true);
        }
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("The order the angles compose in (XYZ: x first). A new order keeps the joint's orientation.");
  }
  ImGui::SameLine();
  ImGui::Checkbox("re-solve keys", &context.ui.resolveKeysOnOrderChange);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("With a new order, every key of the joint's rotation curves is re-solved too, so the animation plays "
                      "the same");
  }
}

// With several joints selected: "3 joints: knee_l, knee_r, elbow_l", and which of them the
// sliders move (the active joint's type) and which they leave (other types).
void drawSelectionHeader(Context& context) {
  const auto wrappedDisabled = [](const char* format, auto... args) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped(format, args...);
    ImGui::PopStyleColor();
  };
  const editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const auto selection = editor.selection();
  std::string names;
  for (std::size_t i = 0; i < selection.size() && i < 8; ++i) names += (i ? ", " : "") + skeleton.joint(selection[i]).name;
  if (selection.size() > 8) names += ", ...";
  ImGui::TextWrapped("%d joints: %s", static_cast<int>(selection.size()), names.c_str());
  const JointDesc& active = skeleton.joint(*editor.selected());
  int same = 0;
  std::string others;
  for (JointIndex joint : selection) {
    const JointDesc& desc = skeleton.joint(joint);
    if (desc.type == active.type && !desc.mimic) ++same;
    else if (joint != *editor.selected()) others += (others.empty() ? "" : ", ") + desc.name;
  }
  if (active.paramCount() == 0) {
    wrappedDisabled("%s is fixed: select a joint with DOFs to edit the ones they share", active.name.c_str());
  } else if (same > 1) {
    wrappedDisabled("Sliders move the %d %s joints by the same amount (each within its limits); values shown: %s", same,
                        std::string(toString(active.type)).c_str(), active.name.c_str());
  } else {
    wrappedDisabled("No other selected joint is %s: the sliders move %s only", std::string(toString(active.type)).c_str(),
                        active.name.c_str());
  }
  if (!others.empty()) wrappedDisabled("Not moved by the sliders (another type): %s", others.c_str());
  ImGui::Separator();
}

}  // namespace

void drawJointPanel(Context& context, const Layout& layout) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const editor::PanelRect& rect = layout.rects.joint;
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + rect.x, viewport->Pos.y + rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::Begin("Joint", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

  editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  if (const auto selected = editor.selected()) {
    const JointDesc& joint = skeleton.joint(*selected);
    if (editor.selection().size() > 1) drawSelectionHeader(context);
    ImGui::Text("%s", joint.name.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("%s%s%s", std::string(toString(joint.type)).c_str(), traits(joint.type).hasOrder ? ", order " : "",
                        traits(joint.type).hasOrder ? std::string(toString(joint.order)).c_str() : "");
    if (joint.parent != kNoParent) ImGui::TextDisabled("parent %s", skeleton.joint(joint.parent).name.c_str());
    for (int p = 0; p < joint.paramCount(); ++p) dofSlider(context, joint.firstParam + p);
    if (joint.swingTwist) drawSwingTwistReadout(editor, joint);
    if (joint.paramCount() == 0) ImGui::TextDisabled("A fixed joint: nothing to pose.");
    if (traits(joint.type).hasOrder) {
      drawEulerOrder(context, *selected);
      drawGimbalWarning(context, *selected);
    }
    if (joint.paramCount() > 0) {
      if (ImGui::Button("Reset joint")) editor.resetJoint(*selected);
      ImGui::SameLine();
      if (ImGui::Button("Copy")) editor.copyJoint(*selected);
      ImGui::SameLine();
      if (ImGui::Button("Paste") && !editor.pasteJoint(*selected)) {
        context.session.setStatus("Nothing to paste onto a " + std::string(toString(joint.type)) + " joint", true);
      }
      const JointIndex other = skeleton.mirror(*selected);
      if (other != *selected) {
        ImGui::SameLine();
        if (ImGui::Button("Select mirror")) editor.select(other);
      }
    }
    const bool pinned = editor.pinned(*selected);
    if (joint.paramCount() > 0) ImGui::SameLine();
    if (ImGui::Button(pinned ? "Unpin" : "Pin")) editor.setPinned(*selected, !pinned);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("P: an IK drag (ctrl+drag a box) keeps pinned joints where they are");
  } else {
    ImGui::TextDisabled("Click a box in the viewport or a joint in the hierarchy.");
  }
  ImGui::Separator();
  drawBreakdownPanel(context);
  ImGui::Separator();
  drawPosePanel(context);
  ImGui::End();
}

}  // namespace posekit::ui
