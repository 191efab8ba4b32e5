#include "editor/hierarchy_rows.hpp"

#include <algorithm>
#include <cctype>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "scene/gizmo.hpp"

namespace posekit::editor {
namespace {

bool containsIgnoringCase(std::string_view text, std::string_view part) {
  if (part.empty()) return true;
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const auto it = std::search(text.begin(), text.end(), part.begin(), part.end(),
                              [&](char a, char b) { return lower(a) == lower(b); });
  return it != text.end();
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

bool filterActive(std::string_view filter) {
  return std::any_of(filter.begin(), filter.end(), [](char c) { return c != ',' && !std::isspace(static_cast<unsigned char>(c)); });
}

}  // namespace

bool nameMatchesFilter(std::string_view name, std::string_view filter) {
  bool anyInclude = false, included = false;
  while (true) {
    const std::size_t comma = filter.find(',');
    std::string_view term = trim(filter.substr(0, comma));
    if (!term.empty() && term.front() == '-') {
      term = trim(term.substr(1));
      if (!term.empty() && containsIgnoringCase(name, term)) return false;
    } else if (!term.empty()) {
      anyInclude = true;
      included = included || containsIgnoringCase(name, term);
    }
    if (comma == std::string_view::npos) break;
    filter.remove_prefix(comma + 1);
  }
  return !anyInclude || included;
}

std::vector<HierarchyRow> hierarchyRows(const Skeleton& skeleton, std::span<const JointIndex> collapsed,
                                        std::string_view filter) {
  const int count = skeleton.jointCount();
  const bool filtering = filterActive(filter);
  // Parents come before children, so one backward pass marks every joint with a match below it.
  std::vector<char> keep(static_cast<std::size_t>(count), 1);
  if (filtering) {
    for (JointIndex i = 0; i < count; ++i) keep[i] = nameMatchesFilter(skeleton.joint(i).name, filter) ? 1 : 0;
    for (JointIndex i = count - 1; i >= 0; --i) {
      const JointIndex parent = skeleton.joint(i).parent;
      if (keep[i] && parent != kNoParent) keep[parent] = 1;
    }
  }
  std::vector<HierarchyRow> rows;
  rows.reserve(static_cast<std::size_t>(count));
  // An explicit stack, not recursion: a 1,000-joint chain is 1,000 levels deep.
  std::vector<HierarchyRow> stack;
  for (JointIndex i = count - 1; i >= 0; --i) {
    if (skeleton.joint(i).parent == kNoParent && keep[i]) stack.push_back({i, 0, !skeleton.children(i).empty()});
  }
  while (!stack.empty()) {
    const HierarchyRow row = stack.back();
    stack.pop_back();
    rows.push_back(row);
    const bool open = filtering || std::find(collapsed.begin(), collapsed.end(), row.joint) == collapsed.end();
    if (!open) continue;
    const auto children = skeleton.children(row.joint);
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      if (keep[*it]) stack.push_back({*it, row.depth + 1, !skeleton.children(*it).empty()});
    }
  }
  return rows;
}

std::vector<HierarchyRow> hierarchyListRows(const Skeleton& skeleton, std::string_view filter) {
  std::vector<HierarchyRow> rows;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    if (nameMatchesFilter(skeleton.joint(i).name, filter)) rows.push_back({i, 0, false});
  }
  return rows;
}

float hierarchyIndentStep(int depth, float base, float least) {
  if (depth <= 3) return base;
  // 0.8^(depth - 3), stopping once it is below `least` (no need to multiply a thousand times).
  float step = base;
  for (int d = 4; d <= depth && step > least; ++d) step *= 0.8f;
  return std::max(step, least);
}

float hierarchyIndent(int depth, float base, float least) {
  float x = 0.0f;
  int d = 1;
  for (; d <= depth; ++d) {
    const float step = hierarchyIndentStep(d, base, least);
    if (step <= least) break;
    x += step;
  }
  if (d <= depth) x += static_cast<float>(depth - d + 1) * least;  // the rest all step by `least`
  return x;
}

std::vector<JointIndex> jointPath(const Skeleton& skeleton, JointIndex joint) {
  std::vector<JointIndex> path;
  for (JointIndex j = joint; j != kNoParent; j = skeleton.joint(j).parent) path.push_back(j);
  std::reverse(path.begin(), path.end());
  return path;
}

std::size_t breadcrumbFirst(std::span<const float> widths, float available, float ellipsis) {
  if (widths.empty()) return 0;
  float total = 0.0f;
  for (float w : widths) total += w;
  if (total <= available) return 0;
  std::size_t first = widths.size() - 1;
  float used = widths.back() + ellipsis;
  while (first > 0 && used + widths[first - 1] <= available) {
    --first;
    used += widths[first];
  }
  return first;
}

std::optional<GimbalMeter> gimbalMeter(const Skeleton& skeleton, const Pose& pose, JointIndex joint) {
  const JointDesc& desc = skeleton.joint(joint);
  const int first = desc.eulerParam();
  if (first < 0) return std::nullopt;
  const auto& params = pose.params;
  const glm::vec3 angles(params.at(static_cast<std::size_t>(first)), params.at(static_cast<std::size_t>(first) + 1),
                         params.at(static_cast<std::size_t>(first) + 2));
  GimbalMeter meter;
  meter.distance = gimbalLockDistance(desc.order, angles);
  meter.fill = std::clamp(1.0f - meter.distance / (0.5f * kPiF), 0.0f, 1.0f);
  meter.warning = meter.distance < scene::kGimbalWarningRadians;
  meter.middleAxis = eulerAxis(desc.order, 1);
  return meter;
}

std::vector<JointIndex> rowRange(std::span<const HierarchyRow> rows, std::optional<JointIndex> anchor, JointIndex clicked) {
  const auto find = [&](JointIndex joint) {
    return std::find_if(rows.begin(), rows.end(), [&](const HierarchyRow& row) { return row.joint == joint; });
  };
  const auto to = find(clicked);
  const auto from = anchor ? find(*anchor) : rows.end();
  if (from == rows.end() || to == rows.end()) return {clicked};
  std::vector<JointIndex> joints;
  const std::ptrdiff_t step = from <= to ? 1 : -1;
  for (auto it = from;; it += step) {
    joints.push_back(it->joint);
    if (it == to) break;
  }
  return joints;
}

}  // namespace posekit::editor
