#pragma once
// Builds a Skeleton from joints given in any order, with parents named.
// build() checks everything at once and throws SkeletonError on the first problem.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "posekit/math/conventions.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// A one-DOF joint that follows another one-DOF joint (URDF's mimic), as a caller describes it:
// its value is multiplier * leader + offset, in radians and metres, whatever it is set to. The
// leader is named; build() resolves it into the joint's Mimic (skeleton.hpp), which holds its index.
struct MimicSpec {
  std::string leader;
  float multiplier = 1.0f;
  float offset = 0.0f;
};

// A spherical joint's swing-twist limits as a caller describes them (joint/swing_twist.hpp). Radians.
struct SwingTwistSpec {
  std::optional<glm::vec3> axis;  // the twist axis in the joint's frame; nullopt: toward the first child
  std::array<float, 4> halfAngles{kPiF, kPiF, kPiF, kPiF};  // +a, -a, +b, -b, each in [0, pi]
  float twistMin = -kPiF;  // in [-pi, pi], min <= max
  float twistMax = kPiF;
};

// A joint as a caller describes it. Angles in radians, lengths in metres.
struct JointSpec {
  std::string name;
  std::optional<std::string> parent;  // nullopt for the root
  JointType type = JointType::Fixed;
  RestOffset offset;
  glm::vec3 axis{0.0f, 0.0f, 1.0f};   // normalized by build(); must not be zero
  EulerOrder order = EulerOrder::XYZ;
  std::array<ParamLimit, kMaxParamsPerJoint> limits{};
  std::optional<ProxyBox> proxy;
  std::optional<MimicSpec> mimic;     // revolute and prismatic only, following one of those
  std::optional<SwingTwistSpec> swingTwist;  // spherical only; its angles then take no min or max
};

// What build() rejected. `joint` is the index of the offending spec in the order they were added
// (-1 when the problem is not one joint's), `field` the spec field ("name", "parent", "axis",
// "offset.translation", "offset.rotation", "limits.<param>", "proxy", "mimic", "swing", "swing.axis", "swing.limits", "twist"), `param` the parameter index
// within the joint for limit problems (-1 otherwise), and `detail` the message without context
// (limits in degrees or metres, as files write them).
class SkeletonError : public std::runtime_error {
 public:
  SkeletonError(int joint, std::string jointName, std::string field, std::string detail,
                int param = -1);
  int joint() const { return joint_; }
  const std::string& field() const { return field_; }
  int param() const { return param_; }
  const std::string& detail() const { return detail_; }

 private:
  int joint_;
  std::string field_;
  int param_;
  std::string detail_;
};

// The box drawn for a joint without an explicit proxy: along the bone to its first child
// (`toChild`, in the joint's frame), 20% of its length thick, the thickness kept within 1 cm and
// 8 cm times `figureScale` (1 for a figure in metres; importers of files in other units pass their
// size relative to a person's). A bone shorter than a micron times the scale gets no box.
ProxyBox boneProxy(const glm::vec3& toChild, float figureScale = 1.0f);

class SkeletonBuilder {
 public:
  explicit SkeletonBuilder(std::string name = {}) : name_(std::move(name)) {}

  // Adds a joint and returns its index among the added specs (not its final skeleton index).
  int addJoint(JointSpec spec);
  int specCount() const { return static_cast<int>(specs_.size()); }

  // Orders the joints parent-before-child and checks them: at least one joint, exactly one root,
  // non-empty unique names, known parents, no cycles, non-zero axes, finite numbers, limits with
  // min <= default <= max, mimics of a known one-DOF joint without cycles, swing-twist limits on
  // spherical joints only, with a twist axis (given or a first child's), half-angles in [0, 180]
  // degrees, twist min <= max within [-180, 180], no per-angle min or max, and the default
  // orientation inside. Throws SkeletonError
  // naming the first problem.
  Skeleton build() const;

 private:
  std::string name_;
  std::vector<JointSpec> specs_;
};

// The specs that build `skeleton` again, in skeleton order (explicit proxies only; derived boxes
// are derived again). SkeletonBuilder(skeleton.name()) fed these builds an equal skeleton.
std::vector<JointSpec> jointSpecs(const Skeleton& skeleton);

// A new skeleton like `skeleton` with joint `joint` composing its Euler angles in `order`. The
// joint's default angles are re-solved for the new order so the default pose keeps its
// orientation (nearestEuler, preferring angles inside the limits); build() throws SkeletonError
// when no such angles fit them. Throws std::invalid_argument when `joint` is out of range or not
// a spherical or free joint. Poses and animations are re-solved by reorderPose / reorderAnimation
// (animation/euler_tools.hpp).
Skeleton withEulerOrder(const Skeleton& skeleton, JointIndex joint, EulerOrder order);

}  // namespace posekit
