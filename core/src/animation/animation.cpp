#include "posekit/animation/animation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "posekit/math/euler.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/text/number_text.hpp"
#include "math/batch_trig.hpp"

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

// A shortest-path slerp from q0 to q1, prepared once per segment (q1 on q0's side, the angle,
// its sine) and then evaluated at any u (BlendQueue::flush); near-parallel ends blend linearly (the sine ratio
// loses precision there).
struct Slerp {
  glm::quat from, to;
  float angle = 0.0f, sine = 0.0f;  // sine 0: blend linearly
};

Slerp prepareSlerp(const glm::quat& q0, glm::quat q1) {
  float cosine = glm::dot(q0, q1);
  if (cosine < 0.0f) {
    q1 = -q1;
    cosine = -cosine;
  }
  if (cosine > 0.9995f) return {q0, q1, 0.0f, 0.0f};
  const float angle = std::acos(cosine);
  return {q0, q1, angle, std::sin(angle)};
}

// Segments' blends of their two end orientations, queued so that their sines and arc tangents
// are computed in batches (batch_trig.hpp): each one's slerp at weight w, back to the angles
// nearest the per-angle blend of the ends (the same computation for cached and rebuilt rotations).
class BlendQueue {
 public:
  BlendQueue() = default;
  BlendQueue(const BlendQueue&) = delete;
  BlendQueue& operator=(const BlendQueue&) = delete;
  ~BlendQueue() = default;

  void push(EulerOrder order, const Slerp& slerp, const glm::vec3& e0, const glm::vec3& e1, float w, float* out) {
    if (count_ == kCapacity) flush();
    blends_[count_++] = {order, slerp, e0 + (e1 - e0) * w, w, out};
  }

  // Writes every queued blend's angles; call before reading them.
  void flush() {
    std::array<float, 2 * kCapacity> sines;
    for (int b = 0; b < count_; ++b) {
      const Blend& blend = blends_[b];
      sines[2 * b] = (1.0f - blend.w) * blend.slerp.angle;
      sines[2 * b + 1] = blend.w * blend.slerp.angle;
    }
    trig::sinBatch(sines.data(), sines.data(), 2 * count_);
    std::array<float, 3 * kCapacity> y, x;
    for (int b = 0; b < count_; ++b) {
      const Blend& blend = blends_[b];
      const Slerp& slerp = blend.slerp;
      const glm::quat q = slerp.sine == 0.0f
                              ? glm::normalize(slerp.from * (1.0f - blend.w) + slerp.to * blend.w)
                              : slerp.from * (sines[2 * b] / slerp.sine) + slerp.to * (sines[2 * b + 1] / slerp.sine);
      const EulerArcTangents t = matrixToEulerArcTangents(blend.order, glm::mat3_cast(q));
      for (int a = 0; a < 3; ++a) {
        y[3 * b + a] = t.y[a];
        x[3 * b + a] = t.x[a];
      }
    }
    trig::atan2Batch(y.data(), x.data(), y.data(), 3 * count_);
    for (int b = 0; b < count_; ++b) {
      const Blend& blend = blends_[b];
      const glm::vec3 angles = nearestEulerOfSolution(blend.order, glm::vec3(y[3 * b], y[3 * b + 1], y[3 * b + 2]),
                                                      blend.reference);
      blend.out[0] = angles[0];
      blend.out[1] = angles[1];
      blend.out[2] = angles[2];
    }
    count_ = 0;
  }

 private:
  static constexpr int kCapacity = 32;
  struct Blend {
    EulerOrder order;
    Slerp slerp;
    glm::vec3 reference;
    float w;
    float* out;
  };
  std::array<Blend, kCapacity> blends_;  // only the first count_ are ever read: no zeroing per sample
  int count_ = 0;
};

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

void sampleQuaternionJoint(const RotationTrack& track, EulerOrder order, double frame, BlendQueue& blends,
                           float* angles) {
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
    if (k >= 0) a = std::max(a, curve->keyFrame(static_cast<std::size_t>(k)));
    if (k + 1 < static_cast<int>(curve->keyCount())) b = std::min(b, curve->keyFrame(static_cast<std::size_t>(k + 1)));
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
    if (k >= 0 && curve->keyFrame(static_cast<std::size_t>(k)) == a) {
      interp = curve->keyInterpolation(static_cast<std::size_t>(k));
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
  blends.push(order, prepareSlerp(q0, q1), e0, e1, w, angles);
}

// As sampleQuaternionJoint, from the joint's cached key rotations; `hint` is where the last
// sample fell in them.
void sampleCachedRotation(const Animation::RotationCache& cache, const RotationTrack& track, double frame,
                          int& hint, BlendQueue& blends, float* angles) {
  const std::vector<Animation::RotationKey>& keys = cache.keys;
  const double lo = keys.front().frame, hi = keys.back().frame;
  double f = frame;
  if (cache.cycles && hi > lo && std::isfinite(f) && (f < lo || f > hi)) f = cycleFrame(f, lo, hi);
  const auto write = [&](const glm::vec3& v) {
    angles[0] = v[0];
    angles[1] = v[1];
    angles[2] = v[2];
  };
  if (!(f > lo && f < hi)) {  // at or beyond the ends (or NaN): the curves' own values
    write(trackAngles(track, f, cache.defaults, true));
    return;
  }
  // keys[i].frame <= f < keys[i + 1].frame: the hint, the next segment, or a binary search.
  const int last = static_cast<int>(keys.size()) - 1;
  int i = std::clamp(hint, 0, last - 1);
  if (!(keys[i].frame <= f && f < keys[i + 1].frame)) {
    if (i + 2 <= last && keys[i + 1].frame <= f && f < keys[i + 2].frame) {
      ++i;
    } else {
      const auto after = std::upper_bound(keys.begin(), keys.end(), f,
                                          [](double x, const Animation::RotationKey& key) { return x < key.frame; });
      i = static_cast<int>(after - keys.begin()) - 1;
    }
  }
  hint = i;
  const Animation::RotationKey& k0 = keys[i];
  const Animation::RotationKey& k1 = keys[i + 1];
  if (f == k0.frame || k0.interp == Interpolation::Step) {
    write(k0.angles);
    return;
  }
  const double u = (f - k0.frame) / (k1.frame - k0.frame);
  const float w = static_cast<float>(k0.interp == Interpolation::Linear ? u : u * u * (3.0 - 2.0 * u));
  blends.push(cache.order, Slerp{k0.rotation, k0.next, k0.angle, k0.sine}, k0.angles, k1.angles, w, angles);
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
  BlendQueue blends;
  for (const JointIndex joint : animation.quaternionJoints()) {
    const int first = animation.rotationParam(joint);
    RotationTrack track;
    std::array<int, 3> local{};
    for (int a = 0; a < 3; ++a) {
      const int c = animation.channelOf(first + a);
      track.curves[a] = c >= 0 ? &channels[c].curve : nullptr;
      track.hints[a] = c >= 0 && cursor != nullptr ? &cursor->segments[c] : &local[a];
    }
    const JointDesc& desc = skeleton.joint(joint);
    const Animation::RotationCache& cache = animation.rotationCache(joint);
    const glm::vec3 defaults(params[first], params[first + 1], params[first + 2]);
    if (cache.keys.size() >= 2 && cache.order == desc.order && cache.defaults == defaults) {
      int noCursor = 0;
      int& hint = cursor != nullptr && cursor->rotationKeys.size() == static_cast<std::size_t>(animation.jointCount())
                      ? cursor->rotationKeys[static_cast<std::size_t>(joint)]
                      : noCursor;
      sampleCachedRotation(cache, track, frame, hint, blends, params.data() + first);
    } else {
      sampleQuaternionJoint(track, desc.order, frame, blends, params.data() + first);
    }
  }
  blends.flush();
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
      quaternionParam_(static_cast<std::size_t>(skeleton.paramCount()), 0),
      rotationCaches_(static_cast<std::size_t>(skeleton.jointCount())),
      jointOfParam_(static_cast<std::size_t>(skeleton.paramCount()), 0) {
  checkFps(fps);
  checkRange(start, end);
  for (const JointDesc& joint : skeleton.joints()) {
    const JointIndex i = static_cast<JointIndex>(&joint - skeleton.joints().data());
    rotationParam_[i] = joint.eulerParam();
    for (int p = 0; p < joint.paramCount(); ++p) jointOfParam_[static_cast<std::size_t>(joint.firstParam + p)] = i;
    if (const int first = joint.eulerParam(); first >= 0) {
      RotationCache& cache = rotationCaches_[static_cast<std::size_t>(i)];
      cache.order = joint.order;
      const int a = first - joint.firstParam;
      cache.defaults = glm::vec3(joint.limits[a].defaultValue, joint.limits[a + 1].defaultValue,
                                 joint.limits[a + 2].defaultValue);
    }
  }
}

bool Animation::operator==(const Animation& other) const {
  return fps_ == other.fps_ && start_ == other.start_ && end_ == other.end_ && channels_ == other.channels_ &&
         channelOfParam_ == other.channelOfParam_ && rotation_ == other.rotation_ &&
         rotationParam_ == other.rotationParam_;
}

void Animation::rebuildRotationCache(JointIndex joint) {
  RotationCache& cache = rotationCaches_[static_cast<std::size_t>(joint)];
  cache.keys.clear();
  cache.cycles = false;
  if (rotation_[static_cast<std::size_t>(joint)] != RotationInterpolation::Quaternion) return;
  const int first = rotationParam_[static_cast<std::size_t>(joint)];
  RotationTrack track;
  std::array<int, 3> hints{};
  std::vector<double> frames;
  for (int a = 0; a < 3; ++a) {
    track.curves[a] = curve(first + a);
    track.hints[a] = &hints[a];
    if (track.curves[a] == nullptr) continue;
    for (std::size_t k = 0; k < track.curves[a]->keyCount(); ++k) frames.push_back(track.curves[a]->keyFrame(k));
    cache.cycles = cache.cycles || track.curves[a]->extrapolation() == Extrapolation::Cycle;
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  cache.keys.reserve(frames.size());
  for (const double frame : frames) {
    RotationKey key;
    key.frame = frame;
    key.angles = trackAngles(track, frame, cache.defaults, true);
    key.rotation = glm::quat_cast(eulerToMatrix(cache.order, key.angles));
    // The segment's interpolation: the first of rx, ry, rz keyed here.
    for (int a = 0; a < 3; ++a) {
      if (track.curves[a] == nullptr) continue;
      int hint = hints[a];
      const int k = track.curves[a]->keyAtOrBefore(frame, hint);
      if (k >= 0 && track.curves[a]->keyFrame(static_cast<std::size_t>(k)) == frame) {
        key.interp = track.curves[a]->keyInterpolation(static_cast<std::size_t>(k));
        break;
      }
    }
    cache.keys.push_back(key);
  }
  for (std::size_t k = 0; k + 1 < cache.keys.size(); ++k) {
    const Slerp slerp = prepareSlerp(cache.keys[k].rotation, cache.keys[k + 1].rotation);
    cache.keys[k].next = slerp.to;
    cache.keys[k].angle = slerp.angle;
    cache.keys[k].sine = slerp.sine;
  }
}

void Animation::rebuildRotationCacheOfParam(int param) {
  if (quaternionParam_[static_cast<std::size_t>(param)] != 0) rebuildRotationCache(jointOfParam_[static_cast<std::size_t>(param)]);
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
  } else {
    const auto at = std::lower_bound(channels_.begin(), channels_.end(), param,
                                     [](const Channel& channel, int p) { return channel.param < p; });
    channels_.insert(at, Channel{param, std::move(curve)});
    for (std::size_t k = 0; k < channels_.size(); ++k) channelOfParam_[static_cast<std::size_t>(channels_[k].param)] = static_cast<int>(k);
  }
  rebuildRotationCacheOfParam(param);
}

bool Animation::removeCurve(int param) {
  if (param < 0 || param >= paramCount()) return false;
  const int c = channelOfParam_[static_cast<std::size_t>(param)];
  if (c < 0) return false;
  channels_.erase(channels_.begin() + c);
  channelOfParam_[static_cast<std::size_t>(param)] = -1;
  for (std::size_t k = 0; k < channels_.size(); ++k) channelOfParam_[static_cast<std::size_t>(channels_[k].param)] = static_cast<int>(k);
  rebuildRotationCacheOfParam(param);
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
  rebuildRotationCache(joint);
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

void samplePlayheadPose(const Skeleton& skeleton, const Animation& animation, double frame,
                        std::span<const float> current, std::span<float> into, bool ignoreLimits) {
  if (current.size() != into.size()) {
    throw std::invalid_argument("samplePlayheadPose: current has " + std::to_string(current.size()) +
                                " values, into " + std::to_string(into.size()));
  }
  sampleAnimation(skeleton, animation, frame, into);
  // Unanimated DOFs keep their values: sampling gave them defaults. (The angles of a slerped
  // joint all come from the slerp.)
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    if (animation.channelOf(p) < 0 && !animation.viaQuaternion(p)) into[p] = current[p];
  }
  clampEdited(skeleton, current, into, ignoreLimits);
}

}  // namespace posekit
