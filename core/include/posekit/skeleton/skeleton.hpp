#pragma once
// The skeleton: an immutable tree of joints, stored parent-before-child in flat arrays.
// Build one with SkeletonBuilder; share it as std::shared_ptr<const Skeleton>.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "posekit/joint/joint_type.hpp"
#include "posekit/joint/swing_twist.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/math/transform.hpp"

namespace posekit {

using JointIndex = int;

enum class Side : std::uint8_t { Center, Left, Right };
inline constexpr JointIndex kNoParent = -1;

// One parameter's range and default, in radians or metres. Unlimited ends are infinite.
struct ParamLimit {
  float min = -std::numeric_limits<float>::infinity();
  float max = std::numeric_limits<float>::infinity();
  float defaultValue = 0.0f;

  bool isLimited() const { return min > -std::numeric_limits<float>::infinity() ||
                                  max < std::numeric_limits<float>::infinity(); }
  bool operator==(const ParamLimit&) const = default;
};

// The rest offset T0 as written: a translation, then a rotation of Euler angles (radians) in `order`.
struct RestOffset {
  glm::vec3 translation{0.0f};
  glm::vec3 rotation{0.0f};
  EulerOrder order = EulerOrder::XYZ;

  Transform toTransform() const;  // Translate(translation) * R(order, rotation)
  bool operator==(const RestOffset&) const = default;
};

// The box the app draws for a joint, in the joint's frame: centred at `center`, rotated by Euler
// angles `rotation` (radians, XYZ), with full edge lengths `size`. A zero size draws nothing.
struct ProxyBox {
  glm::vec3 center{0.0f};
  glm::vec3 size{0.0f};
  glm::vec3 rotation{0.0f};

  Transform jointFromBox() const;
  bool operator==(const ProxyBox&) const = default;
};

// A built mimic joint's coupling to its leader: value = multiplier * leader's value + offset (both
// one-DOF). The leader is a joint index here; MimicSpec (skeleton_builder.hpp) is the same
// coupling as a caller writes it, with the leader named, before the builder resolves it.
struct Mimic {
  JointIndex leader = kNoParent;
  float multiplier = 1.0f;
  float offset = 0.0f;
  bool operator==(const Mimic&) const = default;
};

struct JointDesc {
  std::string name;
  JointIndex parent = kNoParent;
  JointType type = JointType::Fixed;
  RestOffset offset;                 // T0: the joint frame relative to the parent's, at rest
  Transform parentFromRest;          // offset.toTransform(), computed once
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // unit length; revolute and prismatic only
  EulerOrder order = EulerOrder::XYZ;  // spherical and free only
  int firstParam = 0;                // where this joint's values start in a pose
  std::array<ParamLimit, kMaxParamsPerJoint> limits{};  // the first paramCount() are used
  std::optional<ProxyBox> explicitProxy;  // as given; nullopt: derived along the bone
  ProxyBox proxy;                    // the box to draw: explicit, or derived from the first child
  std::optional<Mimic> mimic;        // a revolute or prismatic joint following another one
  // A spherical joint's swing cone and twist range (joint/swing_twist.hpp), in place of limits on
  // its three angles (which are then unlimited); the twist axis resolved (given, or toward the
  // first child).
  std::optional<SwingTwistLimit> swingTwist;

  int paramCount() const { return posekit::paramCount(type); }
  // The pose index of the joint's first Euler angle (rx), or -1 for a type without Euler angles.
  int eulerParam() const { return traits(type).eulerStart < 0 ? -1 : firstParam + traits(type).eulerStart; }
  std::string_view paramName(int i) const { return traits(type).paramNames[i]; }
  ParamKind paramKind(int i) const { return traits(type).paramKinds[i]; }
};

// How the FK kernel moves a joint: its type, with revolute joints about a coordinate axis (the
// common case: elbows, knees) split out, since turning two columns beats a general rotation.
enum class FkMotion : std::uint8_t { Fixed, RevoluteX, RevoluteY, RevoluteZ, Revolute, Prismatic, Spherical, Free };

// What the FK kernel reads per joint, packed for it: the rest transform T0 as four aligned
// columns of a 4x4, the axis, and the indices. Built once by SkeletonBuilder.
struct alignas(16) FkJoint {
  float rest[16];   // column-major T0
  float axis[4];    // xyz: the unit axis (revolute, prismatic); +-1 on a coordinate axis
  JointIndex parent;
  int firstParam;
  FkMotion motion;
  EulerOrder order;
};

class Skeleton {
 public:
  const std::string& name() const { return name_; }
  int jointCount() const { return static_cast<int>(joints_.size()); }
  int paramCount() const { return paramCount_; }

  const JointDesc& joint(JointIndex i) const { return joints_[i]; }
  std::span<const JointDesc> joints() const { return joints_; }
  // parents()[i] < i for every joint but the root, which holds kNoParent.
  std::span<const JointIndex> parents() const { return parents_; }
  // True when `ancestor` lies on `joint`'s path to the root (`joint` itself excluded);
  // kNoParent, the world, is every joint's ancestor.
  bool isAncestor(JointIndex ancestor, JointIndex joint) const {
    if (ancestor == kNoParent) return true;
    for (JointIndex j = parents_[joint]; j != kNoParent; j = parents_[j]) {
      if (j == ancestor) return true;
    }
    return false;
  }
  // The joints as the FK kernel reads them, in skeleton order.
  std::span<const FkJoint> fkJoints() const { return fkJoints_; }
  // The children of joint i, in skeleton order.
  std::span<const JointIndex> children(JointIndex i) const;

  std::optional<JointIndex> findJoint(std::string_view name) const;
  // The pose index of the parameter named `paramName` of joint `joint`, if it has one.
  std::optional<int> findParam(JointIndex joint, std::string_view paramName) const;
  // The joint owning pose parameter `param`.
  JointIndex jointOfParam(int param) const { return paramJoint_[param]; }
  const ParamLimit& paramLimit(int param) const;
  // The mimic joints, each after every joint up its chain of leaders: the order applyMimic and
  // clampToLimits (pose.hpp) set them in.
  std::span<const JointIndex> mimicOrder() const { return mimicOrder_; }

  // The joint on the other side (`arm_l` <-> `arm_r`, `arm.L` <-> `arm.R`, `LeftArm` <->
  // `RightArm`), or the joint itself when it has no counterpart.
  JointIndex mirror(JointIndex i) const { return mirror_[i]; }
  // The side joint i is on, from its name (see sideOfName).
  Side side(JointIndex i) const { return side_[i]; }

 private:
  friend class SkeletonBuilder;
  Skeleton() = default;

  std::string name_;
  std::vector<JointDesc> joints_;
  std::vector<JointIndex> parents_;
  std::vector<FkJoint> fkJoints_;
  std::vector<JointIndex> childStart_;  // children of i: childList_[childStart_[i] .. childStart_[i+1])
  std::vector<JointIndex> childList_;
  std::vector<JointIndex> paramJoint_;
  std::vector<JointIndex> mirror_;
  std::vector<Side> side_;
  std::vector<JointIndex> mimicOrder_;
  std::vector<std::pair<std::string, JointIndex>> byName_;  // sorted by name
  int paramCount_ = 0;
};

// Which side a joint is on, from its name's marker: suffixes _l/_r, _L/_R, .L/.R, .l/.r, and
// prefixes Left/Right or left/right followed by '_' or a capital (LeftArm, left_arm).
Side sideOfName(std::string_view name);

// The name of the other side's counterpart ("hand_l" -> "hand_r"), or nullopt when `name` has no
// side marker.
std::optional<std::string> mirroredName(std::string_view name);

}  // namespace posekit
