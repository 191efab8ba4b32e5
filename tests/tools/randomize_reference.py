#!/usr/bin/env python3
"""Independent reference for tests/core/randomize_test.cpp: MT19937 written out from Matsumoto and
Nishimura's algorithm (init_genrand seeding, as std::mt19937(seed) does) and posekit's documented
mapping (core/include/posekit/pose/randomize.hpp), over the test rig's sampled ranges.

Run: python3 tests/tools/randomize_reference.py   (prints the expected values the test holds)
"""
import math
import struct


class MT19937:
    def __init__(self, seed):
        self.mt = [0] * 624
        self.mt[0] = seed & 0xFFFFFFFF
        for i in range(1, 624):
            self.mt[i] = (1812433253 * (self.mt[i - 1] ^ (self.mt[i - 1] >> 30)) + i) & 0xFFFFFFFF
        self.index = 624

    def next(self):
        if self.index >= 624:
            for i in range(624):
                y = (self.mt[i] & 0x80000000) | (self.mt[(i + 1) % 624] & 0x7FFFFFFF)
                self.mt[i] = self.mt[(i + 397) % 624] ^ (y >> 1) ^ (0x9908B0DF if y & 1 else 0)
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9D2C5680
        y ^= (y << 15) & 0xEFC60000
        y ^= y >> 18
        return y & 0xFFFFFFFF


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def deg(d):
    return f32(f32(d) * f32(math.pi / 180.0))


# The C++ standard's check: the 10000th draw of a default-seeded (5489) mt19937 is 4123659995.
g = MT19937(5489)
for _ in range(9999):
    g.next()
assert g.next() == 4123659995

PI = f32(math.pi)
# The test rig's sampled DOFs in parameter order (hips' translations and the unlimited slide keep
# their values, the mimic hand follows the knee): name, lo, hi.
RANGES = [
    ("hips.rx", -PI, PI), ("hips.ry", -PI, PI), ("hips.rz", -PI, PI),
    ("knee.angle", deg(-10.0), deg(140.0)),
    ("slide.distance", 0.0, f32(0.25)),
    ("shoulder.rx", deg(-90.0), deg(90.0)), ("shoulder.ry", deg(-45.0), deg(30.0)),
    ("shoulder.rz", -PI, deg(60.0)),
]

for seed in (42, 7):
    g = MT19937(seed)
    print("seed", seed)
    for name, lo, hi in RANGES:
        u = (g.next() >> 8) / 16777216.0
        v = min(max(f32(lo + u * (hi - lo)), lo), hi)
        print(f"  {name:16s} {v:.9g}  ({math.degrees(v):.6f} deg)")

# Scope: knee's subtree only (knee, slide; the hand follows the knee).
g = MT19937(42)
print("seed 42, knee subtree")
for name, lo, hi in [r for r in RANGES if r[0] in ("knee.angle", "slide.distance")]:
    u = (g.next() >> 8) / 16777216.0
    print(f"  {name:16s} {min(max(f32(lo + u * (hi - lo)), lo), hi):.9g}")
