#pragma once
// An animation of one skeleton: a scene frame rate, a start and end frame, one curve per animated
// DOF, and per spherical or free joint how its three rotation angles interpolate.
//
// Time t in seconds is frame t * fps (frame 0 at t = 0). Frames may be fractional. Start and end
// are the playback range; sampling outside it is allowed and follows each curve's extrapolation.
//
// Rotation interpolation of a spherical or free joint (its rx, ry, rz DOFs):
//   Euler       (the default) each angle follows its own curve.
//   Quaternion  the keyed orientations are slerped (shortest path). Segments run between adjacent
//               frames of the union of the three curves' keys (they are expected to share frames);
//               at each end the angles are the curves' values there, turned into a rotation with
//               eulerToMatrix in the joint's order. The slerp parameter u is the linear fraction of
//               the segment for Linear, 0 (hold) for Step and smoothstep 3u^2 - 2u^3 for Cubic and
//               Bezier, taking the interpolation of the first of rx, ry, rz that has a key where the
//               segment starts. The result goes back to angles with matrixToEuler, choosing of the
//               two decompositions (each angle shifted by whole turns) the one nearest the
//               per-angle linear blend of the segment's end angles, so angles stay continuous.
//               At a key frame the angles are the curves' values exactly. Before the first and
//               after the last key frame the curves' own values are used; if any of the three
//               curves cycles, the joint repeats the union's key range instead.
//   An unanimated angle of a quaternion joint takes its default.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "posekit/animation/curve.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

enum class RotationInterpolation : std::uint8_t { Euler, Quaternion };

std::string_view toString(RotationInterpolation mode);  // "euler", "quaternion"
std::optional<RotationInterpolation> parseRotationInterpolation(std::string_view text);

// One animated DOF: the pose index it drives and its curve (radians or metres).
struct Channel {
  int param = 0;
  Curve curve;
  bool operator==(const Channel&) const = default;
};

class Animation {
 public:
  // No channels yet, every joint in Euler mode. Throws std::invalid_argument unless fps is finite
  // and above 0 and start <= end, both finite.
  Animation(const Skeleton& skeleton, double fps, double start, double end);

  double fps() const { return fps_; }
  double start() const { return start_; }
  double end() const { return end_; }
  void setFps(double fps);                      // same checks as the constructor
  void setRange(double start, double end);

  double frameAtTime(double seconds) const { return seconds * fps_; }
  double timeAtFrame(double frame) const { return frame / fps_; }

  // The skeleton shape this animation was made for.
  int paramCount() const { return static_cast<int>(channelOfParam_.size()); }
  int jointCount() const { return static_cast<int>(rotation_.size()); }

  // Every animated DOF, in ascending param order.
  std::span<const Channel> channels() const { return channels_; }
  // The channel index of pose parameter `param`, or -1 when it is not animated (or out of range).
  int channelOf(int param) const {
    return param >= 0 && param < paramCount() ? channelOfParam_[static_cast<std::size_t>(param)] : -1;
  }
  // The curve driving `param`, or nullptr.
  const Curve* curve(int param) const;
  // Adds or replaces the curve of `param`. Throws std::invalid_argument when `param` is out of range.
  void setCurve(int param, Curve curve);
  // Removes the curve of `param`; false when it had none.
  bool removeCurve(int param);

  RotationInterpolation rotationInterpolation(JointIndex joint) const { return rotation_.at(static_cast<std::size_t>(joint)); }
  // Throws std::invalid_argument unless `joint` is a spherical or free joint (or mode is Euler).
  void setRotationInterpolation(JointIndex joint, RotationInterpolation mode);
  // The first rotation DOF (rx) of `joint`: firstParam for spherical, firstParam + 3 for free;
  // -1 for joints without Euler angles.
  int rotationParam(JointIndex joint) const { return rotationParam_.at(static_cast<std::size_t>(joint)); }

  // The joints in Quaternion mode, ascending.
  std::span<const JointIndex> quaternionJoints() const { return quaternionJoints_; }
  // True when `param` is a rotation DOF of a joint in Quaternion mode.
  bool viaQuaternion(int param) const { return quaternionParam_[static_cast<std::size_t>(param)] != 0; }

  // Equal fps, range, channels and rotation modes (the rotation caches follow from those).
  bool operator==(const Animation& other) const;

  // A quaternion joint's keyed orientations, cached: the union of its three curves' key frames,
  // each with its angles (unanimated ones at their defaults), its rotation and the interpolation
  // of the segment it starts. Rebuilt from the channels by setCurve, removeCurve and
  // setRotationInterpolation, so sampling slerps between stored rotations instead of building
  // two per sample. Made for the order and defaults the joint had at construction; sampling with
  // a skeleton whose joint differs works from the curves instead.
  struct RotationKey {
    double frame = 0;
    glm::vec3 angles{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    Interpolation interp = Interpolation::Linear;
    // The slerp to the next key, prepared: its rotation on this one's side of the sphere, the
    // angle between the two and its sine (0 when they are near parallel and blend linearly).
    glm::quat next{1.0f, 0.0f, 0.0f, 0.0f};
    float angle = 0.0f;
    float sine = 0.0f;
  };
  struct RotationCache {
    EulerOrder order = EulerOrder::XYZ;
    glm::vec3 defaults{0.0f};
    bool cycles = false;             // one of the three curves cycles
    std::vector<RotationKey> keys;   // ascending frames; empty when no angle is animated
  };
  // The cache of a joint in Quaternion mode (empty keys for other joints).
  const RotationCache& rotationCache(JointIndex joint) const { return rotationCaches_.at(static_cast<std::size_t>(joint)); }

 private:
  void rebuildRotationCache(JointIndex joint);
  void rebuildRotationCacheOfParam(int param);

  double fps_;
  double start_;
  double end_;
  std::vector<Channel> channels_;
  std::vector<int> channelOfParam_;              // per param; -1 when unanimated
  std::vector<RotationInterpolation> rotation_;  // per joint
  std::vector<int> rotationParam_;               // per joint; -1 without Euler angles
  std::vector<std::uint8_t> quaternionParam_;    // per param: 1 for rotation DOFs of quaternion joints
  std::vector<JointIndex> quaternionJoints_;     // ascending
  std::vector<RotationCache> rotationCaches_;    // per joint
  std::vector<JointIndex> jointOfParam_;         // per param
};

// Where each channel's last sample fell, so that playing in frame order finds every curve's
// segment without searching. Only a hint: results never depend on it. One per animation (and
// per playhead); rebuild it when the animation's channels change.
struct AnimationCursor {
  AnimationCursor() = default;
  explicit AnimationCursor(const Animation& animation)
      : segments(animation.channels().size(), 0), rotationKeys(static_cast<std::size_t>(animation.jointCount()), 0) {}
  std::vector<int> segments;      // per channel
  std::vector<int> rotationKeys;  // per joint: where in its rotation cache the last sample fell
};

// Writes the animation's values at `frame` into `params` (size skeleton.paramCount()): animated
// DOFs from their curves (quaternion joints as above), the rest their defaults. Never allocates.
// Throws std::invalid_argument when the animation was made for a different skeleton shape, when
// `params` has the wrong size, or when `cursor` does not have one entry per channel.
void sampleAnimation(const Skeleton& skeleton, const Animation& animation, double frame,
                     std::span<float> params);
void sampleAnimation(const Skeleton& skeleton, const Animation& animation, double frame,
                     std::span<float> params, AnimationCursor& cursor);

// The pose at `frame`, allocating it; for tools and tests rather than playback.
Pose samplePose(const Skeleton& skeleton, const Animation& animation, double frame);

// The pose the playhead makes at `frame` over `current`, the pose being edited (both whole poses'
// values, `into` not overlapping `current`): the animated DOFs sampled, every DOF no curve drives
// keeping its current value, and what that changed clamped to the limits as an edit
// (clampEdited, nothing clamped with `ignoreLimits`). What the window shows when scrubbed there,
// and what its onion-skin ghosts and motion trails show. Never allocates.
void samplePlayheadPose(const Skeleton& skeleton, const Animation& animation, double frame,
                        std::span<const float> current, std::span<float> into, bool ignoreLimits = false);

}  // namespace posekit
