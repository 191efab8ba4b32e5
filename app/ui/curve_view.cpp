#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "posekit/math/conventions.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

constexpr std::size_t kMaxProbedKeys = 2000;  // key marks the probe hears of
constexpr float kPickPixels = 6.0f;           // how near a press must be to a key or handle
constexpr float kDeadZonePixels = 3.0f;       // a key drag's sideways wobble that moves no frames

// One curve on show: its DOF, how its values are shown (degrees or metres, or scaled to 0..1
// between its lowest and highest value when normalized) and how it is drawn.
struct Shown {
  int param = 0;
  const Curve* curve = nullptr;
  float unit = 1.0f;          // internal to shown units (radians to degrees)
  float lo = 0.0f, hi = 1.0f;  // its range in shown units (over its keys and handles)
  ImU32 color = theme::kCurve;
  bool dashed = false;         // a translation
  bool normalize = false;
  float display(float value) const { return normalize ? (value * unit - lo) / (hi - lo) : value * unit; }
  // A change of shown value back into the curve's units.
  float toCurve(float shownDelta) const { return normalize ? shownDelta * (hi - lo) / unit : shownDelta / unit; }
};

// The canvas: the shared time axis across, shown values [v0, v1] up.
struct Canvas {
  const editor::TimeAxis& axis;
  float top = 0, bottom = 1;
  float v0 = 0, v1 = 1;
  float y(float value) const { return bottom - (value - v0) / (v1 - v0) * (bottom - top); }
  float value(float screenY) const { return v0 + (bottom - screenY) / (bottom - top) * (v1 - v0); }
  ImVec2 at(double frame, float value) const { return ImVec2(axis.frameToX(frame), y(value)); }
};

ImU32 axisColor(std::string_view dof) {
  switch (dof.empty() ? ' ' : dof.back()) {
    case 'x': return theme::kCurveX;
    case 'y': return theme::kCurveY;
    case 'z': return theme::kCurveZ;
    default: return theme::kCurve;
  }
}

// The curve's value range over its key span (samples, keys and handles), in shown units.
void measure(Shown& shown) {
  const Curve& curve = *shown.curve;
  float lo = curve.keyValue(0), hi = lo;
  if (curve.isSampled()) {  // every value is a sample: their range, nothing between
    const auto [min, max] = std::minmax_element(curve.samples().begin(), curve.samples().end());
    lo = *min;
    hi = *max;
  }
  constexpr int kSamples = 256;
  const double f0 = curve.firstFrame(), f1 = curve.lastFrame();
  int hint = 0;
  for (int i = 0; i <= kSamples && f1 > f0; ++i) {
    const float v = curve.evaluate(f0 + (f1 - f0) * i / kSamples, hint);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  for (const Key& key : curve.keys()) {
    lo = std::min({lo, key.value, key.value + key.in.value, key.value + key.out.value});
    hi = std::max({hi, key.value, key.value + key.in.value, key.value + key.out.value});
  }
  shown.lo = std::min(lo * shown.unit, hi * shown.unit);
  shown.hi = std::max(lo * shown.unit, hi * shown.unit);
  if (shown.hi - shown.lo < 1e-6f) {  // a flat curve: a unit band about it
    shown.lo -= 0.5f;
    shown.hi += 0.5f;
  }
}

bool isSelected(const CurveViewState& state, int param, double frame) {
  return std::any_of(state.selection.begin(), state.selection.end(),
                     [&](const editor::KeyRef& k) { return k.param == param && std::abs(k.frame - frame) < kFrameTolerance; });
}

bool isShown(const editor::Editor& editor, const CurveViewState& state, int param) {
  return editor.animation().curve(param) && std::find(state.hidden.begin(), state.hidden.end(), param) == state.hidden.end();
}

// Whether the shown curves are normalized: as the checkbox was set, or else when they mix degrees
// and metres (a free joint's), where the translations would lie flat beside the angles.
bool normalizes(const editor::Editor& editor, const CurveViewState& state, const JointDesc& joint) {
  if (state.normalize) return *state.normalize;
  bool angles = false, lengths = false;
  for (int p = 0; p < joint.paramCount(); ++p) {
    if (!isShown(editor, state, joint.firstParam + p)) continue;
    (joint.paramKind(p) == ParamKind::Length ? lengths : angles) = true;
  }
  return angles && lengths;
}

// The DOF list in the gutter: a checkbox per DOF in its curve's colour, "normalize", and for one
// selected key its interpolation and value.
void drawCurveList(Context& context, const JointDesc& joint) {
  CurveViewState& state = context.ui.curveView;
  const editor::Editor& editor = context.session.editor();
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(2.0f, 1.0f));  // three to a row in the gutter
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 2.0f));
  for (int p = 0; p < joint.paramCount(); ++p) {
    const int param = joint.firstParam + p;
    const bool animated = editor.animation().curve(param) != nullptr;
    const auto hidden = std::find(state.hidden.begin(), state.hidden.end(), param);
    bool on = hidden == state.hidden.end();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(axisColor(joint.paramName(p))));
    if (!animated) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.5f);
    if (ImGui::Checkbox(std::string(joint.paramName(p)).c_str(), &on)) {
      if (on) state.hidden.erase(hidden);
      else state.hidden.push_back(param);
      state.fitValues = true;
    }
    if (!animated) ImGui::PopStyleVar();
    ImGui::PopStyleColor();
    if (!animated && ImGui::IsItemHovered()) ImGui::SetTooltip("No keys yet: K keys the joint");
    if (p % 3 != 2 && p + 1 < joint.paramCount()) ImGui::SameLine();
  }
  for (int p = 0; p < joint.paramCount(); ++p) {  // sampled curves: no keys to pick until converted
    const Curve* curve = editor.animation().curve(joint.firstParam + p);
    if (curve == nullptr || !curve->isSampled()) continue;
    ImGui::TextDisabled("%d samples", static_cast<int>(curve->keyCount()));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A value every frame (imported motion); key edits, or the dope sheet's key menu, turn it into keys");
    break;
  }
  bool normalize = normalizes(editor, state, joint);
  if (ImGui::Checkbox("normalize", &normalize)) state.normalize = normalize;
  ImGui::PopStyleVar(2);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Scale every curve to the same height (until set, on when degrees and metres are shown together)");
  }
  if (state.selection.size() != 1) {
    if (!state.selection.empty()) ImGui::TextDisabled("%d keys", static_cast<int>(state.selection.size()));
    return;
  }
  const editor::KeyRef ref = state.selection.front();
  const Curve* curve = editor.animation().curve(ref.param);
  if (!curve) return;
  const auto keys = curve->keys();
  const auto at = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return std::abs(k.frame - ref.frame) < kFrameTolerance; });
  if (at == keys.end()) return;
  Key key = *at;
  ImGui::SetNextItemWidth(timeGutterWidth() - ImGui::GetStyle().WindowPadding.x - 8.0f);
  if (ImGui::BeginCombo("##interpolation", std::string(toString(key.interp)).c_str())) {
    for (Interpolation interp : kAllInterpolations) {
      if (ImGui::Selectable(std::string(toString(interp)).c_str(), interp == key.interp) && interp != key.interp) {
        key.interp = interp;
        context.session.editor().setKey(ref.param, static_cast<std::size_t>(at - keys.begin()), key);
      }
    }
    ImGui::EndCombo();
  }
  const bool angle = joint.paramKind(ref.param - joint.firstParam) == ParamKind::Angle;
  ImGui::TextDisabled("%g: %.2f%s", key.frame, angle ? radiansToDegrees(key.value) : key.value, angle ? " deg" : " m");
}

// The smallest of 1, 2, 5 x 10^k shown units that puts grid lines `minPixels` apart.
double valueStep(double valuesPerPixel, float minPixels) {
  const double wanted = valuesPerPixel * minPixels;
  if (!(wanted > 0.0) || !std::isfinite(wanted)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  for (double mantissa : {1.0, 2.0, 5.0}) {
    if (mantissa * decade >= wanted) return mantissa * decade;
  }
  return 10.0 * decade;
}

// Value grid lines, labelled at the canvas's left edge (degrees or metres); none when
// normalized, where every curve has its own scale.
void drawValueGrid(const Canvas& canvas) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const editor::TimeAxis& axis = canvas.axis;
  const double step = valueStep((canvas.v1 - canvas.v0) / (canvas.bottom - canvas.top), 2.0f * ImGui::GetTextLineHeight());
  const double first = std::ceil(canvas.v0 / step), last = std::floor(canvas.v1 / step);
  char label[32];
  for (double k = first; k <= last && k - first < 100; ++k) {
    const float value = static_cast<float>(k * step);
    const float y = std::round(canvas.y(value));
    draw->AddLine(ImVec2(axis.x0(), y), ImVec2(axis.x1(), y), k == 0.0 ? theme::kGuideLine : theme::valueGrid());
    std::snprintf(label, sizeof label, "%g", k * step + 0.0);  // + 0.0: no "-0"
    draw->AddText(ImVec2(axis.x0() + 3, y - ImGui::GetTextLineHeight()), theme::valueLabel(), label);
  }
}

// Samples every `step` pixels across the visible frames, one polyline (no seams between
// segments); translations dashed, a polyline per dash.
// A sampled curve zoomed out past a sample per pixel: per pixel column the lowest and highest
// sample in it, joined into a polyline or drawn as a bar (peaks between the pixels stay visible;
// no per-frame vertices). False, drawing nothing, when it is zoomed in far enough for drawCurve's own line.
bool drawDecimatedSamples(const Canvas& canvas, const Shown& shown) {
  const editor::TimeAxis& axis = canvas.axis;
  const Curve& curve = *shown.curve;
  if (!curve.isSampled() || shown.dashed || axis.pixelsPerFrame() >= 1.0) return false;
  const std::span<const float> samples = curve.samples();
  const double first = curve.firstFrame();
  const auto index = [&](double frame) {
    return static_cast<std::ptrdiff_t>(std::clamp(std::floor(frame - first), 0.0, static_cast<double>(samples.size() - 1)));
  };
  // Per pixel column, the column's smallest and largest samples. Where they lie close (the curve
  // smooth at this zoom) they join an anti-aliased polyline as before; where they spread over
  // more than kBarPixels (a dense band), the column is a bar from one to the other instead:
  // neighbouring columns share their boundary sample, so bars and lines join. A zigzag polyline
  // through a band's extremes cost llvmpipe 7 ms a frame with a 100,000-frame clip's curves.
  constexpr float kBarPixels = 4.0f, kThickness = 1.5f;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  std::vector<ImVec2> run;
  const auto flush = [&] {
    if (run.size() > 1) draw->AddPolyline(run.data(), static_cast<int>(run.size()), shown.color, 0, kThickness);
    run.clear();
  };
  const float xStart = std::max(axis.x0(), axis.frameToX(first)), xEnd = std::min(axis.x1(), axis.frameToX(curve.lastFrame()));
  for (float x = std::floor(xStart); x <= xEnd; x += 1.0f) {
    const std::ptrdiff_t a = index(axis.xToFrame(x)), b = std::max(a, index(axis.xToFrame(x + 1.0f)));
    const auto [min, max] = std::minmax_element(samples.begin() + a, samples.begin() + b + 1);
    const float yMin = canvas.y(shown.display(*min)), yMax = canvas.y(shown.display(*max));
    if (std::abs(yMax - yMin) > kBarPixels) {
      flush();
      draw->AddRectFilled(ImVec2(x, std::min(yMin, yMax) - 0.5f * kThickness),
                          ImVec2(x + 1.0f, std::max(yMin, yMax) + 0.5f * kThickness), shown.color);
      continue;
    }
    const bool rising = min - samples.begin() < max - samples.begin();
    run.emplace_back(x, rising ? yMin : yMax);
    run.emplace_back(x, rising ? yMax : yMin);
  }
  flush();
  // Hold outside the samples (or the cycle, drawn by the sampling line below when it repeats).
  if (curve.extrapolation() == Extrapolation::Hold) {
    if (xStart > axis.x0()) draw->AddLine(ImVec2(axis.x0(), canvas.y(shown.display(samples.front()))), ImVec2(xStart, canvas.y(shown.display(samples.front()))), shown.color, 1.5f);
    if (xEnd < axis.x1()) draw->AddLine(ImVec2(xEnd, canvas.y(shown.display(samples.back()))), ImVec2(axis.x1(), canvas.y(shown.display(samples.back()))), shown.color, 1.5f);
    return true;
  }
  return xStart <= axis.x0() && xEnd >= axis.x1();
}

void drawCurve(const Canvas& canvas, const Shown& shown) {
  if (drawDecimatedSamples(canvas, shown)) return;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const editor::TimeAxis& axis = canvas.axis;
  constexpr float kStep = 2.0f, kDash = 6.0f, kThickness = 1.5f;
  int hint = 0;
  std::vector<ImVec2> run;
  const auto flush = [&] {
    if (run.size() > 1) draw->AddPolyline(run.data(), static_cast<int>(run.size()), shown.color, 0, kThickness);
    run.clear();
  };
  float travelled = 0.0f;  // along the curve, for the dashes
  ImVec2 previous;
  for (float x = axis.x0(); x <= axis.x1() + kStep; x += kStep) {
    const ImVec2 point(x, canvas.y(shown.display(shown.curve->evaluate(axis.xToFrame(x), hint))));
    if (x > axis.x0()) travelled += std::hypot(point.x - previous.x, point.y - previous.y);
    previous = point;
    const bool on = !shown.dashed || static_cast<int>(travelled / kDash) % 2 == 0;
    if (on) {
      run.push_back(point);
    } else if (!run.empty()) {
      run.push_back(point);  // the dash ends here
      flush();
    }
  }
  flush();
}

// Where a key of `shown` appears, moved by the drag under way when it is selected.
ImVec2 keyOnScreen(const Canvas& canvas, const Shown& shown, const Key& key, bool moving, double dframe, float dshown) {
  return canvas.at(key.frame + (moving ? dframe : 0.0), shown.display(key.value) + (moving ? dshown : 0.0f));
}

// The drag's offset so far: whole frames (none within the dead zone, where zoomed far out one
// pixel is several frames) and shown value.
std::pair<double, float> dragOffset(const Canvas& canvas, const CurveViewState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  double dframe = std::round(canvas.axis.xToFrame(io.MousePos.x) - canvas.axis.xToFrame(state.pressX));
  if (std::abs(io.MousePos.x - state.pressX) < kDeadZonePixels) dframe = 0.0;
  return {dframe, canvas.value(io.MousePos.y) - canvas.value(state.pressY)};
}

// Keys (and the one selected key's Bezier handles): drawn, picked on a press, dragged, box-selected.
void drawAndEditKeys(Context& context, const Canvas& canvas, const std::vector<Shown>& shown, bool hovered) {
  CurveViewState& state = context.ui.curveView;
  editor::Editor& editor = context.session.editor();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImGuiIO& io = ImGui::GetIO();
  const editor::TimeAxis& axis = canvas.axis;
  const bool keysDrag = state.drag == CurveDrag::Keys;
  // The offset shown while the button is held is the one the release applies.
  if (keysDrag && !ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    std::tie(state.dragFrames, state.dragValue) = dragOffset(canvas, state);
  }
  const double dframe = keysDrag ? state.dragFrames : 0.0;
  const float dshown = keysDrag ? state.dragValue : 0.0f;
  const auto near = [&](ImVec2 p) { return std::abs(io.MousePos.x - p.x) <= kPickPixels && std::abs(io.MousePos.y - p.y) <= kPickPixels; };
  // Delete (or Backspace) over the curve view, or with it focused, removes the selected keys.
  if (!state.selection.empty() && state.drag == CurveDrag::None && (hovered || ImGui::IsWindowFocused()) && !io.WantTextInput &&
      (context.ui.keys.pressed(GLFW_KEY_DELETE) || context.ui.keys.pressed(GLFW_KEY_BACKSPACE))) {
    const std::size_t count = state.selection.size();
    if (editor.deleteCurveKeys(state.selection)) {
      context.session.setStatus("Deleted " + std::to_string(count) + (count == 1 ? " key" : " keys"));
    }
    state.selection.clear();
    return;
  }
  const bool press = hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && state.drag == CurveDrag::None;
  bool picked = false;

  // The handles of the one selected key, when its segments are Bezier: picked before keys.
  const Shown* handleCurve = nullptr;
  std::size_t handleKey = 0;
  if (state.selection.size() == 1) {
    for (const Shown& s : shown) {
      if (s.param != state.selection[0].param) continue;
      const auto keys = s.curve->keys();
      for (std::size_t k = 0; k < keys.size(); ++k) {
        if (std::abs(keys[k].frame - state.selection[0].frame) < kFrameTolerance) {
          handleCurve = &s;
          handleKey = k;
        }
      }
    }
  }
  if (handleCurve && !keysDrag) {
    const auto keys = handleCurve->curve->keys();
    const Key& key = keys[handleKey];
    const ImVec2 at = canvas.at(key.frame, handleCurve->display(key.value));
    const auto handle = [&](const Handle& h, CurveDrag drag) {
      const ImVec2 p = canvas.at(key.frame + h.frame, handleCurve->display(key.value + h.value));
      draw->AddLine(at, p, theme::kHandleLine);
      draw->AddCircleFilled(p, 4, theme::kHandle);
      if (press && !picked && near(p)) {
        state.drag = drag;
        picked = true;
      }
    };
    if (handleKey > 0 && keys[handleKey - 1].interp == Interpolation::Bezier) handle(key.in, CurveDrag::InHandle);
    if (key.interp == Interpolation::Bezier && handleKey + 1 < keys.size()) handle(key.out, CurveDrag::OutHandle);
  }

  editor::TimeAxisPart& drawn = context.view.timeline.curves;
  for (const Shown& s : shown) {
    // Keys closer than 3 pixels on average (motion capture, zoomed out) would only thicken the
    // line: then only selected ones are drawn (all can still be picked and box-selected).
    const auto visible = std::count_if(s.curve->keys().begin(), s.curve->keys().end(),
                                       [&](const Key& k) { return k.frame >= axis.f0() && k.frame <= axis.f1(); });
    const bool dense = static_cast<float>(visible) * 3.0f > axis.x1() - axis.x0();
    for (const Key& key : s.curve->keys()) {
      if (key.frame < axis.f0() - 1 || key.frame > axis.f1() + 1) continue;
      const bool selected = isSelected(state, s.param, key.frame);
      const ImVec2 p = keyOnScreen(canvas, s, key, selected && keysDrag, dframe, dshown);
      if (selected || !dense) draw->AddCircleFilled(p, selected ? 4.5f : 3.5f, selected ? theme::kKeySelected : s.color);
      if (drawn.keys.size() < kMaxProbedKeys && key.frame >= axis.f0() && key.frame <= axis.f1()) drawn.keys.push_back({key.frame, p.x, p.y, selected});
      if (!press || picked || !near(p)) continue;
      picked = true;
      const editor::KeyRef ref{s.param, key.frame};
      if (io.KeyShift && selected) {
        std::erase(state.selection, ref);  // shift+click on a selected key: off again
        continue;
      }
      if (!selected) {
        if (!io.KeyShift) state.selection.clear();
        state.selection.push_back(ref);
      }
      state.drag = CurveDrag::Keys;
      state.pressX = io.MousePos.x;
      state.pressY = io.MousePos.y;
      state.dragFrames = 0.0;
      state.dragValue = 0.0f;
    }
  }
  if (press && !picked) {  // empty space: a selection box (shift adds to the selection)
    if (!io.KeyShift) state.selection.clear();
    state.drag = CurveDrag::Box;
    state.pressX = io.MousePos.x;
    state.pressY = io.MousePos.y;
  }

  const ImVec2 mouse = io.MousePos;
  switch (state.drag) {
    case CurveDrag::Box: {
      const ImVec2 lo(std::min(state.pressX, mouse.x), std::min(state.pressY, mouse.y));
      const ImVec2 hi(std::max(state.pressX, mouse.x), std::max(state.pressY, mouse.y));
      draw->AddRectFilled(lo, hi, theme::kSelectBox);
      draw->AddRect(lo, hi, theme::kSelectBoxEdge);
      if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left)) break;
      for (const Shown& s : shown) {
        for (const Key& key : s.curve->keys()) {
          const ImVec2 p = canvas.at(key.frame, s.display(key.value));
          if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && !isSelected(state, s.param, key.frame)) {
            state.selection.push_back({s.param, key.frame});
          }
        }
      }
      state.drag = CurveDrag::None;
      break;
    }
    case CurveDrag::Keys: {
      if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left)) break;
      state.drag = CurveDrag::None;
      if (dframe == 0.0 && dshown == 0.0f) break;  // a click: selection only
      std::vector<float> dvalues;
      std::vector<editor::KeyRef> keys;
      for (const editor::KeyRef& ref : state.selection) {
        const auto of = std::find_if(shown.begin(), shown.end(), [&](const Shown& s) { return s.param == ref.param; });
        if (of == shown.end()) continue;  // hidden since: stays
        keys.push_back(ref);
        dvalues.push_back(of->toCurve(dshown));
      }
      if (editor.moveCurveKeys(keys, dframe, dvalues)) {
        for (editor::KeyRef& ref : state.selection) {
          if (std::find(keys.begin(), keys.end(), ref) != keys.end()) ref.frame += dframe;
        }
      } else if (!keys.empty()) {
        context.session.setStatus("Cannot move the keys there: a moved key would land on another key of its curve", true);
      }
      break;
    }
    case CurveDrag::InHandle:
    case CurveDrag::OutHandle: {
      if (!handleCurve) {
        state.drag = CurveDrag::None;
        break;
      }
      const Key before = handleCurve->curve->keys()[handleKey];
      Key key = before;
      const double frame = axis.xToFrame(mouse.x);
      const float value = (handleCurve->normalize ? canvas.value(mouse.y) * (handleCurve->hi - handleCurve->lo) + handleCurve->lo
                                                  : canvas.value(mouse.y)) / handleCurve->unit;
      if (state.drag == CurveDrag::InHandle) key.in = Handle{std::min(0.0, frame - key.frame), value - key.value};
      else key.out = Handle{std::max(0.0, frame - key.frame), value - key.value};
      draw->AddCircle(mouse, 7.0f, theme::kDragMarker);
      if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left)) break;
      editor.setKey(handleCurve->param, handleKey, key);
      state.drag = CurveDrag::None;
      break;
    }
    case CurveDrag::None: break;
  }
}

}  // namespace

// The curve view: every DOF of the selected joint on the shared time axis (angles in degrees,
// translations in metres, or each scaled to the same height with "normalize", which is on by
// itself while both units are shown, until set), coloured like the
// axes, translations dashed; a checkbox per DOF shows or hides it. A click selects a key (shift
// adds or removes), a drag on empty space box-selects (shift adds), dragging a selected key moves
// every selected key in whole frames and value as one undo step; the one selected
// key shows its interpolation and, for Bezier segments, handles to drag. Home over it frames the
// shown curves in time and value; a middle drag pans both.
ImDrawList* drawCurveView(Context& context) {
  const editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  CurveViewState& state = context.ui.curveView;
  if (state.joint != editor.selected()) {  // another joint: its curves, fitted, nothing selected
    state.joint = editor.selected();
    state.selection.clear();
    state.fitValues = true;
    state.drag = CurveDrag::None;
  }
  ImGui::BeginChild("curves", ImVec2(0, 0), true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const editor::TimeAxis& axis = context.view.timeAxis;
  const ImVec2 childLo = ImGui::GetWindowPos(), childSize = ImGui::GetWindowSize();
  const float border = ImGui::GetStyle().WindowPadding.y;
  context.view.timeline.curves = {true, axis.x0(), axis.x1(), childLo.y, childLo.y + childSize.y, {}};
  if (!editor.selected() || skeleton.joint(*editor.selected()).paramCount() == 0) {
    ImGui::TextDisabled(editor.selected() ? "%s is fixed: it has no curves." : "Select a joint to see its curves.",
                        editor.selected() ? skeleton.joint(*editor.selected()).name.c_str() : "");
    ImDrawList* list = ImGui::GetWindowDrawList();
    ImGui::EndChild();
    return list;
  }
  const JointDesc& joint = skeleton.joint(*editor.selected());
  // The gutter: the DOF list (it may edit a key: the curves are read after it).
  ImGui::PushClipRect(childLo, ImVec2(axis.x0() - 4.0f, childLo.y + childSize.y), true);
  ImGui::BeginGroup();
  drawCurveList(context, joint);
  ImGui::EndGroup();
  ImGui::PopClipRect();

  const bool normalized = normalizes(editor, state, joint);
  if (normalized != state.normalized) {  // toggled, or curves shown or hidden: the value range again
    state.normalized = normalized;
    state.fitValues = true;
  }
  std::vector<Shown> shown;
  for (int p = 0; p < joint.paramCount(); ++p) {
    const int param = joint.firstParam + p;
    if (!isShown(editor, state, param)) continue;
    Shown s;
    s.param = param;
    s.curve = editor.animation().curve(param);
    s.dashed = joint.paramKind(p) == ParamKind::Length;
    s.unit = s.dashed ? 1.0f : radiansToDegrees(1.0f);
    s.color = axisColor(joint.paramName(p));
    s.normalize = normalized;
    measure(s);
    shown.push_back(s);
  }
  std::erase_if(state.selection, [&](const editor::KeyRef& ref) {  // keys gone (undo, delete) leave it
    const Curve* curve = editor.animation().curve(ref.param);
    return !curve || std::none_of(curve->keys().begin(), curve->keys().end(),
                                  [&](const Key& k) { return std::abs(k.frame - ref.frame) < kFrameTolerance; });
  });

  // Home: the shown curves' frames on the shared axis, and their values.
  if (context.ui.timeline.curvesHovered && !ImGui::GetIO().WantTextInput && context.ui.keys.pressed(GLFW_KEY_HOME) &&
      !shown.empty()) {
    double first = shown.front().curve->firstFrame(), last = shown.front().curve->lastFrame();
    for (const Shown& s : shown) {
      first = std::min(first, s.curve->firstFrame());
      last = std::max(last, s.curve->lastFrame());
    }
    context.view.timeAxis.frameRange(first, last);
    state.fitValues = true;
  }
  Canvas canvas{axis, childLo.y + border, childLo.y + childSize.y - border, state.v0, state.v1};
  if (state.fitValues && state.drag == CurveDrag::None && !shown.empty()) {
    float lo = normalized ? 0.0f : shown.front().lo, hi = normalized ? 1.0f : shown.front().hi;
    for (const Shown& s : shown) {
      lo = std::min(lo, normalized ? 0.0f : s.lo);
      hi = std::max(hi, normalized ? 1.0f : s.hi);
    }
    const float pad = 0.06f * (hi - lo);
    state.v0 = canvas.v0 = lo - pad;
    state.v1 = canvas.v1 = hi + pad;
  }
  ImGui::SetCursorScreenPos(ImVec2(axis.x0(), canvas.top));
  ImGui::InvisibleButton("canvas", ImVec2(std::max(1.0f, axis.x1() - axis.x0()), std::max(1.0f, canvas.bottom - canvas.top)));
  const bool hovered = ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem);
  // A middle drag that began over the curves pans their values too, from where the press found them.
  const TimelineState& timeline = context.ui.timeline;
  if (!timeline.panning || !timeline.panOverCurves) {
    state.panValues.reset();
  } else {
    if (!state.panValues) state.panValues = {state.v0, state.v1};
    const float dv = (ImGui::GetIO().MousePos.y - timeline.panFromY) / (canvas.bottom - canvas.top) *
                     (state.panValues->second - state.panValues->first);
    state.v0 = canvas.v0 = state.panValues->first + dv;
    state.v1 = canvas.v1 = state.panValues->second + dv;
    if (dv != 0.0f) state.fitValues = false;
  }

  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(ImVec2(axis.x0() - 6, childLo.y), ImVec2(axis.x1() + 6, childLo.y + childSize.y), true);
  if (!normalized) drawValueGrid(canvas);
  if (shown.empty()) {
    draw->AddText(ImVec2(axis.x0() + 8, canvas.top + 4), ImGui::GetColorU32(ImGuiCol_TextDisabled),
                  ("no curves shown: K keys " + joint.name).c_str());
  }
  for (const Shown& s : shown) drawCurve(canvas, s);
  drawAndEditKeys(context, canvas, shown, hovered);
  draw->PopClipRect();
  ImGui::EndChild();
  return draw;
}

}  // namespace posekit::ui
