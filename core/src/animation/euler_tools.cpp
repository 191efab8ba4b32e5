#include "posekit/animation/euler_tools.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "posekit/math/euler.hpp"

namespace posekit {
namespace {

void checkSameShape(const char* function, const Skeleton& from, const Skeleton& to) {
  bool same = from.jointCount() == to.jointCount() && from.paramCount() == to.paramCount();
  for (JointIndex j = 0; same && j < from.jointCount(); ++j) {
    same = from.joint(j).type == to.joint(j).type && from.joint(j).firstParam == to.joint(j).firstParam;
  }
  if (!same) throw std::invalid_argument(std::string(function) + ": the two skeletons differ in more than Euler orders");
}

void checkAnimation(const char* function, const Skeleton& skeleton, const Animation& animation) {
  if (animation.paramCount() != skeleton.paramCount() || animation.jointCount() != skeleton.jointCount()) {
    throw std::invalid_argument(std::string(function) + ": the animation has " + std::to_string(animation.paramCount()) +
                                " parameters and " + std::to_string(animation.jointCount()) + " joints, the skeleton " +
                                std::to_string(skeleton.paramCount()) + " and " + std::to_string(skeleton.jointCount()));
  }
}

// The index of the key of `curve` at `frame` (within kFrameTolerance), or -1.
int keyAt(const Curve& curve, double frame) {
  int hint = 0;
  const int i = curve.keyAtOrBefore(frame + kFrameTolerance, hint);
  if (i < 0) return -1;
  return std::abs(curve.keyFrame(static_cast<std::size_t>(i)) - frame) <= kFrameTolerance ? i : -1;
}

// A joint's `count` consecutive DOFs starting at `param` (1 for revolute, 3 for Euler angles): their
// curves, limits and defaults.
struct Dofs {
  int param = 0;
  int count = 0;
  std::array<const Curve*, 3> curves{};
  glm::vec3 lo{0.0f}, hi{0.0f}, defaults{0.0f};

  Dofs(const Skeleton& skeleton, const Animation& animation, int first, int n) : param(first), count(n) {
    for (int a = 0; a < n; ++a) {
      curves[static_cast<std::size_t>(a)] = animation.curve(first + a);
      const ParamLimit& limit = skeleton.paramLimit(first + a);
      lo[a] = limit.min;
      hi[a] = limit.max;
      defaults[a] = limit.defaultValue;
    }
  }

  bool animated() const {
    return std::any_of(curves.begin(), curves.begin() + count, [](const Curve* c) { return c != nullptr; });
  }

  // Every key frame of the curves, ascending, frames within kFrameTolerance merged.
  std::vector<double> unionFrames() const {
    std::vector<double> frames;
    for (int a = 0; a < count; ++a) {
      if (const Curve* c = curves[static_cast<std::size_t>(a)]) {
        for (std::size_t k = 0; k < c->keyCount(); ++k) frames.push_back(c->keyFrame(k));
      }
    }
    std::sort(frames.begin(), frames.end());
    std::vector<double> merged;
    for (double f : frames) {
      if (merged.empty() || f - merged.back() > kFrameTolerance) merged.push_back(f);
    }
    return merged;
  }

  // The DOFs' values at `frame`: a key's value exactly where there is one, else the curve's, else
  // the default.
  glm::vec3 valuesAt(double frame) const {
    glm::vec3 v = defaults;
    for (int a = 0; a < count; ++a) {
      const Curve* c = curves[static_cast<std::size_t>(a)];
      if (c == nullptr) continue;
      const int k = keyAt(*c, frame);
      v[a] = k >= 0 ? c->keyValue(static_cast<std::size_t>(k)) : c->evaluate(frame);
    }
    return v;
  }

  // The interpolation a key added at `frame` takes: that of the first curve with a key there.
  Interpolation addedInterpolation(double frame) const {
    for (int a = 0; a < count; ++a) {
      const Curve* c = curves[static_cast<std::size_t>(a)];
      if (c == nullptr) continue;
      const int k = keyAt(*c, frame);
      if (k >= 0) {
        const Interpolation interp = c->keyInterpolation(static_cast<std::size_t>(k));
        return interp == Interpolation::Bezier ? Interpolation::Cubic : interp;
      }
    }
    return Interpolation::Linear;
  }

  // The extrapolation of DOF a's new curve: its own, else the first existing curve's.
  Extrapolation extrapolation(int a) const {
    if (const Curve* c = curves[static_cast<std::size_t>(a)]) return c->extrapolation();
    for (int b = 0; b < count; ++b) {
      if (const Curve* c = curves[static_cast<std::size_t>(b)]) return c->extrapolation();
    }
    return Extrapolation::Hold;
  }
};

// DOF a's new keys at `frames` with `values`: an existing key keeps its interpolation and handles
// (handle values times handleSign[k]; Bezier turned Cubic when `dropBezier`), an added key takes
// addedInterpolation.
std::vector<Key> rebuiltKeys(const Dofs& dofs, int a, const std::vector<double>& frames,
                             const std::vector<glm::vec3>& values, const std::vector<float>& handleSign,
                             bool dropBezier) {
  const Curve* c = dofs.curves[static_cast<std::size_t>(a)];
  std::vector<Key> keys;
  keys.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int existing = c != nullptr ? keyAt(*c, frames[k]) : -1;
    Key key;
    if (existing >= 0) {
      key = c->key(static_cast<std::size_t>(existing));
      key.in.value *= handleSign[k];
      key.out.value *= handleSign[k];
      if (dropBezier) {  // handles were slopes of the old angles
        if (key.interp == Interpolation::Bezier) key.interp = Interpolation::Cubic;
        key.in = key.out = Handle{};
      }
    } else {
      key.frame = frames[k];
      key.interp = dofs.addedInterpolation(frames[k]);
    }
    key.value = values[k][a];
    keys.push_back(key);
  }
  return keys;
}

// filterEuler's pass over a joint whose curves are all sampled on the same frames: straight over
// the float buffers, writing new buffers only for the curves that change (the result is the one
// the keyed pass gives, sampled, as a sample is a Linear key without handles). False, doing
// nothing, for other joints.
bool filterSampled(const JointDesc& desc, const Dofs& dofs, Animation& animation, EulerFilterResult& result) {
  const Curve* shape = nullptr;
  for (int a = 0; a < dofs.count; ++a) {
    const Curve* c = dofs.curves[static_cast<std::size_t>(a)];
    if (c == nullptr) continue;
    if (!c->isSampled()) return false;
    if (shape == nullptr) shape = c;
    if (c->firstFrame() != shape->firstFrame() || c->keyCount() != shape->keyCount()) return false;
  }
  const std::size_t n = shape->keyCount();
  const bool euler = desc.eulerParam() >= 0;
  std::array<std::span<const float>, 3> in{};
  for (int a = 0; a < dofs.count; ++a) {
    if (const Curve* c = dofs.curves[static_cast<std::size_t>(a)]) in[static_cast<std::size_t>(a)] = c->samples();
  }
  std::array<std::vector<float>, 3> out;  // empty until the curve's first change
  std::array<int, 3> differ{};
  glm::vec3 previous(0.0f);
  for (std::size_t k = 0; k < n; ++k) {
    glm::vec3 before = dofs.defaults;
    for (int a = 0; a < dofs.count; ++a) {
      if (!in[static_cast<std::size_t>(a)].empty()) before[a] = in[static_cast<std::size_t>(a)][k];
    }
    const glm::vec3 reference = k == 0 ? before : previous;
    glm::vec3 after = before;
    // Mocap's usual frame: every angle inside its limits and within half a radian of the previous
    // frame's. Then nearestTurn takes no turn off any angle, and the alternate solution, at least
    // pi - 0.5 away on two axes, is further than these angles (within 0.5 on all three): the
    // filter would keep them, so it is not asked.
    bool unchanged = true;
    for (int a = 0; a < dofs.count; ++a) {
      unchanged = unchanged && before[a] >= dofs.lo[a] && before[a] <= dofs.hi[a] && std::abs(before[a] - reference[a]) < 0.5f;
    }
    if (!unchanged && euler) {
      after = nearestEquivalentEuler(desc.order, before, reference, dofs.lo, dofs.hi, nullptr);
    } else if (!unchanged) {
      after.x = nearestTurn(before.x, reference.x, dofs.lo.x, dofs.hi.x);
    }
    for (int a = 0; a < dofs.count; ++a) {
      std::vector<float>& o = out[static_cast<std::size_t>(a)];
      if (after[a] != before[a]) {
        ++differ[static_cast<std::size_t>(a)];
        if (o.empty()) {  // the samples so far are unchanged
          o.reserve(n);
          const auto& i = in[static_cast<std::size_t>(a)];
          if (i.empty()) o.assign(k, dofs.defaults[a]); else o.assign(i.begin(), i.begin() + static_cast<std::ptrdiff_t>(k));
        }
      }
      if (!o.empty() || after[a] != before[a]) o.push_back(after[a]);
    }
    previous = after;
  }
  // Read every curve of the joint before writing any: `dofs` and `shape` point into the animation.
  const double first = shape->firstFrame();
  std::array<Extrapolation, 3> extrapolations{};
  for (int a = 0; a < dofs.count; ++a) extrapolations[static_cast<std::size_t>(a)] = dofs.extrapolation(a);
  bool jointChanged = false;
  for (int a = 0; a < dofs.count; ++a) {
    if (differ[static_cast<std::size_t>(a)] == 0) continue;
    jointChanged = true;
    result.keysChanged += differ[static_cast<std::size_t>(a)];
    if (dofs.curves[static_cast<std::size_t>(a)] == nullptr) result.keysAdded += static_cast<int>(n);
  }
  for (int a = 0; a < dofs.count; ++a) {
    if (differ[static_cast<std::size_t>(a)] == 0) continue;
    animation.setCurve(dofs.param + a, Curve::sampled(first, std::move(out[static_cast<std::size_t>(a)]),
                                                      extrapolations[static_cast<std::size_t>(a)]));
  }
  if (jointChanged) ++result.jointsChanged;
  return true;
}

}  // namespace

void reorderPose(const Skeleton& from, const Skeleton& to, std::span<float> params) {
  checkSameShape("reorderPose", from, to);
  if (static_cast<int>(params.size()) != to.paramCount()) {
    throw std::invalid_argument("reorderPose: params has " + std::to_string(params.size()) + " values, the skeleton " +
                                std::to_string(to.paramCount()) + " parameters");
  }
  for (JointIndex j = 0; j < to.jointCount(); ++j) {
    const JointDesc& was = from.joint(j);
    const JointDesc& now = to.joint(j);
    if (now.eulerParam() < 0 || was.order == now.order) continue;
    const int e = now.eulerParam();
    const glm::vec3 old(params[e], params[e + 1], params[e + 2]);
    glm::vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = to.paramLimit(e + a).min;
      hi[a] = to.paramLimit(e + a).max;
    }
    const glm::vec3 solved = nearestEuler(now.order, eulerToMatrix(was.order, old), old, lo, hi);
    for (int a = 0; a < 3; ++a) params[e + a] = solved[a];
  }
}

void reorderAnimation(const Skeleton& from, const Skeleton& to, Animation& animation) {
  checkSameShape("reorderAnimation", from, to);
  checkAnimation("reorderAnimation", to, animation);
  for (JointIndex j = 0; j < to.jointCount(); ++j) {
    const JointDesc& was = from.joint(j);
    const JointDesc& now = to.joint(j);
    if (now.eulerParam() < 0 || was.order == now.order) continue;
    const int e = now.eulerParam();
    const Dofs oldDofs(from, animation, e, 3);  // defaults of `from`: what the old animation played
    if (!oldDofs.animated()) continue;
    const Dofs newDofs(to, animation, e, 3);     // limits of `to`
    const std::vector<double> frames = oldDofs.unionFrames();
    std::vector<glm::vec3> values(frames.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const glm::vec3 old = oldDofs.valuesAt(frames[k]);
      const glm::vec3 reference = k == 0 ? old : values[k - 1];
      values[k] = nearestEuler(now.order, eulerToMatrix(was.order, old), reference, newDofs.lo, newDofs.hi);
    }
    bool cycles = false;
    for (const Curve* c : oldDofs.curves) cycles = cycles || (c != nullptr && c->extrapolation() == Extrapolation::Cycle);
    const std::vector<float> ones(frames.size(), 1.0f);
    std::array<std::vector<Key>, 3> keys;
    for (int a = 0; a < 3; ++a) keys[static_cast<std::size_t>(a)] = rebuiltKeys(oldDofs, a, frames, values, ones, true);
    for (int a = 0; a < 3; ++a) {
      animation.setCurve(e + a, Curve(std::move(keys[static_cast<std::size_t>(a)]),
                                      cycles ? Extrapolation::Cycle : Extrapolation::Hold));
    }
  }
}

EulerFilterResult filterEuler(const Skeleton& skeleton, Animation& animation, std::optional<JointIndex> joint) {
  checkAnimation("filterEuler", skeleton, animation);
  if (joint && (*joint < 0 || *joint >= skeleton.jointCount())) {
    throw std::invalid_argument("filterEuler: joint " + std::to_string(*joint) + " is out of range (the skeleton has " +
                                std::to_string(skeleton.jointCount()) + " joints)");
  }
  EulerFilterResult result;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (joint && *joint != j) continue;
    const JointDesc& desc = skeleton.joint(j);
    const bool euler = desc.eulerParam() >= 0;
    if (!euler && desc.type != JointType::Revolute) continue;
    const Dofs dofs(skeleton, animation, euler ? desc.eulerParam() : desc.firstParam, euler ? 3 : 1);
    if (!dofs.animated()) continue;
    if (filterSampled(desc, dofs, animation, result)) continue;
    const std::vector<double> frames = dofs.unionFrames();
    const int middle = euler ? eulerAxis(desc.order, 1) : -1;
    std::vector<glm::vec3> before(frames.size()), after(frames.size());
    std::vector<float> middleSign(frames.size(), 1.0f);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      before[k] = dofs.valuesAt(frames[k]);
      const glm::vec3 reference = k == 0 ? before[k] : after[k - 1];
      if (euler) {
        bool alternate = false;
        after[k] = nearestEquivalentEuler(desc.order, before[k], reference, dofs.lo, dofs.hi, &alternate);
        if (alternate) middleSign[k] = -1.0f;
      } else {
        after[k] = before[k];
        after[k].x = nearestTurn(before[k].x, reference.x, dofs.lo.x, dofs.hi.x);
      }
    }
    bool jointChanged = false;
    std::vector<std::pair<int, Curve>> changed;
    for (int a = 0; a < dofs.count; ++a) {
      int differ = 0;
      for (std::size_t k = 0; k < frames.size(); ++k) differ += before[k][a] != after[k][a] ? 1 : 0;
      if (differ == 0) continue;
      jointChanged = true;
      result.keysChanged += differ;
      const Curve* old = dofs.curves[static_cast<std::size_t>(a)];
      result.keysAdded += static_cast<int>(frames.size()) - (old != nullptr ? static_cast<int>(old->keyCount()) : 0);
      const std::vector<float> ones(frames.size(), 1.0f);
      changed.emplace_back(dofs.param + a,
                           Curve(rebuiltKeys(dofs, a, frames, after, a == middle ? middleSign : ones, false),
                                 dofs.extrapolation(a)));
    }
    // Written after every curve of the joint is read: `dofs` points into the animation.
    for (auto& [param, curve] : changed) animation.setCurve(param, std::move(curve));
    if (jointChanged) ++result.jointsChanged;
  }
  return result;
}

}  // namespace posekit
