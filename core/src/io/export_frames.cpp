#include "export_frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "local_tracks.hpp"
#include "math/batch_trig.hpp"
#include "posekit/joint/swing_twist.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

namespace posekit::io::detail {
namespace {

// Whether every value `curve` takes lies within [min, max] with room for rounding to spare.
bool staysWithin(const Curve& curve, const ParamLimit& limit) {
  float lo = std::numeric_limits<float>::infinity();
  float hi = -std::numeric_limits<float>::infinity();
  const auto include = [&](float v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  if (curve.isSampled()) {
    for (const float v : curve.samples()) include(v);
  } else {
    const auto keys = curve.keys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      include(keys[i].value);
      if (keys[i].interp == Interpolation::Bezier && i + 1 < keys.size()) {
        include(keys[i].value + keys[i].out.value);
        include(keys[i + 1].value + keys[i + 1].in.value);
      }
    }
  }
  if (!(lo <= hi)) return false;  // NaN or no values
  const float margin = 1e-5f * std::max({1.0f, std::abs(lo), std::abs(hi)});
  return lo - margin >= limit.min && hi + margin <= limit.max;
}

// Room for rounding (radians) in the bounds below: far above float's error in the quaternion and
// far below any joint's limits.
constexpr float kConeMargin = 1e-4f;

// Whether rotation `q` (of the joint's Euler angles) lies inside the cone and twist range with kConeMargin to
// spare, from bounds that take no arc tangent: clampSwingTwist's decomposition (q with w >= 0,
// the twist 2 atan2(along, w), the swing's rotation vector sv * 2 atan2(|sv|, sw) / |sv|) has
// every angle 2 atan(x / w) at most 2 x / w. False whenever that bound cannot tell (then the real
// test runs), so it only skips rotations clampSwingTwist would keep as they are.
bool clearlyInside(const SwingTwistLimit& limit, const std::array<glm::vec3, 2>& axes, glm::quat q) {
  if (!(limit.twistMin <= -kConeMargin && limit.twistMax >= kConeMargin)) return false;
  if (q.w < 0.0f) q = -q;
  if (!(q.w >= 0.5f)) return false;  // turned by more than 120 degrees: the bounds are loose there
  const glm::vec3 t = limit.twistAxis;
  const float along = q.x * t.x + q.y * t.y + q.z * t.z;
  const float twistBound = 2.0f * std::abs(along) / q.w + kConeMargin;
  if (along >= 0.0f ? twistBound > limit.twistMax : -twistBound < limit.twistMin) return false;
  const float inverseNorm = 1.0f / std::sqrt(along * along + q.w * q.w);
  glm::quat swing = q * glm::conjugate(glm::quat(q.w * inverseNorm, along * inverseNorm * t));
  if (swing.w < 0.0f) swing = -swing;
  if (!(swing.w >= 0.5f)) return false;
  const glm::vec3 sv(swing.x, swing.y, swing.z);
  const float scale = 2.0f / swing.w;
  const auto term = [&](int axis) {
    const glm::vec3& axisVector = axes[static_cast<std::size_t>(axis)];
    const float component = sv.x * axisVector.x + sv.y * axisVector.y + sv.z * axisVector.z;
    const float bound = std::abs(component) * scale + kConeMargin;
    // Near 0 the side is uncertain: the smaller of the two radii.
    const float plus = limit.halfAngles[static_cast<std::size_t>(2 * axis)];
    const float minus = limit.halfAngles[static_cast<std::size_t>(2 * axis + 1)];
    const float r = std::abs(component) < kConeMargin ? std::min(plus, minus) : component > 0.0f ? plus : minus;
    return r > 0.0f ? (bound / r) * (bound / r) : 2.0f;
  };
  return term(0) + term(1) <= 1.0f;
}

}  // namespace

ExportClamp::ExportClamp(const Skeleton& skeleton, const Animation& animation) : skeleton_(skeleton) {
  if (!skeleton.mimicOrder().empty()) {
    whole_ = true;
    return;
  }
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    const Curve* curve = animation.curve(p);
    const bool inside = animation.viaQuaternion(p) ? false
                        : curve != nullptr         ? staysWithin(*curve, limit)
                                                   : limit.defaultValue >= limit.min && limit.defaultValue <= limit.max;
    if (!inside) clamped_.push_back({p, limit});
  }
  for (const JointDesc& joint : skeleton.joints()) {
    if (!joint.swingTwist) continue;
    const SwingTwistLimit& cone = *joint.swingTwist;
    float bound = std::min({cone.twistMax, -cone.twistMin});
    for (const float half : cone.halfAngles) bound = std::min(bound, half);
    cones_.push_back({&joint, joint.eulerParam(), bound, swingAxes(cone.twistAxis)});
  }
  coneHalves_.resize(paddedForBatch(6 * cones_.size()));
  pendingCones_.resize(cones_.size());
}

void ExportClamp::apply(Pose& pose) const {
  if (whole_) {
    clampToLimits(skeleton_, pose);
    return;
  }
  std::vector<float>& params = pose.params;
  // As clampToLimits: a NaN becomes the default, the rest is clamped; then the cones.
  for (const auto& [p, limit] : clamped_) {
    float& value = params[static_cast<std::size_t>(p)];
    if (std::isnan(value)) value = limit.defaultValue;
    else value = std::clamp(value, limit.min, limit.max);
  }
  // The cones the sum cannot tell, their half angles' sines and cosines in one batch (as
  // LocalTracks does: sin(h) and sin(h + pi/2)): three sines, then three shifted, per cone. Each
  // cone reads and clamps only its own angles, so gathering them all first changes nothing.
  std::size_t pending = 0;
  for (std::size_t c = 0; c < cones_.size(); ++c) {
    const std::size_t first = static_cast<std::size_t>(cones_[c].firstAngle);
    const float sum = std::abs(params[first]) + std::abs(params[first + 1]) + std::abs(params[first + 2]);
    if (sum <= cones_[c].bound) continue;  // inside (see the header); false for a NaN
    float* const half = coneHalves_.data() + 6 * pending;
    for (std::size_t a = 0; a < 3; ++a) {
      half[a] = 0.5f * params[first + a];
      half[3 + a] = half[a] + 0.5f * kPiF;
    }
    pendingCones_[pending++] = c;
  }
  if (pending == 0) return;
  trig::sinBatch(coneHalves_.data(), coneHalves_.data(), static_cast<int>(paddedForBatch(6 * pending)));
  for (std::size_t n = 0; n < pending; ++n) {
    const Cone& cone = cones_[pendingCones_[n]];
    const std::size_t first = static_cast<std::size_t>(cone.firstAngle);
    const glm::vec3 angles(params[first], params[first + 1], params[first + 2]);
    // Past 12 rad (or NaN) h + pi/2's rounding would eat into kConeMargin: eulerToQuat's own sines.
    const float* const half = coneHalves_.data() + 6 * n;
    const bool direct = std::abs(angles.x) <= 12.0f && std::abs(angles.y) <= 12.0f && std::abs(angles.z) <= 12.0f;
    const glm::quat q = direct ? halfAngleEulerQuat(cone.joint->order, half, half + 3) : eulerToQuat(cone.joint->order, angles);
    if (clearlyInside(*cone.joint->swingTwist, cone.axes, q)) continue;
    clampSwingTwist(*cone.joint, params);
  }
}

}  // namespace posekit::io::detail
