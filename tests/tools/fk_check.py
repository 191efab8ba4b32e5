#!/usr/bin/env python3
"""fk_check.py - independent forward-kinematics checker for `posekit fk`.

Python 3, standard library only.  It computes its own reference FK for a
rig (+ pose) and compares it with what `posekit fk` prints.

CONVENTIONS (the spec this file checks against)
-----------------------------------------------
* Right-handed, Y up.  Files use metres and degrees; radians inside.
* Column vectors, 4x4 rigid transforms; `world` in the output is the list
  of the matrix's ROWS, so the translation is the last column.
* A joint's local transform is parent-from-child:
      L = T0 * M(q)
      T0 = Translate(offset.translation) * R(offset.order, offset.rotation)
  World(joint) = World(parent) * L, and World(root) = L.
* Euler orders XYZ XZY YXZ YZX ZXY ZYX: the FIRST letter is applied to the
  vector first.  "XYZ" => R = Rz(rz) Ry(ry) Rx(rx);  "ZXY" => R = Ry Rx Rz.
  rotation = [rx, ry, rz] always lists the angles by axis, whatever the order.
* Joint motions M(q), with DOF names:
      fixed                              identity
      revolute   angle                   rotation by angle about unit(axis)
      prismatic  distance                translation by distance * unit(axis)
      spherical  rx ry rz                R(order, rx, ry, rz)
      free       tx ty tz rx ry rz       Translate(tx, ty, tz) * R(order, ...)
  A joint's `order` defaults to "XYZ", offset.order defaults to "XYZ", and
  every offset field defaults to zero / identity.
* DOF value used in FK: pose value if given, else the rig's `default`
  (else 0), then CLAMPED to the rig's [min, max] (either bound optional).
  `--set JOINT.DOF=VALUE` overrides the pose; it splits at the LAST dot,
  so joint names may contain dots ("forearm.L.angle=30").

INDEPENDENCE FROM THE C++ CODE PATH
-----------------------------------
Euler rotations are built as a product of axis-angle QUATERNIONS (then
converted to a matrix); revolute joints use Rodrigues' formula.  No
elementary Rx/Ry/Rz matrices are used by the reference (only by the
self-test, as a cross-check).  Everything is double precision and the
tree is evaluated recursively from the root, whatever the file order.

USAGE
-----
  fk_check.py --posekit PATH [--rig RIG.json [--pose POSE.json]
              [--set JOINT.DOF=VALUE ...]]... [--random N [--seed S]]
              [--tol 1e-5] [--random-tol 1e-4] [--keep DIR] [--timeout SEC]
              [--verbose]
  fk_check.py --self-test

Exit status: 0 all cases agree, 1 some case failed, 2 usage error.
The last line printed is always `fk_check: P passed, F failed`.
"""

import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

# --------------------------------------------------------------------------
# Constants
# --------------------------------------------------------------------------

EULER_ORDERS = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
DOFS_BY_TYPE = {
    "fixed": (),
    "revolute": ("angle",),
    "prismatic": ("distance",),
    "spherical": ("rx", "ry", "rz"),
    "free": ("tx", "ty", "tz", "rx", "ry", "rz"),
}
ANGLE_DOFS = {"angle", "rx", "ry", "rz"}          # degrees in files
UNIT_AXES = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}


class RigError(Exception):
    """The reference could not evaluate a rig / pose / --set argument."""


# --------------------------------------------------------------------------
# Small vector / matrix helpers (lists of floats, 4x4 as list of rows)
# --------------------------------------------------------------------------

def vec_normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    if n == 0.0 or not math.isfinite(n):
        raise RigError("cannot normalize axis %r" % (list(v),))
    return [c / n for c in v]


def mat4_identity():
    return [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]


def mat4_from_rt(rot3, trans):
    """Rigid transform with rotation block rot3 (3x3 rows) and translation."""
    m = mat4_identity()
    for r in range(3):
        m[r][0:3] = list(rot3[r])
        m[r][3] = float(trans[r])
    return m


def mat4_translate(t):
    return mat4_from_rt([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], t)


def mat4_rotate(rot3):
    return mat4_from_rt(rot3, (0.0, 0.0, 0.0))


def mat4_mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)]
            for r in range(4)]


def mat4_apply_point(m, p):
    return [sum(m[r][k] * p[k] for k in range(3)) + m[r][3] for r in range(3)]


def mat4_apply_dir(m, v):
    return [sum(m[r][k] * v[k] for k in range(3)) for r in range(3)]


def format_mat4(m):
    return "\n".join("      [" + ", ".join("%12.7f" % x for x in row) + "]"
                     for row in m)


# --------------------------------------------------------------------------
# Rotations: quaternions for Euler, Rodrigues for revolute axes
# --------------------------------------------------------------------------

def quat_axis_angle(axis, angle_rad):
    """Unit quaternion (w, x, y, z) for a rotation about a unit axis."""
    h = 0.5 * angle_rad
    s = math.sin(h)
    return (math.cos(h), axis[0] * s, axis[1] * s, axis[2] * s)


def quat_mul(a, b):
    """Hamilton product a*b (apply b first, then a)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def quat_to_mat3(q):
    n = math.sqrt(sum(c * c for c in q))
    w, x, y, z = (c / n for c in q)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def euler_to_mat3(order, rx_deg, ry_deg, rz_deg):
    """R(order, rx, ry, rz); the first letter of `order` acts first."""
    if order not in EULER_ORDERS:
        raise RigError("bad Euler order %r" % (order,))
    angles = {"X": rx_deg, "Y": ry_deg, "Z": rz_deg}
    q = (1.0, 0.0, 0.0, 0.0)
    for letter in order:                      # later rotations multiply on the left
        step = quat_axis_angle(UNIT_AXES[letter], math.radians(angles[letter]))
        q = quat_mul(step, q)
    return quat_to_mat3(q)


def rodrigues_mat3(axis, angle_rad):
    """R = cos I + sin [k]x + (1 - cos) k k^T for a unit axis k."""
    kx, ky, kz = axis
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    v = 1.0 - c
    return [[c + kx * kx * v, kx * ky * v - kz * s, kx * kz * v + ky * s],
            [ky * kx * v + kz * s, c + ky * ky * v, ky * kz * v - kx * s],
            [kz * kx * v - ky * s, kz * ky * v + kx * s, c + kz * kz * v]]


# --------------------------------------------------------------------------
# Rig / pose parsing
# --------------------------------------------------------------------------

def _vec3(value, what, default=(0.0, 0.0, 0.0)):
    if value is None:
        return [float(c) for c in default]
    if (not isinstance(value, list) or len(value) != 3 or
            not all(isinstance(c, (int, float)) and not isinstance(c, bool)
                    for c in value)):
        raise RigError("%s must be a list of 3 numbers, got %r" % (what, value))
    return [float(c) for c in value]


def _order(value, what):
    order = "XYZ" if value is None else value
    if order not in EULER_ORDERS:
        raise RigError("%s: bad Euler order %r" % (what, value))
    return order


def _parse_limits(jdict, jtype, name):
    """{dof: {"min": x|None, "max": x|None, "default": x}} for every DOF."""
    limits = {d: {"min": None, "max": None, "default": 0.0}
              for d in DOFS_BY_TYPE[jtype]}
    for entry in jdict.get("dofs") or []:
        dof = entry.get("name")
        if dof not in limits:
            raise RigError("joint %r (%s) has no DOF %r" % (name, jtype, dof))
        for key in ("min", "max", "default"):
            if entry.get(key) is not None:
                limits[dof][key] = float(entry[key])
        lo, hi = limits[dof]["min"], limits[dof]["max"]
        if lo is not None and hi is not None and lo > hi:
            raise RigError("joint %r DOF %r: min %g > max %g" % (name, dof, lo, hi))
    return limits


def parse_joint(jdict):
    name = jdict.get("name")
    if not isinstance(name, str) or not name:
        raise RigError("joint without a name: %r" % (jdict,))
    jtype = jdict.get("type", "fixed")
    if jtype not in DOFS_BY_TYPE:
        raise RigError("joint %r: unknown type %r" % (name, jtype))
    offset = jdict.get("offset") or {}
    joint = {
        "name": name,
        "parent": jdict.get("parent"),
        "type": jtype,
        "order": _order(jdict.get("order"), name + ".order"),
        "axis": None,
        "t0": _vec3(offset.get("translation"), name + ".offset.translation"),
        "r0": _vec3(offset.get("rotation"), name + ".offset.rotation"),
        "order0": _order(offset.get("order"), name + ".offset.order"),
        "limits": _parse_limits(jdict, jtype, name),
    }
    if jtype in ("revolute", "prismatic"):
        if jdict.get("axis") is None:
            raise RigError("joint %r (%s) needs an axis" % (name, jtype))
        joint["axis"] = vec_normalize(_vec3(jdict["axis"], name + ".axis"))
    return joint


def parse_rig(doc):
    """Validate a posekit-rig v1 document; return {name: joint} (file order)."""
    if not isinstance(doc, dict) or doc.get("format") != "posekit-rig":
        raise RigError("not a posekit-rig document")
    if doc.get("version") != 1:
        raise RigError("unsupported rig version %r" % (doc.get("version"),))
    units = doc.get("units") or {}
    if units.get("length", "m") != "m" or units.get("angle", "deg") != "deg":
        raise RigError("reference only supports units m/deg, got %r" % (units,))
    joints = {}
    for jdict in doc.get("joints") or []:
        joint = parse_joint(jdict)
        if joint["name"] in joints:
            raise RigError("duplicate joint name %r" % (joint["name"],))
        joints[joint["name"]] = joint
    if not joints:
        raise RigError("rig has no joints")
    for joint in joints.values():
        if joint["parent"] is not None and joint["parent"] not in joints:
            raise RigError("joint %r: unknown parent %r" % (joint["name"], joint["parent"]))
    return joints


def split_set_arg(text):
    """"forearm.L.angle=30" -> ("forearm.L", "angle", 30.0); last dot splits."""
    lhs, eq, rhs = text.partition("=")
    joint, dot, dof = lhs.rpartition(".")
    if not eq or not dot or not joint or not dof:
        raise RigError("bad --set argument %r (want JOINT.DOF=VALUE)" % (text,))
    try:
        value = float(rhs)
    except ValueError:
        raise RigError("bad --set value in %r" % (text,))
    return joint, dof, value


def gather_values(joints, pose_doc, set_args):
    """Raw requested values {joint: {dof: value}} from pose and --set."""
    requested = {}
    if pose_doc is not None:
        if not isinstance(pose_doc, dict) or pose_doc.get("format") != "posekit-pose":
            raise RigError("not a posekit-pose document")
        for jname, dofs in (pose_doc.get("values") or {}).items():
            for dof, value in dofs.items():
                requested.setdefault(jname, {})[dof] = float(value)
    for text in set_args:
        jname, dof, value = split_set_arg(text)
        requested.setdefault(jname, {})[dof] = value
    for jname, dofs in requested.items():
        if jname not in joints:
            raise RigError("pose/--set names unknown joint %r" % (jname,))
        for dof in dofs:
            if dof not in joints[jname]["limits"]:
                raise RigError("pose/--set names unknown DOF %r.%r" % (jname, dof))
    return requested


def clamp(value, lo, hi):
    if lo is not None and value < lo:
        value = lo
    if hi is not None and value > hi:
        value = hi
    return value


def resolve_values(joints, pose_doc=None, set_args=()):
    """Final clamped DOF values {joint: {dof: value}} in file units (deg / m)."""
    requested = gather_values(joints, pose_doc, set_args)
    values = {}
    for jname, joint in joints.items():
        values[jname] = {}
        for dof, lim in joint["limits"].items():
            raw = requested.get(jname, {}).get(dof, lim["default"])
            values[jname][dof] = clamp(raw, lim["min"], lim["max"])
    return values


# --------------------------------------------------------------------------
# Reference forward kinematics
# --------------------------------------------------------------------------

def offset_transform(joint):
    """T0 = Translate(offset.translation) * R(offset.order, offset.rotation)."""
    rot = euler_to_mat3(joint["order0"], *joint["r0"])
    return mat4_from_rt(rot, joint["t0"])


def joint_motion(joint, v):
    """M(q) for one joint given its DOF values v (deg / m)."""
    jtype = joint["type"]
    if jtype == "fixed":
        return mat4_identity()
    if jtype == "revolute":
        return mat4_rotate(rodrigues_mat3(joint["axis"], math.radians(v["angle"])))
    if jtype == "prismatic":
        return mat4_translate([c * v["distance"] for c in joint["axis"]])
    rot = euler_to_mat3(joint["order"], v["rx"], v["ry"], v["rz"])
    if jtype == "spherical":
        return mat4_rotate(rot)
    return mat4_from_rt(rot, (v["tx"], v["ty"], v["tz"]))      # free


def local_transform(joint, v):
    return mat4_mul(offset_transform(joint), joint_motion(joint, v))


def forward_kinematics(joints, values):
    """{name: world 4x4}, evaluated recursively from the root(s)."""
    children = {name: [] for name in joints}
    roots = []
    for name, joint in joints.items():
        if joint["parent"] is None:
            roots.append(name)
        else:
            children[joint["parent"]].append(name)
    if not roots:
        raise RigError("rig has no root joint (parent: null)")
    world = {}

    def visit(name, parent_world):
        local = local_transform(joints[name], values[name])
        world[name] = local if parent_world is None else mat4_mul(parent_world, local)
        for child in children[name]:
            visit(child, world[name])

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 4 * len(joints) + 100))
    try:
        for root in roots:
            visit(root, None)
    finally:
        sys.setrecursionlimit(limit)
    unreachable = sorted(set(joints) - set(world))
    if unreachable:
        raise RigError("joints in a parent cycle: %s" % ", ".join(unreachable))
    return world


def reference_fk(rig_doc, pose_doc=None, set_args=()):
    """(joints, {name: world}) for a rig document, pose document, --set list."""
    joints = parse_rig(rig_doc)
    values = resolve_values(joints, pose_doc, set_args)
    return joints, forward_kinematics(joints, values)


# --------------------------------------------------------------------------
# Parsing and comparing posekit's output
# --------------------------------------------------------------------------

def _reject_constant(name):
    raise ValueError("non-finite number %s in JSON" % name)


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def parse_fk_output(text):
    """posekit fk stdout -> list of {"name", "parent", "position", "world"}."""
    doc = json.loads(text, parse_constant=_reject_constant)
    if not isinstance(doc, dict) or not isinstance(doc.get("joints"), list):
        raise ValueError('output is not an object with a "joints" list')
    out = []
    for i, j in enumerate(doc["joints"]):
        if not isinstance(j, dict) or not isinstance(j.get("name"), str):
            raise ValueError("joints[%d] has no string name" % i)
        w = j.get("world")
        if (not isinstance(w, list) or len(w) != 4 or
                not all(isinstance(r, list) and len(r) == 4 and all(map(_is_number, r))
                        for r in w)):
            raise ValueError("joint %r: world is not a 4x4 array of numbers" % j["name"])
        p = j.get("position")
        if not isinstance(p, list) or len(p) != 3 or not all(map(_is_number, p)):
            raise ValueError("joint %r: position is not 3 numbers" % j["name"])
        parent = j.get("parent", "<missing>")
        out.append({"name": j["name"], "parent": parent,
                    "position": [float(c) for c in p],
                    "world": [[float(c) for c in r] for r in w]})
    return out


def structure_problems(joints, actual):
    """Joint set, parent names and parents-before-children order."""
    problems = []
    names = [j["name"] for j in actual]
    dups = sorted({n for n in names if names.count(n) > 1})
    if dups:
        problems.append("duplicate joints in output: %s" % ", ".join(dups))
    missing = sorted(set(joints) - set(names))
    extra = sorted(set(names) - set(joints))
    if missing:
        problems.append("missing joints: %s" % ", ".join(missing))
    if extra:
        problems.append("unexpected joints: %s" % ", ".join(extra))
    seen = set()
    for j in actual:
        name = j["name"]
        if name in joints and j["parent"] != joints[name]["parent"]:
            problems.append("joint %r: parent %r, expected %r"
                            % (name, j["parent"], joints[name]["parent"]))
        if j["parent"] is not None and j["parent"] not in seen:
            problems.append("joint %r listed before its parent %r" % (name, j["parent"]))
        seen.add(name)
    return problems


def matrix_error(expected, actual_joint):
    """Max abs difference over the 4x4 world and the position triple."""
    world = actual_joint["world"]
    err = max(abs(expected[r][c] - world[r][c]) for r in range(4) for c in range(4))
    for r in range(3):
        err = max(err, abs(expected[r][3] - actual_joint["position"][r]))
    return err


def compare(joints, expected, actual, tol):
    """Return (ok, problems, worst_name, worst_err)."""
    problems = structure_problems(joints, actual)
    worst_name, worst_err = None, 0.0
    for j in actual:
        if j["name"] not in expected:
            continue
        err = matrix_error(expected[j["name"]], j)
        if worst_name is None or err > worst_err:
            worst_name, worst_err = j["name"], err
    if worst_err > tol:
        problems.append("joint %r: max abs error %.3g > tol %.3g"
                        % (worst_name, worst_err, tol))
    return not problems, problems, worst_name, worst_err


# --------------------------------------------------------------------------
# Running one case
# --------------------------------------------------------------------------

def posekit_argv(case):
    argv = ["fk", case["rig"]]
    if case.get("pose"):
        argv += ["--pose", case["pose"]]
    for s in case.get("sets", ()):
        argv += ["--set", s]
    return argv


def subprocess_runner(posekit, timeout):
    def run(argv):
        try:
            proc = subprocess.run([posekit] + argv, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None, "", "timed out after %gs" % timeout
        except OSError as exc:
            return None, "", "could not run %s: %s" % (posekit, exc)
        return (proc.returncode, proc.stdout.decode("utf-8", "replace"),
                proc.stderr.decode("utf-8", "replace"))
    return run


def load_json(path):
    with open(path, "r", encoding="utf-8") as f:
        return json.load(f)


def run_case(case, runner, tol):
    """Returns a result dict: ok, label, lines (failure report)."""
    label = case["label"]
    result = {"ok": False, "label": label, "lines": []}
    lines = result["lines"]
    try:
        rig_doc = load_json(case["rig"])
        pose_doc = load_json(case["pose"]) if case.get("pose") else None
        joints, expected = reference_fk(rig_doc, pose_doc, case.get("sets", ()))
    except (OSError, ValueError, RigError) as exc:
        lines.append("reference could not evaluate the case: %s" % exc)
        return result
    argv = posekit_argv(case)
    rc, stdout, stderr = runner(argv)
    lines.append("command: posekit " + " ".join(_shell_quote(a) for a in argv))
    if rc is None:
        lines.append("posekit did not run to completion: %s" % stderr)
        return result
    if rc != 0:
        lines.append("posekit exited with status %s; stderr:" % rc)
        lines.append(_indent(stderr.strip() or "<empty>"))
        return result
    try:
        actual = parse_fk_output(stdout)
    except ValueError as exc:
        lines.append("posekit printed invalid output: %s" % exc)
        lines.append("stdout (first 800 chars):")
        lines.append(_indent(stdout[:800] or "<empty>"))
        if stderr.strip():
            lines.append("stderr:")
            lines.append(_indent(stderr.strip()))
        return result
    ok, problems, worst, err = compare(joints, expected, actual, tol)
    result.update(ok=ok, worst=worst, err=err)
    lines.extend(problems)
    if worst is not None:
        by_name = {j["name"]: j for j in actual}
        lines.append("worst joint %r (max abs error %.3g)" % (worst, err))
        lines.append("    expected world:")
        lines.append(format_mat4(expected[worst]))
        lines.append("    actual world:")
        lines.append(format_mat4(by_name[worst]["world"]))
        lines.append("    actual position: %r" % (by_name[worst]["position"],))
    return result


def _shell_quote(arg):
    safe = all(c.isalnum() or c in "._-/=+:," for c in arg)
    return arg if safe and arg else "'" + arg.replace("'", "'\\''") + "'"


def _indent(text, prefix="      "):
    return "\n".join(prefix + line for line in text.splitlines())


# --------------------------------------------------------------------------
# Random rigs
# --------------------------------------------------------------------------

NAME_BASES = ("hips", "spine", "chest", "neck", "head", "shoulder", "arm",
              "forearm", "hand", "finger", "thigh", "shin", "knee", "foot",
              "toe", "tail", "jaw", "wing", "tentacle", "bone")
NAME_SUFFIXES = ("", "", "_l", "_r", ".L", ".R", ".001", ".L.002")


def _r6(x):
    return round(x, 6)


def random_unit(rng):
    while True:
        v = [rng.gauss(0.0, 1.0) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if n > 1e-3:
            return [c / n for c in v]


def random_axis(rng):
    """Non-axis-aligned, deliberately NOT unit length (tests normalization)."""
    while True:
        u = random_unit(rng)
        if max(abs(c) for c in u) < 0.95:
            scale = rng.uniform(0.3, 3.0)
            return [_r6(c * scale) for c in u]


def random_names(rng, n):
    names, used = [], set()
    for i in range(n):
        base = rng.choice(NAME_BASES)
        suffix = rng.choice(NAME_SUFFIXES)
        name = base + suffix
        if name in used:
            name = "%s%d%s" % (base, i, suffix)
        used.add(name)
        names.append(name)
    return names


def random_parents(rng, n):
    """Parent index per joint (index 0 is the single root)."""
    shape = rng.choice(("chain", "bushy", "star", "mixed"))
    parents = [None]
    for i in range(1, n):
        if shape == "chain":
            parents.append(i - 1)
        elif shape == "star":
            parents.append(0)
        elif shape == "bushy":
            parents.append(rng.randrange(i))
        else:
            parents.append(i - 1 if rng.random() < 0.7 else rng.randrange(i))
    return parents


def random_offset(rng):
    if rng.random() < 0.05:
        return None                                    # all-default offset
    offset = {}
    if rng.random() < 0.95:
        length = rng.uniform(0.05, 0.5)
        offset["translation"] = [_r6(c * length) for c in random_unit(rng)]
    if rng.random() < 0.9:
        offset["rotation"] = [_r6(rng.uniform(-180.0, 180.0)) for _ in range(3)]
    if rng.random() < 0.85:
        offset["order"] = rng.choice(EULER_ORDERS)
    return offset


def random_dof_entry(rng, dof):
    """A dofs[] entry (or None), with min < max and default inside."""
    roll = rng.random()
    if roll < 0.35:
        return None
    angle = dof in ANGLE_DOFS
    if angle:
        lo = rng.uniform(-170.0, 60.0)
        hi = rng.uniform(lo + 10.0, 180.0)
    else:
        lo = rng.uniform(-0.5, 0.2)
        hi = rng.uniform(lo + 0.05, 0.6)
    entry = {"name": dof}
    if roll < 0.85:
        entry["min"], entry["max"] = _r6(lo), _r6(hi)
    elif roll < 0.92:
        entry["min"] = _r6(lo)                         # one-sided limit
        hi = None
    if rng.random() < 0.5:
        top = hi if hi is not None else lo + (30.0 if angle else 0.3)
        entry["default"] = _r6(rng.uniform(lo, top))
    return entry


def random_joint(rng, name, parent, is_root):
    types = ("fixed", "revolute", "prismatic", "spherical", "free")
    jtype = rng.choice(types if not is_root or rng.random() < 0.5 else ("free",))
    joint = {"name": name, "parent": parent, "type": jtype}
    if jtype in ("revolute", "prismatic"):
        joint["axis"] = random_axis(rng)
    if jtype in ("spherical", "free") and rng.random() < 0.85:
        joint["order"] = rng.choice(EULER_ORDERS)
    offset = random_offset(rng)
    if offset is not None:
        joint["offset"] = offset
    dofs = [e for e in (random_dof_entry(rng, d) for d in DOFS_BY_TYPE[jtype]) if e]
    rng.shuffle(dofs)
    if dofs or rng.random() < 0.3:
        joint["dofs"] = dofs
    if rng.random() < 0.3:
        joint["proxy"] = {"center": [0, 0.05, 0], "size": [0.1, 0.2, 0.1]}
    return joint


def random_value(rng, dof, entry):
    """A pose value; sometimes deliberately outside the limits."""
    angle = dof in ANGLE_DOFS
    lo = entry.get("min") if entry else None
    hi = entry.get("max") if entry else None
    if (lo is not None or hi is not None) and rng.random() < 0.35:
        bound = lo if hi is None or (lo is not None and rng.random() < 0.5) else hi
        sign = -1.0 if bound is lo else 1.0
        step = rng.uniform(1.0, 40.0) if angle else rng.uniform(0.01, 0.3)
        value = bound + sign * step
        if angle:
            value = max(-180.0, min(180.0, value))
        return round(value, 4)
    return round(rng.uniform(-180.0, 180.0) if angle else rng.uniform(-0.8, 0.8), 4)


def random_pose_and_sets(rng, rig):
    values, candidates = {}, []
    for joint in rig["joints"]:
        entries = {e["name"]: e for e in joint.get("dofs", [])}
        for dof in DOFS_BY_TYPE[joint["type"]]:
            candidates.append((joint["name"], dof, entries.get(dof)))
            if rng.random() < 0.7:
                values.setdefault(joint["name"], {})[dof] = \
                    random_value(rng, dof, entries.get(dof))
    pose = {"format": "posekit-pose", "version": 1, "rig": rig["name"],
            "values": values}
    sets = []
    if candidates:
        dotted = [c for c in candidates if "." in c[0]]
        picks = [rng.choice(dotted)] if dotted else []
        picks += [rng.choice(candidates) for _ in range(rng.randint(1, 2))]
        for jname, dof, entry in picks:
            sets.append("%s.%s=%r" % (jname, dof, random_value(rng, dof, entry)))
    return pose, sets


def random_rig(rng, index):
    n = rng.randint(1, 40) if rng.random() < 0.8 else rng.choice((1, 2, 40))
    names = random_names(rng, n)
    parents = random_parents(rng, n)
    joints = [random_joint(rng, names[i],
                           None if parents[i] is None else names[parents[i]],
                           parents[i] is None)
              for i in range(n)]
    rng.shuffle(joints)                                # shuffled file order
    return {"format": "posekit-rig", "version": 1, "name": "random%03d" % index,
            "units": {"length": "m", "angle": "deg"}, "up": "y",
            "joints": joints}


def write_json(path, doc):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def make_random_cases(n, seed, directory):
    rng = random.Random(seed)
    cases = []
    for i in range(n):
        rig = random_rig(rng, i)
        pose, sets = random_pose_and_sets(rng, rig)
        stem = os.path.join(directory, "random_s%d_%03d" % (seed, i))
        write_json(stem + "_rig.json", rig)
        write_json(stem + "_pose.json", pose)
        cases.append({"label": "random #%d (seed %d, %d joints)" % (i, seed, len(rig["joints"])),
                      "rig": stem + "_rig.json", "pose": stem + "_pose.json",
                      "sets": sets, "generated": True})
    return cases


# --------------------------------------------------------------------------
# Self-test of the reference (no posekit needed)
# --------------------------------------------------------------------------

def _rx(d):
    c, s = math.cos(math.radians(d)), math.sin(math.radians(d))
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def _ry(d):
    c, s = math.cos(math.radians(d)), math.sin(math.radians(d))
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def _rz(d):
    c, s = math.cos(math.radians(d)), math.sin(math.radians(d))
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def _m3mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def _m3vec(m, v):
    return [sum(m[r][k] * v[k] for k in range(3)) for r in range(3)]


def _close(a, b, tol=1e-12):
    if isinstance(a, (int, float)):
        return abs(a - b) <= tol
    return len(a) == len(b) and all(_close(x, y, tol) for x, y in zip(a, b))


def _rig(*joints):
    return {"format": "posekit-rig", "version": 1, "name": "t", "joints": list(joints)}


def _pose(values):
    return {"format": "posekit-pose", "version": 1, "rig": "t", "values": values}


class SelfTest:
    def __init__(self):
        self.passed, self.failed = 0, 0

    def check(self, what, cond, detail=""):
        if cond:
            self.passed += 1
        else:
            self.failed += 1
            print("SELF-TEST FAIL: %s %s" % (what, detail))


def selftest_euler(t):
    v = [0.0, 1.0, 0.0]
    got = _m3vec(euler_to_mat3("XYZ", 90, 0, 90), v)
    t.check("XYZ rx=90 rz=90 maps y to z", _close(got, [0, 0, 1]), got)
    got = _m3vec(euler_to_mat3("ZYX", 90, 0, 90), v)
    t.check("ZYX rx=90 rz=90 maps y to -x", _close(got, [-1, 0, 0]), got)
    got = euler_to_mat3("XYZ", 0, 0, 90)
    t.check("Rz(90) Ry(0) Rx(0) matrix", _close(got, [[0, -1, 0], [1, 0, 0], [0, 0, 1]]), got)
    # Cross-check every order against products of elementary matrices.
    elem = {"X": _rx, "Y": _ry, "Z": _rz}
    rng = random.Random(7)
    for order in EULER_ORDERS:
        for _ in range(20):
            a = {k: rng.uniform(-180, 180) for k in "XYZ"}
            ref = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
            for letter in order:
                ref = _m3mul(elem[letter](a[letter]), ref)
            got = euler_to_mat3(order, a["X"], a["Y"], a["Z"])
            t.check("order %s vs elementary product" % order, _close(got, ref, 1e-12))
    got = euler_to_mat3("ZXY", 10, 20, 30)
    ref = _m3mul(_ry(20), _m3mul(_rx(10), _rz(30)))
    t.check('"ZXY" == Ry Rx Rz', _close(got, ref), got)


def selftest_rodrigues(t):
    rng = random.Random(11)
    for letter, elem in (("X", _rx), ("Y", _ry), ("Z", _rz)):
        for deg in (-170.0, -90.0, 0.0, 33.0, 90.0, 180.0):
            got = rodrigues_mat3(UNIT_AXES[letter], math.radians(deg))
            t.check("Rodrigues about %s by %g" % (letter, deg), _close(got, elem(deg)))
    for _ in range(20):
        axis = random_unit(rng)
        ang = rng.uniform(-math.pi, math.pi)
        got = rodrigues_mat3(axis, ang)
        ref = quat_to_mat3(quat_axis_angle(axis, ang))
        t.check("Rodrigues == quaternion for random axis", _close(got, ref, 1e-12))
        t.check("rotation keeps its axis", _close(_m3vec(got, axis), axis, 1e-12))


def selftest_joints(t):
    # Revolute about z by 90 deg at offset [1,0,0].
    rig = _rig({"name": "a", "parent": None, "type": "revolute", "axis": [0, 0, 1],
                "offset": {"translation": [1, 0, 0]}})
    _, w = reference_fk(rig, _pose({"a": {"angle": 90}}))
    t.check("revolute: child origin -> [1,0,0]",
            _close(mat4_apply_point(w["a"], [0, 0, 0]), [1, 0, 0]))
    t.check("revolute: child x -> world y",
            _close(mat4_apply_dir(w["a"], [1, 0, 0]), [0, 1, 0]))
    # Non-normalized axis; --set overrides pose; default used when absent.
    rig = _rig({"name": "a", "parent": None, "type": "revolute", "axis": [0, 0, 5]})
    _, w = reference_fk(rig, _pose({"a": {"angle": 10}}), ["a.angle=90"])
    t.check("--set overrides pose, axis normalized",
            _close(mat4_apply_dir(w["a"], [1, 0, 0]), [0, 1, 0]))
    rig = _rig({"name": "a", "parent": None, "type": "prismatic", "axis": [0, 2, 0],
                "dofs": [{"name": "distance", "default": 0.25}]})
    _, w = reference_fk(rig)
    t.check("prismatic uses default along unit axis",
            _close(mat4_apply_point(w["a"], [0, 0, 0]), [0, 0.25, 0]))
    # Free joint: Translate(t) * R; offset rotation applies to the motion too.
    rig = _rig({"name": "h", "parent": None, "type": "free",
                "offset": {"translation": [0, 1, 0], "rotation": [0, 0, 90]}})
    _, w = reference_fk(rig, _pose({"h": {"tx": 1, "ry": 90}}))
    t.check("free: origin = T0 * (tx along rotated x)",
            _close(mat4_apply_point(w["h"], [0, 0, 0]), [0, 2, 0]))
    t.check("free: x axis = Rz(90) Ry(90) x",
            _close(mat4_apply_dir(w["h"], [1, 0, 0]),
                   _m3vec(_m3mul(_rz(90), _ry(90)), [1, 0, 0])))
    # Spherical uses its own order.
    rig = _rig({"name": "s", "parent": None, "type": "spherical", "order": "ZYX"})
    _, w = reference_fk(rig, _pose({"s": {"rx": 90, "rz": 90}}))
    t.check("spherical order ZYX", _close(mat4_apply_dir(w["s"], [0, 1, 0]), [-1, 0, 0]))


def selftest_chain_and_limits(t):
    # Planar 2-link arm, shuffled file order, dotted names.
    rig = _rig({"name": "forearm.L", "parent": "arm.L", "type": "revolute",
                "axis": [0, 0, 1], "offset": {"translation": [1, 0, 0]},
                "dofs": [{"name": "angle", "min": 0, "max": 150}]},
               {"name": "hand.L", "parent": "forearm.L", "type": "fixed",
                "offset": {"translation": [1, 0, 0]}},
               {"name": "arm.L", "parent": None, "type": "revolute", "axis": [0, 0, 1]})
    _, w = reference_fk(rig, _pose({"arm.L": {"angle": 90}, "forearm.L": {"angle": 90}}))
    t.check("2-link arm hand at (-1,1,0)",
            _close(mat4_apply_point(w["hand.L"], [0, 0, 0]), [-1, 1, 0]))
    _, w = reference_fk(rig, None, ["forearm.L.angle=200"])
    t.check("clamped to max 150 via --set on a dotted name",
            _close(mat4_apply_dir(w["forearm.L"], [1, 0, 0]),
                   [math.cos(math.radians(150)), math.sin(math.radians(150)), 0]))
    _, w = reference_fk(rig, _pose({"forearm.L": {"angle": -30}}))
    t.check("clamped to min 0", _close(mat4_apply_point(w["hand.L"], [0, 0, 0]), [2, 0, 0]))
    t.check("split at last dot", split_set_arg("forearm.L.rx=-1.5") == ("forearm.L", "rx", -1.5))
    for bad in (_rig({"name": "a", "parent": "b", "type": "fixed"}),
                _rig({"name": "a", "parent": "b", "type": "fixed"},
                     {"name": "b", "parent": "a", "type": "fixed"})):
        try:
            reference_fk(bad)
            t.check("bad rig rejected", False)
        except RigError:
            t.check("bad rig rejected", True)


def fake_posekit_runner(jitter=0.0):
    """In-process stand-in for `posekit fk` built on the reference itself.

    Only used by --self-test to exercise argv building, output parsing and
    comparison.  It lists joints in a different (but valid) order than the
    file and adds `jitter` to every output number to emulate float error.
    """
    def run(argv):
        rig, pose, sets = argv[1], None, []
        rest = argv[2:]
        while rest:
            flag, value, rest = rest[0], rest[1], rest[2:]
            if flag == "--pose":
                pose = value
            else:
                sets.append(value)
        try:
            joints, world = reference_fk(load_json(rig),
                                         load_json(pose) if pose else None, sets)
        except RigError as exc:
            return 1, "", "error: %s" % exc
        order, stack = [], [n for n in joints if joints[n]["parent"] is None]
        while stack:                                   # depth-first, reversed
            name = stack.pop()
            order.append(name)
            stack.extend(n for n in joints if joints[n]["parent"] == name)
        out = [{"name": n, "parent": joints[n]["parent"],
                "position": [world[n][r][3] + jitter for r in range(3)],
                "world": [[x + jitter for x in row] for row in world[n]]}
               for n in order]
        return 0, json.dumps({"joints": out}), ""
    return run


def selftest_pipeline(t):
    tmp = tempfile.mkdtemp(prefix="fk_check_selftest_")
    try:
        cases = make_random_cases(60, 1234, tmp)
        again = make_random_cases(60, 1234, tmp)
        t.check("random cases deterministic for a seed",
                [c["sets"] for c in cases] == [c["sets"] for c in again])
        sizes = []
        for case in cases:
            rig_doc = load_json(case["rig"])
            sizes.append(len(rig_doc["joints"]))
            res = run_case(case, fake_posekit_runner(), 1e-9)
            t.check("pipeline agrees with itself: " + case["label"], res["ok"],
                    "\n".join(res["lines"]))
        t.check("random sizes span 1..40", min(sizes) == 1 and max(sizes) == 40, sizes)
        res = run_case(cases[0], fake_posekit_runner(jitter=1e-3), 1e-4)
        t.check("pipeline detects a 1e-3 error", not res["ok"])
        bad = lambda argv: (0, '{"joints": [', "")
        t.check("pipeline rejects invalid JSON", not run_case(cases[0], bad, 1)["ok"])
        crash = lambda argv: (3, "", "boom")
        res = run_case(cases[0], crash, 1)
        t.check("pipeline reports non-zero exit with stderr",
                not res["ok"] and any("boom" in l for l in res["lines"]))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def run_self_test():
    t = SelfTest()
    for fn in (selftest_euler, selftest_rodrigues, selftest_joints,
               selftest_chain_and_limits, selftest_pipeline):
        try:
            fn(t)
        except Exception as exc:                       # report, don't crash
            t.check(fn.__name__ + " raised", False, repr(exc))
    print("fk_check self-test: %d passed, %d failed" % (t.passed, t.failed))
    return 0 if t.failed == 0 else 1


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

class _CaseAction(argparse.Action):
    """--rig starts a case; --pose / --set attach to the latest --rig."""

    def __call__(self, parser, namespace, value, option_string=None):
        cases = getattr(namespace, "cases", None) or []
        namespace.cases = cases
        if option_string == "--rig":
            cases.append({"label": value, "rig": value, "pose": None, "sets": []})
        elif not cases:
            parser.error("%s must follow a --rig" % option_string)
        elif option_string == "--pose":
            if cases[-1]["pose"]:
                parser.error("only one --pose per --rig")
            cases[-1]["pose"] = value
            cases[-1]["label"] = "%s + %s" % (cases[-1]["rig"], value)
        else:
            cases[-1]["sets"].append(value)


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Independent forward-kinematics checker for `posekit fk`.")
    p.add_argument("--posekit", help="path to the posekit executable")
    p.add_argument("--rig", action=_CaseAction, dest="cases", metavar="RIG.json",
                   help="rig to check (repeatable)")
    p.add_argument("--pose", action=_CaseAction, dest="cases", metavar="POSE.json",
                   help="pose for the preceding --rig")
    p.add_argument("--set", action=_CaseAction, dest="cases", metavar="JOINT.DOF=VALUE",
                   help="--set passed to posekit for the preceding --rig (repeatable)")
    p.add_argument("--random", type=int, default=0, metavar="N",
                   help="also check N random rigs")
    p.add_argument("--seed", type=int, default=1, help="seed for --random (default 1)")
    p.add_argument("--tol", type=float, default=1e-5,
                   help="max abs error for --rig cases (default 1e-5)")
    p.add_argument("--random-tol", type=float, default=1e-4,
                   help="max abs error for random cases (default 1e-4)")
    p.add_argument("--keep", metavar="DIR",
                   help="write random rigs/poses here and keep them all")
    p.add_argument("--timeout", type=float, default=60.0,
                   help="seconds per posekit run (default 60)")
    p.add_argument("--verbose", "-v", action="store_true",
                   help="print one line per passing case too")
    p.add_argument("--self-test", action="store_true",
                   help="check the reference itself; no posekit needed")
    args = p.parse_args(argv)
    args.cases = args.cases or []
    if not args.self_test:
        if not args.posekit:
            p.error("--posekit is required (or use --self-test)")
        if not args.cases and args.random <= 0:
            p.error("nothing to check: give --rig and/or --random N")
        if args.random < 0:
            p.error("--random must be >= 0")
    return args


def remove_case_files(case):
    for key in ("rig", "pose"):
        if case.get(key):
            try:
                os.remove(case[key])
            except OSError:
                pass


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if args.self_test:
        return run_self_test()
    cases = [dict(c, tol=args.tol) for c in args.cases]
    tmp_dir = None
    if args.random > 0:
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            directory = args.keep
        else:
            directory = tmp_dir = tempfile.mkdtemp(prefix="fk_check_")
        cases += [dict(c, tol=args.random_tol)
                  for c in make_random_cases(args.random, args.seed, directory)]
    runner = subprocess_runner(args.posekit, args.timeout)
    passed = failed = 0
    for case in cases:
        res = run_case(case, runner, case["tol"])
        if res["ok"]:
            passed += 1
            if args.verbose:
                print("ok   %s (worst %.3g at %r)" % (case["label"], res["err"], res["worst"]))
            if case.get("generated") and not args.keep:
                remove_case_files(case)
            continue
        failed += 1
        print("FAIL %s" % case["label"])
        print("  rig:  %s" % case["rig"])
        if case.get("pose"):
            print("  pose: %s" % case["pose"])
        for line in res["lines"]:
            print("  " + line if not line.startswith("    ") else line)
    if tmp_dir and not os.listdir(tmp_dir):
        os.rmdir(tmp_dir)
    print("fk_check: %d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
