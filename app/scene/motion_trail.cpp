#include "scene/motion_trail.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "posekit/joint/joint_type.hpp"

namespace posekit::scene {

std::optional<TrailRange> trailRange(double playhead, int halfWidth, bool whole, double start, double end) {
  if (!std::isfinite(playhead) || !std::isfinite(start) || !std::isfinite(end)) return std::nullopt;
  const double lo = std::ceil(start - kFrameTolerance), hi = std::floor(end + kFrameTolerance);
  if (lo > hi) return std::nullopt;
  double first = lo, last = hi;
  if (!whole) {
    const double centre = std::round(playhead);
    const double half = std::max(0, halfWidth);
    first = std::max(lo, centre - half);
    last = std::min(hi, centre + half);
    if (first > last) return std::nullopt;  // the playhead lies further than halfWidth outside the range
  }
  return TrailRange{static_cast<int>(first), static_cast<int>(last)};
}

std::vector<int> trailKeyParams(const Skeleton& skeleton, JointIndex joint) {
  if (joint < 0 || joint >= skeleton.jointCount()) {
    throw std::invalid_argument("trailKeyParams: joint " + std::to_string(joint) + " of " + std::to_string(skeleton.jointCount()));
  }
  std::vector<int> params;
  const auto addAll = [&](JointIndex j) {
    const JointDesc& d = skeleton.joint(j);
    for (int p = 0; p < d.paramCount(); ++p) params.push_back(d.firstParam + p);
    if (d.mimic) {
      const JointDesc& leader = skeleton.joint(d.mimic->leader);
      for (int p = 0; p < leader.paramCount(); ++p) params.push_back(leader.firstParam + p);
    }
  };
  const JointDesc& own = skeleton.joint(joint);
  for (int p = 0; p < own.paramCount(); ++p) {
    if (own.paramKind(p) == ParamKind::Length) params.push_back(own.firstParam + p);
  }
  if (own.mimic && own.type == JointType::Prismatic) {
    const JointDesc& leader = skeleton.joint(own.mimic->leader);
    for (int p = 0; p < leader.paramCount(); ++p) params.push_back(leader.firstParam + p);
  }
  for (JointIndex j = own.parent; j != kNoParent; j = skeleton.joint(j).parent) addAll(j);
  std::sort(params.begin(), params.end());
  params.erase(std::unique(params.begin(), params.end()), params.end());
  return params;
}

float MotionTrails::speedFraction(float speed) const {
  const float span = std::max(maxSpeed - minSpeed, kTrailMinSpeedSpan);
  return std::clamp((speed - minSpeed) / span, 0.0f, 1.0f);
}

void MotionTrailBuilder::build(const Skeleton& skeleton, const Animation& animation, TrailRange range,
                               std::span<const JointIndex> joints, const TrailSampler& sample, MotionTrails& out) {
  if (animation.paramCount() != skeleton.paramCount() || animation.jointCount() != skeleton.jointCount()) {
    throw std::invalid_argument("MotionTrailBuilder::build: the animation was made for another skeleton shape");
  }
  for (const JointIndex j : joints) {
    if (j < 0 || j >= skeleton.jointCount()) {
      throw std::invalid_argument("MotionTrailBuilder::build: joint " + std::to_string(j) + " of " +
                                  std::to_string(skeleton.jointCount()));
    }
  }
  out.range = range;
  out.fps = animation.fps();
  out.trails.clear();
  out.positions.clear();
  out.speeds.clear();
  out.keys.clear();
  out.minSpeed = out.maxSpeed = 0.0f;
  const int frames = range.frameCount();
  if (frames <= 0 || joints.empty()) return;

  // Every frame's pose, then FK of all of them at once (poses across SIMD lanes).
  const std::size_t paramCount = static_cast<std::size_t>(skeleton.paramCount());
  const std::size_t jointCount = static_cast<std::size_t>(skeleton.jointCount());
  params_.resize(paramCount * static_cast<std::size_t>(frames));
  world_.resize(jointCount * static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    sample(range.first + f, std::span<float>(params_).subspan(static_cast<std::size_t>(f) * paramCount, paramCount));
  }
  if (!scratch_ || scratchFor_ != &skeleton || scratchJoints_ != skeleton.jointCount() || scratchParams_ != skeleton.paramCount()) {
    scratch_.emplace(skeleton);
    scratchFor_ = &skeleton;
    scratchJoints_ = skeleton.jointCount();
    scratchParams_ = skeleton.paramCount();
  }
  computeWorldTransformsBatch(skeleton, params_, world_, *scratch_);

  const float fps = static_cast<float>(animation.fps());
  bool firstSpeed = true;
  for (const JointIndex joint : joints) {
    const std::size_t base = out.positions.size();
    out.trails.push_back({joint, base});
    for (int f = 0; f < frames; ++f) {
      out.positions.emplace_back(world_[static_cast<std::size_t>(f) * jointCount + static_cast<std::size_t>(joint)][3]);
    }
    // A point's speed: the mean of its segments' (one at an end, 0 for a single frame).
    for (int f = 0; f < frames; ++f) {
      const glm::vec3* p = out.positions.data() + base;
      float sum = 0.0f;
      int n = 0;
      if (f > 0) {
        sum += glm::length(p[f] - p[f - 1]) * fps;
        ++n;
      }
      if (f + 1 < frames) {
        sum += glm::length(p[f + 1] - p[f]) * fps;
        ++n;
      }
      const float speed = n > 0 ? sum / static_cast<float>(n) : 0.0f;
      out.speeds.push_back(speed);
      out.minSpeed = firstSpeed ? speed : std::min(out.minSpeed, speed);
      out.maxSpeed = firstSpeed ? speed : std::max(out.maxSpeed, speed);
      firstSpeed = false;
    }
    out.keys.resize(out.keys.size() + static_cast<std::size_t>(frames), 0);
    keyParams_ = trailKeyParams(skeleton, joint);
    for (const int param : keyParams_) {
      const Curve* curve = animation.curve(param);
      if (!curve) continue;
      const auto mark = [&](double frame) {
        const double whole = std::round(frame);
        if (std::abs(frame - whole) > kFrameTolerance) return;
        if (whole < range.first || whole > range.last) return;
        out.keys[base + static_cast<std::size_t>(static_cast<int>(whole) - range.first)] = 1;
      };
      if (curve->isSampled()) {
        // A sampled curve (a BVH import's) has a value every frame: its ends are its keys, as the
        // dope sheet shows it (a band with a diamond at each end) and Editor::keyFrames lists it.
        mark(curve->firstFrame());
        mark(curve->lastFrame());
        continue;
      }
      const auto keys = curve->keys();
      auto it = std::lower_bound(keys.begin(), keys.end(), static_cast<double>(range.first) - kFrameTolerance,
                                 [](const Key& k, double frame) { return k.frame < frame; });
      for (; it != keys.end() && it->frame <= static_cast<double>(range.last) + kFrameTolerance; ++it) mark(it->frame);
    }
  }
}

glm::vec4 trailSpeedColor(float fraction) {
  constexpr glm::vec3 kSlow{0.25f, 0.5f, 1.0f}, kMid{1.0f, 0.9f, 0.2f}, kFast{1.0f, 0.2f, 0.15f};
  const float t = std::clamp(fraction, 0.0f, 1.0f);
  const glm::vec3 c = t < 0.5f ? glm::mix(kSlow, kMid, t * 2.0f) : glm::mix(kMid, kFast, t * 2.0f - 1.0f);
  return {c, 1.0f};
}

namespace {

// The camera's projection, made once per drawing rather than once per point: projectToScreen's
// formula, and whether the point lies in front of the camera.
struct Projector {
  glm::mat4 clipFromWorld;
  glm::vec2 size;
  Projector(const OrbitCamera& camera, glm::vec2 viewport)
      : clipFromWorld(camera.clipFromWorld(viewport.x / std::max(viewport.y, 1.0f))), size(viewport) {}
  // The point in viewport pixels, or nullopt behind the camera.
  std::optional<glm::vec2> operator()(const glm::vec3& p) const {
    const glm::vec4 clip = clipFromWorld * glm::vec4(p, 1.0f);
    if (!(clip.w > 1e-6f && clip.z >= -clip.w)) return std::nullopt;
    return glm::vec2((clip.x / clip.w * 0.5f + 0.5f) * size.x, (0.5f - clip.y / clip.w * 0.5f) * size.y);
  }
};

constexpr int kDotSides = 10;
const std::array<glm::vec2, kDotSides>& unitDot() {
  static const std::array<glm::vec2, kDotSides> ring = [] {
    std::array<glm::vec2, kDotSides> r;
    for (int k = 0; k < kDotSides; ++k) {
      const float a = 6.2831853f * static_cast<float>(k) / kDotSides;
      r[static_cast<std::size_t>(k)] = glm::vec2(std::cos(a), std::sin(a));
    }
    return r;
  }();
  return ring;
}

void addDot(Overlay& out, glm::vec2 centre, float radius, const glm::vec4& color) {
  std::array<glm::vec2, kDotSides> ring;
  for (std::size_t k = 0; k < ring.size(); ++k) ring[k] = centre + radius * unitDot()[k];
  out.addPolygon(ring, color);
}

}  // namespace

void drawMotionTrails(const MotionTrails& trails, const OrbitCamera& camera, glm::vec2 size, Overlay& out) {
  const int frames = trails.range.frameCount();
  const Projector project(camera, size);
  std::vector<glm::vec2> screen(static_cast<std::size_t>(std::max(frames, 0)));
  std::vector<std::uint8_t> visible(screen.size());
  for (const JointTrail& t : trails.trails) {
    const auto positions = trails.positionsOf(t);
    const auto speeds = trails.speedsOf(t);
    const auto keys = trails.keysOf(t);
    for (int f = 0; f < frames; ++f) {
      const auto p = project(positions[static_cast<std::size_t>(f)]);
      screen[static_cast<std::size_t>(f)] = p.value_or(glm::vec2(0.0f));
      visible[static_cast<std::size_t>(f)] = p ? 1 : 0;
    }
    for (int f = 0; f + 1 < frames; ++f) {
      const std::size_t i = static_cast<std::size_t>(f);
      if (!visible[i] || !visible[i + 1]) continue;
      const float segment = glm::length(positions[i + 1] - positions[i]) * static_cast<float>(trails.fps);
      const std::array<glm::vec2, 2> line = {screen[i], screen[i + 1]};
      glm::vec4 color = trailSpeedColor(trails.speedFraction(segment));
      color.a = 0.85f;
      out.addPolyline(line, color, kTrailLineWidth, false);
    }
    for (int f = 0; f < frames; ++f) {
      const std::size_t i = static_cast<std::size_t>(f);
      if (!visible[i]) continue;
      const glm::vec4 color = trailSpeedColor(trails.speedFraction(speeds[i]));
      if (keys[i]) {
        addDot(out, screen[i], kTrailKeyDotRadius + 1.5f, glm::vec4(0.05f, 0.05f, 0.05f, 0.9f));
        addDot(out, screen[i], kTrailKeyDotRadius, color);
      } else {
        addDot(out, screen[i], kTrailDotRadius, color);
      }
    }
  }
}

std::vector<TrailKeyMark> trailKeyMarks(const MotionTrails& trails, const OrbitCamera& camera, glm::vec2 size) {
  std::vector<TrailKeyMark> marks;
  const int frames = trails.range.frameCount();
  const Projector project(camera, size);
  for (const JointTrail& t : trails.trails) {
    const auto positions = trails.positionsOf(t);
    const auto keys = trails.keysOf(t);
    for (int f = 0; f < frames; ++f) {
      const std::size_t i = static_cast<std::size_t>(f);
      if (!keys[i]) continue;
      if (const auto p = project(positions[i])) marks.push_back({t.joint, trails.range.first + f, *p});
    }
  }
  return marks;
}

std::optional<TrailKeyMark> pickTrailKey(const MotionTrails& trails, const OrbitCamera& camera, glm::vec2 size,
                                         glm::vec2 cursor, float radius) {
  std::optional<TrailKeyMark> best;
  float bestDistance = radius;
  for (const TrailKeyMark& mark : trailKeyMarks(trails, camera, size)) {
    const float d = glm::length(mark.screen - cursor);
    if (d <= bestDistance) {
      bestDistance = d;
      best = mark;
    }
  }
  return best;
}

}  // namespace posekit::scene
