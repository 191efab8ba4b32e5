#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "posekit/math/conventions.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

constexpr std::size_t kMaxProbedKeys = 2000;  // key marks the probe hears of, per part
const ImU32 kSampledBand = IM_COL32(220, 220, 220, 70);  // a sampled curve's frames (a key per frame)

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
  // Sampled curves (a value every frame, BVH) show as a band over their frames, not a diamond
  // per frame; the diamonds at its ends are keys like any other (editing one converts the curve).
  if (const auto band = editor.sampledRange(row.joint, row.param)) {
    const float h = (row.param ? 0.16f : 0.22f) * rowHeight;
    const float x0 = std::max(track.x(band->first), track.axis.x0() - 8), x1 = std::min(track.x(band->second), track.axis.x1() + 8);
    if (x1 >= x0) draw->AddRectFilled(ImVec2(x0, y - h), ImVec2(x1, y + h), kSampledBand, 2.0f);
  }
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

// The key menu's sampled-curve items: convert this row's joint's (or every) sampled curve to a
// key per frame, or to as few keys as keep within a tolerance in degrees (metres for translations).
void drawSampledMenu(Context& context, std::optional<JointIndex> joint) {
  editor::Editor& editor = context.session.editor();
  if (!editor.sampledRange()) return;
  ImGui::Separator();
  float& toleranceDegrees = context.ui.dopeSheet.reduceDegrees;
  float& toleranceMillimetres = context.ui.dopeSheet.reduceMillimetres;
  std::vector<JointIndex> joints;
  if (joint && editor.sampledRange(joint)) joints.push_back(*joint);  // the UI's single selection
  const std::string what = editor.jointsLabel(joints);
  const auto report = [&](int curves, const char* verb) {
    context.session.setStatus(std::string(verb) + " " + std::to_string(curves) + " sampled curves");
  };
  if (ImGui::MenuItem(("Convert to keys: " + what).c_str())) report(editor.convertSampledCurves(joints), "Converted");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A Linear key per frame of each sampled curve (as editing a key does)");
  ImGui::SetNextItemWidth(80.0f);
  ImGui::InputFloat("deg##reduce", &toleranceDegrees, 0.0f, 0.0f, "%.3f");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80.0f);
  ImGui::InputFloat("mm##reduce", &toleranceMillimetres, 0.0f, 0.0f, "%.2f");
  toleranceDegrees = std::max(toleranceDegrees, 0.0f);
  toleranceMillimetres = std::max(toleranceMillimetres, 0.0f);
  if (ImGui::MenuItem(("Reduce keys: " + what).c_str())) {
    const editor::Editor::KeyTolerance tolerance{degreesToRadians(toleranceDegrees), toleranceMillimetres * 0.001f};
    report(editor.convertSampledCurves(joints, tolerance), "Reduced");
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("As few Linear keys as keep every frame within the tolerance");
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
    drawSampledMenu(context, joint);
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
