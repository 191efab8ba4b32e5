// trail_bench: motion trails of 10 joints over 241 frames (the playhead +-120) of a keyed human
// clip (assets/rigs/human.json, every DOF keyed every 5 frames, cubic), the work the window does
// once a frame while View > Motion trails is on:
//   Trails/editor   editor::updateMotionTrails: each frame's pose as Editor::poseAt makes it
//                   (sampling, unanimated DOFs kept, limits), FK of all 241 poses in one
//                   computeWorldTransformsBatch call, speeds and key marks
//   Trails/sample   the same through scene::MotionTrailBuilder with a bare sampleAnimation
//                   sampler (no limits): what the editor's clamping adds shows as the difference
//   Trails/draw     Trails/editor plus drawMotionTrails into an overlay (the projection and the
//                   segments and dots the renderer draws)
// The Time column is per update (one window frame). Target: under 1 ms of CPU.
//
// Typical run (Release build):
//   trail_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <array>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "bench_animations.hpp"
#include "editor/editor.hpp"
#include "editor/motion_trails.hpp"
#include "posekit/pose/pose.hpp"
#include "scene/camera.hpp"
#include "scene/motion_trail.hpp"

namespace {

using namespace posekit;

constexpr int kFrames = 1000;
constexpr int kHalfWidth = 120;   // 241 frames
constexpr double kPlayhead = 500.0;
constexpr std::array<const char*, 10> kJoints = {"hips", "head", "wrist_l", "wrist_r", "elbow_l",
                                                 "elbow_r", "ankle_l", "ankle_r", "knee_l", "knee_r"};

// The random keys brought within the limits, key frame by key frame, as an animator's keys are:
// keyedAnimation draws the cone joints' angles across +-180 deg, and projecting those onto their
// cones at every frame (about 1 us a joint) would be most of what this bench measures.
Animation insideLimits(const Skeleton& skeleton, Animation animation) {
  std::vector<std::vector<Key>> keys;
  for (const Channel& c : animation.channels()) keys.emplace_back(c.curve.keys().begin(), c.curve.keys().end());
  for (std::size_t k = 0; k < keys.front().size(); ++k) {
    Pose pose = samplePose(skeleton, animation, keys.front()[k].frame);
    clampToLimits(skeleton, pose);
    for (std::size_t c = 0; c < keys.size(); ++c) keys[c][k].value = pose.params[static_cast<std::size_t>(animation.channels()[c].param)];
  }
  std::vector<int> params;
  for (const Channel& c : animation.channels()) params.push_back(c.param);
  for (std::size_t c = 0; c < keys.size(); ++c) animation.setCurve(params[c], Curve(std::move(keys[c])));
  return animation;
}

struct Input {
  std::shared_ptr<const Skeleton> skeleton;
  editor::Editor editor;
  std::vector<JointIndex> joints;
};

Input& input() {
  static Input in = [] {
    auto skeleton = std::make_shared<const Skeleton>(bench::loadHuman("trail_bench"));
    editor::Document doc;
    doc.skeleton = skeleton;
    doc.pose = defaultPose(*skeleton);
    doc.animation = insideLimits(*skeleton, bench::keyedAnimation(*skeleton, kFrames, 5, 20261221u, 24.0));
    Input result{skeleton, editor::Editor(std::move(doc)), {}};
    for (const char* name : kJoints) {
      const auto j = skeleton->findJoint(name);
      if (!j) bench::fail("trail_bench", std::string("the human rig has no joint ") + name);
      result.joints.push_back(*j);
    }
    result.editor.setFrame(kPlayhead);
    return result;
  }();
  return in;
}

editor::MotionTrailView trailView() {
  editor::MotionTrailView view;
  view.on = true;
  view.halfWidth = kHalfWidth;
  return view;
}

void trailsEditor(benchmark::State& state) {
  Input& in = input();
  editor::MotionTrailView view = trailView();
  for (auto _ : state) {
    editor::updateMotionTrails(view, in.editor, in.joints);
    benchmark::DoNotOptimize(view.trails.positions.data());
  }
  if (view.trails.trails.size() != kJoints.size() || view.trails.range.frameCount() != 2 * kHalfWidth + 1) {
    bench::fail("trail_bench", "the trails do not cover 10 joints x 241 frames");
  }
  state.counters["frames"] = view.trails.range.frameCount();
  state.counters["joints"] = static_cast<double>(view.trails.trails.size());
}

void trailsSample(benchmark::State& state) {
  Input& in = input();
  scene::MotionTrailBuilder builder;
  scene::MotionTrails trails;
  const Skeleton& skeleton = *in.skeleton;
  const Animation& animation = in.editor.animation();
  const scene::TrailSampler sample = [&](int frame, std::span<float> params) { sampleAnimation(skeleton, animation, frame, params); };
  const scene::TrailRange range{static_cast<int>(kPlayhead) - kHalfWidth, static_cast<int>(kPlayhead) + kHalfWidth};
  for (auto _ : state) {
    builder.build(skeleton, animation, range, in.joints, sample, trails);
    benchmark::DoNotOptimize(trails.positions.data());
  }
}

void trailsDraw(benchmark::State& state) {
  Input& in = input();
  editor::MotionTrailView view = trailView();
  scene::OrbitCamera camera;
  scene::Overlay overlay;
  for (auto _ : state) {
    editor::updateMotionTrails(view, in.editor, in.joints);
    overlay.clear();
    scene::drawMotionTrails(view.trails, camera, {1280.0f, 720.0f}, overlay);
    benchmark::DoNotOptimize(overlay.points().data());
  }
}

}  // namespace

BENCHMARK(trailsEditor)->Name("Trails/editor")->Unit(benchmark::kMicrosecond);
BENCHMARK(trailsSample)->Name("Trails/sample")->Unit(benchmark::kMicrosecond);
BENCHMARK(trailsDraw)->Name("Trails/draw")->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
