#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "posekit/math/conventions.hpp"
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

  // The summary row, then each animated joint, opened into its animated DOFs when expanded.
  struct Row {
    std::optional<JointIndex> joint;
    std::optional<int> param;
  };
  std::vector<Row> rows{{std::nullopt, std::nullopt}};
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (editor.keyFrames(j).empty()) continue;
    rows.push_back({j, std::nullopt});
    if (std::find(state.dopeExpanded.begin(), state.dopeExpanded.end(), j) == state.dopeExpanded.end()) continue;
    const JointDesc& desc = skeleton.joint(j);
    for (int p = 0; p < desc.paramCount(); ++p) {
      if (animation.curve(desc.firstParam + p)) rows.push_back({j, desc.firstParam + p});
    }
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

  for (const Row& row : rows) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const bool rowSelected = row.joint && !row.param && editor.selected() == row.joint;
    if (row.joint && !row.param) {
      // A joint row: a button opens or closes its DOF rows.
      auto& open = state.dopeExpanded;
      const auto at = std::find(open.begin(), open.end(), *row.joint);
      ImGui::PushID(*row.joint);
      if (ImGui::SmallButton(at == open.end() ? "+" : "-")) {
        if (at == open.end()) open.push_back(*row.joint);
        else open.erase(at);
      }
      ImGui::PopID();
      ImGui::SameLine();
    }
    const std::string name = row.param ? "    " + std::string(skeleton.joint(*row.joint).paramName(*row.param - skeleton.joint(*row.joint).firstParam))
                             : row.joint ? skeleton.joint(*row.joint).name
                                         : "all keys";
    ImGui::TextColored(rowSelected ? ImVec4(1.0f, 0.7f, 0.3f, 1.0f) : ImGui::GetStyleColorVec4(ImGuiCol_Text), "%s", name.c_str());
    const float y = origin.y + 0.5f * rowHeight;
    draw->AddLine(ImVec2(trackLeft, y), ImVec2(trackLeft + trackWidth, y), IM_COL32(128, 128, 128, 60));
    for (double frame : editor.keyFrames(row.joint, row.param)) {
      if (frame < start || frame > end) continue;
      const bool selected = state.dopeSelection && state.dopeSelection->joint == row.joint &&
                            state.dopeSelection->param == row.param && state.dopeSelection->frame == frame;
      const float x = selected && state.dopeDragging ? xOf(frameOf(io.MousePos.x)) : xOf(frame);
      const float r = (row.param ? 0.22f : 0.3f) * rowHeight;
      const ImU32 color = selected ? IM_COL32(255, 170, 40, 255) : IM_COL32(220, 220, 220, 255);
      draw->AddQuadFilled(ImVec2(x, y - r), ImVec2(x + r, y), ImVec2(x, y + r), ImVec2(x - r, y), color);
      // Hit test: the diamond's square, for clicks that start on it.
      const bool over = std::abs(io.MousePos.x - x) <= r + 2 && std::abs(io.MousePos.y - y) <= r + 2 && ImGui::IsWindowHovered();
      if (over && ImGui::IsMouseClicked(0)) {
        state.dopeSelection = AppState::DopeKey{row.joint, row.param, frame};
        state.dopeDragging = true;
        if (row.joint) editor.select(*row.joint);
      }
      if (over && ImGui::IsMouseClicked(1)) {
        state.dopeSelection = AppState::DopeKey{row.joint, row.param, frame};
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
      if (editor.moveKeys(state.dopeSelection->joint, state.dopeSelection->frame, to, state.dopeSelection->param)) {
        state.dopeSelection->frame = to;
      } else {
        setStatus(state, "Cannot move the keys onto frame " + std::to_string(static_cast<int>(to)) + ": keys are there", true);
      }
    }
  }
  if (state.dopeSelection && ImGui::IsWindowFocused() &&
      (ImGui::IsKeyPressed(GLFW_KEY_DELETE, false) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE, false))) {
    editor.deleteKeys(state.dopeSelection->joint, state.dopeSelection->frame, state.dopeSelection->param);
    state.dopeSelection.reset();
  }
  if (ImGui::BeginPopup("key")) {
    if (state.dopeSelection) {
      const auto [joint, param, frame] = *state.dopeSelection;
      const std::string what = param ? editor::paramLabel(skeleton, *param) : joint ? skeleton.joint(*joint).name : "all keys";
      ImGui::TextDisabled("%s at frame %g", what.c_str(), frame);
      for (Interpolation interp : kAllInterpolations) {
        if (ImGui::MenuItem(std::string(toString(interp)).c_str())) editor.setKeyInterpolation(joint, frame, interp, param);
      }
      ImGui::Separator();
      if (ImGui::MenuItem("Copy")) editor.copyKeys(joint, frame, param);
      if (ImGui::MenuItem("Go to frame")) {
        stop(state);
        editor.setFrame(frame);
      }
      if (ImGui::MenuItem("Delete")) {
        editor.deleteKeys(joint, frame, param);
        state.dopeSelection.reset();
      }
    }
    ImGui::EndPopup();
  }
  ImGui::EndChild();
}

// The curve view for one DOF of the selected joint: the curve over the playback range (angles in
// degrees), its keys and, for Bezier segments, their handles. Drag a key to move it in frame and
// value, drag a handle to shape the segment, pick a key's interpolation; each drag is one undo
// step, applied when the mouse is released.
void drawCurveView(AppState& state) {
  editor::Editor& editor = state.editor;
  const Skeleton& skeleton = editor.skeleton();
  if (!editor.selected()) {
    ImGui::TextDisabled("Select a joint to see its curves.");
    return;
  }
  const JointDesc& joint = skeleton.joint(*editor.selected());
  if (joint.paramCount() == 0) {
    ImGui::TextDisabled("%s is fixed: it has no curves.", joint.name.c_str());
    return;
  }
  if (!state.curveParam || skeleton.jointOfParam(*state.curveParam) != *editor.selected()) {
    state.curveParam = joint.firstParam;
    state.curveKey.reset();
  }
  const int param = *state.curveParam;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::BeginCombo("DOF", std::string(joint.paramName(param - joint.firstParam)).c_str())) {
    for (int p = 0; p < joint.paramCount(); ++p) {
      const bool animated = editor.animation().curve(joint.firstParam + p) != nullptr;
      const std::string label = std::string(joint.paramName(p)) + (animated ? "" : " (no keys)");
      if (ImGui::Selectable(label.c_str(), joint.firstParam + p == param)) {
        state.curveParam = joint.firstParam + p;
        state.curveKey.reset();
      }
    }
    ImGui::EndCombo();
  }
  const Curve* curve = editor.animation().curve(param);
  if (!curve) {
    ImGui::SameLine();
    ImGui::TextDisabled("no keys: press K to key %s", joint.name.c_str());
    return;
  }
  const bool angle = joint.paramKind(param - joint.firstParam) == ParamKind::Angle;
  const float unit = angle ? static_cast<float>(180.0 / kPi) : 1.0f;  // shown in degrees or metres
  if (state.curveKey && *state.curveKey >= curve->keys().size()) state.curveKey.reset();
  if (state.curveKey) {
    Key key = curve->keys()[*state.curveKey];
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    int interp = static_cast<int>(key.interp);
    const char* names[] = {"step", "linear", "cubic", "bezier"};
    if (ImGui::Combo("interpolation", &interp, names, 4)) {
      key.interp = static_cast<Interpolation>(interp);
      editor.setKey(param, *state.curveKey, key);
    }
    ImGui::SameLine();
    ImGui::Text("key at %g: %.3f %s", key.frame, key.value * unit, angle ? "deg" : "m");
  }

  const Animation& animation = editor.animation();
  const double f0 = std::min(animation.start(), curve->firstFrame());
  const double f1 = std::max({animation.end(), curve->lastFrame(), f0 + 1.0});
  ImGui::BeginChild("curve", ImVec2(0, 0), true);
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 size(std::max(20.0f, ImGui::GetContentRegionAvail().x), std::max(20.0f, ImGui::GetContentRegionAvail().y));
  ImGui::InvisibleButton("canvas", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* draw = ImGui::GetWindowDrawList();

  // Value range: the curve's samples and its handles, padded.
  float v0 = curve->keys()[0].value, v1 = v0;
  const int samples = static_cast<int>(size.x / 2);
  for (int i = 0; i <= samples; ++i) {
    const float v = curve->evaluate(f0 + (f1 - f0) * i / samples);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  for (const Key& key : curve->keys()) {
    v0 = std::min({v0, key.value + key.in.value, key.value + key.out.value});
    v1 = std::max({v1, key.value + key.in.value, key.value + key.out.value});
  }
  const float pad = std::max(0.05f * (v1 - v0), 1e-3f);
  v0 -= pad;
  v1 += pad;
  const auto toScreen = [&](double frame, float value) {
    return ImVec2(lo.x + static_cast<float>((frame - f0) / (f1 - f0)) * size.x, lo.y + (v1 - value) / (v1 - v0) * size.y);
  };
  const auto fromScreen = [&](ImVec2 p) {
    return std::pair(f0 + (p.x - lo.x) / size.x * (f1 - f0), v1 - (p.y - lo.y) / size.y * (v1 - v0));
  };

  // Zero line, playhead, the curve.
  if (v0 < 0 && v1 > 0) draw->AddLine(toScreen(f0, 0), toScreen(f1, 0), IM_COL32(128, 128, 128, 80));
  draw->AddLine(toScreen(editor.frame(), v0), toScreen(editor.frame(), v1), IM_COL32(90, 160, 255, 200), 2.0f);
  ImVec2 previous = toScreen(f0, curve->evaluate(f0));
  for (int i = 1; i <= samples; ++i) {
    const double f = f0 + (f1 - f0) * i / samples;
    const ImVec2 point = toScreen(f, curve->evaluate(f));
    draw->AddLine(previous, point, IM_COL32(240, 200, 80, 255), 1.5f);
    previous = point;
  }

  // Keys and handles; what the mouse grabs.
  const ImGuiIO& io = ImGui::GetIO();
  const auto near = [&](ImVec2 p) { return std::abs(io.MousePos.x - p.x) <= 6 && std::abs(io.MousePos.y - p.y) <= 6; };
  const auto keys = curve->keys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Key& key = keys[k];
    const bool selected = state.curveKey == k;
    const ImVec2 at = toScreen(key.frame, key.value);
    const bool bezierOut = key.interp == Interpolation::Bezier && k + 1 < keys.size();
    const bool bezierIn = k > 0 && keys[k - 1].interp == Interpolation::Bezier;
    if (selected && bezierIn) {
      const ImVec2 h = toScreen(key.frame + key.in.frame, key.value + key.in.value);
      draw->AddLine(at, h, IM_COL32(200, 200, 200, 160));
      draw->AddCircleFilled(h, 4, IM_COL32(200, 200, 255, 255));
      if (hovered && near(h) && ImGui::IsMouseClicked(0)) state.curveDrag = 2;
    }
    if (selected && bezierOut) {
      const ImVec2 h = toScreen(key.frame + key.out.frame, key.value + key.out.value);
      draw->AddLine(at, h, IM_COL32(200, 200, 200, 160));
      draw->AddCircleFilled(h, 4, IM_COL32(200, 200, 255, 255));
      if (hovered && near(h) && ImGui::IsMouseClicked(0)) state.curveDrag = 3;
    }
    draw->AddCircleFilled(at, selected ? 5.0f : 4.0f, selected ? IM_COL32(255, 170, 40, 255) : IM_COL32(230, 230, 230, 255));
    if (hovered && near(at) && ImGui::IsMouseClicked(0) && state.curveDrag == 0) {
      state.curveKey = k;
      state.curveDrag = 1;
    }
  }
  if (hovered && ImGui::IsMouseClicked(0) && state.curveDrag == 0) state.curveKey.reset();

  // While dragging, show where it goes; on release, one edit.
  if (state.curveDrag != 0 && state.curveKey) {
    const auto [frame, value] = fromScreen(io.MousePos);
    Key key = keys[*state.curveKey];
    if (state.curveDrag == 1) {
      key.frame = std::round(frame);
      key.value = static_cast<float>(value);
    } else if (state.curveDrag == 2) {
      key.in = Handle{std::min(0.0, frame - key.frame), static_cast<float>(value) - key.value};
    } else {
      key.out = Handle{std::max(0.0, frame - key.frame), static_cast<float>(value) - key.value};
    }
    draw->AddCircle(toScreen(state.curveDrag == 1 ? key.frame : frame, static_cast<float>(state.curveDrag == 1 ? key.value : value)),
                    7.0f, IM_COL32(255, 255, 255, 255));
    if (ImGui::IsMouseReleased(0)) {
      if (!editor.setKey(param, *state.curveKey, key) && state.curveDrag == 1 && key.frame != keys[*state.curveKey].frame) {
        setStatus(state, "Another key is on frame " + std::to_string(static_cast<int>(key.frame)), true);
      }
      // The key may have moved in the list: find it again by its frame.
      const Curve* now = editor.animation().curve(param);
      for (std::size_t k = 0; now && k < now->keys().size(); ++k) {
        if (now->keys()[k].frame == key.frame) state.curveKey = k;
      }
      state.curveDrag = 0;
    }
  } else if (ImGui::IsMouseReleased(0)) {
    state.curveDrag = 0;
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
  ImGui::Checkbox("Keys", &state.dopeSheet);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the dope sheet and the curve view");
  if (state.dopeSheet) {
    ImGui::SameLine();
    if (ImGui::Button("Paste keys here") && !editor.pasteKeys(std::round(editor.frame()))) {
      setStatus(state, "No keys copied: right-click a key in the dope sheet and choose Copy", true);
    }
  }

  drawScrubber(state);
  if (state.dopeSheet && ImGui::BeginTabBar("keys")) {
    if (ImGui::BeginTabItem("Dope sheet")) {
      drawDopeSheet(state);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Curves")) {
      drawCurveView(state);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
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
