#include "posekit/skeleton/skeleton.hpp"

#include <algorithm>
#include <array>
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

std::optional<std::string> mirroredName(std::string_view name) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kSuffixes = {{
      {"_l", "_r"}, {"_L", "_R"}, {".L", ".R"}, {".l", ".r"}}};
  for (const auto& [left, right] : kSuffixes) {
    for (const auto& [from, to] : {std::pair(left, right), std::pair(right, left)}) {
      if (name.size() > from.size() && name.ends_with(from)) {
        return std::string(name.substr(0, name.size() - from.size())) + std::string(to);
      }
    }
  }
  // Motion-capture style prefixes: LeftArm, Left_Arm, left_arm.
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 2> kPrefixes = {{
      {"Left", "Right"}, {"left", "right"}}};
  for (const auto& [left, right] : kPrefixes) {
    for (const auto& [from, to] : {std::pair(left, right), std::pair(right, left)}) {
      if (name.size() > from.size() && name.starts_with(from)) {
        const char next = name[from.size()];
        if (next == '_' || (next >= 'A' && next <= 'Z')) {
          return std::string(to) + std::string(name.substr(from.size()));
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace posekit
