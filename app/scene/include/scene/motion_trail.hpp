#pragma once
// Motion trails: the path of joint origins over whole frames around the playhead, computed on the
// CPU (sampling and FK of every frame of the range, batched through computeWorldTransformsBatch)
// and drawn as 2D overlay drawing projected from the world (over the figure, not depth-tested).
//   Points: each trailed joint's world origin at every whole frame of the range.
//   Speed: m/s (world units per second) per segment, |p[i+1] - p[i]| * fps; a point's speed is the
//     mean of the segments either side (the one segment at an end). Colours run slow -> fast,
//     blue -> yellow -> red, on the min..max of the speeds of every trail drawn together (the
//     span at least kTrailMinSpeedSpan, so a near-steady motion does not sweep the whole scale).
//   Key marks: a frame is a key frame of a joint's trail when a key of a DOF that moves the joint's
//     origin lies on it: any DOF of a joint above it (and, for a mimic joint among them, its
//     leader's), and the joint's own translations (prismatic distance, free tx ty tz). A joint's own
//     rotation turns its children, not its origin, so its rotation keys do not mark its own trail.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/overlay.hpp"

namespace posekit::scene {

inline constexpr float kTrailMinSpeedSpan = 0.1f;  // m/s
inline constexpr float kTrailLineWidth = 2.0f;     // pixels
inline constexpr float kTrailDotRadius = 2.0f;     // pixels, a frame's dot
inline constexpr float kTrailKeyDotRadius = 4.5f;  // pixels, a key frame's dot
inline constexpr float kTrailKeyPickPixels = 6.0f; // a click this near a key dot's centre takes it

// Whole frames first..last, inclusive.
struct TrailRange {
  int first = 0;
  int last = 0;
  int frameCount() const { return last - first + 1; }
  bool operator==(const TrailRange&) const = default;
};

// The frames a trail covers: the playhead's nearest whole frame +-halfWidth frames, or the whole
// range when `whole`; either clipped to the playback range [ceil(start), floor(end)]. nullopt when
// nothing is left (a playback range holding no whole frame).
std::optional<TrailRange> trailRange(double playhead, int halfWidth, bool whole, double start, double end);

// The joints a trail shows the origins of, whose DOFs' keys mark it (see the top): every DOF of the
// joints above `joint`, their mimic leaders', and `joint`'s own Length DOFs. Ascending.
std::vector<int> trailKeyParams(const Skeleton& skeleton, JointIndex joint);

// One joint's trail in MotionTrails: `positions`, `speeds` and `keys` hold frameCount entries
// each from `first`.
struct JointTrail {
  JointIndex joint = 0;
  std::size_t first = 0;
};

struct MotionTrails {
  TrailRange range;
  double fps = 24.0;
  std::vector<JointTrail> trails;
  std::vector<glm::vec3> positions;  // world origin per trail per frame
  std::vector<float> speeds;         // m/s per trail per frame (see the top)
  std::vector<std::uint8_t> keys;    // 1 where that frame is a key frame of the trail's joint
  float minSpeed = 0.0f, maxSpeed = 0.0f;  // over every point
  bool empty() const { return trails.empty(); }
  std::span<const glm::vec3> positionsOf(const JointTrail& t) const {
    return std::span<const glm::vec3>(positions).subspan(t.first, static_cast<std::size_t>(range.frameCount()));
  }
  std::span<const float> speedsOf(const JointTrail& t) const {
    return std::span<const float>(speeds).subspan(t.first, static_cast<std::size_t>(range.frameCount()));
  }
  std::span<const std::uint8_t> keysOf(const JointTrail& t) const {
    return std::span<const std::uint8_t>(keys).subspan(t.first, static_cast<std::size_t>(range.frameCount()));
  }
  // 0 (slowest) .. 1 (fastest) on the shared scale.
  float speedFraction(float speed) const;
};

// Writes the pose at whole frame `frame` into `params` (size skeleton.paramCount()).
using TrailSampler = std::function<void(int frame, std::span<float> params)>;

// Builds trails, reusing its buffers from call to call (no allocation once they have grown).
class MotionTrailBuilder {
 public:
  // The trails of `joints` over `range`: each frame's pose from `sample`, FK of all of them in
  // one computeWorldTransformsBatch call, key marks from `animation`'s curves (keys within
  // kFrameTolerance of a whole frame). `out` is overwritten. Throws std::invalid_argument for a
  // joint out of range or an animation of another skeleton shape.
  void build(const Skeleton& skeleton, const Animation& animation, TrailRange range,
             std::span<const JointIndex> joints, const TrailSampler& sample, MotionTrails& out);

 private:
  std::vector<float> params_;
  std::vector<glm::mat4> world_;
  std::optional<FkBuffers> scratch_;
  const Skeleton* scratchFor_ = nullptr;
  int scratchJoints_ = -1, scratchParams_ = -1;
  std::vector<int> keyParams_;
};

// The colour of a speed fraction (0 slow: blue, 0.5: yellow, 1 fast: red), opaque.
glm::vec4 trailSpeedColor(float fraction);

// The trails into `out` (appended): a segment per frame pair in its speed's colour, a dot per
// frame, a larger dot with a dark rim per key frame. `size` is the viewport in pixels.
void drawMotionTrails(const MotionTrails& trails, const OrbitCamera& camera, glm::vec2 size, Overlay& out);

// A key dot as the viewport shows it.
struct TrailKeyMark {
  JointIndex joint = 0;
  int frame = 0;
  glm::vec2 screen{0.0f};  // viewport pixels
};
// Every key dot in front of the camera, projected, trail after trail.
std::vector<TrailKeyMark> trailKeyMarks(const MotionTrails& trails, const OrbitCamera& camera, glm::vec2 size);
// The key dot nearest `cursor` within `radius` pixels (the last drawn on a tie: it is on top).
std::optional<TrailKeyMark> pickTrailKey(const MotionTrails& trails, const OrbitCamera& camera, glm::vec2 size,
                                         glm::vec2 cursor, float radius = kTrailKeyPickPixels);

}  // namespace posekit::scene
