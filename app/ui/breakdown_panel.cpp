#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {
namespace {

// Where the last item drew, in window coordinates (as the probe reports them).
editor::PanelRect lastItemRect() {
  const ImVec2 origin = ImGui::GetMainViewport()->Pos;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  return {lo.x - origin.x, lo.y - origin.y, hi.x - lo.x, hi.y - lo.y};
}

// A live slider over the editor's drag: each change calls `drag(value / 100)`, release commits
// one undo step, Esc puts the values back (and the slider ignores the mouse until it is let go).
template <typename Drag>
void liveSlider(Context& context, const char* id, float& percent, float lo, float hi, Drag drag) {
  editor::Editor& editor = context.session.editor();
  UiState::BreakdownState& state = context.ui.breakdown;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  const bool edited = ImGui::SliderFloat(id, &percent, lo, hi, "%.0f %%", ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemActivated()) {
    state.cancelled = false;
    state.startPercent = percent;
  }
  const bool escape = context.ui.keys.pressed(GLFW_KEY_ESCAPE);
  if ((ImGui::IsItemActive() || ImGui::IsItemDeactivated()) && escape && !state.cancelled) {
    editor.cancelDrag();  // the values the drag started from, no undo step
    state.cancelled = true;
    context.ui.escapeTaken = true;
  }
  if (state.cancelled && (ImGui::IsItemActive() || ImGui::IsItemDeactivated())) {
    percent = state.startPercent;
  } else if (edited) {
    drag(percent / 100.0f);
  }
  if (ImGui::IsItemDeactivated()) {
    if (!state.cancelled) editor.endDrag();
    state.cancelled = false;
  }
}

}  // namespace

void drawBreakdownPanel(Context& context) {
  editor::Editor& editor = context.session.editor();
  UiState::BreakdownState& state = context.ui.breakdown;
  context.view.breakdownSlider = {};
  context.view.pushRelaxSlider = {};
  // The scope: the selected joints, or every joint (with nothing selected, or "all joints").
  std::vector<JointIndex> joints;
  if (!state.allJoints) joints.assign(editor.selection().begin(), editor.selection().end());
  const std::string scope = editor.jointsLabel(joints);

  ImGui::TextUnformatted("Breakdown");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", scope.c_str());
  ImGui::SameLine();
  ImGui::Checkbox("all joints", &state.allJoints);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Blend every joint, not only the selection");

  std::string why;
  const bool can = editor.canBreakdown(joints, &why);
  ImGui::BeginDisabled(!can);
  ImGui::PushID("breakdown");
  liveSlider(context, "##breakdown", state.percent, -50.0f, 150.0f,
             [&](float t) { editor.dragBreakdown(t, joints); });
  context.view.breakdownSlider = lastItemRect();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("Blend the keys before and after the playhead: 0 %% the previous, 100 %% the next, beyond overshoots. "
                      "Rotations slerp. One undo step per drag, Esc cancels; with auto-key it keys at the playhead.");
  }
  const auto preset = [&](const char* label, float percent, const char* tip) {
    if (ImGui::Button(label)) {
      state.percent = percent;
      editor.breakdown(percent / 100.0f, joints);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  };
  // Shift+E (Blender's breakdowner key): 50 %, like the button.
  const ImGuiIO& io = ImGui::GetIO();
  if (can && !io.WantTextInput && !context.ui.modalTransform.active() && !editor.dragging() &&
      context.ui.keys.pressed(GLFW_KEY_E, kModShift, kModCtrl | kModAlt)) {
    state.percent = 50.0f;
    editor.breakdown(0.5f, joints);
  }
  preset("<< 25 %", 25.0f, "Favour the previous key (25 %)");
  ImGui::SameLine();
  preset("50 %", 50.0f, "Halfway between the keys (shift+E)");
  ImGui::SameLine();
  preset("75 % >>", 75.0f, "Favour the next key (75 %)");
  ImGui::PopID();
  ImGui::EndDisabled();
  if (!can) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", why.c_str());
    ImGui::PopTextWrapPos();
  }

  // Push / relax to rest: 100 % is the pose as it is; the slider springs back there on release.
  ImGui::TextUnformatted("Push / relax to rest");
  ImGui::PushID("pushrelax");
  liveSlider(context, "##pushrelax", state.pushRelaxPercent, 0.0f, 200.0f,
             [&](float factor) { editor.dragPushRelax(factor, joints); });
  context.view.pushRelaxSlider = lastItemRect();
  if (ImGui::IsItemDeactivated()) state.pushRelaxPercent = 100.0f;
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Below 100 %% relaxes toward the rest pose (0 %%: rest), above pushes away from it. Esc cancels.");
  }
  if (ImGui::Button("Relax")) editor.pushRelax(0.8f, joints);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("80 %%: a fifth of the way to the rest pose");
  ImGui::SameLine();
  if (ImGui::Button("Push")) editor.pushRelax(1.25f, joints);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("125 %%: a quarter further from the rest pose");
  ImGui::PopID();
}

}  // namespace posekit::ui
