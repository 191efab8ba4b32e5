#include <algorithm>
#include <cmath>
#include <string>

#include <imgui.h>

#include "panels.hpp"
#include "posekit/math/conventions.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

// The canvas: frames [f0, f1] across, values [v0, v1] up, in the curve's own units.
struct Canvas {
  ImVec2 lo, size;
  double f0 = 0, f1 = 1;
  float v0 = 0, v1 = 1;
  ImVec2 toScreen(double frame, float value) const {
    return ImVec2(lo.x + static_cast<float>((frame - f0) / (f1 - f0)) * size.x, lo.y + (v1 - value) / (v1 - v0) * size.y);
  }
  std::pair<double, float> fromScreen(ImVec2 p) const {
    return {f0 + (p.x - lo.x) / size.x * (f1 - f0), v1 - (p.y - lo.y) / size.y * (v1 - v0)};
  }
};

// The DOF picker; returns the DOF to show (the joint's first when the selection changed).
int pickCurveParam(Context& context, const JointDesc& joint, JointIndex selected) {
  const editor::Editor& editor = context.session.editor();
  CurveViewState& curveView = context.ui.curveView;
  if (!curveView.param || editor.skeleton().jointOfParam(*curveView.param) != selected) {
    curveView.param = joint.firstParam;
    curveView.key.reset();
  }
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::BeginCombo("DOF", std::string(joint.paramName(*curveView.param - joint.firstParam)).c_str())) {
    for (int p = 0; p < joint.paramCount(); ++p) {
      const bool animated = editor.animation().curve(joint.firstParam + p) != nullptr;
      const std::string label = std::string(joint.paramName(p)) + (animated ? "" : " (no keys)");
      if (ImGui::Selectable(label.c_str(), joint.firstParam + p == *curveView.param)) {
        curveView.param = joint.firstParam + p;
        curveView.key.reset();
      }
    }
    ImGui::EndCombo();
  }
  return *curveView.param;
}

// The selected key's interpolation and value, beside the DOF picker.
void drawKeyFields(Context& context, int param, const Curve& curve, float unit, bool angle) {
  CurveViewState& curveView = context.ui.curveView;
  if (curveView.key && *curveView.key >= curve.keys().size()) curveView.key.reset();
  if (!curveView.key) return;
  Key key = curve.keys()[*curveView.key];
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
  if (ImGui::BeginCombo("interpolation", std::string(toString(key.interp)).c_str())) {
    for (Interpolation interp : kAllInterpolations) {
      if (ImGui::Selectable(std::string(toString(interp)).c_str(), interp == key.interp) && interp != key.interp) {
        key.interp = interp;
        context.session.editor().setKey(param, *curveView.key, key);
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::Text("key at %g: %.3f %s", key.frame, key.value * unit, angle ? "deg" : "m");
}

// The value range: the curve's samples and its handles, padded.
void fitValues(Canvas& canvas, const Curve& curve, int samples) {
  float v0 = curve.keys()[0].value, v1 = v0;
  for (int i = 0; i <= samples; ++i) {
    const float v = curve.evaluate(canvas.f0 + (canvas.f1 - canvas.f0) * i / samples);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  for (const Key& key : curve.keys()) {
    v0 = std::min({v0, key.value + key.in.value, key.value + key.out.value});
    v1 = std::max({v1, key.value + key.in.value, key.value + key.out.value});
  }
  const float pad = std::max(0.05f * (v1 - v0), 1e-3f);
  canvas.v0 = v0 - pad;
  canvas.v1 = v1 + pad;
}

// Zero line, playhead, the curve.
void drawCurve(const Canvas& canvas, const Curve& curve, double playhead, int samples) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (canvas.v0 < 0 && canvas.v1 > 0) draw->AddLine(canvas.toScreen(canvas.f0, 0), canvas.toScreen(canvas.f1, 0), theme::kGuideLine);
  draw->AddLine(canvas.toScreen(playhead, canvas.v0), canvas.toScreen(playhead, canvas.v1), theme::kPlayhead, 2.0f);
  ImVec2 previous = canvas.toScreen(canvas.f0, curve.evaluate(canvas.f0));
  for (int i = 1; i <= samples; ++i) {
    const double f = canvas.f0 + (canvas.f1 - canvas.f0) * i / samples;
    const ImVec2 point = canvas.toScreen(f, curve.evaluate(f));
    draw->AddLine(previous, point, theme::kCurve, 1.5f);
    previous = point;
  }
}

// Keys and, on the selected key, its Bezier handles; a click on one starts a drag of it.
void drawKeysAndHandles(CurveViewState& curveView, const Canvas& canvas, const Curve& curve, bool hovered) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImGuiIO& io = ImGui::GetIO();
  const auto near = [&](ImVec2 p) { return std::abs(io.MousePos.x - p.x) <= 6 && std::abs(io.MousePos.y - p.y) <= 6; };
  const auto handle = [&](ImVec2 at, const Key& key, const Handle& h, CurveDrag drag) {
    const ImVec2 p = canvas.toScreen(key.frame + h.frame, key.value + h.value);
    draw->AddLine(at, p, theme::kHandleLine);
    draw->AddCircleFilled(p, 4, theme::kHandle);
    if (hovered && near(p) && ImGui::IsMouseClicked(0)) curveView.drag = drag;
  };
  const auto keys = curve.keys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Key& key = keys[k];
    const bool selected = curveView.key == k;
    const ImVec2 at = canvas.toScreen(key.frame, key.value);
    if (selected && k > 0 && keys[k - 1].interp == Interpolation::Bezier) handle(at, key, key.in, CurveDrag::InHandle);
    if (selected && key.interp == Interpolation::Bezier && k + 1 < keys.size()) handle(at, key, key.out, CurveDrag::OutHandle);
    draw->AddCircleFilled(at, selected ? 5.0f : 4.0f, selected ? theme::kKeySelected : theme::kKey);
    if (hovered && near(at) && ImGui::IsMouseClicked(0) && curveView.drag == CurveDrag::None) {
      curveView.key = k;
      curveView.drag = CurveDrag::Key;
    }
  }
  if (hovered && ImGui::IsMouseClicked(0) && curveView.drag == CurveDrag::None) curveView.key.reset();
}

// While dragging, shows where the key or handle goes; on release, one edit.
void handleCurveDrag(Context& context, const Canvas& canvas, int param, const Curve& curve) {
  CurveViewState& curveView = context.ui.curveView;
  if (curveView.drag == CurveDrag::None || !curveView.key) {
    if (ImGui::IsMouseReleased(0)) curveView.drag = CurveDrag::None;
    return;
  }
  const auto [frame, value] = canvas.fromScreen(ImGui::GetIO().MousePos);
  const Key before = curve.keys()[*curveView.key];
  Key key = before;
  switch (curveView.drag) {
    case CurveDrag::Key:
      key.frame = std::round(frame);
      key.value = value;
      break;
    case CurveDrag::InHandle: key.in = Handle{std::min(0.0, frame - key.frame), value - key.value}; break;
    case CurveDrag::OutHandle: key.out = Handle{std::max(0.0, frame - key.frame), value - key.value}; break;
    case CurveDrag::None: break;
  }
  const bool movingKey = curveView.drag == CurveDrag::Key;
  ImGui::GetWindowDrawList()->AddCircle(canvas.toScreen(movingKey ? key.frame : frame, movingKey ? key.value : value), 7.0f,
                                        theme::kDragMarker);
  if (!ImGui::IsMouseReleased(0)) return;
  editor::Editor& editor = context.session.editor();
  if (!editor.setKey(param, *curveView.key, key) && movingKey && key.frame != before.frame) {
    context.session.setStatus("Another key is on frame " + std::to_string(static_cast<int>(key.frame)), true);
  }
  // The key may have moved in the list: find it again by its frame.
  const Curve* now = editor.animation().curve(param);
  for (std::size_t k = 0; now && k < now->keys().size(); ++k) {
    if (now->keys()[k].frame == key.frame) curveView.key = k;
  }
  curveView.drag = CurveDrag::None;
}

}  // namespace

// The curve view for one DOF of the selected joint: the curve over the playback range (angles in
// degrees), its keys and, for Bezier segments, their handles. Drag a key to move it in frame and
// value, drag a handle to shape the segment, pick a key's interpolation; each drag is one undo
// step, applied when the mouse is released.
void drawCurveView(Context& context) {
  const editor::Editor& editor = context.session.editor();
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
  const int param = pickCurveParam(context, joint, *editor.selected());
  const Curve* curve = editor.animation().curve(param);
  if (!curve) {
    ImGui::SameLine();
    ImGui::TextDisabled("no keys: press K to key %s", joint.name.c_str());
    return;
  }
  const bool angle = joint.paramKind(param - joint.firstParam) == ParamKind::Angle;
  const float unit = angle ? radiansToDegrees(1.0f) : 1.0f;  // shown in degrees or metres
  drawKeyFields(context, param, *curve, unit, angle);

  const Animation& animation = editor.animation();
  Canvas canvas;
  canvas.f0 = std::min(animation.start(), curve->firstFrame());
  canvas.f1 = std::max({animation.end(), curve->lastFrame(), canvas.f0 + 1.0});
  ImGui::BeginChild("curve", ImVec2(0, 0), true);
  canvas.lo = ImGui::GetCursorScreenPos();
  canvas.size = ImVec2(std::max(20.0f, ImGui::GetContentRegionAvail().x), std::max(20.0f, ImGui::GetContentRegionAvail().y));
  ImGui::InvisibleButton("canvas", canvas.size);
  const bool hovered = ImGui::IsItemHovered();
  const int samples = static_cast<int>(canvas.size.x / 2);
  fitValues(canvas, *curve, samples);
  drawCurve(canvas, *curve, editor.frame(), samples);
  drawKeysAndHandles(context.ui.curveView, canvas, *curve, hovered);
  handleCurveDrag(context, canvas, param, *curve);
  ImGui::EndChild();
}

}  // namespace posekit::ui
