#include <imgui.h>

#include "panels.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

// True when the joint's name or any descendant's matches the filter (so matches keep their path).
bool subtreeMatches(const Skeleton& skeleton, JointIndex joint, const ImGuiTextFilter& filter) {
  if (filter.PassFilter(skeleton.joint(joint).name.c_str())) return true;
  for (JointIndex child : skeleton.children(joint)) {
    if (subtreeMatches(skeleton, child, filter)) return true;
  }
  return false;
}

void drawNode(Context& context, JointIndex joint, const ImGuiTextFilter& filter) {
  editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  if (filter.IsActive() && !subtreeMatches(skeleton, joint, filter)) return;
  const JointDesc& desc = skeleton.joint(joint);
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                             ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_DefaultOpen;
  if (skeleton.children(joint).empty()) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
  if (editor.selected() == joint) flags |= ImGuiTreeNodeFlags_Selected;
  if (filter.IsActive()) ImGui::SetNextItemOpen(true);
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(joint)), flags, "%s",
                                      desc.name.c_str());
  // The selection follows viewport clicks: a newly selected joint scrolls into view once.
  if (editor.selected() == joint && context.ui.hierarchyScrolledTo != joint) {
    ImGui::SetScrollHereY();
    context.ui.hierarchyScrolledTo = joint;
  }
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) editor.select(joint);
  if (ImGui::IsItemHovered()) {
    context.view.hovered = joint;
    ImGui::SetTooltip("%s: %s joint, %d DOF%s", desc.name.c_str(), std::string(toString(desc.type)).c_str(),
                      desc.paramCount(), desc.paramCount() == 1 ? "" : "s");
  }
  if (editor.pinned(joint)) {
    ImGui::SameLine();
    ImGui::TextColored(theme::kPinText, "(pinned)");
  }
  if (open && !(flags & ImGuiTreeNodeFlags_NoTreePushOnOpen)) {
    for (JointIndex child : skeleton.children(joint)) drawNode(context, child, filter);
    ImGui::TreePop();
  }
}

}  // namespace

void drawHierarchyPanel(Context& context, const Layout& layout) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + layout.menuHeight));
  ImGui::SetNextWindowSize(ImVec2(layout.leftWidth, viewport->Size.y - layout.menuHeight - layout.statusHeight));
  ImGui::Begin("Hierarchy", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##filter", "filter joints", context.ui.hierarchyFilter.data(), context.ui.hierarchyFilter.size());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Filter joints by name: arm,leg shows both, -hand hides hands");
  const ImGuiTextFilter filter(context.ui.hierarchyFilter.data());
  ImGui::Separator();
  ImGui::BeginChild("tree");
  drawNode(context, 0, filter);
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace posekit::ui
