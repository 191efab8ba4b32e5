#include "posekit/skeleton/skeleton.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <utility>

namespace posekit {

Transform RestOffset::toTransform() const {
  return {eulerToMatrix(order, rotation), translation};
}

Transform ProxyBox::jointFromBox() const {
  return {eulerToMatrix(EulerOrder::XYZ, rotation), center};
}

std::span<const JointIndex> Skeleton::children(JointIndex i) const {
  return std::span(childList_).subspan(childStart_[i], childStart_[i + 1] - childStart_[i]);
}

std::optional<JointIndex> Skeleton::findJoint(std::string_view name) const {
  const auto it = std::lower_bound(byName_.begin(), byName_.end(), name,
                                   [](const auto& entry, std::string_view n) { return entry.first < n; });
  if (it == byName_.end() || it->first != name) return std::nullopt;
  return it->second;
}

std::optional<int> Skeleton::findParam(JointIndex joint, std::string_view paramName) const {
  const JointDesc& desc = joints_[joint];
  for (int p = 0; p < desc.paramCount(); ++p) {
    if (desc.paramName(p) == paramName) return desc.firstParam + p;
  }
  return std::nullopt;
}

const ParamLimit& Skeleton::paramLimit(int param) const {
  const JointDesc& desc = joints_[paramJoint_[param]];
  return desc.limits[param - desc.firstParam];
}

namespace {

// Side markers, left form first: suffixes, then motion-capture style prefixes (LeftArm, left_arm).
constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kSideSuffixes = {{
    {"_l", "_r"}, {"_L", "_R"}, {".L", ".R"}, {".l", ".r"}}};
constexpr std::array<std::pair<std::string_view, std::string_view>, 2> kSidePrefixes = {{
    {"Left", "Right"}, {"left", "right"}}};

struct SideMarker {
  Side side = Side::Center;
  std::string_view other;  // the marker of the other side
  bool prefix = false;
  std::size_t length = 0;
};

SideMarker findSideMarker(std::string_view name) {
  for (const auto& [left, right] : kSideSuffixes) {
    if (name.size() > left.size() && name.ends_with(left)) return {Side::Left, right, false, left.size()};
    if (name.size() > right.size() && name.ends_with(right)) return {Side::Right, left, false, right.size()};
  }
  for (const auto& [left, right] : kSidePrefixes) {
    for (const auto& [marker, other, side] : {std::tuple(left, right, Side::Left), std::tuple(right, left, Side::Right)}) {
      if (name.size() > marker.size() && name.starts_with(marker)) {
        const char next = name[marker.size()];
        if (next == '_' || (next >= 'A' && next <= 'Z')) return {side, other, true, marker.size()};
      }
    }
  }
  return {};
}

}  // namespace

Side sideOfName(std::string_view name) { return findSideMarker(name).side; }

std::optional<std::string> mirroredName(std::string_view name) {
  const SideMarker marker = findSideMarker(name);
  if (marker.side == Side::Center) return std::nullopt;
  if (marker.prefix) return std::string(marker.other) + std::string(name.substr(marker.length));
  return std::string(name.substr(0, name.size() - marker.length)) + std::string(marker.other);
}

}  // namespace posekit
