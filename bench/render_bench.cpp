// render_bench: whole frames headless at 1280x720, through EGL and through OSMesa side by side
// (each name ends in /EGL or /OSMesa; on this machine both are Mesa's llvmpipe).
//
//   ClearOnly          bind the target, clear, glFinish: the floor every frame pays
//   BareBoxes/N        N boxes in one instanced draw with the flat ID shader, no grid or
//                      background: the "bare instanced-box program" the targets are set against
//   Frame/Human        FK + draw list + upload + draw (background, grid, shaded boxes,
//                      selection axes) + glFinish, for the human rig
//   Frame/Crowd1000    the same for 1,000 humans in different poses (27,000 boxes, one draw)
//   Frame/HumanGhosts5 Frame/Human at frame 60 of a clip keyed every 10 frames (poses as the
//                      crowd's), with the onion skin on: 5 ghosts each side, every frame, sampled
//                      and FK'd (batched) each frame as the window does; Frame/HumanAnimated is the
//                      same frame with no ghosts, the figure to compare against
//   Frame/HumanWaveGhosts5  the same at frame 8 of assets/anims/wave.json (one arm moving, as a
//                      real clip), against Frame/HumanWave without ghosts
// Counters split a frame into its stages, in milliseconds: fk_ms, build_ms (instances on the
// CPU; the ghosts' sampling and FK too), submit_ms (upload and draw calls), finish_ms (glFinish:
// llvmpipe rasterizes here), and cpu_ms, the whole process's CPU time per frame (llvmpipe's
// threads included): the work a frame takes, steadier than wall time while other builds run.
//
//   render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glad/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include "offscreen/gl_context.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "render/box_renderer.hpp"
#include "render/offscreen_target.hpp"
#include "scene/onion_skin.hpp"

namespace {

using namespace posekit;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr int kCrowd = 1000;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the whole process (every llvmpipe thread included), in milliseconds.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

using offscreen::GlBackend;

// One GL context, renderer, target and rig per backend for the whole run.
struct Fixture {
  std::unique_ptr<offscreen::GlContext> context;
  render::BoxRenderer renderer;
  render::OffscreenTarget target{kWidth, kHeight, 0};
  Skeleton skeleton;

  static Skeleton loadHuman() {
    const char* path = std::getenv("POSEKIT_HUMAN_RIG");
    auto rig = io::loadRigFile(path ? path : POSEKIT_HUMAN_RIG_PATH);
    if (!rig) {
      std::fprintf(stderr, "render_bench: %s\n", rig.error().toString().c_str());
      std::exit(1);
    }
    return std::move(rig).value();
  }
  explicit Fixture(GlBackend backend)
      : context(backend == GlBackend::Egl ? offscreen::makeEglContext() : offscreen::makeOsMesaContext()), skeleton(loadHuman()) {}
};

// The backend's fixture, its context current (the GL functions are loaded for it).
Fixture& fixture(GlBackend backend) {
  static Fixture* fixtures[2] = {};
  Fixture*& f = fixtures[backend == GlBackend::Egl ? 0 : 1];
  if (!f) f = new Fixture(backend);  // lives until exit, like the process's GL
  f->context->makeCurrent();
  return *f;
}

std::vector<float> randomPoses(const Skeleton& skeleton, int count) {
  std::mt19937 rng(7);
  std::vector<float> params(static_cast<std::size_t>(count) * skeleton.paramCount());
  for (int k = 0; k < count; ++k) {
    for (int p = 0; p < skeleton.paramCount(); ++p) {
      const ParamLimit& limit = skeleton.paramLimit(p);
      const float lo = std::isfinite(limit.min) ? limit.min : -0.5f;
      const float hi = std::isfinite(limit.max) ? limit.max : 0.5f;
      // Half the range around the default keeps the crowd standing, not tangled.
      const float mid = limit.defaultValue;
      params[static_cast<std::size_t>(k) * skeleton.paramCount() + p] =
          std::uniform_real_distribution<float>(mid + 0.3f * (lo - mid), mid + 0.3f * (hi - mid))(rng);
    }
  }
  return params;
}

void ClearOnly(benchmark::State& state, GlBackend backend) {
  Fixture& f = fixture(backend);
  for (auto _ : state) {
    f.target.bind();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
  }
}

void BareBoxes(benchmark::State& state, GlBackend backend) {
  Fixture& f = fixture(backend);
  const int count = static_cast<int>(state.range(0));
  // A square wall of boxes facing the camera, filling the view as the crowd does.
  scene::DrawList list;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  for (int i = 0; i < count; ++i) {
    const glm::vec3 at((i % side - side / 2) * 0.5f, (i / side - side / 2) * 0.5f, 0.0f);
    list.boxes.add({glm::translate(glm::mat4(1.0f), at), glm::vec4(0.3f, 0.3f, 0.3f, 1.0f), glm::vec4(0.8f)});
  }
  scene::OrbitCamera camera;
  camera.target = glm::vec3(0.0f);
  camera.frame(Bounds{glm::vec3(-0.25f * side, -0.25f * side, -0.2f), glm::vec3(0.25f * side, 0.25f * side, 0.2f)},
               static_cast<float>(kWidth) / kHeight);
  for (auto _ : state) {
    f.target.bind();
    f.renderer.drawIds(list, camera, kWidth, kHeight);
    glFinish();
  }
  state.counters["boxes"] = static_cast<double>(count);
}

// Frames 0..120, every DOF keyed every 10 frames with the crowd's poses (cubic).
Animation ghostClip(const Skeleton& skeleton) {
  constexpr int kKeys = 13;
  const std::vector<float> poses = randomPoses(skeleton, kKeys);
  Animation animation(skeleton, 30.0, 0.0, 10.0 * (kKeys - 1));
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    std::vector<Key> keys;
    for (int k = 0; k < kKeys; ++k) {
      keys.push_back({10.0 * k, poses[static_cast<std::size_t>(k) * skeleton.paramCount() + p], Interpolation::Cubic, {}, {}});
    }
    animation.setCurve(p, Curve(std::move(keys)));
  }
  return animation;
}

// assets/anims/wave.json: the left arm rises, waves and comes down.
Animation waveClip(const Skeleton& skeleton) {
  auto anim = io::loadAnimationFile(POSEKIT_WAVE_ANIM_PATH, skeleton);
  if (!anim) {
    std::fprintf(stderr, "render_bench: %s\n", anim.error().toString().c_str());
    std::exit(1);
  }
  return std::move(anim).value();
}

enum class Clip { None, Keyed, Wave };

// A whole frame for `figures` posed humans, with the stages timed separately. With a clip, one
// figure at its frame 60 (Keyed: ghostClip) or 8 (Wave: the arm rising), with `ghosts`
// onion-skin ghosts each side (0: none).
void Frame(benchmark::State& state, GlBackend backend, int figures, Clip clip = Clip::None, int ghosts = 0) {
  Fixture& f = fixture(backend);
  const Skeleton& skeleton = f.skeleton;
  const std::optional<Animation> animation = clip == Clip::Keyed  ? std::optional(ghostClip(skeleton))
                                             : clip == Clip::Wave ? std::optional(waveClip(skeleton))
                                                                  : std::nullopt;
  const double playhead = clip == Clip::Wave ? 8.0 : 60.0;
  const std::vector<float> poses = animation ? samplePose(skeleton, *animation, playhead).params : randomPoses(skeleton, figures);
  scene::OnionSkin onion;
  const scene::OnionSkinSettings onionSettings{.enabled = ghosts > 0, .before = ghosts, .after = ghosts};
  const Pose current{poses};
  std::vector<glm::mat4> world(static_cast<std::size_t>(figures) * skeleton.jointCount());
  FkBuffers scratch(skeleton);
  // Figures stand on a grid, a metre apart.
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(figures))));
  std::vector<glm::mat4> placement(figures);
  for (int k = 0; k < figures; ++k) {
    placement[k] = glm::translate(glm::mat4(1.0f), glm::vec3((k % columns - columns / 2) * 1.0f, 0.0f,
                                                             -(k / columns) * 1.0f));
  }
  scene::SceneOptions options;
  options.selected = options.axesJoint = skeleton.findJoint("elbow_l");
  scene::DrawList list;
  scene::OrbitCamera camera;
  camera.applyPreset(scene::CameraPreset::ThreeQuarter);
  computeWorldTransformsBatch(skeleton, poses, world, scratch);
  Bounds bounds = proxyBounds(skeleton, std::span(world).first(skeleton.jointCount()));
  if (figures > 1) {
    bounds.min = glm::vec3(-0.5f * columns - 0.5f, 0.0f, -1.0f * columns);
    bounds.max = glm::vec3(0.5f * columns + 0.5f, 1.8f, 0.5f);
  }
  camera.frame(bounds, static_cast<float>(kWidth) / kHeight);
  render::FrameSettings frame;
  frame.width = kWidth;
  frame.height = kHeight;

  double fkMs = 0, buildMs = 0, submitMs = 0, finishMs = 0;
  const double cpuStart = processCpuMs();
  for (auto _ : state) {
    auto t = Clock::now();
    computeWorldTransformsBatch(skeleton, poses, world, scratch);
    fkMs += millisecondsSince(t);

    t = Clock::now();
    list.clear();
    for (int k = 0; k < figures; ++k) {
      const auto figureWorld = std::span<const glm::mat4>(world).subspan(static_cast<std::size_t>(k) * skeleton.jointCount(),
                                                                          skeleton.jointCount());
      if (k == 0) scene::addFigureToDrawList(skeleton, figureWorld, options, list);
      else list.boxes.addFigure(skeleton, figureWorld, options, placement[k]);
    }
    if (animation && ghosts > 0) {
      onion.build(skeleton, *animation, playhead, current, onionSettings, options.palette, list.ghosts, true,
                  std::span<const glm::mat4>(world).first(skeleton.jointCount()));
    }
    buildMs += millisecondsSince(t);

    t = Clock::now();
    f.target.bind();
    f.renderer.draw(list, camera, frame);
    submitMs += millisecondsSince(t);

    t = Clock::now();
    glFinish();
    finishMs += millisecondsSince(t);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cpu_ms"] = (processCpuMs() - cpuStart) / n;
  state.counters["fk_ms"] = fkMs / n;
  state.counters["build_ms"] = buildMs / n;
  state.counters["submit_ms"] = submitMs / n;
  state.counters["finish_ms"] = finishMs / n;
  state.counters["boxes"] = static_cast<double>(list.boxes.boxes().size() + list.ghosts.boxes().size());
}

void FrameHuman(benchmark::State& state, GlBackend backend) { Frame(state, backend, 1); }
void FrameCrowd(benchmark::State& state, GlBackend backend) { Frame(state, backend, kCrowd); }
void FrameHumanAnimated(benchmark::State& state, GlBackend backend) { Frame(state, backend, 1, Clip::Keyed, 0); }
void FrameHumanGhosts(benchmark::State& state, GlBackend backend) { Frame(state, backend, 1, Clip::Keyed, 5); }
void FrameWave(benchmark::State& state, GlBackend backend) { Frame(state, backend, 1, Clip::Wave, 0); }
void FrameWaveGhosts(benchmark::State& state, GlBackend backend) { Frame(state, backend, 1, Clip::Wave, 5); }

}  // namespace

BENCHMARK_CAPTURE(ClearOnly, EGL, GlBackend::Egl)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(ClearOnly, OSMesa, GlBackend::OsMesa)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BareBoxes, EGL, GlBackend::Egl)->Arg(20)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BareBoxes, OSMesa, GlBackend::OsMesa)->Arg(20)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameHuman, EGL, GlBackend::Egl)->Name("Frame/Human/EGL")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameHuman, OSMesa, GlBackend::OsMesa)->Name("Frame/Human/OSMesa")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameHumanAnimated, EGL, GlBackend::Egl)->Name("Frame/HumanAnimated/EGL")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameHumanAnimated, OSMesa, GlBackend::OsMesa)->Name("Frame/HumanAnimated/OSMesa")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameHumanGhosts, EGL, GlBackend::Egl)->Name("Frame/HumanGhosts5/EGL")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameHumanGhosts, OSMesa, GlBackend::OsMesa)->Name("Frame/HumanGhosts5/OSMesa")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameWave, EGL, GlBackend::Egl)->Name("Frame/HumanWave/EGL")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameWave, OSMesa, GlBackend::OsMesa)->Name("Frame/HumanWave/OSMesa")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameWaveGhosts, EGL, GlBackend::Egl)->Name("Frame/HumanWaveGhosts5/EGL")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameWaveGhosts, OSMesa, GlBackend::OsMesa)->Name("Frame/HumanWaveGhosts5/OSMesa")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameCrowd, EGL, GlBackend::Egl)->Name("Frame/Crowd1000/EGL")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FrameCrowd, OSMesa, GlBackend::OsMesa)->Name("Frame/Crowd1000/OSMesa")->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
