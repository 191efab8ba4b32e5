#pragma once
// The window's colours and the camera's speeds, named once.

#include <imgui.h>

namespace posekit::ui::theme {

// Curves, keys and the playhead in the timeline, dope sheet and curve view.
inline const ImU32 kPlayhead = IM_COL32(90, 160, 255, 200);
inline const ImU32 kKeyMarker = IM_COL32(255, 200, 60, 255);  // ticks on the ruler
inline const ImU32 kRulerBackground = IM_COL32(0, 0, 0, 60);
inline const ImU32 kOutsideRange = IM_COL32(0, 0, 0, 70);  // frames outside the playback range
inline const ImU32 kSelectBox = IM_COL32(120, 170, 255, 60);
inline const ImU32 kSelectBoxEdge = IM_COL32(120, 170, 255, 200);
// The curve view's curves, coloured like the axes (and the gizmo's rings); a DOF with no axis
// (a revolute angle, a prismatic offset) takes kCurve.
inline const ImU32 kCurveX = IM_COL32(235, 85, 85, 255);
inline const ImU32 kCurveY = IM_COL32(120, 205, 90, 255);
inline const ImU32 kCurveZ = IM_COL32(90, 145, 255, 255);
inline const ImU32 kKey = IM_COL32(220, 220, 220, 255);
inline const ImU32 kKeySelected = IM_COL32(255, 170, 40, 255);
inline const ImU32 kCurve = IM_COL32(240, 200, 80, 255);
inline const ImU32 kHandle = IM_COL32(200, 200, 255, 255);
inline const ImU32 kHandleLine = IM_COL32(200, 200, 200, 160);
inline const ImU32 kGuideLine = IM_COL32(128, 128, 128, 60);  // a dope sheet row, the curve's zero
inline const ImU32 kDragMarker = IM_COL32(255, 255, 255, 255);
inline const ImU32 kCursorLabel = IM_COL32(255, 220, 60, 255);  // the R and G keys' label: the gizmo's active yellow
inline const ImU32 kCursorLabelBackground = IM_COL32(0, 0, 0, 150);  // behind the R and G keys' label
// The IK drag's label, and the pins' markers (in the viewport and the hierarchy).
inline const ImU32 kChain = IM_COL32(90, 230, 205, 255);
inline const ImU32 kPin = IM_COL32(255, 90, 160, 255);
inline const ImU32 kBoxSelectFill = IM_COL32(255, 160, 40, 40);   // the viewport's box select
inline const ImU32 kBoxSelectEdge = IM_COL32(255, 170, 60, 230);
inline const ImVec4 kPinText(1.0f, 0.35f, 0.63f, 1.0f);
// The ruler's ticks and labels and the curve view's value grid: from ImGui's text colours, so
// they read in the light theme too.
inline ImU32 rulerLabel() { return ImGui::GetColorU32(ImGuiCol_Text); }
inline ImU32 rulerTick() { return ImGui::GetColorU32(ImGuiCol_TextDisabled); }
inline ImU32 valueGrid() { return ImGui::GetColorU32(ImGuiCol_Text, 0.07f); }
inline ImU32 valueLabel() { return ImGui::GetColorU32(ImGuiCol_TextDisabled); }
// Text.
inline const ImVec4 kStatusError(1.0f, 0.45f, 0.35f, 1.0f);
inline const ImVec4 kStatusOk(0.6f, 0.85f, 0.6f, 1.0f);
inline const ImVec4 kWarning(1.0f, 0.75f, 0.2f, 1.0f);
inline const ImVec4 kOutOfLimitsFrame(0.45f, 0.28f, 0.05f, 1.0f);  // a slider whose value is outside its limits
inline const ImVec4 kRowSelected(1.0f, 0.7f, 0.3f, 1.0f);

// The hierarchy's gimbal meters: the track, the fill, and the fill within 10 degrees of lock.
inline const ImU32 kMeterTrack = IM_COL32(70, 70, 70, 255);
inline const ImU32 kMeterFill = IM_COL32(120, 170, 220, 255);
inline const ImU32 kMeterWarning = IM_COL32(255, 190, 50, 255);  // theme::kWarning

// The camera under the mouse.
inline constexpr float kOrbitRadiansPerPixel = 0.008f;
inline constexpr float kTimeZoomPerWheelStep = 1.2f;  // the time axis's zoom per wheel notch
inline constexpr float kZoomPerWheelStep = 0.88f;    // distance factor per wheel notch
inline constexpr float kClickSlopPixels = 3.0f;      // a press that moves less is a click

}  // namespace posekit::ui::theme
