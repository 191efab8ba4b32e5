#include <algorithm>
#include <string>

#include <imgui.h>

#include "editor/hierarchy_rows.hpp"
#include "panels.hpp"
#include "posekit/math/conventions.hpp"
#include "theme.hpp"

namespace posekit::ui {
namespace {

// The selection's path from the root, one small button per joint (a click selects it), the
// front left out behind "..." when the whole path does not fit.
void drawBreadcrumb(Context& context) {
  editor::Editor& editor = context.session.editor();
  const auto selected = editor.selected();
  if (!selected) {
    ImGui::TextDisabled("no joint selected");
    return;
  }
  const Skeleton& skeleton = editor.skeleton();
  const std::vector<JointIndex> path = editor::jointPath(skeleton, *selected);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float separator = ImGui::CalcTextSize(">").x + 2.0f * style.ItemSpacing.x;
  std::vector<float> widths;
  widths.reserve(path.size());
  for (JointIndex joint : path) {
    widths.push_back(ImGui::CalcTextSize(skeleton.joint(joint).name.c_str()).x + 2.0f * style.FramePadding.x + separator);
  }
  const float ellipsis = ImGui::CalcTextSize("...").x + separator;
  const std::size_t first = editor::breadcrumbFirst(widths, ImGui::GetContentRegionAvail().x + separator, ellipsis);
  if (first > 0) {
    ImGui::TextDisabled("...");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%d more joints up to the root", static_cast<int>(first));
    ImGui::SameLine();
  }
  for (std::size_t i = first; i < path.size(); ++i) {
    if (i > first) {
      ImGui::SameLine();
      ImGui::TextDisabled(">");
      ImGui::SameLine();
    }
    ImGui::PushID(static_cast<int>(path[i]));
    if (ImGui::SmallButton(skeleton.joint(path[i]).name.c_str())) editor.select(path[i]);
    ImGui::PopID();
  }
}

struct RowStyle {
  float base = 0.0f;    // the first levels' indent
  float least = 0.0f;   // the deepest levels' indent
  float arrow = 0.0f;   // the open/close arrow's width
  float height = 0.0f;  // one row
  float meter = 0.0f;   // a gimbal meter's width (right-aligned in the visible part of the row)
};

// A spherical or free joint's gimbal meter at the right edge of its row: a bar filling up as
// the middle Euler angle nears +-90 degrees, in the warning colour within 10 degrees of it (when
// the joint panel shows its warning too).
void drawGimbalMeter(const JointDesc& desc, const editor::GimbalMeter& meter, const RowStyle& style, float right, float top) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float rowHeight = style.height - ImGui::GetStyle().ItemSpacing.y;
  const float barHeight = std::max(3.0f, rowHeight * 0.4f);
  const ImVec2 a(right - style.meter, top + (rowHeight - barHeight) * 0.5f);
  const ImVec2 b(right, a.y + barHeight);
  draw->AddRectFilled(a, b, theme::kMeterTrack);
  draw->AddRectFilled(a, ImVec2(a.x + style.meter * meter.fill, b.y), meter.warning ? theme::kMeterWarning : theme::kMeterFill);
  if (ImGui::IsMouseHoveringRect(a, ImVec2(b.x, top + rowHeight)) && ImGui::IsWindowHovered()) {
    ImGui::SetTooltip("%s: the middle angle (%c, order %s) is %.1f deg from +-90 (gimbal lock)%s", desc.name.c_str(),
                      "XYZ"[meter.middleAxis], std::string(toString(desc.order)).c_str(),
                      static_cast<double>(radiansToDegrees(meter.distance)),
                      meter.warning ? ": the first and last axes almost coincide" : "");
  }
}

float rowIndent(const RowStyle& style, int depth) { return editor::hierarchyIndent(depth, style.base, style.least); }

// One row: guide lines for the levels above it, the arrow, the name (clipped by the child
// window, scrolled sideways), "(pinned)".
void drawRow(Context& context, std::span<const editor::HierarchyRow> rows, const editor::HierarchyRow& row, const RowStyle& style,
             bool filtering) {
  editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& desc = skeleton.joint(row.joint);
  ImGui::PushID(static_cast<int>(row.joint));
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float left = origin.x;  // the row's start, scrolled
  const float x = left + rowIndent(style, row.depth);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // Faint guide lines down from each level's arrow, for the levels far enough apart to tell.
  const float clipLeft = ImGui::GetWindowPos().x, clipRight = clipLeft + ImGui::GetWindowWidth();
  for (int level = 0; level < row.depth; ++level) {
    if (editor::hierarchyIndentStep(level + 1, style.base, style.least) < 4.0f) break;
    const float gx = left + rowIndent(style, level) + style.arrow * 0.5f;
    if (gx < clipLeft || gx > clipRight) continue;
    draw->AddLine(ImVec2(gx, origin.y), ImVec2(gx, origin.y + style.height), theme::kGuideLine);
  }
  const bool active = editor.selected() == row.joint;
  const bool selected = active || editor.isSelected(row.joint);
  // The row's selectable spans the content width, so a click anywhere on it selects: ctrl+click
  // toggles the joint in the selection, shift+click selects the rows from the active joint's to it.
  // Selected rows besides the active one are lit more faintly.
  if (selected && !active) {
    ImVec4 faint = ImGui::GetStyleColorVec4(ImGuiCol_Header);
    faint.w *= 0.45f;
    ImGui::PushStyleColor(ImGuiCol_Header, faint);
  }
  if (ImGui::Selectable("##row", selected, ImGuiSelectableFlags_AllowItemOverlap, ImVec2(0, style.height - ImGui::GetStyle().ItemSpacing.y))) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl) editor.toggleSelect(row.joint);
    else if (io.KeyShift) editor.setSelection(editor::rowRange(rows, editor.selected(), row.joint), row.joint);
    else editor.select(row.joint);
    context.ui.hierarchyScrolledTo = editor.selected();  // clicked here: it is in view already
  }
  if (selected && !active) ImGui::PopStyleColor();
  if (ImGui::IsItemHovered()) {
    context.view.hovered = row.joint;
    const std::string parent = desc.parent == kNoParent ? "" : ", child of " + skeleton.joint(desc.parent).name;
    ImGui::SetTooltip("%s: %s joint, %d DOF%s%s", desc.name.c_str(), std::string(toString(desc.type)).c_str(),
                      desc.paramCount(), desc.paramCount() == 1 ? "" : "s", parent.c_str());
  }
  if (row.hasChildren) {
    const bool open = filtering || std::find(context.ui.hierarchyCollapsed.begin(), context.ui.hierarchyCollapsed.end(),
                                             row.joint) == context.ui.hierarchyCollapsed.end();
    ImGui::SetCursorScreenPos(ImVec2(x, origin.y));
    if (ImGui::InvisibleButton("##open", ImVec2(style.arrow, style.height - ImGui::GetStyle().ItemSpacing.y)) && !filtering) {
      auto& collapsed = context.ui.hierarchyCollapsed;
      if (open) collapsed.push_back(row.joint);
      else std::erase(collapsed, row.joint);
    }
    if (ImGui::IsItemHovered() && !filtering) ImGui::SetTooltip(open ? "Close %s" : "Open %s", desc.name.c_str());
    const float cy = origin.y + (style.height - ImGui::GetStyle().ItemSpacing.y) * 0.5f;
    const float r = style.arrow * 0.3f;
    const float cx = x + style.arrow * 0.5f;
    const ImU32 colour = ImGui::GetColorU32(ImGuiCol_Text);
    if (open) draw->AddTriangleFilled(ImVec2(cx - r, cy - r * 0.6f), ImVec2(cx + r, cy - r * 0.6f), ImVec2(cx, cy + r * 0.8f), colour);
    else draw->AddTriangleFilled(ImVec2(cx - r * 0.6f, cy - r), ImVec2(cx - r * 0.6f, cy + r), ImVec2(cx + r * 0.8f, cy), colour);
  }
  const ImVec2 text(x + style.arrow, origin.y);
  // A joint with a DOF outside its limits (left there while limits were ignored) reads in orange.
  const bool outside = editor.jointOutOfLimits(row.joint);
  draw->AddText(text, outside ? ImGui::GetColorU32(theme::kWarning) : ImGui::GetColorU32(ImGuiCol_Text), desc.name.c_str());
  if (editor.pinned(row.joint)) {
    const float w = ImGui::CalcTextSize(desc.name.c_str()).x + ImGui::GetStyle().ItemSpacing.x;
    draw->AddText(ImVec2(text.x + w, text.y), ImGui::GetColorU32(theme::kPinText), "(pinned)");
  }
  if (const auto meter = editor::gimbalMeter(skeleton, editor.pose(), row.joint)) {
    drawGimbalMeter(desc, *meter, style, clipRight - ImGui::GetStyle().ScrollbarSize, origin.y);
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x, origin.y + style.height));
  ImGui::PopID();
}

}  // namespace

void drawHierarchyPanel(Context& context, const Layout& layout) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const editor::PanelRect& rect = layout.rects.hierarchy;
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + rect.x, viewport->Pos.y + rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::Begin("Hierarchy", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  editor::Editor& editor = context.session.editor();
  const Skeleton& skeleton = editor.skeleton();

  bool list = context.ui.hierarchyList;
  if (ImGui::RadioButton("Tree", !list)) list = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The joints as a tree: the arrows open and close a joint's children");
  ImGui::SameLine();
  if (ImGui::RadioButton("List", list)) list = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Every joint whose name passes the filter, in one flat list");
  if (list != context.ui.hierarchyList) {
    context.ui.hierarchyList = list;
    context.ui.hierarchyScrolledTo.reset();  // bring the selection into view in the other mode
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##filter", "filter joints", context.ui.hierarchyFilter.data(), context.ui.hierarchyFilter.size())) {
    context.ui.hierarchyScrolledTo.reset();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Filter joints by name: arm,leg shows both, -hand hides hands");
  drawBreadcrumb(context);
  ImGui::Separator();

  const std::string_view filter(context.ui.hierarchyFilter.data());
  const bool filtering = filter.find_first_not_of(" ,") != std::string_view::npos;
  const std::vector<editor::HierarchyRow> rows =
      list ? editor::hierarchyListRows(skeleton, filter) : editor::hierarchyRows(skeleton, context.ui.hierarchyCollapsed, filter);
  RowStyle style;
  style.base = ImGui::GetStyle().IndentSpacing * 0.6f;
  style.least = std::max(1.0f, ImGui::GetFontSize() * 0.08f);
  style.arrow = ImGui::GetFontSize();
  style.height = ImGui::GetTextLineHeightWithSpacing();
  style.meter = ImGui::GetFontSize() * 2.5f;
  // The widest row sets how far the tree scrolls sideways (the clipper draws only the rows in view).
  float widest = 0.0f;
  for (const editor::HierarchyRow& row : rows) {
    widest = std::max(widest, rowIndent(style, row.depth) + style.arrow + ImGui::CalcTextSize(skeleton.joint(row.joint).name.c_str()).x +
                                  (editor.pinned(row.joint) ? ImGui::CalcTextSize(" (pinned)").x : 0.0f) +
                                  (traits(skeleton.joint(row.joint).type).hasOrder ? style.meter + ImGui::GetStyle().ScrollbarSize : 0.0f));
  }
  // At least the panel's width, so a row's highlight spans the panel even when every name is short.
  ImGui::SetNextWindowContentSize(ImVec2(std::max(widest + ImGui::GetStyle().ItemSpacing.x,
                                                  ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ScrollbarSize),
                                         0.0f));
  ImGui::BeginChild("tree", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
  if (rows.empty()) ImGui::TextDisabled("no joint matches the filter");
  // The selection follows viewport clicks: a newly selected joint scrolls into view once, both ways.
  if (const auto selected = editor.selected(); selected && context.ui.hierarchyScrolledTo != selected) {
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const editor::HierarchyRow& r) { return r.joint == *selected; });
    if (it != rows.end()) {
      const float y = static_cast<float>(it - rows.begin()) * style.height;
      const float view = ImGui::GetWindowHeight();
      if (y < ImGui::GetScrollY() || y + style.height > ImGui::GetScrollY() + view) ImGui::SetScrollY(std::max(0.0f, y - view * 0.4f));
      const float x = rowIndent(style, it->depth);
      const float width = ImGui::GetWindowWidth();
      const float nameWidth = style.arrow + ImGui::CalcTextSize(skeleton.joint(*selected).name.c_str()).x;
      if (x < ImGui::GetScrollX() || x + nameWidth > ImGui::GetScrollX() + width) {
        ImGui::SetScrollX(std::max(0.0f, x - std::max(0.0f, width - nameWidth) * 0.25f));
      }
    }
    context.ui.hierarchyScrolledTo = selected;
  }
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(rows.size()), style.height);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) drawRow(context, rows, rows[static_cast<std::size_t>(i)], style, filtering);
  }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace posekit::ui
