// Motion trails (scene/motion_trail.hpp, editor/motion_trails.hpp): the points are FK's world
// origins of the frames sampled one by one, the range stays inside the playback range, key marks
// sit on the frames of the keys that move the origin, and colours order by speed.

#include <cmath>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "editor/motion_trails.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "scene/gizmo.hpp"
#include "scene/motion_trail.hpp"
#include "support/fixtures.hpp"
#include "support/human_session.hpp"

using namespace posekit;

namespace {

const std::filesystem::path kWave = POSEKIT_SOURCE_DIR "/assets/anims/wave.json";

JointIndex jointNamed(const Skeleton& skeleton, std::string_view name) {
  const auto j = skeleton.findJoint(name);
  REQUIRE(j.has_value());
  return *j;
}

std::vector<int> keyFramesOf(const scene::MotionTrails& trails, std::size_t trail) {
  std::vector<int> frames;
  const auto keys = trails.keysOf(trails.trails.at(trail));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i]) frames.push_back(trails.range.first + static_cast<int>(i));
  }
  return frames;
}

// A prismatic root sliding along x with linear keys 0, 0.1, 0.5, 1.5 m at frames 0, 4, 8, 12
// (24 fps: 0.6, 2.4 and 6 m/s), and a revolute child 1 m up it.
struct Slider {
  Skeleton skeleton = test::build({test::withAxis(test::spec("slide", std::nullopt, JointType::Prismatic), {1, 0, 0}),
                                   test::withAxis(test::spec("arm", "slide", JointType::Revolute, {0, 1, 0}), {0, 0, 1})});
  Animation animation{skeleton, 24.0, 0.0, 12.0};
  Slider() {
    std::vector<Key> keys;
    const float values[] = {0.0f, 0.1f, 0.5f, 1.5f};
    for (int k = 0; k < 4; ++k) keys.push_back(Key{4.0 * k, values[k], Interpolation::Linear, {}, {}});
    animation.setCurve(0, Curve(keys));
    animation.setCurve(1, Curve(std::vector<Key>{Key{6.0, 0.5f, Interpolation::Linear, {}, {}}}));
  }
  scene::TrailSampler sampler() const {
    return [this](int frame, std::span<float> params) { sampleAnimation(skeleton, animation, frame, params); };
  }
};

}  // namespace

TEST_CASE("motion trails: the range is the playhead +-N whole frames, clipped to the playback range") {
  using scene::TrailRange;
  CHECK(scene::trailRange(20.0, 24, false, 0.0, 48.0) == TrailRange{0, 44});
  CHECK(scene::trailRange(2.0, 24, false, 0.0, 48.0) == TrailRange{0, 26});
  CHECK(scene::trailRange(46.0, 24, false, 0.0, 48.0) == TrailRange{22, 48});
  CHECK(scene::trailRange(10.4, 3, false, 0.0, 48.0) == TrailRange{7, 13});  // about the nearest whole frame
  CHECK(scene::trailRange(10.6, 3, false, 0.0, 48.0) == TrailRange{8, 14});
  CHECK(scene::trailRange(30.0, 5, true, 0.0, 48.0) == TrailRange{0, 48});
  CHECK(scene::trailRange(30.0, 5, true, 0.5, 47.5) == TrailRange{1, 47});
  CHECK(scene::trailRange(0.0, 0, false, 0.0, 48.0) == TrailRange{0, 0});
  CHECK_FALSE(scene::trailRange(100.0, 10, false, 0.0, 48.0).has_value());  // the playhead far past the end
  CHECK_FALSE(scene::trailRange(0.0, 10, true, 0.2, 0.8).has_value());      // no whole frame in the range
}

TEST_CASE("motion trails: each point is the joint's FK world origin at its frame, sampled on its own") {
  editor::Session session = test::humanSession();
  REQUIRE(session.openAnimation(kWave));
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const JointIndex wrist = jointNamed(skeleton, "wrist_l"), elbow = jointNamed(skeleton, "elbow_l");
  editor.setFrame(20.0);
  editor::MotionTrailView view;
  view.on = true;
  const JointIndex selection[] = {wrist, elbow};
  editor::updateMotionTrails(view, editor, selection);
  const scene::MotionTrails& trails = view.trails;
  REQUIRE(trails.range == scene::TrailRange{0, 44});  // +-24 frames (1 s at 24 fps), clipped at 0
  REQUIRE(trails.trails.size() == 2);
  FkBuffers fk(skeleton);
  for (std::size_t t = 0; t < 2; ++t) {
    const auto points = trails.positionsOf(trails.trails[t]);
    REQUIRE(points.size() == 45);
    for (int frame = 0; frame <= 44; ++frame) {
      CAPTURE(frame);
      computeForwardKinematics(skeleton, editor.poseAt(frame), fk);
      const glm::vec3 expected(fk.world[static_cast<std::size_t>(selection[t])][3]);
      CHECK(glm::length(points[static_cast<std::size_t>(frame)] - expected) < 1e-5f);
    }
  }
  // The wrist moves: the trail is not one point.
  CHECK(glm::length(trails.positionsOf(trails.trails[0])[12] - trails.positionsOf(trails.trails[0])[0]) > 0.1f);

  SUBCASE("an unkeyed edit at the playhead moves the playhead's point at once, and only it") {
    const int shoulder = skeleton.joint(jointNamed(skeleton, "upper_arm_l")).firstParam + 2;
    const glm::vec3 before19 = trails.positionsOf(trails.trails[0])[19];
    editor.setParam(shoulder, editor.pose().params[shoulder] - 0.5f);
    editor::updateMotionTrails(view, editor, selection);
    computeForwardKinematics(skeleton, editor.pose(), fk);
    CHECK(glm::length(view.trails.positionsOf(view.trails.trails[0])[20] - glm::vec3(fk.world[wrist][3])) < 1e-5f);
    CHECK(glm::length(view.trails.positionsOf(view.trails.trails[0])[19] - before19) < 1e-6f);
  }
  SUBCASE("a key edit shows in the next update") {
    const int elbowAngle = skeleton.joint(elbow).firstParam;
    editor.setFrame(30.0);
    editor.setParam(elbowAngle, 0.3f);
    editor.keyJoint(elbow);
    editor.setFrame(20.0);
    editor::updateMotionTrails(view, editor, selection);
    computeForwardKinematics(skeleton, editor.poseAt(30.0), fk);
    CHECK(glm::length(view.trails.positionsOf(view.trails.trails[0])[30] - glm::vec3(fk.world[wrist][3])) < 1e-5f);
  }
  SUBCASE("key marks: the keys of every joint above, not the joint's own rotation") {
    // wrist_l: upper_arm_l rz (0 12 36 48), elbow_l (0 12 18 24 30 36 48), spine rz (0 24 48).
    CHECK(keyFramesOf(trails, 0) == std::vector<int>{0, 12, 18, 24, 30, 36});
    // elbow_l: its own angle's keys (18, 30) turn the forearm, not the elbow.
    CHECK(keyFramesOf(trails, 1) == std::vector<int>{0, 12, 24, 36});
  }
  SUBCASE("whole playback range, every joint") {
    view.wholeRange = true;
    view.allJoints = true;
    editor::updateMotionTrails(view, editor, {});
    CHECK(view.trails.range == scene::TrailRange{0, 48});
    CHECK(view.trails.trails.size() == static_cast<std::size_t>(skeleton.jointCount()));
  }
  SUBCASE("nothing when off, with nothing selected, or with no curves") {
    view.on = false;
    editor::updateMotionTrails(view, editor, selection);
    CHECK(view.trails.empty());
    view.on = true;
    editor::updateMotionTrails(view, editor, {});
    CHECK(view.trails.empty());
  }
}

TEST_CASE("motion trails: key parameters are the ancestors' DOFs and the joint's own translations") {
  const Skeleton human = test::makeHuman();
  const JointIndex hips = jointNamed(human, "Hips"), spine = jointNamed(human, "Spine");
  CHECK(scene::trailKeyParams(human, hips) == std::vector<int>{0, 1, 2});  // tx ty tz, not rx ry rz
  CHECK(scene::trailKeyParams(human, spine) == std::vector<int>{0, 1, 2, 3, 4, 5});
  CHECK_THROWS_AS(scene::trailKeyParams(human, 999), std::invalid_argument);
}

TEST_CASE("motion trails: a sampled curve (a BVH import's) marks its two ends as keys") {
  Slider s;
  std::vector<float> samples;
  for (int f = 2; f <= 9; ++f) samples.push_back(0.1f * static_cast<float>(f));
  s.animation.setCurve(0, Curve::sampled(2.0, samples));  // frames 2 .. 9
  scene::MotionTrailBuilder builder;
  scene::MotionTrails trails;
  const JointIndex joints[] = {1};
  builder.build(s.skeleton, s.animation, {0, 12}, joints, s.sampler(), trails);
  REQUIRE(trails.trails.size() == 1);
  CHECK(keyFramesOf(trails, 0) == std::vector<int>{2, 9});
  CHECK(trails.positionsOf(trails.trails[0])[5].x == doctest::Approx(0.5f));  // the sample at frame 5
}

TEST_CASE("motion trails: speeds in m/s per frame, colours ordered slow to fast") {
  Slider s;
  scene::MotionTrailBuilder builder;
  scene::MotionTrails trails;
  const JointIndex joints[] = {0, 1};
  builder.build(s.skeleton, s.animation, {0, 12}, joints, s.sampler(), trails);
  REQUIRE(trails.trails.size() == 2);
  const auto speeds = trails.speedsOf(trails.trails[0]);
  CHECK(speeds[1] == doctest::Approx(0.6f).epsilon(1e-4));
  CHECK(speeds[4] == doctest::Approx(1.5f).epsilon(1e-4));  // the mean of 0.6 and 2.4 either side
  CHECK(speeds[6] == doctest::Approx(2.4f).epsilon(1e-4));
  CHECK(speeds[12] == doctest::Approx(6.0f).epsilon(1e-4));
  CHECK(trails.minSpeed == doctest::Approx(0.6f).epsilon(1e-4));
  CHECK(trails.maxSpeed == doctest::Approx(6.0f).epsilon(1e-4));
  CHECK(trails.positionsOf(trails.trails[1])[8] == glm::vec3(0.5f, 1.0f, 0.0f));
  // The slide's own translation keys mark both trails; the arm's rotation key (6) marks neither.
  CHECK(keyFramesOf(trails, 0) == std::vector<int>{0, 4, 8, 12});
  CHECK(keyFramesOf(trails, 1) == std::vector<int>{0, 4, 8, 12});

  // Faster is redder and less blue, all the way along the scale.
  float previous = -2.0f;
  for (int i = 0; i <= 20; ++i) {
    const glm::vec4 c = scene::trailSpeedColor(static_cast<float>(i) / 20.0f);
    CHECK(c.r - c.b > previous);
    previous = c.r - c.b;
  }
  CHECK(trails.speedFraction(0.6f) == 0.0f);
  CHECK(trails.speedFraction(6.0f) == 1.0f);
  CHECK(trails.speedFraction(1.5f) < trails.speedFraction(2.4f));
  // A near-steady trail does not spread over the whole scale.
  scene::MotionTrails steady;
  steady.minSpeed = 1.0f;
  steady.maxSpeed = 1.01f;
  CHECK(steady.speedFraction(1.01f) < 0.2f);

  SUBCASE("drawn: a segment per frame pair in its speed's colour, a dot per frame, rimmed key dots") {
    scene::OrbitCamera camera;
    camera.look(scene::CameraView{scene::CameraPreset::Front}, Bounds{{-0.5f, -0.5f, -0.5f}, {2.0f, 1.5f, 0.5f}}, 1.0f);
    const glm::vec2 size(256, 256);
    scene::Overlay overlay;
    const JointIndex one[] = {0};
    builder.build(s.skeleton, s.animation, {0, 12}, one, s.sampler(), trails);
    scene::drawMotionTrails(trails, camera, size, overlay);
    // 12 segments, 13 dots, 4 of them key dots drawn twice (rim and fill).
    REQUIRE(overlay.shapes().size() == 12 + 13 + 4);
    CHECK(overlay.shapes()[0].color.r - overlay.shapes()[0].color.b < overlay.shapes()[11].color.r - overlay.shapes()[11].color.b);
    for (std::size_t i = 0; i < 12; ++i) CHECK(overlay.shapes()[i].kind == scene::OverlayShape::Kind::Polyline);

    const auto marks = scene::trailKeyMarks(trails, camera, size);
    REQUIRE(marks.size() == 4);
    CHECK(marks[2].frame == 8);
    CHECK(glm::length(marks[2].screen - scene::projectToScreen(camera, size, {0.5f, 0.0f, 0.0f})) < 1e-3f);
    const auto picked = scene::pickTrailKey(trails, camera, size, marks[2].screen + glm::vec2(3.0f, -2.0f));
    REQUIRE(picked.has_value());
    CHECK(picked->frame == 8);
    CHECK_FALSE(scene::pickTrailKey(trails, camera, size, marks[2].screen + glm::vec2(0.0f, 20.0f)).has_value());
  }
}
