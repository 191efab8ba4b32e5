#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {

float timeGutterWidth() { return ImGui::GetFontSize() * 11.0f; }

namespace {

// The frame ruler on the shared time axis: frame numbers by the axis's tick step (smaller ticks
// between them), the frames outside the playback range shaded, a tick per key of the selection
// (or of every DOF when nothing is selected) and the playhead's frame. A click or drag moves the
// playhead, on whole frames. The gutter at the left shows the current frame.
void drawRuler(Context& context) {
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  const Animation& animation = editor.animation();
  editor::TimeAxis& axis = context.view.timeAxis;
  editor::TimeAxisPart& drawn = context.view.timeline.ruler;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float height = ImGui::GetTextLineHeight() * 1.6f;

  ImGui::TextDisabled("frame %g", editor.frame());
  ImGui::SetCursorScreenPos(ImVec2(axis.x0(), origin.y));
  ImGui::InvisibleButton("ruler", ImVec2(std::max(1.0f, axis.x1() - axis.x0()), height));
  const bool active = ImGui::IsItemActive();
  if (active) {
    const double frame = std::round(axis.xToFrame(ImGui::GetIO().MousePos.x));
    if (frame != editor.frame() || session.playing()) session.goToFrame(frame);
  }
  context.ui.timeline.scrubbing = active;
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + height + ImGui::GetStyle().ItemSpacing.y));

  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float top = origin.y, bottom = origin.y + height;
  draw->PushClipRect(ImVec2(axis.x0(), top), ImVec2(axis.x1(), bottom), true);
  draw->AddRectFilled(ImVec2(axis.x0(), top), ImVec2(axis.x1(), bottom), theme::kRulerBackground);
  const float startX = axis.frameToX(animation.start()), endX = axis.frameToX(animation.end());
  if (startX > axis.x0()) draw->AddRectFilled(ImVec2(axis.x0(), top), ImVec2(startX, bottom), theme::kOutsideRange);
  if (endX < axis.x1()) draw->AddRectFilled(ImVec2(endX, top), ImVec2(axis.x1(), bottom), theme::kOutsideRange);

  // Labels at least five digits' width apart; minor ticks between them where they have room.
  const double step = axis.tickStep(ImGui::CalcTextSize("00000").x + 6.0f);
  context.view.timeline.tickStep = step;
  const double leading = std::round(step / std::pow(10.0, std::floor(std::log10(step) + 1e-9)));  // 1, 2 or 5
  const double minor = step / (leading == 2.0 ? 2.0 : 5.0);
  if (minor >= 1.0 && minor * axis.pixelsPerFrame() >= 4.0) {
    for (double f = std::ceil(axis.f0() / minor) * minor; f <= axis.f1(); f += minor) {
      const float x = std::round(axis.frameToX(f));
      draw->AddLine(ImVec2(x, bottom - 4), ImVec2(x, bottom), theme::rulerTick());
    }
  }
  char label[32];
  for (double f = std::ceil(axis.f0() / step) * step; f <= axis.f1(); f += step) {
    const float x = std::round(axis.frameToX(f));
    draw->AddLine(ImVec2(x, bottom - 9), ImVec2(x, bottom), theme::rulerTick());
    std::snprintf(label, sizeof label, "%.0f", f + 0.0);  // + 0.0: no "-0"
    // A label the right edge would cut ("3" of 300) is left out; its tick stays.
    if (x + 3 + ImGui::CalcTextSize(label).x <= axis.x1()) draw->AddText(ImVec2(x + 3, top + 1), theme::rulerLabel(), label);
  }
  drawn = {true, axis.x0(), axis.x1(), top, bottom, {}};
  for (double key : editor.keyFrames(editor.selected())) {
    if (key < axis.f0() || key > axis.f1()) continue;
    const float x = axis.frameToX(key);
    draw->AddTriangleFilled(ImVec2(x - 4, bottom), ImVec2(x + 4, bottom), ImVec2(x, bottom - 6), theme::kKeyMarker);
    drawn.keys.push_back({key, x, bottom - 3});
  }
  draw->PopClipRect();
}

// Zoom (the wheel over the ruler or the curve view, ctrl+wheel over any of them), pan (middle
// drag) and follow (the playhead kept in view during playback and when it jumps) of the shared time axis;
// `top` is the ruler's top edge, the key areas lie below it. Home anywhere over the timeline
// but the curve view (which frames its curves) frames the playback range.
void handleTimeAxisInput(Context& context, float top) {
  const ImGuiIO& io = ImGui::GetIO();
  editor::TimeAxis& axis = context.view.timeAxis;
  TimelineState& state = context.ui.timeline;
  const editor::TimelineDrawn& drawn = context.view.timeline;
  const bool overWindow = ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows | ImGuiHoveredFlags_AllowWhenBlockedByActiveItem);
  const auto inside = [&](const editor::TimeAxisPart& part) {
    return part.shown && io.MousePos.y >= part.top && io.MousePos.y <= part.bottom;
  };
  const bool overAxis = overWindow && io.MousePos.y >= top;
  const bool overRuler = overAxis && inside(drawn.ruler);
  state.hovered = overWindow;
  state.curvesHovered = overAxis && inside(drawn.curves);
  if (io.MouseWheel != 0.0f && ((overRuler || state.curvesHovered) || (overAxis && io.KeyCtrl))) {
    // Over the gutter: about the axis's left end, not a frame off to its left.
    axis.zoomAbout(std::clamp(io.MousePos.x, axis.x0(), axis.x1()), std::pow(theme::kTimeZoomPerWheelStep, io.MouseWheel));
  }
  // The pan from where the press found the axis, by the cursor's travel since (not summed
  // frame deltas, which drop motion between frames).
  if (overAxis && ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
    state.panning = true;
    state.panFrom = io.MousePos.x;
    state.panFromY = io.MousePos.y;
    state.panOverCurves = state.curvesHovered;
    state.panFrames = {axis.f0(), axis.f1()};
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle)) state.panning = false;
  if (state.panning) {
    axis.setFrames(state.panFrames.first, state.panFrames.second);
    axis.pan(io.MousePos.x - state.panFrom);
  }
  // Follow: during playback, and when the playhead jumps (the arrows, first / last key, a script),
  // but not while the ruler drags it (it is under the cursor).
  const double frame = context.session.editor().frame();
  if ((context.session.playing() || state.lastFrame != frame) && !state.scrubbing) axis.follow(frame);
  state.lastFrame = frame;
  if (overWindow && !state.curvesHovered && !io.WantTextInput && context.ui.keys.pressed(GLFW_KEY_HOME)) {
    const Animation& animation = context.session.editor().animation();
    axis.frameRange(animation.start(), animation.end());
  }
}

// The playhead: one line from the ruler's top through the dope sheet and the curve view, in
// `over`, the draw list of the timeline's last part (child windows draw after their parent, and
// popups after them all), clipped to the timeline window's axis columns.
void drawPlayhead(Context& context, ImDrawList* over) {
  const editor::TimeAxis& axis = context.view.timeAxis;
  editor::TimelineDrawn& drawn = context.view.timeline;
  const double frame = context.session.editor().frame();
  drawn.playheadShown = frame >= axis.f0() && frame <= axis.f1();
  if (!drawn.playheadShown) return;
  const float x = axis.frameToX(frame);
  float bottom = drawn.ruler.bottom;
  if (drawn.dopeSheet.shown) bottom = std::max(bottom, drawn.dopeSheet.bottom);
  if (drawn.curves.shown) bottom = std::max(bottom, drawn.curves.bottom);
  drawn.playheadX = x;
  drawn.playheadTop = drawn.ruler.top;
  drawn.playheadBottom = bottom;
  const ImVec2 lo = ImGui::GetWindowPos();
  const ImVec2 hi(lo.x + ImGui::GetWindowSize().x, lo.y + ImGui::GetWindowSize().y);
  over->PushClipRect(ImVec2(std::max(lo.x, axis.x0() - 6), lo.y), ImVec2(std::min(hi.x, axis.x1() + 6), hi.y), false);
  // A filled rectangle rather than a line: no antialiased fringe, the same two pixels all the way down.
  over->AddRectFilled(ImVec2(x - 1.0f, drawn.ruler.top), ImVec2(x + 1.0f, bottom), theme::kPlayhead);
  over->AddTriangleFilled(ImVec2(x - 5, drawn.ruler.top), ImVec2(x + 5, drawn.ruler.top), ImVec2(x, drawn.ruler.top + 6),
                          theme::kPlayhead);
  over->PopClipRect();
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
                                        ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                        ImGuiWindowFlags_NoScrollWithMouse);
  const Animation& animation = editor.animation();
  const auto keys = [&] { return editor.keyFrames(editor.selected()); };  // only on a click

  if (ImGui::Button("|<")) {
    const auto frames = keys();
    session.goToFrame(frames.empty() ? animation.start() : frames.front());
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
    const auto frames = keys();
    session.goToFrame(frames.empty() ? animation.end() : frames.back());
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Last key (shift+right)");
  ImGui::SameLine();
  bool loop = session.loop();
  if (ImGui::Checkbox("Loop", &loop)) session.setLoop(loop);
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  ImGui::SameLine();
  ImGui::BeginDisabled(!editor.selected());
  if (ImGui::Button("Key")) editor.keySelection();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Key the selected joints (K or I)");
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

  // The shared time axis: from the gutter's right edge to the window's, less room for a scrollbar.
  editor::TimeAxis& axis = context.view.timeAxis;
  const float left = ImGui::GetCursorScreenPos().x;
  axis.setPixels(left + timeGutterWidth(),
                 left + ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ScrollbarSize - ImGui::GetStyle().WindowPadding.x);
  const std::pair<double, double> playback{animation.start(), animation.end()};
  if (context.ui.timeline.framedRange != playback) {  // the first frame, a new animation or range
    axis.frameRange(playback.first, playback.second);
    context.ui.timeline.framedRange = playback;
  }
  handleTimeAxisInput(context, ImGui::GetCursorScreenPos().y);  // on where the parts were last frame
  context.view.timeline = {};
  drawRuler(context);
  ImDrawList* last = ImGui::GetWindowDrawList();
  if (context.view.showKeys) {
    // The keys area starts under its splitter, however tall the timeline above was dragged.
    const float keysTop = viewport->Pos.y + layout.rects.keys.y;
    if (ImGui::GetCursorScreenPos().y < keysTop) ImGui::SetCursorScreenPos(ImVec2(ImGui::GetCursorScreenPos().x, keysTop));
    // The dope sheet above the curve view, both on the ruler's axis.
    const float avail = ImGui::GetContentRegionAvail().y;
    drawDopeSheet(context, std::max(ImGui::GetTextLineHeightWithSpacing() * 2.5f, std::floor(avail * 0.4f)));
    last = drawCurveView(context);
  }
  drawPlayhead(context, last);
  ImGui::End();
}

void handleTimelineShortcuts(Context& context) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || io.WantCaptureKeyboard) return;
  editor::Session& session = context.session;
  editor::Editor& editor = session.editor();
  const KeyPresses& presses = context.ui.keys;  // with the modifiers held as each key went down
  const auto keys = [&] { return editor.keyFrames(editor.selected()); };  // only when a key asks for them
  for (int i = presses.count(GLFW_KEY_SPACE); i > 0; --i) session.togglePlay(editor::Clock::now());
  // The arrows step once per press and per auto-repeat; with shift, to the first / last key.
  if (presses.count(GLFW_KEY_LEFT, kModShift, 0, true) > 0) {
    const auto frames = keys();
    session.goToFrame(frames.empty() ? editor.animation().start() : frames.front());
  }
  if (const int steps = presses.count(GLFW_KEY_LEFT, 0, kModShift, true)) session.goToFrame(std::round(editor.frame()) - steps);
  if (presses.count(GLFW_KEY_RIGHT, kModShift, 0, true) > 0) {
    const auto frames = keys();
    session.goToFrame(frames.empty() ? editor.animation().end() : frames.back());
  }
  if (const int steps = presses.count(GLFW_KEY_RIGHT, 0, kModShift, true)) session.goToFrame(std::round(editor.frame()) + steps);
  if (presses.pressed(GLFW_KEY_K, kModShift, kModCtrl) || presses.pressed(GLFW_KEY_I, kModShift, kModCtrl)) editor.keyAll();
  if ((presses.pressed(GLFW_KEY_K, 0, kModCtrl | kModShift) || presses.pressed(GLFW_KEY_I, 0, kModCtrl | kModShift)) &&
      editor.selected()) {
    editor.keySelection();  // every selected joint
  }
}

}  // namespace posekit::ui
