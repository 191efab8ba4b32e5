#pragma once
// What the hierarchy panel shows, with no UI in it: the rows of the joint tree (depth first,
// collapsed subtrees left out, a filter keeping matches and their ancestors), the flat list of
// matching joints, how far each depth is indented, and which part of a joint's path a
// breadcrumb of limited width shows.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::editor {

struct HierarchyRow {
  JointIndex joint = 0;
  int depth = 0;  // 0 for a root
  bool hasChildren = false;
};

// True when `name` passes `filter`: comma-separated terms, each a case-insensitive substring; a
// term starting with '-' excludes names containing the rest. Passes when some including term
// matches (or there are none) and no excluding term does; an empty filter passes everything.
bool nameMatchesFilter(std::string_view name, std::string_view filter);

// The tree's rows, depth first in skeleton order among siblings. Children of a joint in
// `collapsed` are left out (unless a filter is active: then every match is shown). With a
// non-empty filter, only joints that match or have a matching descendant are kept.
std::vector<HierarchyRow> hierarchyRows(const Skeleton& skeleton, std::span<const JointIndex> collapsed,
                                        std::string_view filter);
// Every joint whose name matches `filter`, in skeleton order (depth 0 each): the list mode.
std::vector<HierarchyRow> hierarchyListRows(const Skeleton& skeleton, std::string_view filter);

// Shift+click in the hierarchy: the joints of the rows from `anchor`'s row to `clicked`'s, both
// included, in row order from the anchor (so the clicked joint comes last and becomes active).
// Only {clicked} when the anchor has no row (collapsed away, filtered out, or nullopt).
std::vector<JointIndex> rowRange(std::span<const HierarchyRow> rows, std::optional<JointIndex> anchor, JointIndex clicked);

// The indent of one step down to `depth` (>= 1): `base` for the first three levels, then
// shrinking by 0.8 per level down to `least`, so deep trees stay narrow and shallow ones read as usual.
float hierarchyIndentStep(int depth, float base, float least);
// Where a row at `depth` starts: the sum of the steps down to it (0 for a root).
float hierarchyIndent(int depth, float base, float least);

// The joints from the root down to `joint`, both included.
std::vector<JointIndex> jointPath(const Skeleton& skeleton, JointIndex joint);

// The first of `widths` (a breadcrumb's parts, root first) to show so that the parts from it to
// the last, plus `ellipsis` when some are left out at the front, fit in `available`. The last part
// is always shown, even when it alone is too wide.
std::size_t breadcrumbFirst(std::span<const float> widths, float available, float ellipsis);

// The gimbal meter a spherical or free joint's row shows: how close its middle Euler angle is to
// +-90 degrees (gimbal lock), so trouble shows before it happens.
struct GimbalMeter {
  float distance = 0.0f;  // gimbalLockDistance: radians from +-90 degrees, 0 at lock, pi/2 at most
  float fill = 0.0f;      // what the meter shows: 1 - distance / 90 degrees, 0 (far) to 1 (locked)
  bool warning = false;   // within scene::kGimbalWarningRadians (10 degrees), as the joint panel warns
  int middleAxis = 0;     // the middle angle's axis (0 = x, 1 = y, 2 = z)
};
// nullopt for a joint without Euler angles (fixed, revolute, prismatic).
std::optional<GimbalMeter> gimbalMeter(const Skeleton& skeleton, const Pose& pose, JointIndex joint);

}  // namespace posekit::editor
