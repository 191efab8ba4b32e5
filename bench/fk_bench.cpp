// fk_bench: posekit's forward kinematics against two baselines on the same inputs: the naive glm
// FK in naive_fk.hpp and Orocos KDL's TreeFkSolverPos_recursive (kdl_fk.hpp).
//
// For each input, posekit runs once per instruction-set target this CPU supports (forced in
// turn: posekit/AVX3 = AVX-512, posekit/AVX2, posekit/SSE4, posekit/SSSE3, posekit/SCALAR, the
// portable fallback), then naive, then KDL:
//   HumanPose    the human rig (assets/rigs/human.json), one random pose within limits
//   Tree1000     a random 1,000-joint tree of every joint type and Euler order
//   HumanBatch   1,000 random human poses through computeWorldTransformsBatch, into a
//                std::vector<glm::mat4> (16-byte aligned: its address mod 64, whatever malloc
//                gave, is the output_mod64 column)
//   HumanBatchAligned64   the same into a buffer at a 64-byte boundary (one cache line per matrix)
//   HumanBatchOffset16    the same 16 bytes past a 64-byte boundary (every matrix on two lines)
// The ns_per_joint column is CPU time per joint (per pose-joint for the batch), printed with its
// unit; the Time column is per call (per 1,000 poses for the batch).
// Before anything is timed, each input is run through every implementation and target once and
// the program aborts if any world matrix element differs from naive's by more than 1e-4.
//
// Typical run (Release build):
//   fk_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/mat4x4.hpp>

#include "bench_animations.hpp"
#include "kdl_fk.hpp"
#include "naive_fk.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/fk/fk_targets.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"

namespace {

using namespace posekit;
using posekit::bench::NaiveRig;

constexpr unsigned kSeed = 20240611u;
constexpr int kTreeJoints = 1000;
constexpr int kBatchPoses = 1000;

[[noreturn]] void fail(const std::string& message) { bench::fail("fk_bench", message); }
Skeleton loadHuman() { return bench::loadHuman("fk_bench"); }
using bench::randomPose;

// kTreeJoints joints; each joint's parent is the previous joint half the time (chains) and a
// uniformly random earlier joint otherwise (branching).
std::string treeJointName(int i) { return "j" + std::to_string(i); }

Skeleton makeRandomTree() {
  std::mt19937 rng(kSeed + 1);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> typeOf(0, static_cast<int>(kAllJointTypes.size()) - 1);
  std::uniform_int_distribution<int> orderOf(0, static_cast<int>(kAllEulerOrders.size()) - 1);
  SkeletonBuilder builder("random_tree");
  for (int i = 0; i < kTreeJoints; ++i) {
    JointSpec spec;
    spec.name = treeJointName(i);
    if (i > 0) {
      const int parent = std::bernoulli_distribution(0.5)(rng)
                             ? i - 1
                             : std::uniform_int_distribution<int>(0, i - 1)(rng);
      spec.parent = treeJointName(parent);
    }
    spec.type = kAllJointTypes[typeOf(rng)];
    spec.offset.translation = 0.3f * glm::vec3(unit(rng), unit(rng), unit(rng));
    spec.offset.rotation = kPiF * glm::vec3(unit(rng), unit(rng), unit(rng));
    spec.offset.order = kAllEulerOrders[orderOf(rng)];
    glm::vec3 axis(unit(rng), unit(rng), unit(rng));
    if (glm::length(axis) < 0.1f) axis = glm::vec3(0.0f, 0.0f, 1.0f);
    spec.axis = axis;
    spec.order = kAllEulerOrders[orderOf(rng)];
    builder.addJoint(std::move(spec));
  }
  return builder.build();
}

void checkSame(const char* input, const std::vector<glm::mat4>& posekit,
               const std::vector<glm::mat4>& naive, int jointCount) {
  if (posekit.size() != naive.size()) fail(std::string(input) + ": result sizes differ");
  float worst = 0.0f;
  for (std::size_t m = 0; m < posekit.size(); ++m) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        const float diff = std::abs(posekit[m][c][r] - naive[m][c][r]);
        if (!(diff <= 1e-4f)) {
          fail(std::string(input) + ": naive and posekit disagree at pose " +
               std::to_string(m / jointCount) + ", joint " + std::to_string(m % jointCount) +
               ", element [" + std::to_string(c) + "][" + std::to_string(r) + "]: posekit " +
               std::to_string(posekit[m][c][r]) + ", naive " + std::to_string(naive[m][c][r]) +
               " (tolerance 1e-4); the comparison would be meaningless");
        }
        worst = std::max(worst, diff);
      }
    }
  }
  std::fprintf(stderr, "fk_bench: %s: naive matches posekit, largest difference %.3g\n", input,
               static_cast<double>(worst));
}

struct Input {
  Skeleton skeleton;
  NaiveRig naive;
  std::vector<float> params;  // one pose, or poseCount poses back to back
  int poseCount;
};

Input makeSinglePoseInput(const char* name, Skeleton skeleton, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<float> params = randomPose(skeleton, rng);
  NaiveRig naive = bench::makeNaiveRig(skeleton);

  FkBuffers buffers(skeleton);
  computeForwardKinematics(skeleton, params, buffers);
  std::vector<glm::mat4> naiveWorld(skeleton.jointCount());
  bench::naiveForwardKinematics(naive, params, naiveWorld);
  checkSame(name, buffers.world, naiveWorld, skeleton.jointCount());
  return {std::move(skeleton), std::move(naive), std::move(params), 1};
}

const Input& humanPose() {
  static const Input input = makeSinglePoseInput("HumanPose", loadHuman(), kSeed);
  return input;
}

const Input& tree1000() {
  static const Input input = makeSinglePoseInput("Tree1000", makeRandomTree(), kSeed + 2);
  return input;
}

const Input& humanBatch() {
  static const Input input = [] {
    Skeleton skeleton = loadHuman();
    std::mt19937 rng(kSeed + 3);
    std::vector<float> params;
    params.reserve(static_cast<std::size_t>(kBatchPoses) * skeleton.paramCount());
    for (int k = 0; k < kBatchPoses; ++k) {
      const std::vector<float> pose = randomPose(skeleton, rng);
      params.insert(params.end(), pose.begin(), pose.end());
    }
    NaiveRig naive = bench::makeNaiveRig(skeleton);
    const std::size_t total = static_cast<std::size_t>(kBatchPoses) * skeleton.jointCount();
    std::vector<glm::mat4> world(total);
    FkBuffers scratch(skeleton);
    computeWorldTransformsBatch(skeleton, params, world, scratch);
    std::vector<glm::mat4> naiveWorld(total);
    bench::naiveForwardKinematicsBatch(naive, params, naiveWorld);
    checkSame("HumanBatch", world, naiveWorld, skeleton.jointCount());
    return Input{std::move(skeleton), std::move(naive), std::move(params), kBatchPoses};
  }();
  return input;
}

// ns_per_joint = CPU time / (iterations * joints): an inverted per-joint rate, so it is in seconds
// and the console prints it with its unit ("12.3ns"); JSON output holds seconds. For the batch the
// joints are pose-joints (poses * joints per iteration). Also reports what each row measured.
void report(benchmark::State& state, const Input& input) {
  const double jointsPerIteration =
      static_cast<double>(input.skeleton.jointCount()) * input.poseCount;
  state.counters["ns_per_joint"] = benchmark::Counter(
      jointsPerIteration,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["joints"] = input.skeleton.jointCount();
  state.counters["poses"] = input.poseCount;
}

// Both implementations get an opaque input (DoNotOptimize on the parameters) and have their
// output forced to memory after every call (DoNotOptimize on the result plus ClobberMemory).
void runPosekitSingle(benchmark::State& state, const Input& input) {
  FkBuffers buffers(input.skeleton);
  const std::span<const float> params(input.params);
  for (auto _ : state) {
    benchmark::DoNotOptimize(params.data());
    computeForwardKinematics(input.skeleton, params, buffers);
    benchmark::DoNotOptimize(buffers.world.data());
    benchmark::ClobberMemory();
  }
  report(state, input);
}

void runNaiveSingle(benchmark::State& state, const Input& input) {
  std::vector<glm::mat4> world(input.skeleton.jointCount());
  const std::span<const float> params(input.params);
  for (auto _ : state) {
    benchmark::DoNotOptimize(params.data());
    bench::naiveForwardKinematics(input.naive, params, world);
    benchmark::DoNotOptimize(world.data());
    benchmark::ClobberMemory();
  }
  report(state, input);
}

void runKdl(benchmark::State& state, const Input& input) {
  static std::unique_ptr<bench::KdlRig> rigs[3];
  const int slot = &input == &humanPose() ? 0 : &input == &tree1000() ? 1 : 2;
  if (!rigs[slot]) rigs[slot] = bench::makeKdlRig(input.skeleton);
  bench::KdlRig& rig = *rigs[slot];
  std::vector<glm::mat4> world(static_cast<std::size_t>(input.poseCount) * input.skeleton.jointCount());
  const std::span<const float> params(input.params);
  for (auto _ : state) {
    benchmark::DoNotOptimize(params.data());
    bench::kdlForwardKinematicsBatch(rig, params, world);
    benchmark::DoNotOptimize(world.data());
    benchmark::ClobberMemory();
  }
  report(state, input);
}

// `total` matrices `offset` bytes (a multiple of 16) past a 64-byte boundary.
class OffsetOutput {
 public:
  OffsetOutput(std::size_t total, std::size_t offset) : lines_(total + 1) {
    auto* bytes = reinterpret_cast<unsigned char*>(lines_.data()) + offset;
    matrices_ = std::span<glm::mat4>(
        std::uninitialized_fill_n(reinterpret_cast<glm::mat4*>(bytes), total, glm::mat4(0.0f)) - total, total);
  }
  std::span<glm::mat4> matrices() const { return matrices_; }

 private:
  struct alignas(64) Line { float f[16]; };
  std::vector<Line> lines_;
  std::span<glm::mat4> matrices_;
};

// The output: a std::vector<glm::mat4> as callers hold it (offset < 0), or `offset` bytes past a
// 64-byte boundary.
void runPosekitBatch(benchmark::State& state, const Input& input, int offset) {
  FkBuffers scratch(input.skeleton);
  const std::size_t total = static_cast<std::size_t>(input.poseCount) * input.skeleton.jointCount();
  std::vector<glm::mat4> plain(offset < 0 ? total : 0);
  const OffsetOutput placed(offset < 0 ? 0 : total, offset < 0 ? 0 : static_cast<std::size_t>(offset));
  const std::span<glm::mat4> world = offset < 0 ? std::span<glm::mat4>(plain) : placed.matrices();
  state.counters["output_mod64"] = static_cast<double>(reinterpret_cast<std::uintptr_t>(world.data()) % 64);
  const std::span<const float> params(input.params);
  for (auto _ : state) {
    benchmark::DoNotOptimize(params.data());
    computeWorldTransformsBatch(input.skeleton, params, world, scratch);
    benchmark::DoNotOptimize(world.data());
    benchmark::ClobberMemory();
  }
  report(state, input);
}

void runNaiveBatch(benchmark::State& state, const Input& input) {
  std::vector<glm::mat4> world(static_cast<std::size_t>(input.poseCount) * input.skeleton.jointCount());
  const std::span<const float> params(input.params);
  for (auto _ : state) {
    benchmark::DoNotOptimize(params.data());
    bench::naiveForwardKinematicsBatch(input.naive, params, world);
    benchmark::DoNotOptimize(world.data());
    benchmark::ClobberMemory();
  }
  report(state, input);
}

// Every target and KDL against naive on `input`, before anything is timed.
void checkAll(const char* name, const Input& input) {
  const std::size_t total = static_cast<std::size_t>(input.poseCount) * input.skeleton.jointCount();
  std::vector<glm::mat4> naive(total);
  bench::naiveForwardKinematicsBatch(input.naive, input.params, naive);
  for (const FkTarget& target : supportedFkTargets()) {
    forceFkTarget(target);
    std::vector<glm::mat4> world(total);
    if (input.poseCount == 1) {
      FkBuffers buffers(input.skeleton);
      computeForwardKinematics(input.skeleton, input.params, buffers);
      world = buffers.world;
    } else {
      FkBuffers scratch(input.skeleton);
      computeWorldTransformsBatch(input.skeleton, input.params, world, scratch);
      // And at each 16-byte offset from a cache line (large batches stream to some of them).
      for (int offset : {0, 16, 32, 48}) {
        const OffsetOutput placed(total, static_cast<std::size_t>(offset));
        computeWorldTransformsBatch(input.skeleton, input.params, placed.matrices(), scratch);
        checkSame((std::string(name) + " posekit/" + target.name + " at 64n+" + std::to_string(offset)).c_str(),
                  std::vector<glm::mat4>(placed.matrices().begin(), placed.matrices().end()), naive,
                  input.skeleton.jointCount());
      }
    }
    checkSame((std::string(name) + " posekit/" + target.name).c_str(), world, naive, input.skeleton.jointCount());
  }
  resetFkTarget();
  auto rig = bench::makeKdlRig(input.skeleton);
  std::vector<glm::mat4> kdl(total);
  bench::kdlForwardKinematicsBatch(*rig, input.params, kdl);
  checkSame((std::string(name) + " KDL").c_str(), kdl, naive, input.skeleton.jointCount());
}

// Per input: posekit on every target, widest first, then naive, then KDL.
void registerAll() {
  const struct { const char* name; const Input& (*input)(); bool batch; } kInputs[] = {
      {"HumanPose", humanPose, false}, {"Tree1000", tree1000, false}, {"HumanBatch", humanBatch, true},
      {"HumanBatchAligned64", humanBatch, true}, {"HumanBatchOffset16", humanBatch, true}};
  const std::vector<FkTarget> targets = supportedFkTargets();
  for (const auto& row : kInputs) {
    const std::string name = row.name;
    const int offset = name == "HumanBatchAligned64" ? 0 : name == "HumanBatchOffset16" ? 16 : -1;
    const bool placed = offset >= 0;
    if (!placed) checkAll(row.name, row.input());
    for (const FkTarget& target : targets) {
      const auto input = row.input;
      const bool batch = row.batch;
      benchmark::RegisterBenchmark((std::string("BM_") + row.name + "_posekit/" + target.name).c_str(),
                                   [input, batch, offset, target](benchmark::State& state) {
                                     forceFkTarget(target);
                                     if (batch) runPosekitBatch(state, input(), offset); else runPosekitSingle(state, input());
                                     resetFkTarget();
                                   });
    }
    if (placed) continue;  // the baselines are HumanBatch's
    const auto input = row.input;
    if (row.batch) {
      benchmark::RegisterBenchmark((std::string("BM_") + row.name + "_naive").c_str(),
                                   [input](benchmark::State& state) { runNaiveBatch(state, input()); });
    } else {
      benchmark::RegisterBenchmark((std::string("BM_") + row.name + "_naive").c_str(),
                                   [input](benchmark::State& state) { runNaiveSingle(state, input()); });
    }
    benchmark::RegisterBenchmark((std::string("BM_") + row.name + "_kdl").c_str(),
                                 [input](benchmark::State& state) { runKdl(state, input()); });
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  registerAll();
  std::fprintf(stderr, "fk_bench: dispatch picks %s on this CPU\n", activeFkTarget().name);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
