#include "scene/onion_skin.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "posekit/math/transform.hpp"

namespace posekit::scene {
namespace {

// Up to `count` key frames of any channel strictly before (or, `after`, after) `playhead`, within
// [lo, hi], nearest first.
std::vector<double> nearestKeyFrames(const Animation& animation, double playhead, int count, bool after) {
  std::vector<double> frames;
  if (count <= 0) return frames;
  const double lo = animation.start() - kFrameTolerance;
  const double hi = animation.end() + kFrameTolerance;
  for (const Channel& channel : animation.channels()) {
    // Key frames by index, so a sampled curve (a key every frame) reads like a keyed one.
    const Curve& curve = channel.curve;
    const std::size_t keyCount = curve.keyCount();
    // After: up from the first key past the playhead; before: down from the last key before it.
    const std::size_t first = after ? curve.keysThrough(playhead) : curve.keysBefore(playhead);
    // Each curve gives at most `count` candidates: its own nearest keys on that side.
    if (after) {
      for (std::size_t i = first, taken = 0; i < keyCount && taken < static_cast<std::size_t>(count); ++i) {
        const double f = curve.keyFrame(i);
        if (f > hi) break;
        if (f < lo) continue;
        frames.push_back(f);
        ++taken;
      }
    } else {
      for (std::size_t i = first, taken = 0; i > 0 && taken < static_cast<std::size_t>(count);) {
        const double f = curve.keyFrame(--i);
        if (f < lo) break;
        if (f > hi) continue;
        frames.push_back(f);
        ++taken;
      }
    }
  }
  // Nearest first, each frame once (keys of different curves at the same frame are one key frame).
  if (after) std::sort(frames.begin(), frames.end());
  else std::sort(frames.begin(), frames.end(), std::greater<>());
  frames.erase(std::unique(frames.begin(), frames.end(),
                           [](double a, double b) { return std::abs(a - b) <= kFrameTolerance; }),
               frames.end());
  if (frames.size() > static_cast<std::size_t>(count)) frames.resize(static_cast<std::size_t>(count));
  return frames;
}

// The frames of one side, nearest first.
std::vector<double> sideFrames(const Animation& animation, double playhead, const OnionSkinSettings& s, GhostSide side) {
  const bool after = side == GhostSide::After;
  const int count = after ? s.after : s.before;
  if (s.spacing == GhostSpacing::Keys) return nearestKeyFrames(animation, playhead, count, after);
  std::vector<double> frames;
  for (int k = 1; k <= count; ++k) {
    const double frame = playhead + (after ? 1.0 : -1.0) * k * s.step;
    if (frame < animation.start() - kFrameTolerance || frame > animation.end() + kFrameTolerance) break;
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace

std::string_view toString(GhostSpacing spacing) {
  switch (spacing) {
    case GhostSpacing::Frames: return "frames";
    case GhostSpacing::Keys: return "keys";
  }
  return "frames";
}

std::optional<GhostSpacing> parseGhostSpacing(std::string_view text) {
  if (text == "frames") return GhostSpacing::Frames;
  if (text == "keys") return GhostSpacing::Keys;
  return std::nullopt;
}

OnionSkinSettings clamped(OnionSkinSettings settings) {
  settings.before = std::clamp(settings.before, 0, kMaxGhosts);
  settings.after = std::clamp(settings.after, 0, kMaxGhosts);
  settings.step = std::clamp(settings.step, 1, kMaxGhostStep);
  return settings;
}

float ghostAlpha(int distance, int count) {
  if (count <= 1) return kGhostNearAlpha;
  const float t = static_cast<float>(distance - 1) / static_cast<float>(count - 1);
  return kGhostNearAlpha + (kGhostFarAlpha - kGhostNearAlpha) * std::clamp(t, 0.0f, 1.0f);
}

std::vector<GhostFrame> ghostFrames(const Animation& animation, double playhead, const OnionSkinSettings& settings) {
  std::vector<GhostFrame> ghosts;
  if (!settings.enabled || animation.channels().empty() || !std::isfinite(playhead)) return ghosts;
  const OnionSkinSettings s = clamped(settings);
  const std::vector<double> before = sideFrames(animation, playhead, s, GhostSide::Before);
  const std::vector<double> after = sideFrames(animation, playhead, s, GhostSide::After);
  const int beforeCount = static_cast<int>(before.size());
  const int afterCount = static_cast<int>(after.size());
  // Farthest first: a ghost's fade follows its place on its side, so the side's last is the faintest.
  for (int d = std::max(beforeCount, afterCount); d >= 1; --d) {
    if (d <= beforeCount) ghosts.push_back({before[d - 1], GhostSide::Before, d, ghostAlpha(d, s.before)});
    if (d <= afterCount) ghosts.push_back({after[d - 1], GhostSide::After, d, ghostAlpha(d, s.after)});
  }
  return ghosts;
}

void OnionSkin::build(const Skeleton& skeleton, const Animation& animation, double playhead, const Pose& pose,
                      const OnionSkinSettings& settings, const Palette& palette, BoxInstances& out, bool clampLimits,
                      std::span<const glm::mat4> figureWorld) {
  const int params = skeleton.paramCount();
  if (static_cast<int>(pose.params.size()) != params) {
    throw std::invalid_argument("OnionSkin::build: pose has " + std::to_string(pose.params.size()) +
                                " parameters, skeleton has " + std::to_string(params));
  }
  const GhostSampler sample = [&](double frame, std::span<float> into) {
    samplePlayheadPose(skeleton, animation, frame, pose.params, into, !clampLimits);
  };
  build(skeleton, animation, playhead, settings, palette, sample, out, figureWorld);
}

void OnionSkin::build(const Skeleton& skeleton, const Animation& animation, double playhead,
                      const OnionSkinSettings& settings, const Palette& palette, const GhostSampler& sample,
                      BoxInstances& out, std::span<const glm::mat4> figureWorld) {
  const int joints = skeleton.jointCount();
  const int params = skeleton.paramCount();
  if (animation.paramCount() != params || animation.jointCount() != joints) {
    throw std::invalid_argument("OnionSkin::build: the animation has " + std::to_string(animation.paramCount()) +
                                " parameters, the skeleton " + std::to_string(params));
  }
  if (!figureWorld.empty() && static_cast<int>(figureWorld.size()) != joints) {
    throw std::invalid_argument("OnionSkin::build: figureWorld has " + std::to_string(figureWorld.size()) +
                                " transforms, the skeleton " + std::to_string(joints) + " joints");
  }
  frames_ = ghostFrames(animation, playhead, settings);
  if (frames_.empty()) return;
  if (!scratch_ || jointCount_ != joints || paramCount_ != params) {
    scratch_.emplace(skeleton);
    jointCount_ = joints;
    paramCount_ = params;
  }
  const std::size_t ghostCount = frames_.size();
  params_.resize(ghostCount * static_cast<std::size_t>(params));
  world_.resize(ghostCount * static_cast<std::size_t>(joints));
  for (std::size_t g = 0; g < ghostCount; ++g) {
    sample(frames_[g].frame, std::span<float>(params_).subspan(g * static_cast<std::size_t>(params), static_cast<std::size_t>(params)));
  }
  computeWorldTransformsBatch(skeleton, params_, world_, *scratch_);

  for (std::size_t g = 0; g < ghostCount; ++g) {
    const GhostFrame& ghost = frames_[g];
    const glm::vec4 color(ghost.side == GhostSide::Before ? palette.ghostBefore : palette.ghostAfter, ghost.alpha);
    const std::span<const glm::mat4> w = world(g);
    for (JointIndex i = 0; i < joints; ++i) {
      const ProxyBox& box = skeleton.joint(i).proxy;
      if (box.size.x <= 0.0f || box.size.y <= 0.0f || box.size.z <= 0.0f) continue;
      if (!figureWorld.empty() && w[static_cast<std::size_t>(i)] == figureWorld[static_cast<std::size_t>(i)]) continue;
      out.add({w[static_cast<std::size_t>(i)] * toMat4(box.jointFromBox()), glm::vec4(box.size, 0.0f), color});
    }
  }
}

std::span<const glm::mat4> OnionSkin::world(std::size_t index) const {
  if (index >= frames_.size()) throw std::invalid_argument("OnionSkin::world: no ghost " + std::to_string(index));
  return std::span<const glm::mat4>(world_).subspan(index * static_cast<std::size_t>(jointCount_),
                                                     static_cast<std::size_t>(jointCount_));
}

}  // namespace posekit::scene
