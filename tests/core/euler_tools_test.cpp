#include <array>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/animation/animation.hpp"
#include "posekit/animation/euler_tools.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

constexpr float kHalfTurn = test::kPiF;

Key makeKey(double frame, float value, Interpolation interp = Interpolation::Linear) {
  Key key;
  key.frame = frame;
  key.value = value;
  key.interp = interp;
  return key;
}

// A small figure whose spherical and free joints compose in `order`: a free root, a spherical
// spine with a rest rotation and non-zero default angles, a spherical arm, a revolute hand.
Skeleton rigIn(EulerOrder order) {
  JointSpec hips = test::spec("hips", std::nullopt, JointType::Free);
  JointSpec spine = test::spec("spine", "hips", JointType::Spherical, {0, 0.2f, 0});
  spine.offset.rotation = {0.1f, -0.3f, 0.2f};
  spine = test::withLimit(spine, 0, -10.0f, 10.0f, 0.3f);
  spine = test::withLimit(spine, 1, -10.0f, 10.0f, -0.2f);
  spine = test::withLimit(spine, 2, -10.0f, 10.0f, 0.5f);
  JointSpec arm = test::spec("arm", "spine", JointType::Spherical, {0.3f, 0.1f, 0});
  JointSpec hand = test::withAxis(test::spec("hand", "arm", JointType::Revolute, {0.3f, 0, 0}), {0, 1, 0});
  JointSpec tip = test::spec("tip", "hand", JointType::Fixed, {0.1f, 0, 0});
  for (JointSpec* s : {&hips, &spine, &arm}) s->order = order;
  return test::build({hips, spine, arm, hand, tip});
}

Skeleton reorderAll(const Skeleton& skeleton, EulerOrder order) {
  Skeleton out = skeleton;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (traits(skeleton.joint(j).type).hasOrder) out = withEulerOrder(out, j, order);
  }
  return out;
}

std::vector<glm::mat4> worldOf(const Skeleton& skeleton, std::span<const float> params) {
  FkBuffers buffers(skeleton);
  computeForwardKinematics(skeleton, params, buffers);
  return buffers.world;
}

float worstWorldDifference(const Skeleton& a, std::span<const float> pa, const Skeleton& b, std::span<const float> pb) {
  const auto wa = worldOf(a, pa);
  const auto wb = worldOf(b, pb);
  float worst = 0.0f;
  for (std::size_t j = 0; j < wa.size(); ++j) worst = std::max(worst, test::maxDifference(wa[j], wb[j]));
  return worst;
}

glm::mat3 rotationOf(EulerOrder order, const glm::vec3& angles) { return glm::mat3(test::referenceEuler(order, angles)); }

// The key frames of every curve of `animation` driving params [first, first + count).
std::set<double> keyFrames(const Animation& animation, int first, int count) {
  std::set<double> frames;
  for (int p = first; p < first + count; ++p) {
    if (const Curve* c = animation.curve(p)) {
      for (const Key& k : c->keys()) frames.insert(k.frame);
    }
  }
  return frames;
}

float largestStep(const Curve& curve) {
  float worst = 0.0f;
  const auto keys = curve.keys();
  for (std::size_t k = 1; k < keys.size(); ++k) worst = std::max(worst, std::abs(keys[k].value - keys[k - 1].value));
  return worst;
}

// Keys at `frames` following a random walk from `start` with steps within +-step.
Curve walk(std::mt19937& rng, const std::vector<double>& frames, float start, float step,
           Interpolation interp = Interpolation::Linear) {
  std::uniform_real_distribution<float> d(-step, step);
  std::vector<Key> keys;
  float v = start;
  for (double f : frames) {
    keys.push_back(Key{f, v, interp, {}, {}});
    v += d(rng);
  }
  return Curve(std::move(keys));
}

}  // namespace

TEST_CASE("euler: the alternate solution and whole turns give the same rotation, for every order") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(-kHalfTurn, kHalfTurn);
  for (EulerOrder order : kAllEulerOrders) {
    const std::string orderName(toString(order));
    CAPTURE(orderName);
    for (int n = 0; n < 50; ++n) {
      const glm::vec3 a(angle(rng), angle(rng), angle(rng));
      const glm::vec3 alt = alternateEuler(order, a);
      CHECK(test::maxDifference(rotationOf(order, a), rotationOf(order, alt)) < 1e-5f);
      // The alternate of the order's terms: first and last + pi, middle pi - middle.
      const int middle = test::orderAxes(order)[1];
      CHECK(std::abs(wrapAngle(alt[middle] + a[middle] - kHalfTurn)) < 1e-5f);
      const glm::vec3 reference = alt + glm::vec3(2 * kHalfTurn, -2 * kHalfTurn, 0.01f);
      bool alternate = false;
      const glm::vec3 chosen = nearestEquivalentEuler(order, a, reference, glm::vec3(-INFINITY), glm::vec3(INFINITY), &alternate);
      CHECK(alternate);
      CHECK(test::maxDifference(chosen, reference) < 0.02f);
      CHECK(test::maxDifference(rotationOf(order, a), rotationOf(order, chosen)) < 1e-4f);
    }
  }
}

TEST_CASE("euler: nearestEquivalentEuler hands back the angles bit for bit when they are nearest") {
  const glm::vec3 a(0.3f, -0.2f, 1.7f);
  bool alternate = true;
  const glm::vec3 same = nearestEquivalentEuler(EulerOrder::ZXY, a, a + 0.1f, glm::vec3(-INFINITY), glm::vec3(INFINITY), &alternate);
  CHECK_FALSE(alternate);
  CHECK(same.x == a.x);
  CHECK(same.y == a.y);
  CHECK(same.z == a.z);
}

TEST_CASE("reorder: jointSpecs rebuilds an equal skeleton") {
  const Skeleton skeleton = test::makeHuman();
  SkeletonBuilder builder(skeleton.name());
  for (const JointSpec& s : jointSpecs(skeleton)) builder.addJoint(s);
  const Skeleton again = builder.build();
  REQUIRE(again.jointCount() == skeleton.jointCount());
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& a = skeleton.joint(j);
    const JointDesc& b = again.joint(j);
    CHECK(a.name == b.name);
    CHECK(a.parent == b.parent);
    CHECK((a.type == b.type));
    CHECK(a.offset == b.offset);
    CHECK(a.limits == b.limits);
    CHECK(a.proxy == b.proxy);
    CHECK((a.order == b.order));
  }
}

TEST_CASE("reorder: a new order keeps every joint's world transform in the pose, for all 30 order pairs") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> angle(-kHalfTurn, kHalfTurn);
  int pairs = 0;
  for (EulerOrder from : kAllEulerOrders) {
    for (EulerOrder to : kAllEulerOrders) {
      if (from == to) continue;
      ++pairs;
      const std::string fromName(toString(from));
    CAPTURE(fromName);
      const std::string toName(toString(to));
    CAPTURE(toName);
      const Skeleton before = rigIn(from);
      const Skeleton after = reorderAll(before, to);
      CHECK((after.joint(1).order == to));
      CHECK((after.joint(3).order == before.joint(3).order));  // the revolute hand keeps its own
      // The defaults were re-solved: the default pose does not move.
      CHECK(worstWorldDifference(before, defaultPose(before).params, after, defaultPose(after).params) < 1e-5f);
      for (int n = 0; n < 20; ++n) {
        Pose pose = defaultPose(before);
        for (float& v : pose.params) v = angle(rng);
        Pose solved = pose;
        reorderPose(before, after, solved.params);
        CHECK(worstWorldDifference(before, pose.params, after, solved.params) < 1e-4f);
        // Translations and the revolute angle are not touched.
        for (int p : {0, 1, 2, 12}) CHECK(solved.params[static_cast<std::size_t>(p)] == pose.params[static_cast<std::size_t>(p)]);
      }
    }
  }
  CHECK(pairs == 30);
}

TEST_CASE("reorder: every key keeps the joint's transform and the new keys are continuous, for all 30 order pairs") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> angle(-kHalfTurn, kHalfTurn);
  for (EulerOrder from : kAllEulerOrders) {
    for (EulerOrder to : kAllEulerOrders) {
      if (from == to) continue;
      const std::string fromName(toString(from));
    CAPTURE(fromName);
      const std::string toName(toString(to));
    CAPTURE(toName);
      const Skeleton before = rigIn(from);
      const Skeleton after = reorderAll(before, to);
      Animation animation(before, 30.0, 0.0, 40.0);
      // The hips' three angles are keyed at different frames; the spine on shared frames with a
      // step and a Bezier key; the arm has only ry animated.
      animation.setCurve(3, walk(rng, {0, 8, 16, 24, 32, 40}, angle(rng), 0.5f));
      animation.setCurve(4, walk(rng, {0, 10, 20, 30, 40}, angle(rng), 0.5f, Interpolation::Cubic));
      animation.setCurve(5, walk(rng, {0, 20, 40}, angle(rng), 0.5f));
      for (int p = 6; p < 9; ++p) animation.setCurve(p, walk(rng, {0, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40}, angle(rng), 0.4f));
      {
        std::vector<Key> keys(animation.curve(6)->keys().begin(), animation.curve(6)->keys().end());
        keys[2].interp = Interpolation::Step;
        keys[4].interp = Interpolation::Bezier;
        keys[4].out = Handle{1.0, 0.3f};
        animation.setCurve(6, Curve(keys));
      }
      animation.setCurve(10, walk(rng, {0, 10, 20, 30, 40}, angle(rng), 0.5f));
      const Animation old = animation;
      reorderAnimation(before, after, animation);

      for (JointIndex j : {0, 1, 2}) {
        CAPTURE(j);
        const int e = before.joint(j).eulerParam();
        const std::set<double> frames = keyFrames(old, e, 3);
        for (int a = 0; a < 3; ++a) {
          const Curve* c = animation.curve(e + a);
          REQUIRE(c != nullptr);
          std::set<double> got;
          for (const Key& k : c->keys()) got.insert(k.frame);
          CHECK(got == frames);  // every angle keyed at the union of the old key frames
          CHECK(largestStep(*c) < kHalfTurn);
          for (const Key& k : c->keys()) CHECK((k.interp != Interpolation::Bezier));
        }
        FkBuffers a(before), b(after);
        for (double f : frames) {
          CAPTURE(f);
          computeForwardKinematics(before, samplePose(before, old, f), a);
          computeForwardKinematics(after, samplePose(after, animation, f), b);
          CHECK(test::maxDifference(a.local[static_cast<std::size_t>(j)], b.local[static_cast<std::size_t>(j)]) < 1e-4f);
        }
      }
      // At frames every joint has keys on, every world transform is the same.
      for (double f : {0.0, 40.0}) {
        CHECK(worstWorldDifference(before, samplePose(before, old, f).params, after, samplePose(after, animation, f).params) <
              1e-4f);
      }
      // The step key stayed a step.
      CHECK((animation.curve(6)->keys()[2].interp == Interpolation::Step));
    }
  }
}

TEST_CASE("reorder: a joint without Euler angles is refused") {
  const Skeleton skeleton = rigIn(EulerOrder::XYZ);
  CHECK_THROWS_WITH_AS(withEulerOrder(skeleton, 3, EulerOrder::ZXY),
                       "withEulerOrder: joint 'hand' is revolute, not spherical or free", std::invalid_argument);
  CHECK_THROWS_WITH_AS(withEulerOrder(skeleton, 9, EulerOrder::ZXY),
                       "withEulerOrder: joint 9 is out of range (the skeleton has 5 joints)", std::invalid_argument);
}

TEST_CASE("filter: a planted flipping curve gets back its continuous angles, orientations unchanged, for every order") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> step(-0.25f, 0.25f);
  std::uniform_int_distribution<int> coin(0, 1), turns(-1, 1);
  for (EulerOrder order : kAllEulerOrders) {
    const std::string orderName(toString(order));
    CAPTURE(orderName);
    const Skeleton skeleton = test::build({[&] {
      JointSpec s = test::spec("ball", std::nullopt, JointType::Spherical);
      s.order = order;
      return s;
    }()});
    const int middle = test::orderAxes(order)[1];
    // A smooth path: first and last angles drift freely, the middle stays within +-1.2 rad (away
    // from gimbal lock, where the solutions become many).
    std::vector<glm::vec3> path{{0.4f, 0.2f, -0.5f}};
    for (int k = 1; k < 80; ++k) {
      glm::vec3 next = path.back() + glm::vec3(step(rng), step(rng), step(rng)) * 2.0f;
      next[middle] = std::clamp(path.back()[middle] + step(rng), -1.2f, 1.2f);
      path.push_back(next);
    }
    // Stored as a decomposer would write it: each key principal or alternate, plus whole turns.
    std::array<std::vector<Key>, 3> keys;
    std::vector<glm::vec3> stored;
    for (std::size_t k = 0; k < path.size(); ++k) {
      glm::vec3 a = matrixToEuler(order, rotationOf(order, path[k]));
      if (k > 0) {
        if (coin(rng) == 1) a = alternateEuler(order, a);
        for (int i = 0; i < 3; ++i) a[i] += 2 * kHalfTurn * static_cast<float>(turns(rng));
      }
      stored.push_back(a);
      for (int i = 0; i < 3; ++i) keys[static_cast<std::size_t>(i)].push_back(makeKey(static_cast<double>(k), a[i]));
    }
    Animation animation(skeleton, 30.0, 0.0, 79.0);
    for (int i = 0; i < 3; ++i) animation.setCurve(i, Curve(keys[static_cast<std::size_t>(i)]));
    REQUIRE(largestStep(*animation.curve(0)) > kHalfTurn);  // the plant flips

    const EulerFilterResult result = filterEuler(skeleton, animation);
    CHECK(result.jointsChanged == 1);
    CHECK(result.keysChanged > 40);
    CHECK(result.keysAdded == 0);
    for (int i = 0; i < 3; ++i) {
      const auto filtered = animation.curve(i)->keys();
      REQUIRE(filtered.size() == path.size());
      CHECK(largestStep(*animation.curve(i)) < kHalfTurn);
      for (std::size_t k = 0; k < path.size(); ++k) {
        CAPTURE(k);
        CHECK(std::abs(filtered[k].value - path[k][i]) < 1e-3f);
      }
    }
    for (std::size_t k = 0; k < path.size(); ++k) {
      const glm::vec3 got(animation.curve(0)->keys()[k].value, animation.curve(1)->keys()[k].value,
                          animation.curve(2)->keys()[k].value);
      CHECK(test::maxDifference(rotationOf(order, got), rotationOf(order, stored[k])) < 1e-5f);
    }
    // A filtered animation has nothing left to filter.
    const EulerFilterResult again = filterEuler(skeleton, animation);
    CHECK(again.keysChanged == 0);
  }
}

TEST_CASE("filter: curves keyed at different frames get shared keys and keep the orientation at each") {
  const Skeleton skeleton = test::build({test::spec("ball", std::nullopt, JointType::Spherical)});
  Animation animation(skeleton, 30.0, 0.0, 20.0);
  // At frame 10 the angles are the alternate of (0.2, 0.1, 0.3): the filter flips that key back.
  const glm::vec3 alt = alternateEuler(EulerOrder::XYZ, {0.2f, 0.1f, 0.3f});
  animation.setCurve(0, Curve({makeKey(0, 0.1f), makeKey(10, alt.x), makeKey(20, 0.3f)}));
  animation.setCurve(1, Curve({makeKey(0, 0.0f), makeKey(5, 0.05f), makeKey(10, alt.y), makeKey(15, 0.1f), makeKey(20, 0.1f)}));
  animation.setCurve(2, Curve({makeKey(0, 0.2f), makeKey(10, alt.z), makeKey(20, 0.3f)}));
  const Animation old = animation;
  const EulerFilterResult result = filterEuler(skeleton, animation);
  CHECK(result.keysChanged == 3);
  CHECK(result.keysAdded == 4);  // rx and rz got frames 5 and 15
  CHECK(animation.curve(0)->keys().size() == 5);
  CHECK(animation.curve(1)->keys().size() == 5);
  CHECK(animation.curve(0)->keys()[2].value == doctest::Approx(0.2f).epsilon(1e-5));
  CHECK(animation.curve(1)->keys()[2].value == doctest::Approx(0.1f).epsilon(1e-5));
  for (double f : {0.0, 5.0, 10.0, 15.0, 20.0}) {
    CAPTURE(f);
    const Pose a = samplePose(skeleton, old, f);
    const Pose b = samplePose(skeleton, animation, f);
    CHECK(test::maxDifference(rotationOf(EulerOrder::XYZ, {a.params[0], a.params[1], a.params[2]}),
                              rotationOf(EulerOrder::XYZ, {b.params[0], b.params[1], b.params[2]})) < 1e-5f);
  }
}

TEST_CASE("filter: a locked axis stays locked, revolute joints lose whole turns, Bezier handles follow a flip") {
  SUBCASE("locked axis") {
    // Two rotation channels, as BVH import makes them: ry locked at 0.
    const Skeleton skeleton = test::build({test::withLimit(test::spec("ball", std::nullopt, JointType::Spherical), 1, 0, 0)});
    Animation animation(skeleton, 30.0, 0.0, 2.0);
    animation.setCurve(0, Curve({makeKey(0, 3.0f), makeKey(1, -3.1f), makeKey(2, -3.0f)}));
    animation.setCurve(2, Curve({makeKey(0, 0.1f), makeKey(1, 0.2f), makeKey(2, 0.3f)}));
    filterEuler(skeleton, animation);
    CHECK(animation.curve(1) == nullptr);
    CHECK(animation.curve(0)->keys()[1].value == doctest::Approx(-3.1f + 2 * kHalfTurn));
    CHECK(animation.curve(0)->keys()[2].value == doctest::Approx(-3.0f + 2 * kHalfTurn));
    CHECK(animation.curve(2)->keys()[1].value == 0.2f);
  }
  SUBCASE("revolute") {
    const Skeleton skeleton = test::makeChain(1, JointType::Revolute);
    Animation animation(skeleton, 30.0, 0.0, 2.0);
    animation.setCurve(0, Curve({makeKey(0, 3.0f), makeKey(1, -3.1f), makeKey(2, 9.0f)}));
    const EulerFilterResult result = filterEuler(skeleton, animation);
    CHECK(result.keysChanged == 2);
    CHECK(animation.curve(0)->keys()[1].value == doctest::Approx(-3.1f + 2 * kHalfTurn));
    CHECK(animation.curve(0)->keys()[2].value == doctest::Approx(9.0f - 2 * kHalfTurn));
  }
  SUBCASE("bezier") {
    const Skeleton skeleton = test::build({test::spec("ball", std::nullopt, JointType::Spherical)});
    Animation animation(skeleton, 30.0, 0.0, 1.0);
    const glm::vec3 alt = alternateEuler(EulerOrder::XYZ, {0.2f, 0.1f, 0.3f});
    const Handle in{-0.5, 0.25f};
    animation.setCurve(0, Curve({makeKey(0, 0.1f, Interpolation::Bezier), Key{1, alt.x, Interpolation::Bezier, in, {}}}));
    animation.setCurve(1, Curve({makeKey(0, 0.0f, Interpolation::Bezier), Key{1, alt.y, Interpolation::Bezier, in, {}}}));
    animation.setCurve(2, Curve({makeKey(0, 0.2f, Interpolation::Bezier), Key{1, alt.z, Interpolation::Bezier, in, {}}}));
    filterEuler(skeleton, animation);
    CHECK(animation.curve(0)->keys()[1].in == in);  // first and last angles: + pi, same slope
    CHECK(animation.curve(1)->keys()[1].in == Handle{-0.5, -0.25f});  // the middle: pi - b, slope flipped
    CHECK((animation.curve(1)->keys()[1].interp == Interpolation::Bezier));
  }
}
