#!/usr/bin/env python3
"""Writes a long BVH clip for timing the window's open (docs/performance.md, "Opening a long clip").

30 joints in a chain-and-branches figure: the root with 6 channels (Xposition Yposition Zposition
Zrotation Xrotation Yrotation) and 29 joints with 3 (Zrotation Xrotation Yrotation), 93 channels
in all; every channel a sine wave of its own frequency and phase (degrees within +-60, root
positions in centimetres). 100,000 frames at 120 fps by default, about 78 MB.

    python3 bench/make_long_bvh.py OUT.bvh [--frames N]
"""

import argparse
import math


def hierarchy(joints):
    """The HIERARCHY text: a spine of 10 joints from the root, then four limbs of 5 and a tail of 0."""
    lines = ["HIERARCHY", "ROOT j0", "{", "\tOFFSET 0 90 0",
             "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"]
    # Limbs branch off the root: 29 more joints as 5 chains (6, 6, 6, 6, 5).
    chains = [6, 6, 6, 6, 5]
    assert sum(chains) + 1 == joints
    index = 1
    for c, length in enumerate(chains):
        depth = 1
        for _ in range(length):
            pad = "\t" * depth
            lines += [pad + "JOINT j%d" % index, pad + "{",
                      pad + "\tOFFSET %d %d 0" % ((c - 2) * 3, 8),
                      pad + "\tCHANNELS 3 Zrotation Xrotation Yrotation"]
            index += 1
            depth += 1
        pad = "\t" * depth
        lines += [pad + "End Site", pad + "{", pad + "\tOFFSET 0 5 0", pad + "}"]
        for d in range(depth - 1, 0, -1):
            lines.append("\t" * d + "}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--frames", type=int, default=100000)
    args = parser.parse_args()
    joints = 30
    channels = 6 + 3 * (joints - 1)
    freq = [0.002 + 0.0007 * c for c in range(channels)]
    phase = [0.37 * c for c in range(channels)]
    amplitude = [20.0, 5.0, 20.0] + [60.0] * (channels - 3)
    offset = [0.0, 90.0, 0.0] + [0.0] * (channels - 3)
    with open(args.out, "w", newline="\n") as f:
        f.write(hierarchy(joints))
        f.write("MOTION\nFrames: %d\nFrame Time: %.8f\n" % (args.frames, 1.0 / 120.0))
        for frame in range(args.frames):
            f.write(" ".join("%.4f" % (offset[c] + amplitude[c] * math.sin(freq[c] * frame + phase[c]))
                             for c in range(channels)))
            f.write("\n")


if __name__ == "__main__":
    main()
