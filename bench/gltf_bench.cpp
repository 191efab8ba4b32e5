// gltf_bench: glTF export of a long clip, beside the sampling and FK it cannot avoid.
//
// The clip: the human rig (assets/rigs/human.json), every DOF keyed every 5 frames over 10,000
// frames (cubic keys, random values within limits, as in anim_bench), so the export samples
// 10,001 frames. One benchmark iteration is one whole export or one whole pass:
//   SampleFk/10000_frames      baseline: sampleAnimation (with a cursor) + computeForwardKinematics
//                              for every frame
//   SampleClampFk/10000_frames baseline: the same with clampToLimits on each sampled pose, which
//                              every export does (the poses as the app plays them)
//   GltfExport/glb_10000_frames   io::writeGlb, the bytes of a .glb in memory
//   GltfExport/gltf_10000_frames  io::writeGltf, JSON text + .bin bytes in memory
// ns_per_frame is CPU time per exported frame; MB is the output size. The ratio of an export to
// SampleClampFk is the cost of turning poses into glTF (quaternions, buffers, JSON, GLB chunks).
// Set POSEKIT_GLTF_BENCH_OUT=FILE.glb to also write the exported clip there (to validate it).
//
// Typical run (Release build):
//   gltf_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_animations.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/gltf_export.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace {

using namespace posekit;

constexpr unsigned kSeed = 20240611u;
constexpr int kFrames = 10000;
constexpr int kKeyStep = 5;

[[noreturn]] void fail(const std::string& message) { bench::fail("gltf_bench", message); }
Skeleton loadHuman() { return bench::loadHuman("gltf_bench"); }

struct Input {
  Skeleton skeleton;
  Animation animation;
};

const Input& input() {
  static const Input in = [] {
    Skeleton skeleton = loadHuman();
    Animation animation = bench::keyedAnimation(skeleton, kFrames, kKeyStep, kSeed);
    if (const char* out = std::getenv("POSEKIT_GLTF_BENCH_OUT")) {
      if (auto error = io::saveGltfFile(out, skeleton, defaultPose(skeleton), &animation)) fail(*error);
      std::fprintf(stderr, "gltf_bench: wrote %s\n", out);
    }
    std::fprintf(stderr, "gltf_bench: %d joints, %d DOFs, %d frames exported\n", skeleton.jointCount(),
                 skeleton.paramCount(), kFrames + 1);
    return Input{std::move(skeleton), std::move(animation)};
  }();
  return in;
}

void report(benchmark::State& state, std::size_t bytes) {
  state.counters["ns_per_frame"] = benchmark::Counter(
      kFrames + 1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_SampleFk(benchmark::State& state) {
  const Input& in = input();
  std::vector<float> params(in.skeleton.paramCount());
  FkBuffers buffers(in.skeleton);
  for (auto _ : state) {
    AnimationCursor cursor(in.animation);
    for (int k = 0; k <= kFrames; ++k) {
      sampleAnimation(in.skeleton, in.animation, k, params, cursor);
      computeForwardKinematics(in.skeleton, params, buffers);
      benchmark::DoNotOptimize(buffers.local.data());
    }
    benchmark::ClobberMemory();
  }
  report(state, 0);
}

// The same with clampToLimits between sampling and FK: what every export (and the app's playback)
// does with each sampled pose, so the honest floor of an export.
void BM_SampleClampFk(benchmark::State& state) {
  const Input& in = input();
  Pose pose = defaultPose(in.skeleton);
  FkBuffers buffers(in.skeleton);
  for (auto _ : state) {
    AnimationCursor cursor(in.animation);
    for (int k = 0; k <= kFrames; ++k) {
      sampleAnimation(in.skeleton, in.animation, k, pose.params, cursor);
      clampToLimits(in.skeleton, pose);
      computeForwardKinematics(in.skeleton, pose, buffers);
      benchmark::DoNotOptimize(buffers.local.data());
    }
    benchmark::ClobberMemory();
  }
  report(state, 0);
}

void BM_GltfExport_glb(benchmark::State& state) {
  const Input& in = input();
  const Pose pose = defaultPose(in.skeleton);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string glb = io::writeGlb(in.skeleton, pose, &in.animation);
    bytes = glb.size();
    benchmark::DoNotOptimize(glb.data());
  }
  report(state, bytes);
}

void BM_GltfExport_gltf(benchmark::State& state) {
  const Input& in = input();
  const Pose pose = defaultPose(in.skeleton);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const io::GltfDocument document = io::writeGltf(in.skeleton, pose, &in.animation, "clip.bin");
    bytes = document.json.size() + document.bin.size();
    benchmark::DoNotOptimize(document.bin.data());
  }
  report(state, bytes);
}

BENCHMARK(BM_SampleFk)->Name("SampleFk/10000_frames")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleClampFk)->Name("SampleClampFk/10000_frames")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GltfExport_glb)->Name("GltfExport/glb_10000_frames")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GltfExport_gltf)->Name("GltfExport/gltf_10000_frames")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
