#pragma once
// Onion skin (ghosts): the figure at frames before and after the playhead, drawn as translucent
// boxes in two tints (before the playhead warm, after it cool) that fade with their distance in
// time. Nothing is baked: each drawn frame samples the animation at the ghost frames and runs
// batched FK, so an edit of the pose or of a key shows in the ghosts at once. Ghost boxes carry
// pick id 0 and go into DrawList::ghosts, which neither picking nor the ID pass reads.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/box_instances.hpp"
#include "scene/scene_style.hpp"

namespace posekit::scene {

// How ghosts are spaced: every `step` frames from the playhead, or at the nearest key frames
// (frames where any DOF has a key).
enum class GhostSpacing : std::uint8_t { Frames, Keys };
std::string_view toString(GhostSpacing spacing);  // "frames", "keys"
std::optional<GhostSpacing> parseGhostSpacing(std::string_view text);

inline constexpr int kMaxGhosts = 10;      // per side
inline constexpr int kMaxGhostStep = 100;  // frames between ghosts in frames mode

struct OnionSkinSettings {
  bool enabled = false;
  int before = 3;  // ghosts before the playhead, 0..kMaxGhosts
  int after = 3;   // and after it
  GhostSpacing spacing = GhostSpacing::Frames;
  int step = 1;    // frames mode: a ghost every `step` frames, 1..kMaxGhostStep
  bool operator==(const OnionSkinSettings&) const = default;
};

// The settings with every number brought into its range.
OnionSkinSettings clamped(OnionSkinSettings settings);

enum class GhostSide : std::uint8_t { Before, After };

struct GhostFrame {
  double frame = 0;
  GhostSide side = GhostSide::Before;
  int distance = 1;    // 1 for the ghost nearest the playhead on its side, 2 for the next, ...
  float alpha = 0.0f;  // opacity of its boxes
};

// Opacity of the nearest and the farthest ghost of a side; those between are spaced evenly.
inline constexpr float kGhostNearAlpha = 0.45f;
inline constexpr float kGhostFarAlpha = 0.10f;
// The opacity of the ghost `distance` (1..count) of a side holding `count` ghosts.
float ghostAlpha(int distance, int count);

// Which frames get ghosts, farthest from the playhead first (the order they are drawn in, so the
// nearer ghosts lie over the farther), the two sides alternating at each distance. Frames mode:
// playhead - k * step for k = 1..before and playhead + k * step for k = 1..after; keys mode: the
// `before` key frames nearest the playhead strictly before it (by more than kFrameTolerance)
// and the `after` ones after it. Either way only frames within the animation's start..end count,
// so a playhead near an end has fewer ghosts on that side. Empty when the settings are off or
// the animation has no channels. `alpha` fades by the ghost's place among those of its side.
std::vector<GhostFrame> ghostFrames(const Animation& animation, double playhead, const OnionSkinSettings& settings);

// Writes the pose at `frame` into `params` (size skeleton.paramCount()): the figure as moving
// the playhead to `frame` would pose it. The window passes Editor::poseAt.
using GhostSampler = std::function<void(double frame, std::span<float> params)>;

// Builds the ghosts of one figure; keeps its buffers from call to call.
class OnionSkin {
 public:
  // Computes the ghost frames (ghostFrames), the pose at each from `sample`, their FK in one
  // batch, and appends their boxes to `out`: every joint's proxy box (zero-size proxies skipped)
  // in palette.ghostBefore or palette.ghostAfter with the ghost's alpha, pick id 0. Given the
  // live figure's world transforms (`figureWorld`, jointCount of them), a ghost box whose joint
  // has exactly the live figure's transform is left out: the figure's opaque box, drawn first at
  // the same depth, hides it anyway (the body of a clip that moves one arm), and drawing it would
  // only cost time. Throws std::invalid_argument when the animation or `figureWorld` does not fit
  // the skeleton.
  void build(const Skeleton& skeleton, const Animation& animation, double playhead, const OnionSkinSettings& settings,
             const Palette& palette, const GhostSampler& sample, BoxInstances& out,
             std::span<const glm::mat4> figureWorld = {});
  // The same with each ghost posed as Editor::poseAt poses a document holding `pose`: the
  // animation sampled there, DOFs no curve drives keep their values in `pose`, and what the
  // curves changed clamped to the limits (clampEdited; nothing clamped when `clampLimits` is
  // false, as with Ignore limits), so an unanimated DOF left outside its limits stays where it
  // is. Throws std::invalid_argument also when `pose` does not fit the skeleton.
  void build(const Skeleton& skeleton, const Animation& animation, double playhead, const Pose& pose,
             const OnionSkinSettings& settings, const Palette& palette, BoxInstances& out, bool clampLimits = true,
             std::span<const glm::mat4> figureWorld = {});

  // The last build's ghost frames, and the world transforms of ghost `index` (jointCount of them).
  std::span<const GhostFrame> frames() const { return frames_; }
  std::span<const glm::mat4> world(std::size_t index) const;

 private:
  std::vector<GhostFrame> frames_;
  std::vector<float> params_;     // every ghost's pose, one after the other
  std::vector<glm::mat4> world_;  // every ghost's world transforms
  std::optional<FkBuffers> scratch_;
  int jointCount_ = 0;
  int paramCount_ = 0;
};

}  // namespace posekit::scene
