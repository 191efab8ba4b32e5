#include "posekit/animation/animation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "posekit/math/euler.hpp"
#include "posekit/text/number_text.hpp"

namespace posekit {
namespace {

constexpr std::array<std::string_view, 2> kRotationNames = {"euler", "quaternion"};

void checkFps(double fps) {
  if (!std::isfinite(fps) || !(fps > 0.0)) {
    throw std::invalid_argument("Animation: fps must be finite and above 0, got " + formatForMessage(fps));
  }
}

void checkRange(double start, double end) {
  if (!std::isfinite(start) || !std::isfinite(end) || !(start <= end)) {
    throw std::invalid_argument("Animation: the range must be finite with start <= end, got start " +
                                formatForMessage(start) + ", end " + formatForMessage(end));
  }
}

// Shortest-path slerp; near-parallel ends blend linearly (the sine ratio loses precision there).
glm::quat slerpShortest(const glm::quat& q0, glm::quat q1, float u) {
  float cosine = glm::dot(q0, q1);
  if (cosine < 0.0f) {
    q1 = -q1;
    cosine = -cosine;
  }
  if (cosine > 0.9995f) return glm::normalize(q0 * (1.0f - u) + q1 * u);
  const float angle = std::acos(cosine);
  const float sine = std::sin(angle);
  return q0 * (std::sin((1.0f - u) * angle) / sine) + q1 * (std::sin(u * angle) / sine);
}

// One quaternion joint: its three rotation curves (null when an angle is unanimated) and hints.
struct RotationTrack {
  std::array<const Curve*, 3> curves{};
  std::array<int*, 3> hints{};
};

// The track's angles at `frame`, each curve read with its own extrapolation; unanimated angles
// keep what `fallback` holds (the defaults).
glm::vec3 trackAngles(const RotationTrack& track, double frame, const glm::vec3& fallback, bool moveHints) {
  glm::vec3 angles = fallback;
  for (int a = 0; a < 3; ++a) {
    if (track.curves[a] == nullptr) continue;
    int copy = *track.hints[a];
    angles[a] = track.curves[a]->evaluate(frame, moveHints ? *track.hints[a] : copy);
  }
  return angles;
}

void sampleQuaternionJoint(const RotationTrack& track, EulerOrder order, double frame, float* angles) {
  const glm::vec3 defaults(angles[0], angles[1], angles[2]);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool cycles = false;
  for (const Curve* curve : track.curves) {
    if (curve == nullptr) continue;
    lo = std::min(lo, curve->firstFrame());
    hi = std::max(hi, curve->lastFrame());
    cycles = cycles || curve->extrapolation() == Extrapolation::Cycle;
  }
  if (!(lo <= hi)) return;  // no rotation curve: the defaults stay

  double f = frame;
  if (cycles && hi > lo && std::isfinite(f) && (f < lo || f > hi)) f = cycleFrame(f, lo, hi);
  const auto write = [&](const glm::vec3& v) {
    angles[0] = v[0];
    angles[1] = v[1];
    angles[2] = v[2];
  };
  if (!(f > lo && f < hi)) {  // at or beyond the ends (or NaN): the curves' own values
    write(trackAngles(track, f, defaults, true));
    return;
  }

  // The segment [a, b) of the union of the curves' key frames holding f.
  double a = -std::numeric_limits<double>::infinity();
  double b = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c) {
    const Curve* curve = track.curves[c];
    if (curve == nullptr) continue;
    const int k = curve->keyAtOrBefore(f, *track.hints[c]);
    const std::span<const Key> keys = curve->keys();
    if (k >= 0) a = std::max(a, keys[k].frame);
    if (k + 1 < static_cast<int>(keys.size())) b = std::min(b, keys[k + 1].frame);
  }
  if (f == a) {
    write(trackAngles(track, f, defaults, true));
    return;
  }

  Interpolation interp = Interpolation::Linear;
  for (int c = 0; c < 3; ++c) {
    const Curve* curve = track.curves[c];
    if (curve == nullptr) continue;
    int hint = *track.hints[c];
    const int k = curve->keyAtOrBefore(a, hint);
    if (k >= 0 && curve->keys()[k].frame == a) {
      interp = curve->keys()[k].interp;
      break;
    }
  }
  const glm::vec3 e0 = trackAngles(track, a, defaults, false);
  if (interp == Interpolation::Step) {
    write(e0);
    return;
  }
  const glm::vec3 e1 = trackAngles(track, b, defaults, false);
  const double u = (f - a) / (b - a);
  const float w = static_cast<float>(interp == Interpolation::Linear ? u : u * u * (3.0 - 2.0 * u));

  const glm::quat q0 = glm::quat_cast(eulerToMatrix(order, e0));
  const glm::quat q1 = glm::quat_cast(eulerToMatrix(order, e1));
  const glm::mat3 rotation = glm::mat3_cast(slerpShortest(q0, q1, w));
  const glm::vec3 reference = e0 + (e1 - e0) * w;
  write(nearestEuler(order, rotation, reference));
}

void sample(const Skeleton& skeleton, const Animation& animation, double frame, std::span<float> params,
            AnimationCursor* cursor) {
  if (animation.paramCount() != skeleton.paramCount() || animation.jointCount() != skeleton.jointCount()) {
    throw std::invalid_argument("sampleAnimation: animation is for " + std::to_string(animation.jointCount()) +
                                " joints and " + std::to_string(animation.paramCount()) +
                                " parameters, skeleton has " + std::to_string(skeleton.jointCount()) +
                                " joints and " + std::to_string(skeleton.paramCount()) + " parameters");
  }
  if (static_cast<int>(params.size()) != skeleton.paramCount()) {
    throw std::invalid_argument("sampleAnimation: params has " + std::to_string(params.size()) +
                                " entries, skeleton has " + std::to_string(skeleton.paramCount()) + " parameters");
  }
  const std::span<const Channel> channels = animation.channels();
  if (cursor != nullptr && cursor->segments.size() != channels.size()) {
    throw std::invalid_argument("sampleAnimation: cursor has " + std::to_string(cursor->segments.size()) +
                                " entries, animation has " + std::to_string(channels.size()) + " channels");
  }

  for (const JointDesc& joint : skeleton.joints()) {
    for (int p = 0; p < joint.paramCount(); ++p) params[joint.firstParam + p] = joint.limits[p].defaultValue;
  }
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const Channel& channel = channels[c];
    if (animation.viaQuaternion(channel.param)) continue;
    int local = 0;
    params[channel.param] = channel.curve.evaluate(frame, cursor != nullptr ? cursor->segments[c] : local);
  }
  for (const JointIndex joint : animation.quaternionJoints()) {
    const int first = animation.rotationParam(joint);
    RotationTrack track;
    std::array<int, 3> local{};
    for (int a = 0; a < 3; ++a) {
      const int c = animation.channelOf(first + a);
      track.curves[a] = c >= 0 ? &channels[c].curve : nullptr;
      track.hints[a] = c >= 0 && cursor != nullptr ? &cursor->segments[c] : &local[a];
    }
    sampleQuaternionJoint(track, skeleton.joint(joint).order, frame, params.data() + first);
  }
}

}  // namespace

std::string_view toString(RotationInterpolation mode) { return kRotationNames[static_cast<int>(mode)]; }

std::optional<RotationInterpolation> parseRotationInterpolation(std::string_view text) {
  for (const RotationInterpolation mode : {RotationInterpolation::Euler, RotationInterpolation::Quaternion}) {
    if (toString(mode) == text) return mode;
  }
  return std::nullopt;
}

Animation::Animation(const Skeleton& skeleton, double fps, double start, double end)
    : fps_(fps),
      start_(start),
      end_(end),
      channelOfParam_(static_cast<std::size_t>(skeleton.paramCount()), -1),
      rotation_(static_cast<std::size_t>(skeleton.jointCount()), RotationInterpolation::Euler),
      rotationParam_(static_cast<std::size_t>(skeleton.jointCount()), -1),
      quaternionParam_(static_cast<std::size_t>(skeleton.paramCount()), 0) {
  checkFps(fps);
  checkRange(start, end);
  for (const JointDesc& joint : skeleton.joints()) {
    const JointIndex i = static_cast<JointIndex>(&joint - skeleton.joints().data());
    rotationParam_[i] = joint.eulerParam();
  }
}

void Animation::setFps(double fps) {
  checkFps(fps);
  fps_ = fps;
}

void Animation::setRange(double start, double end) {
  checkRange(start, end);
  start_ = start;
  end_ = end;
}

const Curve* Animation::curve(int param) const {
  const int c = channelOf(param);
  return c >= 0 ? &channels_[static_cast<std::size_t>(c)].curve : nullptr;
}

void Animation::setCurve(int param, Curve curve) {
  if (param < 0 || param >= paramCount()) {
    throw std::invalid_argument("Animation::setCurve: param " + std::to_string(param) + " is out of range; " +
                                "the skeleton has " + std::to_string(paramCount()) + " parameters");
  }
  if (const int c = channelOfParam_[static_cast<std::size_t>(param)]; c >= 0) {
    channels_[static_cast<std::size_t>(c)].curve = std::move(curve);
    return;
  }
  const auto at = std::lower_bound(channels_.begin(), channels_.end(), param,
                                   [](const Channel& channel, int p) { return channel.param < p; });
  channels_.insert(at, Channel{param, std::move(curve)});
  for (std::size_t c = 0; c < channels_.size(); ++c) channelOfParam_[static_cast<std::size_t>(channels_[c].param)] = static_cast<int>(c);
}

bool Animation::removeCurve(int param) {
  if (param < 0 || param >= paramCount()) return false;
  const int c = channelOfParam_[static_cast<std::size_t>(param)];
  if (c < 0) return false;
  channels_.erase(channels_.begin() + c);
  channelOfParam_[static_cast<std::size_t>(param)] = -1;
  for (std::size_t k = 0; k < channels_.size(); ++k) channelOfParam_[static_cast<std::size_t>(channels_[k].param)] = static_cast<int>(k);
  return true;
}

void Animation::setRotationInterpolation(JointIndex joint, RotationInterpolation mode) {
  if (joint < 0 || joint >= jointCount()) {
    throw std::invalid_argument("Animation::setRotationInterpolation: joint " + std::to_string(joint) +
                                " is out of range; the skeleton has " + std::to_string(jointCount()) + " joints");
  }
  const int first = rotationParam_[static_cast<std::size_t>(joint)];
  if (first < 0) {
    if (mode == RotationInterpolation::Euler) return;
    throw std::invalid_argument("Animation::setRotationInterpolation: joint " + std::to_string(joint) +
                                " has no Euler angles; only spherical and free joints interpolate by quaternion");
  }
  rotation_[static_cast<std::size_t>(joint)] = mode;
  for (int a = 0; a < 3; ++a) {
    quaternionParam_[static_cast<std::size_t>(first + a)] = mode == RotationInterpolation::Quaternion ? 1 : 0;
  }
  quaternionJoints_.clear();
  for (JointIndex j = 0; j < jointCount(); ++j) {
    if (rotation_[static_cast<std::size_t>(j)] == RotationInterpolation::Quaternion) quaternionJoints_.push_back(j);
  }
}

void sampleAnimation(const Skeleton& skeleton, const Animation& animation, double frame,
                     std::span<float> params) {
  sample(skeleton, animation, frame, params, nullptr);
}

void sampleAnimation(const Skeleton& skeleton, const Animation& animation, double frame,
                     std::span<float> params, AnimationCursor& cursor) {
  sample(skeleton, animation, frame, params, &cursor);
}

Pose samplePose(const Skeleton& skeleton, const Animation& animation, double frame) {
  Pose pose;
  pose.params.resize(static_cast<std::size_t>(skeleton.paramCount()));
  sampleAnimation(skeleton, animation, frame, pose.params);
  return pose;
}

}  // namespace posekit
