#include <algorithm>
#include <cmath>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

// The frame ruler: a scrubber over the playback range with a tick per key of the selection
// (or of every DOF when nothing is selected). Dragging it moves the playhead.
void drawScrubber(editor::Session& session) {
  editor::Editor& editor = session.editor();
  const Animation& animation = editor.animation();
  float frame = static_cast<float>(editor.frame());
  const float start = static_cast<float>(animation.start());
  const float end = static_cast<float>(std::max(animation.end(), animation.start() + 1.0));
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##frame", &frame, start, end, "frame %.0f", ImGuiSliderFlags_AlwaysClamp)) {
    session.goToFrame(std::round(frame));
  }
  // Key markers over the slider.
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const float grab = ImGui::GetStyle().GrabMinSize;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (double key : editor.keyFrames(editor.selected())) {
    if (key < start || key > end) continue;
    const float t = static_cast<float>((key - start) / (end - start));
    const float x = lo.x + grab * 0.5f + t * (hi.x - lo.x - grab);
    draw->AddTriangleFilled(ImVec2(x - 4, hi.y), ImVec2(x + 4, hi.y), ImVec2(x, hi.y - 6), theme::kKeyMarker);
  }
}

}  // namespace

void drawTimelinePanel(Context& context, const Layout& layout) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  // One window over the timeline, the keys splitter and the keys area (layout.rects); kept
  // behind the splitter bars when focused, so the keys splitter over it stays pressable.
  const editor::PanelRect& rect = layout.rects.timeline;
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + rect.x, viewport->Pos.y + rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, std::max(rect.height, layout.rects.keys.bottom() - rect.y)));
  ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  const Animation& animation = editor.animation();
  const auto keys = editor.keyFrames(editor.selected());

  if (ImGui::Button("|<")) {
    session.goToFrame(keys.empty() ? animation.start() : keys.front());
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("First key (shift+left)");
  ImGui::SameLine();
  if (ImGui::Button("<")) {
    session.goToFrame(std::round(editor.frame()) - 1);
  }
  ImGui::SameLine();
  if (ImGui::Button(session.playing() ? "Pause" : "Play")) session.togglePlay(editor::Clock::now());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button(">")) {
    session.goToFrame(std::round(editor.frame()) + 1);
  }
  ImGui::SameLine();
  if (ImGui::Button(">|")) {
    session.goToFrame(keys.empty() ? animation.end() : keys.back());
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Last key (shift+right)");
  ImGui::SameLine();
  bool loop = session.loop();
  if (ImGui::Checkbox("Loop", &loop)) session.setLoop(loop);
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
  ImGui::Checkbox("Keys", &context.view.showKeys);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the dope sheet and the curve view");
  if (context.view.showKeys) {
    ImGui::SameLine();
    if (ImGui::Button("Paste keys here") && !editor.pasteKeys(std::round(editor.frame()))) {
      session.setStatus("No keys copied: right-click a key in the dope sheet and choose Copy", true);
    }
  }

  drawScrubber(session);
  // The keys area starts under its splitter, however tall the timeline above was dragged.
  if (context.view.showKeys) {
    const float keysTop = viewport->Pos.y + layout.rects.keys.y;
    if (ImGui::GetCursorScreenPos().y < keysTop) ImGui::SetCursorScreenPos(ImVec2(ImGui::GetCursorScreenPos().x, keysTop));
  }
  if (context.view.showKeys && ImGui::BeginTabBar("keys")) {
    if (ImGui::BeginTabItem("Dope sheet")) {
      drawDopeSheet(context);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Curves")) {
      drawCurveView(context);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void handleTimelineShortcuts(Context& context) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || io.WantCaptureKeyboard) return;
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  const KeyPresses& presses = context.ui.keys;  // with the modifiers held as each key went down
  const auto keys = editor.keyFrames(editor.selected());
  for (int i = presses.count(GLFW_KEY_SPACE); i > 0; --i) session.togglePlay(editor::Clock::now());
  // The arrows step once per press and per auto-repeat; with shift, to the first / last key.
  if (presses.count(GLFW_KEY_LEFT, kModShift, 0, true) > 0) session.goToFrame(keys.empty() ? editor.animation().start() : keys.front());
  if (const int steps = presses.count(GLFW_KEY_LEFT, 0, kModShift, true)) session.goToFrame(std::round(editor.frame()) - steps);
  if (presses.count(GLFW_KEY_RIGHT, kModShift, 0, true) > 0) session.goToFrame(keys.empty() ? editor.animation().end() : keys.back());
  if (const int steps = presses.count(GLFW_KEY_RIGHT, 0, kModShift, true)) session.goToFrame(std::round(editor.frame()) + steps);
  if (presses.pressed(GLFW_KEY_K, kModShift, kModCtrl) || presses.pressed(GLFW_KEY_I, kModShift, kModCtrl)) editor.keyAll();
  if ((presses.pressed(GLFW_KEY_K, 0, kModCtrl | kModShift) || presses.pressed(GLFW_KEY_I, 0, kModCtrl | kModShift)) &&
      editor.selected()) {
    editor.keyJoint(*editor.selected());
  }
}

}  // namespace posekit::ui
