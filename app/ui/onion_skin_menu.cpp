// View > Onion skin: the toggle (O) and its settings (ghosts before / after, frames or keys, step).

#include <string>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels.hpp"

namespace posekit::ui {
namespace {

std::string onionSkinSummary(const scene::OnionSkinSettings& onion) {
  if (!onion.enabled) return "Onion skin off";
  std::string text = "Onion skin: " + std::to_string(onion.before) + " before, " + std::to_string(onion.after) + " after, ";
  if (onion.spacing == scene::GhostSpacing::Keys) return text + "at key frames";
  return text + (onion.step == 1 ? std::string("every frame") : "every " + std::to_string(onion.step) + " frames");
}

}  // namespace

void drawOnionSkinMenu(Context& context) {
  scene::OnionSkinSettings& onion = context.view.onionSkin;
  ImGui::MenuItem("Onion skin", "O", &onion.enabled);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ghosts of the figure before (warm) and after (cool) the playhead");
  if (!ImGui::BeginMenu("Onion skin settings")) return;
  bool together = onion.before == onion.after;
  int both = onion.before;
  if (together && ImGui::SliderInt("Ghosts each side", &both, 0, scene::kMaxGhosts)) onion.before = onion.after = both;
  ImGui::SliderInt("Before", &onion.before, 0, scene::kMaxGhosts);
  ImGui::SliderInt("After", &onion.after, 0, scene::kMaxGhosts);
  if (ImGui::RadioButton("By frames", onion.spacing == scene::GhostSpacing::Frames)) onion.spacing = scene::GhostSpacing::Frames;
  ImGui::SameLine();
  if (ImGui::RadioButton("By keys", onion.spacing == scene::GhostSpacing::Keys)) onion.spacing = scene::GhostSpacing::Keys;
  if (onion.spacing == scene::GhostSpacing::Frames) ImGui::SliderInt("Every k frames", &onion.step, 1, 20);
  onion = scene::clamped(onion);
  ImGui::EndMenu();
}

void handleOnionSkinKeys(Context& context) {
  // O alone (ctrl+O opens a pose); an even number of taps in one frame cancels out.
  if (context.ui.keys.count(GLFW_KEY_O, 0, kModCtrl | kModAlt | kModShift | kModSuper) % 2 == 0) return;
  scene::OnionSkinSettings& onion = context.view.onionSkin;
  onion.enabled = !onion.enabled;
  context.session.setStatus(onionSkinSummary(onion));
}

}  // namespace posekit::ui
