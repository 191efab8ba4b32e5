// View > Motion trails: the menu's items, the M key and a click on a trail's key dot.

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"
#include "scene/motion_trail.hpp"

namespace posekit::ui {

void drawMotionTrailsMenu(Context& context) {
  editor::MotionTrailView& trails = context.view.motionTrails;
  ImGui::MenuItem("Motion trails", "M", &trails.on);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("The path of the selected joint's origin around the playhead, coloured by speed (blue slow, red fast);\n"
                      "large dots are keys that move it (click one to jump there)");
  }
  if (!trails.on) return;
  ImGui::Indent();
  ImGui::MenuItem("Trails of every joint", nullptr, &trails.allJoints);
  ImGui::MenuItem("Whole playback range", nullptr, &trails.wholeRange);
  if (!trails.wholeRange) {
    int frames = trails.framesEitherSide(context.session.editor().animation().fps());
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
    if (ImGui::InputInt("frames either side", &frames)) trails.halfWidth = std::clamp(frames, 0, 100000);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Default: the frame rate (one second either side of the playhead)");
  }
  ImGui::Unindent();
}

void handleMotionTrailKeys(Context& context) {
  if (context.ui.keys.count(GLFW_KEY_M, 0, kModCtrl | kModShift | kModAlt) % 2 == 1) {
    context.view.motionTrails.on = !context.view.motionTrails.on;
  }
}

bool handleMotionTrailClick(Context& context, glm::vec2 cursor, bool overViewport) {
  const editor::View& view = context.view;
  if (!overViewport || !view.motionTrails.on || view.motionTrails.trails.empty() || !ImGui::IsMouseClicked(0)) return false;
  if (ImGui::GetIO().KeyCtrl || ImGui::GetIO().KeyShift) return false;  // IK drag and pan keep their clicks
  const glm::vec2 size(static_cast<float>(view.viewport.width), static_cast<float>(view.viewport.height));
  const auto mark = scene::pickTrailKey(view.motionTrails.trails, view.camera, size, cursor,
                                        scene::kTrailKeyPickPixels * ImGui::GetIO().DisplayFramebufferScale.y);
  if (!mark) return false;
  context.session.goToFrame(static_cast<double>(mark->frame));
  return true;
}

}  // namespace posekit::ui
