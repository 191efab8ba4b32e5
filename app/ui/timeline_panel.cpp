#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "ui/app_commands.hpp"
#include "ui/panels.hpp"

namespace posekit::ui {
namespace {

// The frame ruler: a scrubber over the playback range with a tick per key of the selection
// (or of every DOF when nothing is selected). Dragging it moves the playhead.
void drawScrubber(AppState& state) {
  editor::Editor& editor = state.editor;
  const Animation& animation = editor.animation();
  float frame = static_cast<float>(editor.frame());
  const float start = static_cast<float>(animation.start());
  const float end = static_cast<float>(std::max(animation.end(), animation.start() + 1.0));
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##frame", &frame, start, end, "frame %.0f", ImGuiSliderFlags_AlwaysClamp)) {
    stop(state);
    editor.setFrame(std::round(frame));
  }
  // Key markers over the slider.
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const float grab = ImGui::GetStyle().GrabMinSize;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (double key : editor.keyFrames(editor.selected())) {
    if (key < start || key > end) continue;
    const float t = static_cast<float>((key - start) / (end - start));
    const float x = lo.x + grab * 0.5f + t * (hi.x - lo.x - grab);
    draw->AddTriangleFilled(ImVec2(x - 4, hi.y), ImVec2(x + 4, hi.y), ImVec2(x, hi.y - 6), IM_COL32(255, 200, 60, 255));
  }
}

// The dope sheet: a summary row and one row per animated joint, a diamond per key column. Click
// selects a column, dragging moves it (whole frames), right-click edits it, Delete removes it.
void drawDopeSheet(AppState& state) {
  editor::Editor& editor = state.editor;
  const Animation& animation = editor.animation();
  const Skeleton& skeleton = editor.skeleton();
  const double start = animation.start();
  const double end = std::max(animation.end(), animation.start() + 1.0);

  std::vector<std::optional<JointIndex>> rows{std::nullopt};  // the summary row first
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (!editor.keyFrames(j).empty()) rows.emplace_back(j);
  }
  const float nameWidth = ImGui::GetFontSize() * 9.0f;
  const float rowHeight = ImGui::GetTextLineHeightWithSpacing();
  ImGui::BeginChild("dopesheet", ImVec2(0, 0), true);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float trackLeft = ImGui::GetCursorScreenPos().x + nameWidth;
  const float trackWidth = std::max(10.0f, ImGui::GetContentRegionAvail().x - nameWidth - 8.0f);
  const auto xOf = [&](double frame) { return trackLeft + static_cast<float>((frame - start) / (end - start)) * trackWidth; };
  const auto frameOf = [&](float x) { return std::round(start + (x - trackLeft) / trackWidth * (end - start)); };
  const ImGuiIO& io = ImGui::GetIO();

  // The playhead across every row.
  const float top = ImGui::GetCursorScreenPos().y;
  const float bottom = top + rowHeight * static_cast<float>(rows.size());
  draw->AddLine(ImVec2(xOf(editor.frame()), top), ImVec2(xOf(editor.frame()), bottom), IM_COL32(90, 160, 255, 200), 2.0f);

  for (const auto& row : rows) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const bool rowSelected = editor.selected() == row && row.has_value();
    ImGui::TextColored(rowSelected ? ImVec4(1.0f, 0.7f, 0.3f, 1.0f) : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%s",
                       row ? skeleton.joint(*row).name.c_str() : "all keys");
    const float y = origin.y + 0.5f * rowHeight;
    draw->AddLine(ImVec2(trackLeft, y), ImVec2(trackLeft + trackWidth, y), IM_COL32(128, 128, 128, 60));
    for (double frame : editor.keyFrames(row)) {
      if (frame < start || frame > end) continue;
      const bool selected = state.dopeSelection && state.dopeSelection->joint == row && state.dopeSelection->frame == frame;
      const float x = selected && state.dopeDragging ? xOf(frameOf(io.MousePos.x)) : xOf(frame);
      const float r = 0.3f * rowHeight;
      const ImU32 color = selected ? IM_COL32(255, 170, 40, 255) : IM_COL32(220, 220, 220, 255);
      draw->AddQuadFilled(ImVec2(x, y - r), ImVec2(x + r, y), ImVec2(x, y + r), ImVec2(x - r, y), color);
      // Hit test: the diamond's square, for clicks that start on it.
      const bool over = std::abs(io.MousePos.x - x) <= r + 2 && std::abs(io.MousePos.y - y) <= r + 2 && ImGui::IsWindowHovered();
      if (over && ImGui::IsMouseClicked(0)) {
        state.dopeSelection = AppState::DopeKey{row, frame};
        state.dopeDragging = true;
        if (row) editor.select(*row);
      }
      if (over && ImGui::IsMouseClicked(1)) {
        state.dopeSelection = AppState::DopeKey{row, frame};
        ImGui::OpenPopup("key");
      }
    }
    ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + rowHeight));
  }
  ImGui::Dummy(ImVec2(1, 1));

  if (state.dopeDragging && ImGui::IsMouseReleased(0)) {
    state.dopeDragging = false;
    const double to = frameOf(io.MousePos.x);
    if (state.dopeSelection && to != state.dopeSelection->frame) {
      if (editor.moveKeys(state.dopeSelection->joint, state.dopeSelection->frame, to)) {
        state.dopeSelection->frame = to;
      } else {
        setStatus(state, "Cannot move the keys onto frame " + std::to_string(static_cast<int>(to)) + ": keys are there", true);
      }
    }
  }
  if (state.dopeSelection && ImGui::IsWindowFocused() &&
      (ImGui::IsKeyPressed(GLFW_KEY_DELETE, false) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE, false))) {
    editor.deleteKeys(state.dopeSelection->joint, state.dopeSelection->frame);
    state.dopeSelection.reset();
  }
  if (ImGui::BeginPopup("key")) {
    if (state.dopeSelection) {
      const auto& [joint, frame] = *state.dopeSelection;
      ImGui::TextDisabled("%s at frame %g", joint ? skeleton.joint(*joint).name.c_str() : "all keys", frame);
      for (Interpolation interp : kAllInterpolations) {
        if (ImGui::MenuItem(std::string(toString(interp)).c_str())) editor.setKeyInterpolation(joint, frame, interp);
      }
      ImGui::Separator();
      if (ImGui::MenuItem("Copy")) editor.copyKeys(joint, frame);
      if (ImGui::MenuItem("Go to frame")) {
        stop(state);
        editor.setFrame(frame);
      }
      if (ImGui::MenuItem("Delete")) {
        editor.deleteKeys(joint, frame);
        state.dopeSelection.reset();
      }
    }
    ImGui::EndPopup();
  }
  ImGui::EndChild();
}

}  // namespace

void drawTimelinePanel(AppState& state, const Layout& layout) {
  editor::Editor& editor = state.editor;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + layout.leftWidth,
                                 viewport->Pos.y + viewport->Size.y - layout.statusHeight - layout.timelineHeight));
  ImGui::SetNextWindowSize(ImVec2(viewport->Size.x - layout.leftWidth - layout.rightWidth, layout.timelineHeight));
  ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoScrollbar);
  const Animation& animation = editor.animation();
  const auto keys = editor.keyFrames(editor.selected());

  if (ImGui::Button("|<")) {
    stop(state);
    editor.setFrame(keys.empty() ? animation.start() : keys.front());
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("First key (shift+left)");
  ImGui::SameLine();
  if (ImGui::Button("<")) {
    stop(state);
    editor.setFrame(std::round(editor.frame()) - 1);
  }
  ImGui::SameLine();
  if (ImGui::Button(state.playing ? "Pause" : "Play")) state.playing ? stop(state) : play(state);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button(">")) {
    stop(state);
    editor.setFrame(std::round(editor.frame()) + 1);
  }
  ImGui::SameLine();
  if (ImGui::Button(">|")) {
    stop(state);
    editor.setFrame(keys.empty() ? animation.end() : keys.back());
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Last key (shift+right)");
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &state.loop);
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  ImGui::BeginDisabled(!editor.selected());
  if (ImGui::Button("Key")) editor.keyJoint(*editor.selected());
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Key the selected joint (K or I)");
  ImGui::SameLine();
  if (ImGui::Button("Key all")) editor.keyAll();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Key every DOF (shift+K)");
  ImGui::SameLine();
  bool autoKey = editor.autoKey();
  if (ImGui::Checkbox("Auto-key", &autoKey)) editor.setAutoKey(autoKey);
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();

  // Range and rate: applied when the field is left, as one undo step each.
  int range[2] = {static_cast<int>(animation.start()), static_cast<int>(animation.end())};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
  ImGui::InputInt2("start/end", range);
  if (ImGui::IsItemDeactivatedAfterEdit() && range[0] <= range[1]) editor.setRange(range[0], range[1]);
  ImGui::SameLine();
  double fps = animation.fps();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 4);
  ImGui::InputDouble("fps", &fps, 0.0, 0.0, "%g");
  if (ImGui::IsItemDeactivatedAfterEdit() && fps > 0) editor.setFps(fps);
  ImGui::SameLine();
  ImGui::Text("%d channels", static_cast<int>(animation.channels().size()));
  ImGui::SameLine();
  ImGui::Checkbox("Dope sheet", &state.dopeSheet);
  if (state.dopeSheet) {
    ImGui::SameLine();
    if (ImGui::Button("Paste keys here") && !editor.pasteKeys(std::round(editor.frame()))) {
      setStatus(state, "No keys copied: right-click a key in the dope sheet and choose Copy", true);
    }
  }

  drawScrubber(state);
  if (state.dopeSheet) drawDopeSheet(state);
  ImGui::End();
}

void handleTimelineShortcuts(AppState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || io.WantCaptureKeyboard) return;
  editor::Editor& editor = state.editor;
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const auto keys = editor.keyFrames(editor.selected());
  if (pressed(GLFW_KEY_SPACE)) state.playing ? stop(state) : play(state);
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT, true)) {
    stop(state);
    editor.setFrame(io.KeyShift ? (keys.empty() ? editor.animation().start() : keys.front()) : std::round(editor.frame()) - 1);
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT, true)) {
    stop(state);
    editor.setFrame(io.KeyShift ? (keys.empty() ? editor.animation().end() : keys.back()) : std::round(editor.frame()) + 1);
  }
  if (!io.KeyCtrl && (pressed(GLFW_KEY_K) || pressed(GLFW_KEY_I))) {
    if (io.KeyShift) editor.keyAll();
    else if (editor.selected()) editor.keyJoint(*editor.selected());
  }
}

}  // namespace posekit::ui
