#pragma once
// Joint types and their traits: how many parameters each has, what they are called and whether
// they are angles or lengths. Everything that loops over a joint's parameters reads these traits,
// so adding a type means adding a row here and a case in jointMotion().

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace posekit {

enum class JointType : std::uint8_t { Fixed, Revolute, Prismatic, Spherical, Free };

inline constexpr std::array<JointType, 5> kAllJointTypes = {
    JointType::Fixed, JointType::Revolute, JointType::Prismatic, JointType::Spherical,
    JointType::Free};

inline constexpr int kMaxParamsPerJoint = 6;

enum class ParamKind : std::uint8_t { Angle, Length };

struct JointTraits {
  std::string_view name;  // as written in rig files
  int paramCount;
  std::array<std::string_view, kMaxParamsPerJoint> paramNames;
  std::array<ParamKind, kMaxParamsPerJoint> paramKinds;
  bool hasAxis;   // revolute and prismatic move about or along an axis
  bool hasOrder;  // spherical and free compose three Euler angles
  int eulerStart;  // where the three Euler angles (rx, ry, rz) start among the joint's parameters; -1 without
};

inline constexpr std::array<JointTraits, 5> kJointTraits = {{
    {"fixed", 0, {}, {}, false, false, -1},
    {"revolute", 1, {"angle"}, {ParamKind::Angle}, true, false, -1},
    {"prismatic", 1, {"distance"}, {ParamKind::Length}, true, false, -1},
    {"spherical", 3, {"rx", "ry", "rz"},
     {ParamKind::Angle, ParamKind::Angle, ParamKind::Angle}, false, true, 0},
    {"free", 6, {"tx", "ty", "tz", "rx", "ry", "rz"},
     {ParamKind::Length, ParamKind::Length, ParamKind::Length,
      ParamKind::Angle, ParamKind::Angle, ParamKind::Angle}, false, true, 3},
}};

// Every type with an Euler order has its three angles, and only those.
static_assert([] {
  for (const JointTraits& t : kJointTraits) {
    if (t.hasOrder != (t.eulerStart >= 0)) return false;
    if (t.hasOrder && (t.eulerStart + 3 > t.paramCount || t.paramNames[static_cast<std::size_t>(t.eulerStart)] != "rx"))
      return false;
  }
  return true;
}());

constexpr const JointTraits& traits(JointType type) {
  return kJointTraits[static_cast<std::size_t>(type)];
}
constexpr int paramCount(JointType type) { return traits(type).paramCount; }

std::string_view toString(JointType type);
std::optional<JointType> parseJointType(std::string_view text);

}  // namespace posekit
