// bvh_bench: BVH parse and export throughput on a large generated clip, each beside the floor any
// BVH reader or writer pays, run in the same process:
//   Parse           readBvh of the whole text: hierarchy, every frame row, the rig and one
//                   sampled curve per channel (a float per frame), and the Euler filter
//   ScanNumbers     the baseline for Parse: std::from_chars over every whitespace-separated number
//                   of the same text, and nothing else
//   Export          writeBvh of the clip: sampling every frame, FK, the decomposition of rotations
//                   where a rest rotation is baked in, and the text
//   FormatNumbers   the baseline for Export: std::to_chars of as many floats as Export writes,
//                   appended to a string that grows by doubling
//   FormatNumbersReserved  the same into a string reserved at the text's size (the writer
//                   reserves its rows after the first, so this is the like-for-like floor)
// bytes_per_second is the BVH text read or written. The clip: the human rig, every DOF keyed every
// 5 frames (cubic, random values within limits) over 20,000 frames, exported once before timing
// (about 12.8 MB); the program checks the text reads back with the right frame count first.
//
// Typical run (Release build):
//   bvh_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_animations.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/rig_json.hpp"

namespace {

using namespace posekit;

constexpr unsigned kSeed = 20241214u;
constexpr int kFrames = 20000;
constexpr int kKeyStep = 5;

[[noreturn]] void fail(const std::string& message) { bench::fail("bvh_bench", message); }

struct Clip {
  Skeleton skeleton;
  Animation animation;
  std::string text;
};

const Clip& animation() {
  static const Clip instance = [] {
    Skeleton skeleton = bench::loadHuman("bvh_bench");
    Animation animation = bench::keyedAnimation(skeleton, kFrames - 1, kKeyStep, kSeed, 120.0);
    std::string text = io::writeBvh(skeleton, animation);
    const auto back = io::readBvh(text, "bench.bvh");
    if (!back) fail("the generated clip does not read back: " + back.error().toString());
    if (back.value().animation.end() != kFrames - 1) fail("the generated clip reads back with the wrong frame count");
    return Clip{std::move(skeleton), std::move(animation), std::move(text)};
  }();
  return instance;
}

void Parse(benchmark::State& state) {
  const std::string& text = animation().text;
  for (auto _ : state) {
    auto result = io::readBvh(text, "bench.bvh");
    benchmark::DoNotOptimize(result);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}

void ScanNumbers(benchmark::State& state) {
  const std::string& text = animation().text;
  const std::size_t motion = text.find("MOTION");
  for (auto _ : state) {
    double sum = 0.0;
    const char* p = text.data() + motion;
    const char* end = text.data() + text.size();
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')) ++p;
      const char* start = p;
      while (p < end && *p != ' ' && *p != '\n' && *p != '\t' && *p != '\r') ++p;
      double value = 0.0;
      std::from_chars(start, p, value);  // words ("Frames:") simply fail
      sum += value;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}

void Export(benchmark::State& state) {
  const Clip& c = animation();
  for (auto _ : state) {
    std::string text = io::writeBvh(c.skeleton, c.animation);
    benchmark::DoNotOptimize(text);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(c.text.size()));
}

// `reserved`: the string gets the text's size up front (FormatNumbersReserved), as the writer
// reserves its rows' room after the first row; else it grows by doubling (FormatNumbers).
void formatNumbers(benchmark::State& state, bool reserved) {
  const Clip& c = animation();
  // As many values as the file's frame rows hold, with the spread of real ones.
  std::size_t count = 0;
  for (std::size_t i = c.text.find("MOTION"); i < c.text.size(); ++i) count += c.text[i] == ' ' || c.text[i] == '\n';
  std::vector<float> values(count);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<float> value(-180.0f, 180.0f);
  for (float& v : values) v = value(rng);
  for (auto _ : state) {
    std::string out;
    if (reserved) out.reserve(c.text.size());
    char buffer[32];
    for (float v : values) {
      out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
      out += ' ';
    }
    benchmark::DoNotOptimize(out);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(c.text.size()));
}

void FormatNumbers(benchmark::State& state) { formatNumbers(state, false); }
void FormatNumbersReserved(benchmark::State& state) { formatNumbers(state, true); }

}  // namespace

BENCHMARK(Parse)->Unit(benchmark::kMillisecond);
BENCHMARK(ScanNumbers)->Unit(benchmark::kMillisecond);
BENCHMARK(Export)->Unit(benchmark::kMillisecond);
BENCHMARK(FormatNumbers)->Unit(benchmark::kMillisecond);
BENCHMARK(FormatNumbersReserved)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
