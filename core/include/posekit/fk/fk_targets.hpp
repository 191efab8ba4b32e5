#pragma once
// The instruction sets FK runs on. posekit's FK is compiled for several (Google Highway's targets
// on x86-64: AVX3 = AVX-512 F/BW/DQ/VL, AVX2 (+FMA, BMI2), SSE4, SSSE3, and EMU128, portable C++
// for the x86-64 baseline with SSE2) and runs on the widest one the CPU has, chosen at run time.
// Every target computes the same operations in the same order, so results agree across them.
// Tests and benchmarks use these to run each target in turn.

#include <cstdint>
#include <vector>

namespace posekit {

struct FkTarget {
  std::int64_t bits;  // Highway's HWY_* bit for the target
  const char* name;   // Highway's name: "AVX3", "AVX2", "SSE4", "SSSE3", "EMU128", ...
};

// The targets this build has that this CPU runs, widest first; the last one runs on any CPU.
std::vector<FkTarget> supportedFkTargets();

// From now on FK in this process runs on `target` (one of supportedFkTargets()), until
// resetFkTarget(). Process-wide and not thread-safe: for tests and benchmarks.
void forceFkTarget(const FkTarget& target);
void resetFkTarget();

// The target the next FK call runs on.
FkTarget activeFkTarget();

}  // namespace posekit
