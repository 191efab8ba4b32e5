#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

constexpr std::size_t kMaxProbedKeys = 2000;  // key marks the probe hears of, per part

// A row of the dope sheet: the summary (no joint), a joint, or one DOF of a joint.
struct Row {
  std::optional<JointIndex> joint;
  std::optional<int> param;
};

// The summary row, then each animated joint, opened into its animated DOFs when expanded.
std::vector<Row> dopeSheetRows(const editor::Editor& editor, const std::vector<JointIndex>& expanded) {
  const Skeleton& skeleton = editor.skeleton();
  std::vector<Row> rows{{std::nullopt, std::nullopt}};
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (editor.keyFrames(j).empty()) continue;
    rows.push_back({j, std::nullopt});
    if (std::find(expanded.begin(), expanded.end(), j) == expanded.end()) continue;
    const JointDesc& desc = skeleton.joint(j);
    for (int p = 0; p < desc.paramCount(); ++p) {
      if (editor.animation().curve(desc.firstParam + p)) rows.push_back({j, desc.firstParam + p});
    }
  }
  return rows;
}

// The key tracks on the view's time axis, whole frames.
struct Track {
  const editor::TimeAxis& axis;
  float x(double frame) const { return axis.frameToX(frame); }
  double frame(float screenX) const { return std::round(axis.xToFrame(screenX)); }
  bool visible(double frame) const { return frame >= axis.f0() && frame <= axis.f1(); }
};

// The row's name at the left; a joint row gets a button that opens or closes its DOF rows.
void drawRowName(Context& context, const Row& row) {
  const editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  if (row.joint && !row.param) {
    auto& open = context.ui.dopeSheet.expanded;
    const auto at = std::find(open.begin(), open.end(), *row.joint);
    ImGui::PushID(*row.joint);
    if (ImGui::SmallButton(at == open.end() ? "+" : "-")) {
      if (at == open.end()) open.push_back(*row.joint);
      else open.erase(at);
    }
    ImGui::PopID();
    ImGui::SameLine();
  }
  const std::string name = row.param   ? "    " + std::string(skeleton.joint(*row.joint).paramName(*row.param - skeleton.joint(*row.joint).firstParam))
                           : row.joint ? skeleton.joint(*row.joint).name
                                       : "all keys";
  const bool rowSelected = row.joint && !row.param && editor.selected() == row.joint;
  ImGui::TextColored(rowSelected ? theme::kRowSelected : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%s", name.c_str());
}

// The row's diamonds, one per key column; a click selects (and starts a drag), right-click opens
// the key menu.
void drawRowKeys(Context& context, const Row& row, const Track& track, float y, float rowHeight,
                 editor::TimeAxisPart& drawn) {
  editor::Editor& editor = context.session.editor();
  DopeSheetState& dope = context.ui.dopeSheet;
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddLine(ImVec2(track.axis.x0(), y), ImVec2(track.axis.x1(), y), theme::kGuideLine);
  for (double frame : editor.keyFrames(row.joint, row.param)) {
    if (!track.visible(frame)) continue;
    const bool selected = dope.selection && dope.selection->joint == row.joint && dope.selection->param == row.param &&
                          dope.selection->frame == frame;
    const float x = selected && dope.dragging ? track.x(track.frame(io.MousePos.x)) : track.x(frame);
    const float r = (row.param ? 0.22f : 0.3f) * rowHeight;
    draw->AddQuadFilled(ImVec2(x, y - r), ImVec2(x + r, y), ImVec2(x, y + r), ImVec2(x - r, y),
                        selected ? theme::kKeySelected : theme::kKey);
    if (!row.joint && drawn.keys.size() < kMaxProbedKeys) drawn.keys.push_back({frame, x, y});
    // Hit test: the diamond's square, for clicks that start on it.
    const bool over = std::abs(io.MousePos.x - x) <= r + 2 && std::abs(io.MousePos.y - y) <= r + 2 && ImGui::IsWindowHovered();
    if (over && ImGui::IsMouseClicked(0)) {
      dope.selection = DopeSheetState::Column{row.joint, row.param, frame};
      dope.dragging = true;
      if (row.joint) editor.select(*row.joint);
    }
    if (over && ImGui::IsMouseClicked(1)) {
      dope.selection = DopeSheetState::Column{row.joint, row.param, frame};
      ImGui::OpenPopup("key");
    }
  }
}

// A drag released moves the column; Delete removes it.
void handleColumnEdits(Context& context, const Track& track) {
  editor::Editor& editor = context.session.editor();
  DopeSheetState& dope = context.ui.dopeSheet;
  if (dope.dragging && ImGui::IsMouseReleased(0)) {
    dope.dragging = false;
    const double to = track.frame(ImGui::GetIO().MousePos.x);
    if (dope.selection && to != dope.selection->frame) {
      if (editor.moveKeys(dope.selection->joint, dope.selection->frame, to, dope.selection->param)) {
        dope.selection->frame = to;
      } else {
        context.session.setStatus("Cannot move the keys onto frame " + std::to_string(static_cast<int>(to)) + ": keys are there",
                                  true);
      }
    }
  }
  if (dope.selection && ImGui::IsWindowFocused() &&
      (context.ui.keys.pressed(GLFW_KEY_DELETE) || context.ui.keys.pressed(GLFW_KEY_BACKSPACE))) {
    editor.deleteKeys(dope.selection->joint, dope.selection->frame, dope.selection->param);
    dope.selection.reset();
  }
}

void runEulerFilter(Context& context, std::optional<JointIndex> joint) {
  const int changed = context.session.editor().filterEulerCurves(joint);
  context.session.setStatus(changed == 0 ? std::string("Filter Euler: the curves have no jumps or flips")
                                         : "Filter Euler: " + std::to_string(changed) + " keys changed");
}

// The right-click menu of a key column: interpolation, copy, go to, delete, the Euler filter.
void drawKeyMenu(Context& context) {
  if (!ImGui::BeginPopup("key")) return;
  editor::Editor& editor = context.session.editor();
  DopeSheetState& dope = context.ui.dopeSheet;
  if (dope.selection) {
    const auto [joint, param, frame] = *dope.selection;
    const Skeleton& skeleton = editor.skeleton();
    const std::string what = param ? editor::paramLabel(skeleton, *param) : joint ? skeleton.joint(*joint).name : "all keys";
    ImGui::TextDisabled("%s at frame %g", what.c_str(), frame);
    for (Interpolation interp : kAllInterpolations) {
      if (ImGui::MenuItem(std::string(toString(interp)).c_str())) editor.setKeyInterpolation(joint, frame, interp, param);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Copy")) editor.copyKeys(joint, frame, param);
    if (ImGui::MenuItem("Go to frame")) context.session.goToFrame(frame);
    if (ImGui::MenuItem("Delete")) {
      editor.deleteKeys(joint, frame, param);
      dope.selection.reset();
    }
    ImGui::Separator();
    // The Euler continuity filter, on the whole curves: this row's joint, or every joint.
    if (joint && ImGui::MenuItem(("Filter Euler: " + skeleton.joint(*joint).name).c_str())) runEulerFilter(context, joint);
    if (ImGui::MenuItem("Filter Euler: all joints")) runEulerFilter(context, std::nullopt);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Takes whole-turn jumps and flips out of rotation curves; the pose at every key stays");
  }
  ImGui::EndPopup();
}

}  // namespace

// The dope sheet: a summary row and one row per animated joint, a diamond per key column. Click
// selects a column, dragging moves it (whole frames), right-click edits it, Delete removes it.
void drawDopeSheet(Context& context, float height) {
  const editor::Editor& editor = context.session.editor();
  const std::vector<Row> rows = dopeSheetRows(editor, context.ui.dopeSheet.expanded);
  const float rowHeight = ImGui::GetTextLineHeightWithSpacing();
  const ImGuiWindowFlags flags = ImGui::GetIO().KeyCtrl ? ImGuiWindowFlags_NoScrollWithMouse : 0;  // ctrl+wheel zooms time
  ImGui::BeginChild("dopesheet", ImVec2(0, height), true, flags);
  const Track track{context.view.timeAxis};
  editor::TimeAxisPart& drawn = context.view.timeline.dopeSheet;
  const ImVec2 childLo = ImGui::GetWindowPos();
  drawn = {true, track.axis.x0(), track.axis.x1(), childLo.y, childLo.y + ImGui::GetWindowSize().y, {}};
  // Names in the gutter, keys on the axis: each clipped to its own side.
  const float gutterRight = track.axis.x0() - 4.0f;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const Row& row : rows) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::PushClipRect(ImVec2(childLo.x, origin.y), ImVec2(gutterRight, origin.y + rowHeight), true);
    drawRowName(context, row);
    ImGui::PopClipRect();
    draw->PushClipRect(ImVec2(track.axis.x0() - 8, childLo.y), ImVec2(track.axis.x1() + 8, drawn.bottom), true);
    drawRowKeys(context, row, track, origin.y + 0.5f * rowHeight, rowHeight, drawn);
    draw->PopClipRect();
    ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + rowHeight));
  }
  ImGui::Dummy(ImVec2(1, 1));
  handleColumnEdits(context, track);
  drawKeyMenu(context);
  ImGui::EndChild();
}

}  // namespace posekit::ui
