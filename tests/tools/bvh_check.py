#!/usr/bin/env python3
"""bvh_check.py - checks `posekit import` + `posekit export` on BVH files against a reference
computed from the file itself.

Python 3, standard library only, its own BVH parser, double precision.

For each FILE.bvh it runs
    posekit import FILE.bvh --rig-out R.json --anim-out A.json
    posekit export R.json --anim A.json --out W.json
and compares the world position of every joint in every frame of W.json with its own reading of
the file, to TOL times the clip's size (the largest extent of all joints' positions over all
frames).

THE REFERENCE (what a BVH file means)
-------------------------------------
* A joint's local transform is Translate(OFFSET + its position channels) times its rotation
  channels multiplied in the order they are listed: "Zrotation Xrotation Yrotation" is
  Rz * Rx * Ry (so the last one listed acts on the vector first). Degrees in the file.
* world(joint) = world(parent) * local(joint); the root's parent is the identity.
* An End Site is a joint with OFFSET only, named "<parent>_end" (posekit's name for it).
* The motion values are read as one stream of numbers, Frames x (channels of all joints, in
  hierarchy order); line breaks inside it do not matter here.
Rotations are elementary matrices; the tree is walked recursively from the root.

USAGE
-----
  bvh_check.py --posekit PATH FILE.bvh... [--tol 1e-5] [--keep DIR] [--timeout SEC] [--verbose]
  bvh_check.py --self-test

Exit status: 0 every file agrees, 1 some file failed, 2 usage error.
The last line printed is always `bvh_check: P passed, F failed`.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile


class BvhError(Exception):
    pass


# ---- matrices (4x4, lists of rows, column vectors) ---------------------------------------------

def mat_identity():
    return [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]


def mat_mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def mat_translate(t):
    m = mat_identity()
    for k in range(3):
        m[k][3] = t[k]
    return m


def mat_rotate(axis, degrees):
    """Rotation by `degrees` about coordinate axis 0 (x), 1 (y) or 2 (z), right-handed."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = mat_identity()
    m[i][i], m[i][j] = c, -s
    m[j][i], m[j][j] = s, c
    return m


# ---- the BVH parser ----------------------------------------------------------------------------

CHANNELS = {"Xposition": ("pos", 0), "Yposition": ("pos", 1), "Zposition": ("pos", 2),
            "Xrotation": ("rot", 0), "Yrotation": ("rot", 1), "Zrotation": ("rot", 2)}


class Joint:
    def __init__(self, name, parent):
        self.name = name
        self.parent = parent
        self.offset = (0.0, 0.0, 0.0)
        self.channels = []  # [("pos"|"rot", axis)], in listing order
        self.children = []
        self.first_value = 0  # index of its first channel in a frame's values


class Tokens:
    def __init__(self, text):
        self.items = text.split()
        self.at = 0

    def next(self, what):
        if self.at == len(self.items):
            raise BvhError("expected %s, found the end of the file" % what)
        self.at += 1
        return self.items[self.at - 1]

    def expect(self, word):
        token = self.next('"%s"' % word)
        if token != word:
            raise BvhError('expected "%s", found "%s"' % (word, token))

    def number(self, what):
        token = self.next(what)
        try:
            value = float(token)
        except ValueError:
            raise BvhError('expected %s, found "%s"' % (what, token))
        if not math.isfinite(value):
            raise BvhError('expected %s, found "%s"' % (what, token))
        return value


def parse_joint(tokens, name, parent, joints, end_site=False):
    joint = Joint(name, parent)
    joints.append(joint)
    tokens.expect("{")
    tokens.expect("OFFSET")
    joint.offset = tuple(tokens.number("an OFFSET number") for _ in range(3))
    if not end_site:
        tokens.expect("CHANNELS")
        count = int(tokens.next("a channel count"))
        for _ in range(count):
            token = tokens.next("a channel name")
            if token not in CHANNELS:
                raise BvhError('unknown channel "%s"' % token)
            joint.channels.append(CHANNELS[token])
    while True:
        token = tokens.next('"JOINT", "End Site" or "}"')
        if token == "}":
            return joint
        if end_site:
            raise BvhError('an End Site holds only OFFSET, found "%s"' % token)
        if token == "JOINT":
            child = parse_joint(tokens, tokens.next("a joint name"), joint, joints)
        elif token == "End":
            tokens.expect("Site")
            child = parse_joint(tokens, name + "_end", joint, joints, end_site=True)
        else:
            raise BvhError('expected "JOINT", "End Site" or "}", found "%s"' % token)
        joint.children.append(child)


def parse_bvh(text):
    """Returns (root, joints in file order, frame_time, frames: lists of values)."""
    tokens = Tokens(text)
    tokens.expect("HIERARCHY")
    tokens.expect("ROOT")
    joints = []
    root = parse_joint(tokens, tokens.next("the root's name"), None, joints)
    names = [j.name for j in joints]
    if len(set(names)) != len(names):
        raise BvhError("duplicate joint names")
    width = 0
    for j in joints:
        j.first_value = width
        width += len(j.channels)
    tokens.expect("MOTION")
    tokens.expect("Frames:")
    count = int(tokens.next("a frame count"))
    tokens.expect("Frame")
    tokens.expect("Time:")
    frame_time = tokens.number("the frame time")
    frames = []
    for _ in range(count):
        frames.append([tokens.number("a motion value") for _ in range(width)])
    return root, joints, frame_time, frames


def world_positions(root, values):
    """{joint name: (x, y, z)} for one frame's values."""
    out = {}

    def visit(joint, parent_world):
        translation = list(joint.offset)
        rotation = mat_identity()
        for c, (kind, axis) in enumerate(joint.channels):
            v = values[joint.first_value + c]
            if kind == "pos":
                translation[axis] += v
            else:
                rotation = mat_mul(rotation, mat_rotate(axis, v))
        world = mat_mul(parent_world, mat_mul(mat_translate(translation), rotation))
        out[joint.name] = (world[0][3], world[1][3], world[2][3])
        for child in joint.children:
            visit(child, world)

    visit(root, mat_identity())
    return out


def reference(text):
    """Every frame's world positions, as a list of {name: (x, y, z)}."""
    root, _, _, frames = parse_bvh(text)
    return [world_positions(root, values) for values in frames]


# ---- posekit -----------------------------------------------------------------------------------

def run_posekit(posekit, bvh_path, work, timeout):
    rig = os.path.join(work, "rig.json")
    anim = os.path.join(work, "anim.json")
    world = os.path.join(work, "world.json")
    for argv in ([posekit, "import", bvh_path, "--rig-out", rig, "--anim-out", anim],
                 [posekit, "export", rig, "--anim", anim, "--out", world]):
        result = subprocess.run(argv, capture_output=True, text=True, timeout=timeout)
        if result.returncode != 0:
            raise BvhError("%s exited with %d: %s" % (" ".join(argv[1:2]), result.returncode,
                                                      (result.stderr or result.stdout).strip()))
    with open(world, encoding="utf-8") as f:
        doc = json.load(f)
    frames = []
    for frame in doc["frames"]:
        frames.append({j["name"]: tuple(float(x) for x in j["position"]) for j in frame["joints"]})
    return frames


def clip_size(expected):
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for frame in expected:
        for p in frame.values():
            for k in range(3):
                lo[k] = min(lo[k], p[k])
                hi[k] = max(hi[k], p[k])
    return max(1e-9, max(hi[k] - lo[k] for k in range(3)))


def compare(expected, actual, tol):
    """(problems, (worst difference, frame, joint), limit); no problems when everything agrees."""
    limit = tol * clip_size(expected)
    if len(actual) != len(expected):
        return ["posekit gives %d frames, the file has %d" % (len(actual), len(expected))], (0.0, None, None), limit
    problems = []
    worst = (0.0, None, None)
    for f, (want, got) in enumerate(zip(expected, actual)):
        if set(want) != set(got):
            missing = sorted(set(want) - set(got))
            extra = sorted(set(got) - set(want))
            return ["frame %d: joints missing %s, unexpected %s" % (f, missing[:5], extra[:5])], worst, limit
        for name, p in want.items():
            d = max(abs(p[k] - got[name][k]) for k in range(3))
            if d > worst[0]:
                worst = (d, f, name)
            if d > limit and len(problems) < 10:
                problems.append("frame %d joint %s: posekit %s, reference %s, off by %.3g (limit %.3g)"
                                % (f, name, got[name], p, d, limit))
    return problems, worst, limit


def check_file(posekit, path, tol, keep, timeout, verbose):
    with open(path, encoding="utf-8", errors="strict", newline="") as f:
        text = f.read()
    expected = reference(text)
    work = tempfile.mkdtemp(prefix="bvh_check_")
    try:
        actual = run_posekit(posekit, path, work, timeout)
        problems, worst, limit = compare(expected, actual, tol)
        if verbose or problems:
            print("  %s: %d frames x %d joints, worst %.3g at frame %s joint %s (limit %.3g)"
                  % (os.path.basename(path), len(expected), len(expected[0]) if expected else 0,
                     worst[0], worst[1], worst[2], limit))
        return problems
    finally:
        if keep:
            dest = os.path.join(keep, os.path.splitext(os.path.basename(path))[0])
            shutil.rmtree(dest, ignore_errors=True)
            shutil.copytree(work, dest)
        shutil.rmtree(work, ignore_errors=True)


# ---- self-test ---------------------------------------------------------------------------------

SELF_TEST_BVH = (
    "HIERARCHY\r\nROOT hips\r\n{\r\n\tOFFSET 0 0 0\r\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
    "\tJOINT knee\r\n\t{\r\n\t\tOFFSET 0 -2 0\r\n\t\tCHANNELS 1 Xrotation\r\n"
    "\t\tEnd Site\r\n\t\t{\r\n\t\t\tOFFSET 0 0 1\r\n\t\t}\r\n\t}\r\n}\r\n"
    "MOTION\r\nFrames: 3\r\nFrame Time: 0.04\r\n"
    "0 0 0 0 0 0 0\r\n"
    "1 2 3 90 0 0 90\r\n"
    "0 0 0 90 90 0\r\n0\r\n")  # a row split over two lines: values are one stream


def self_test():
    failures = []

    def near(name, got, want, eps=1e-12):
        if max(abs(g - w) for g, w in zip(got, want)) > eps:
            failures.append("%s: got %s, want %s" % (name, got, want))

    # Elementary rotations, right-handed: Rz(90) takes x to y, Rx(90) takes y to z, Ry(90) z to x.
    def apply(m, v):
        return tuple(sum(m[r][k] * v[k] for k in range(3)) for r in range(3))
    near("Rz(90) x", apply(mat_rotate(2, 90), (1, 0, 0)), (0, 1, 0))
    near("Rx(90) y", apply(mat_rotate(0, 90), (0, 1, 0)), (0, 0, 1))
    near("Ry(90) z", apply(mat_rotate(1, 90), (0, 0, 1)), (1, 0, 0))

    frames = reference(SELF_TEST_BVH)
    if len(frames) != 3 or sorted(frames[0]) != ["hips", "knee", "knee_end"]:
        failures.append("parse: %d frames, joints %s" % (len(frames), sorted(frames[0]) if frames else []))
    else:
        # Rest: the knee 2 below the hips, its End Site 1 ahead in z.
        near("frame 0 knee", frames[0]["knee"], (0, -2, 0))
        near("frame 0 knee_end", frames[0]["knee_end"], (0, -2, 1))
        # Frame 1: hips at (1, 2, 3) turned 90 about z; the knee offset (0, -2, 0) becomes (2, 0, 0).
        # The knee turns 90 about x: (0, 0, 1) -> (0, -1, 0) -> (1, 0, 0) after the hips' turn.
        near("frame 1 hips", frames[1]["hips"], (1, 2, 3))
        near("frame 1 knee", frames[1]["knee"], (3, 2, 3))
        near("frame 1 knee_end", frames[1]["knee_end"], (4, 2, 3))
        # Frame 2: "Zrotation Xrotation" with z = x = 90 is Rz * Rx: x acts first. The knee offset
        # (0, -2, 0): Rx(90) -> (0, 0, -2), then Rz leaves it. Listed the other way round, Rx * Rz,
        # it would be (2, 0, 0) -> (2, 0, 0): the test tells the two apart.
        near("frame 2 knee", frames[2]["knee"], (0, 0, -2))
        # The End Site's (0, 0, 1), the knee unturned: Rx(90) -> (0, -1, 0), Rz(90) -> (1, 0, 0).
        near("frame 2 knee_end", frames[2]["knee_end"], (1, 0, -2))

    # Broken files are refused by the reference too.
    for broken in ("", "HIERARCHY\nROOT a\n{\nOFFSET 0 0\n}",
                   SELF_TEST_BVH.replace("Frames: 3", "Frames: 4")):
        try:
            reference(broken)
            failures.append("accepted a broken file: %r" % broken[:40])
        except BvhError:
            pass

    # The comparison: identical frames pass, one joint moved by more than tol * size fails.
    moved = [dict(f) for f in frames]
    moved[1]["knee"] = (moved[1]["knee"][0] + 1e-3, moved[1]["knee"][1], moved[1]["knee"][2])
    if compare(frames, frames, 1e-5)[0]:
        failures.append("compare: identical frames differ")
    if not compare(frames, moved, 1e-5)[0]:
        failures.append("compare: a joint moved by 1e-3 passed")

    for f in failures:
        print("self-test: " + f)
    print("bvh_check: %d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("files", nargs="*", metavar="FILE.bvh")
    parser.add_argument("--posekit", help="the posekit executable")
    parser.add_argument("--tol", type=float, default=1e-5, help="relative to the clip's size")
    parser.add_argument("--keep", help="copy each file's rig, anim and world JSON into DIR/NAME")
    parser.add_argument("--timeout", type=float, default=300)
    parser.add_argument("--verbose", action="store_true")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not args.files or not args.posekit:
        parser.print_usage(sys.stderr)
        print("bvh_check: give --posekit and at least one FILE.bvh (or --self-test)", file=sys.stderr)
        return 2
    passed = failed = 0
    for path in args.files:
        try:
            problems = check_file(args.posekit, path, args.tol, args.keep, args.timeout, args.verbose)
        except (OSError, BvhError, subprocess.TimeoutExpired, ValueError, KeyError) as e:
            problems = ["%s: %s" % (type(e).__name__, e)]
        if problems:
            failed += 1
            print("FAIL %s" % path)
            for p in problems:
                print("  " + p)
        else:
            passed += 1
            print("ok   %s" % path)
    print("bvh_check: %d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
