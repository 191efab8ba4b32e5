// anim_bench: sampling a whole pose from an animation, alone and followed by forward kinematics.
//
// The clip: the human rig (assets/rigs/human.json), every DOF keyed every 5 frames over 10,000
// frames (2,001 cubic keys per curve, random values within limits), sampled at the middle of each
// frame (k + 0.5, so every sample interpolates). One benchmark iteration samples one frame:
//   Sample/sequential          playback order, with an AnimationCursor
//   Sample/sequential_nocursor playback order, binary search every curve
//   Sample/random              the same frames shuffled, with a cursor (which rarely hits)
//   SampleQuaternion/sequential  as Sample/sequential with every spherical and free joint in
//                              quaternion mode (slerps between the cached key rotations, their
//                              sines and matrixToEuler's arc tangents batched across joints)
//   SampleFk/sequential, SampleFk/random  sampling, then computeForwardKinematics into FkBuffers
// ns_per_dof is CPU time per DOF per frame, printed with its unit; the Time column is per frame.
// Before anything is timed the program checks that cursor and cursorless sampling agree bit for
// bit in both orders, and that key frames give the key values, and aborts otherwise.
//
// Typical run (Release build):
//   anim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_animations.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace {

using namespace posekit;

constexpr unsigned kSeed = 20240611u;
constexpr int kFrames = 10000;
constexpr int kKeyStep = 5;

[[noreturn]] void fail(const std::string& message) { bench::fail("anim_bench", message); }
Skeleton loadHuman() { return bench::loadHuman("anim_bench"); }

Animation makeAnimation(const Skeleton& skeleton, bool quaternion) {
  Animation animation = bench::keyedAnimation(skeleton, kFrames, kKeyStep, kSeed);
  for (JointIndex j = 0; j < skeleton.jointCount() && quaternion; ++j) {
    if (traits(skeleton.joint(j).type).hasOrder) animation.setRotationInterpolation(j, RotationInterpolation::Quaternion);
  }
  return animation;
}

struct Input {
  Skeleton skeleton;
  Animation euler;
  Animation quaternion;
  std::vector<double> sequential;  // k + 0.5
  std::vector<double> shuffled;
};

void checkAgree(const Skeleton& skeleton, const Animation& animation, const std::vector<double>& frames,
                const char* what) {
  AnimationCursor cursor(animation);
  std::vector<float> withCursor(skeleton.paramCount());
  std::vector<float> without(skeleton.paramCount());
  for (const double frame : frames) {
    sampleAnimation(skeleton, animation, frame, withCursor, cursor);
    sampleAnimation(skeleton, animation, frame, without);
    if (std::memcmp(withCursor.data(), without.data(), without.size() * sizeof(float)) != 0) {
      fail(std::string(what) + ": sampling with and without a cursor differ at frame " + std::to_string(frame));
    }
  }
}

const Input& input() {
  static const Input in = [] {
    Skeleton skeleton = loadHuman();
    Animation euler = makeAnimation(skeleton, false);
    Animation quaternion = makeAnimation(skeleton, true);
    std::vector<double> sequential(kFrames);
    for (int k = 0; k < kFrames; ++k) sequential[k] = k + 0.5;
    std::vector<double> shuffled = sequential;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(kSeed + 1));

    checkAgree(skeleton, euler, sequential, "euler, sequential");
    checkAgree(skeleton, euler, shuffled, "euler, random");
    checkAgree(skeleton, quaternion, sequential, "quaternion, sequential");
    std::vector<float> params(skeleton.paramCount());
    sampleAnimation(skeleton, quaternion, 10.0 * kKeyStep, params);
    for (const Channel& channel : quaternion.channels()) {
      if (params[channel.param] != channel.curve.keys()[10].value) fail("a key frame does not give its key's value");
    }
    std::fprintf(stderr, "anim_bench: %d DOFs, %d keys per curve; cursor and cursorless sampling agree\n",
                 skeleton.paramCount(), kFrames / kKeyStep + 1);
    return Input{std::move(skeleton), std::move(euler), std::move(quaternion), std::move(sequential),
                 std::move(shuffled)};
  }();
  return in;
}

void report(benchmark::State& state, const Skeleton& skeleton) {
  state.counters["ns_per_dof"] = benchmark::Counter(
      skeleton.paramCount(), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["dofs"] = skeleton.paramCount();
}

enum class Mode { Cursor, NoCursor, CursorFk };

void run(benchmark::State& state, const Animation& animation, const std::vector<double>& frames, Mode mode) {
  const Input& in = input();
  std::vector<float> params(in.skeleton.paramCount());
  AnimationCursor cursor(animation);
  FkBuffers buffers(in.skeleton);
  std::size_t next = 0;
  for (auto _ : state) {
    const double frame = frames[next];
    next = next + 1 == frames.size() ? 0 : next + 1;
    if (mode == Mode::NoCursor) {
      sampleAnimation(in.skeleton, animation, frame, params);
    } else {
      sampleAnimation(in.skeleton, animation, frame, params, cursor);
    }
    if (mode == Mode::CursorFk) {
      computeForwardKinematics(in.skeleton, params, buffers);
      benchmark::DoNotOptimize(buffers.world.data());
    }
    benchmark::DoNotOptimize(params.data());
    benchmark::ClobberMemory();
  }
  report(state, in.skeleton);
}

void BM_Sample_sequential(benchmark::State& s) { run(s, input().euler, input().sequential, Mode::Cursor); }
void BM_Sample_sequential_nocursor(benchmark::State& s) { run(s, input().euler, input().sequential, Mode::NoCursor); }
void BM_Sample_random(benchmark::State& s) { run(s, input().euler, input().shuffled, Mode::Cursor); }
void BM_SampleQuaternion_sequential(benchmark::State& s) {
  run(s, input().quaternion, input().sequential, Mode::Cursor);
}
void BM_SampleFk_sequential(benchmark::State& s) { run(s, input().euler, input().sequential, Mode::CursorFk); }
void BM_SampleFk_random(benchmark::State& s) { run(s, input().euler, input().shuffled, Mode::CursorFk); }

BENCHMARK(BM_Sample_sequential);
BENCHMARK(BM_Sample_sequential_nocursor);
BENCHMARK(BM_Sample_random);
BENCHMARK(BM_SampleQuaternion_sequential);
BENCHMARK(BM_SampleFk_sequential);
BENCHMARK(BM_SampleFk_random);

}  // namespace

BENCHMARK_MAIN();
