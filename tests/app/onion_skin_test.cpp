// The onion skin's scene building: which frames get ghosts, their side, tint and fade, and their
// boxes at FK of the ghost frame.

#include <algorithm>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <initializer_list>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include "editor/editor.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/transform.hpp"
#include "scene/onion_skin.hpp"
#include "support/fixtures.hpp"

namespace {

using namespace posekit;
using scene::GhostFrame;
using scene::GhostSide;
using scene::GhostSpacing;
using scene::OnionSkinSettings;

Skeleton human() {
  auto rig = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(rig.ok());
  return std::move(rig).value();
}

// A linear curve through (frame, value) pairs.
Curve linear(std::initializer_list<std::pair<double, float>> points) {
  std::vector<Key> keys;
  for (const auto& [frame, value] : points) keys.push_back({frame, value, Interpolation::Linear, {}, {}});
  return Curve(std::move(keys));
}

int param(const Skeleton& skeleton, const char* joint, int dof) {
  const auto j = skeleton.findJoint(joint);
  REQUIRE(j.has_value());
  return skeleton.joint(*j).firstParam + dof;
}

// Frames 0..40 at 30 fps. hips.ty keyed at 0, 10, 20, 30; elbow_l keyed at 5, 10, 35 and at 50
// (past the end); knee_l at 0 and 40; spine.rx at 20. All values inside the limits.
Animation testAnimation(const Skeleton& skeleton) {
  Animation animation(skeleton, 30.0, 0.0, 40.0);
  animation.setCurve(param(skeleton, "hips", 1), linear({{0, 0.0f}, {10, 0.10f}, {20, -0.05f}, {30, 0.20f}}));
  animation.setCurve(param(skeleton, "elbow_l", 0), linear({{5, 0.2f}, {10, 1.2f}, {35, 0.4f}, {50, 2.0f}}));
  animation.setCurve(param(skeleton, "knee_l", 0), linear({{0, 0.1f}, {40, 1.4f}}));
  animation.setCurve(param(skeleton, "spine", 0), linear({{20, 0.3f}}));
  return animation;
}

OnionSkinSettings settings(int before, int after, GhostSpacing spacing = GhostSpacing::Frames, int step = 1) {
  return {.enabled = true, .before = before, .after = after, .spacing = spacing, .step = step};
}

struct Expected {
  double frame;
  GhostSide side;
  int distance;
};

void checkFrames(const std::vector<GhostFrame>& actual, std::vector<Expected> expected) {
  REQUIRE(actual.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CAPTURE(i);
    CHECK(actual[i].frame == doctest::Approx(expected[i].frame));
    CHECK(actual[i].side == expected[i].side);
    CHECK(actual[i].distance == expected[i].distance);
  }
}

// The frames of one side, nearest first.
std::vector<double> side(const std::vector<GhostFrame>& ghosts, GhostSide s) {
  std::vector<std::pair<int, double>> byDistance;
  for (const GhostFrame& g : ghosts) {
    if (g.side == s) byDistance.emplace_back(g.distance, g.frame);
  }
  std::sort(byDistance.begin(), byDistance.end());
  std::vector<double> frames;
  for (const auto& [d, f] : byDistance) frames.push_back(f);
  return frames;
}

constexpr auto B = GhostSide::Before;
constexpr auto A = GhostSide::After;

}  // namespace

TEST_CASE("onion skin: frames mode, farthest first, sides alternating") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  checkFrames(scene::ghostFrames(animation, 20.0, settings(3, 2)),
              {{17, B, 3}, {18, B, 2}, {22, A, 2}, {19, B, 1}, {21, A, 1}});
}

TEST_CASE("onion skin: keys mode counts every frame of a sampled curve as a key") {
  const Skeleton skeleton = human();
  Animation animation(skeleton, 30.0, 0.0, 40.0);
  animation.setCurve(param(skeleton, "knee_l", 0), Curve::sampled(10.0, std::vector<float>(11, 0.5f)));  // 10..20
  animation.setCurve(param(skeleton, "spine", 0), linear({{2, 0.3f}, {30, 0.1f}}));
  checkFrames(scene::ghostFrames(animation, 11.0, settings(3, 2, GhostSpacing::Keys)),
              {{2, B, 2}, {13, A, 2}, {10, B, 1}, {12, A, 1}});
}

TEST_CASE("onion skin: frames mode with a step, cut at the clip's ends") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  const auto ghosts = scene::ghostFrames(animation, 20.0, settings(10, 10, GhostSpacing::Frames, 5));
  CHECK(side(ghosts, B) == std::vector<double>{15, 10, 5, 0});
  CHECK(side(ghosts, A) == std::vector<double>{25, 30, 35, 40});
  // At the start nothing lies before; at the end nothing after.
  const auto atStart = scene::ghostFrames(animation, 0.0, settings(3, 3));
  CHECK(side(atStart, B).empty());
  CHECK(side(atStart, A) == std::vector<double>{1, 2, 3});
  const auto atEnd = scene::ghostFrames(animation, 40.0, settings(3, 3));
  CHECK(side(atEnd, B) == std::vector<double>{39, 38, 37});
  CHECK(side(atEnd, A).empty());
  const auto nearEnd = scene::ghostFrames(animation, 38.0, settings(3, 3));
  CHECK(side(nearEnd, A) == std::vector<double>{39, 40});
}

TEST_CASE("onion skin: N = 1 and N = 10 each side") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  checkFrames(scene::ghostFrames(animation, 12.0, settings(1, 1)), {{11, B, 1}, {13, A, 1}});
  const auto ten = scene::ghostFrames(animation, 20.0, settings(10, 10));
  REQUIRE(ten.size() == 20);
  CHECK(side(ten, B) == std::vector<double>{19, 18, 17, 16, 15, 14, 13, 12, 11, 10});
  CHECK(side(ten, A) == std::vector<double>{21, 22, 23, 24, 25, 26, 27, 28, 29, 30});
  // Separately: none before, some after.
  const auto afterOnly = scene::ghostFrames(animation, 20.0, settings(0, 2));
  CHECK(side(afterOnly, B).empty());
  CHECK(side(afterOnly, A) == std::vector<double>{21, 22});
  // Out-of-range counts are brought to 0..10.
  CHECK(scene::ghostFrames(animation, 20.0, settings(25, -3)).size() == 10);
}

TEST_CASE("onion skin: keys mode takes the nearest key frames of any DOF, inside the clip") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  // Key frames of the clip: 0, 5, 10, 20, 30, 35, 40 (50 lies past the end).
  const auto onKey = scene::ghostFrames(animation, 20.0, settings(2, 2, GhostSpacing::Keys));
  checkFrames(onKey, {{5, B, 2}, {35, A, 2}, {10, B, 1}, {30, A, 1}});  // the key at the playhead is no ghost
  const auto between = scene::ghostFrames(animation, 12.5, settings(3, 3, GhostSpacing::Keys));
  CHECK(side(between, B) == std::vector<double>{10, 5, 0});
  CHECK(side(between, A) == std::vector<double>{20, 30, 35});
  const auto ten = scene::ghostFrames(animation, 20.0, settings(10, 10, GhostSpacing::Keys));
  CHECK(side(ten, B) == std::vector<double>{10, 5, 0});
  CHECK(side(ten, A) == std::vector<double>{30, 35, 40});
  const auto one = scene::ghostFrames(animation, 20.0, settings(1, 1, GhostSpacing::Keys));
  checkFrames(one, {{10, B, 1}, {30, A, 1}});
  CHECK(side(scene::ghostFrames(animation, 0.0, settings(3, 3, GhostSpacing::Keys)), B).empty());
  CHECK(side(scene::ghostFrames(animation, 40.0, settings(3, 3, GhostSpacing::Keys)), A).empty());
  // The step has no say in keys mode.
  CHECK(side(scene::ghostFrames(animation, 20.0, settings(2, 2, GhostSpacing::Keys, 7)), A) == std::vector<double>{30, 35});
}

TEST_CASE("onion skin: ghosts fade with distance, nearest 0.45 to farthest 0.10") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  const auto ghosts = scene::ghostFrames(animation, 20.0, settings(3, 4));
  std::vector<float> before(4, -1.0f), after(5, -1.0f);
  for (const GhostFrame& g : ghosts) (g.side == B ? before : after)[static_cast<std::size_t>(g.distance)] = g.alpha;
  CHECK(before[1] == doctest::Approx(0.45f));
  CHECK(before[2] == doctest::Approx(0.275f));
  CHECK(before[3] == doctest::Approx(0.10f));
  CHECK(after[1] == doctest::Approx(0.45f));
  CHECK(after[4] == doctest::Approx(0.10f));
  CHECK(after[1] > after[2]);
  CHECK(after[2] > after[3]);
  CHECK(after[3] > after[4]);
  // Drawn farthest first: along the list, each side's ghosts only get nearer.
  int lastBefore = 99, lastAfter = 99;
  for (const GhostFrame& g : ghosts) {
    int& last = g.side == B ? lastBefore : lastAfter;
    CHECK(g.distance < last);
    last = g.distance;
  }
  // A single ghost is the nearest one.
  CHECK(scene::ghostFrames(animation, 20.0, settings(1, 0)).front().alpha == doctest::Approx(0.45f));
}

TEST_CASE("onion skin: no ghosts when off or with no animation") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  OnionSkinSettings off = settings(3, 3);
  off.enabled = false;
  CHECK(scene::ghostFrames(animation, 20.0, off).empty());
  const Animation empty(skeleton, 30.0, 0.0, 40.0);
  CHECK(scene::ghostFrames(empty, 20.0, settings(3, 3)).empty());
  CHECK(scene::ghostFrames(empty, 20.0, settings(3, 3, GhostSpacing::Keys)).empty());

  scene::OnionSkin onion;
  scene::BoxInstances boxes;
  onion.build(skeleton, animation, 20.0, defaultPose(skeleton), off, scene::darkPalette(), boxes);
  CHECK(boxes.boxes().empty());
  onion.build(skeleton, empty, 20.0, defaultPose(skeleton), settings(3, 3), scene::darkPalette(), boxes);
  CHECK(boxes.boxes().empty());
  CHECK(onion.frames().empty());
}

TEST_CASE("onion skin: boxes at FK of each ghost frame, tinted by side, never pickable") {
  const Skeleton skeleton = human();
  const Animation animation = testAnimation(skeleton);
  int proxies = 0;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const glm::vec3 size = skeleton.joint(i).proxy.size;
    if (size.x > 0 && size.y > 0 && size.z > 0) ++proxies;
  }
  REQUIRE(proxies > 10);
  const scene::Palette palette = scene::darkPalette();
  CHECK(palette.ghostBefore.r > palette.ghostBefore.b);  // warm
  CHECK(palette.ghostAfter.b > palette.ghostAfter.r);    // cool

  for (const GhostSpacing spacing : {GhostSpacing::Frames, GhostSpacing::Keys}) {
    const std::string spacingName(scene::toString(spacing));
    CAPTURE(spacingName);
    scene::OnionSkin onion;
    scene::BoxInstances boxes;
    // The current pose is the default pose, as samplePose gives unanimated DOFs.
    onion.build(skeleton, animation, 17.0, defaultPose(skeleton), settings(4, 3, spacing, 3), palette, boxes);
    const auto frames = onion.frames();
    REQUIRE(frames.size() == (spacing == GhostSpacing::Frames ? 7u : 6u));
    REQUIRE(boxes.boxes().size() == frames.size() * static_cast<std::size_t>(proxies));
    FkBuffers reference(skeleton);
    const auto& expected = reference.world;
    for (std::size_t g = 0; g < frames.size(); ++g) {
      CAPTURE(frames[g].frame);
      computeForwardKinematics(skeleton, samplePose(skeleton, animation, frames[g].frame), reference);
      const auto world = onion.world(g);
      for (JointIndex i = 0; i < skeleton.jointCount(); ++i) CHECK(test::maxDifference(world[i], expected[i]) < 1e-5f);
      int box = 0;
      for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
        const ProxyBox& proxy = skeleton.joint(i).proxy;
        if (proxy.size.x <= 0 || proxy.size.y <= 0 || proxy.size.z <= 0) continue;
        const scene::BoxInstance& b = boxes.boxes()[g * static_cast<std::size_t>(proxies) + static_cast<std::size_t>(box++)];
        CHECK(test::maxDifference(b.worldFromBox, expected[i] * toMat4(proxy.jointFromBox())) < 1e-5f);
        CHECK(b.sizeAndId.w == 0.0f);  // pick id 0: nothing
        const glm::vec3 tint = frames[g].side == B ? palette.ghostBefore : palette.ghostAfter;
        CHECK(test::maxDifference(glm::vec3(b.color), tint) == 0.0f);
        CHECK(b.color.a == frames[g].alpha);
      }
    }
  }
}

TEST_CASE("onion skin: ghosts follow edits of the pose and of the keys, with no baking") {
  const Skeleton skeleton = human();
  Animation animation = testAnimation(skeleton);
  scene::OnionSkin onion;
  scene::BoxInstances boxes;
  Pose pose = defaultPose(skeleton);
  const auto wrist = *skeleton.findJoint("wrist_l");
  const auto hipsParam = param(skeleton, "hips", 1);

  onion.build(skeleton, animation, 20.0, pose, settings(1, 1), scene::darkPalette(), boxes);
  const glm::mat4 wristBefore = onion.world(0)[wrist];
  const glm::mat4 hipsAfter = onion.world(1)[0];

  // An unanimated DOF edited in the current pose shows in every ghost.
  pose.params[param(skeleton, "clavicle_l", 2)] = 0.4f;
  boxes.clear();
  onion.build(skeleton, animation, 20.0, pose, settings(1, 1), scene::darkPalette(), boxes);
  CHECK(test::maxDifference(onion.world(0)[wrist], wristBefore) > 1e-3f);

  // A key moved: the ghost at frame 21 follows the new curve.
  animation.setCurve(hipsParam, linear({{0, 0.0f}, {10, 0.10f}, {20, -0.05f}, {30, 1.20f}}));
  boxes.clear();
  onion.build(skeleton, animation, 20.0, pose, settings(1, 1), scene::darkPalette(), boxes);
  const float expectedY = -0.05f + (1.20f + 0.05f) * 0.1f;
  CHECK(onion.world(1)[0][3].y - hipsAfter[3].y == doctest::Approx(expectedY - (-0.05f + 0.25f * 0.1f)).epsilon(1e-4));
}

TEST_CASE("onion skin: a ghost is the figure scrubbed to its frame, an unanimated DOF outside its limits included") {
  const auto skeleton = std::make_shared<const Skeleton>(human());
  const int elbowR = param(*skeleton, "elbow_r", 0);  // no curve drives it; limits 0..150 degrees
  editor::Editor editor(editor::Document{skeleton, "human.json", defaultPose(*skeleton), {}, testAnimation(*skeleton), {}});
  editor.setFrame(20.0);
  // Left outside its limits while they were ignored, then limits on again: nobody touched it
  // since, so scrubbing keeps it there.
  editor.setIgnoreLimits(true);
  editor.setParam(elbowR, 3.0f);
  editor.setIgnoreLimits(false);
  REQUIRE(editor.pose().params[elbowR] == 3.0f);
  REQUIRE(editor.outOfLimits(elbowR));

  const auto hand = static_cast<std::size_t>(*skeleton->findJoint("wrist_r"));
  const scene::GhostSampler sample = [&](double frame, std::span<float> params) { editor.poseAt(frame, params); };
  scene::OnionSkin withSampler, withPose;
  scene::BoxInstances boxes;
  withSampler.build(*skeleton, editor.animation(), 20.0, settings(2, 2), scene::darkPalette(), sample, boxes);
  // The pose form (posekit render --ghosts) poses them the same way.
  withPose.build(*skeleton, editor.animation(), 20.0, editor.pose(), settings(2, 2), scene::darkPalette(), boxes);
  REQUIRE(withSampler.frames().size() == 4);
  REQUIRE(withPose.frames().size() == 4);

  FkBuffers fk(*skeleton);
  for (std::size_t g = 0; g < 4; ++g) {
    const double frame = withSampler.frames()[g].frame;
    CAPTURE(frame);
    // What the figure shows scrubbed there, on a copy of the editor.
    editor::Editor scrubbed = editor;
    scrubbed.setFrame(frame);
    CHECK(scrubbed.pose().params[elbowR] == 3.0f);
    computeForwardKinematics(*skeleton, scrubbed.pose(), fk);
    CHECK(test::maxDifference(withSampler.world(g)[hand], fk.world[hand]) < 1e-5f);
    CHECK(test::maxDifference(withPose.world(g)[hand], fk.world[hand]) < 1e-5f);
    // Clamping every DOF would have bent the elbow back to 150 degrees: a different hand.
    Pose clamped = scrubbed.pose();
    clampToLimits(*skeleton, clamped);
    computeForwardKinematics(*skeleton, clamped, fk);
    CHECK(test::maxDifference(withSampler.world(g)[hand], fk.world[hand]) > 1e-2f);
  }
}

TEST_CASE("onion skin: given the live figure, a ghost box exactly where its box stands is left out") {
  const Skeleton skeleton = human();
  Animation animation(skeleton, 30.0, 0.0, 40.0);
  const int elbowL = param(skeleton, "elbow_l", 0);
  animation.setCurve(elbowL, linear({{0, 0.2f}, {40, 1.4f}}));  // the left forearm moves, nothing else
  Pose pose = defaultPose(skeleton);
  pose.params[elbowL] = 0.8f;  // frame 20
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, pose, fk);  // the window's FK of the figure: one pose

  // The joints that move: elbow_l and the joints below it, with a box.
  const auto elbow = *skeleton.findJoint("elbow_l");
  std::vector<JointIndex> moving;
  int proxies = 0;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const ProxyBox& proxy = skeleton.joint(i).proxy;
    if (proxy.size.x <= 0 || proxy.size.y <= 0 || proxy.size.z <= 0) continue;
    ++proxies;
    for (JointIndex j = i; j != kNoParent; j = skeleton.parents()[j]) {
      if (j == elbow) {
        moving.push_back(i);
        break;
      }
    }
  }
  REQUIRE(moving.size() >= 2);  // the forearm and the hand at least
  REQUIRE(static_cast<int>(moving.size()) < proxies);

  scene::OnionSkin onion;
  scene::BoxInstances all, culled;
  onion.build(skeleton, animation, 20.0, pose, settings(2, 2), scene::darkPalette(), all);
  CHECK(all.boxes().size() == 4 * static_cast<std::size_t>(proxies));
  onion.build(skeleton, animation, 20.0, pose, settings(2, 2), scene::darkPalette(), culled, true, fk.world);
  REQUIRE(culled.boxes().size() == 4 * moving.size());
  for (std::size_t g = 0; g < 4; ++g) {
    Pose ghost = pose;
    ghost.params[elbowL] = 0.2f + 1.2f * static_cast<float>(onion.frames()[g].frame / 40.0);
    FkBuffers expected(skeleton);
    computeForwardKinematics(skeleton, ghost, expected);
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const auto i = static_cast<std::size_t>(moving[k]);
      const glm::mat4 box = expected.world[i] * toMat4(skeleton.joint(moving[k]).proxy.jointFromBox());
      CHECK(test::maxDifference(culled.boxes()[g * moving.size() + k].worldFromBox, box) < 1e-5f);
    }
  }
  std::vector<glm::mat4> tooShort(3);
  CHECK_THROWS_AS(onion.build(skeleton, animation, 20.0, pose, settings(2, 2), scene::darkPalette(), culled, true, tooShort),
                  std::invalid_argument);
}

TEST_CASE("onion skin: spacing names") {
  CHECK((scene::parseGhostSpacing("frames") == GhostSpacing::Frames));
  CHECK((scene::parseGhostSpacing("keys") == GhostSpacing::Keys));
  CHECK_FALSE(scene::parseGhostSpacing("key").has_value());
  CHECK(scene::toString(GhostSpacing::Keys) == "keys");
}
