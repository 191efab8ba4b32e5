#!/usr/bin/env python3
"""End-to-end with real mouse and keyboard input: the posekit window under its own Xvfb, driven
by xdotool as a user would drive it, checked through the files the window saves.

Each case runs `posekit --script` with a script that opens the bundled human rig, looks from a
fixed camera, saves the start pose and writes a probe (where joints and gizmo rings are on the
screen, scripts/README: `probe`), then waits for this test's signal files (`wait-file`) while the
window keeps taking input. Meanwhile the test presses, drags and types with xdotool at the
probed places, signals, and the script saves what the window holds and quits.

Cases:
  ring-rz, ring-ry  drag one of upper_arm_l's rings: that DOF alone changes, by a plausible
                    amount and sign (the elbow goes where that turn sends it)
  undo              drag a ring, ctrl+z: the pose is the start pose exactly
  escape            Esc in the middle of a drag: the values go back, nothing changed is saved
  ik                ctrl-drag wrist_l's box: the wrist follows the cursor on the camera-facing
                    plane through the grabbed point, within a pixel's worth of distance
  pin               select ankle_l, P to pin it, ctrl-drag the hips: the foot stays within 1e-4 m
  taps              instant key taps (xdotool key, down and up at once, between two frames): ctrl+z
                    after a `set` undoes it, K / I / K at three frames key all three, and R X 30
                    Enter turns the joint 30 degrees about its own x
  resize            drag the hierarchy | 3D view splitter 80 px right: the probe's 3D view starts
                    80 px further right and is 80 px narrower; a double-click on the bar puts it
                    back; a second drag (40 px left) is in settings.ini on quit and in the next
                    window's layout
  follow            the CMU walk: shift+F (Follow) keeps the root on the same window pixel as
                    the playhead moves 290 frames on; shift+Home (Frame whole animation) then
                    moves the camera back and keeps the root in the viewport
  align             the keys area open, keys at frames 5, 12 and 30: the ruler's key ticks, the
                    dope sheet's diamonds and the curve view's keys sit at the same x (within a
                    pixel, and where the axis puts the frame), the playhead is one line through
                    all three; a click on the ruler at frame 27's x moves the playhead to 27, a
                    drag along it to 8, ctrl+wheel zooms about the cursor, a middle drag pans by
                    the dragged pixels, Home frames the playback range, the view follows a
                    jump of the playhead out of it (shift+right): aligned after each
  curves            box-select on empty space takes the keys of all three curves at one frame, a
                    drag of one moves them together by whole frames, Delete removes the three,
                    one ctrl+z brings them back, a second undoes the move
The ik and pin cases skip (77) until the window has IK drags and pins: the script language's
`pin` line is their sign.

usage: e2e_mouse_test.py POSEKIT RIG CASE
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb or xdotool is missing or the
case's feature is not built yet. POSEKIT_E2E_SCREENSHOTS=DIR saves the screen just before each
release into DIR (needs ImageMagick's `import`; for looking at what the test does, not checked).
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

# A fixed view, three-quarter from the figure's front left, a little from above.
CAMERA = "35,15,4.5"
SCREEN = "1600x900x24"
STEPS, STEP_SECONDS = 20, 0.03    # a drag in small steps over several frames, as a hand moves
PROBE_TIMEOUT_SECONDS = 120        # the first frame under ASan and llvmpipe is slow
SKIP = 77
DOUBLE_TRIES = 4


class Fail(Exception):
    pass


class Skip(Exception):
    pass


def log(message):
    print(f"e2e-mouse: {message}", flush=True)


def wait_for(path, process, what, timeout=PROBE_TIMEOUT_SECONDS):
    """Polls for `path`, failing early when posekit has exited."""
    deadline = time.monotonic() + timeout
    while not os.path.exists(path):
        if process.poll() is not None:
            out, err = process.communicate()
            raise Fail(f"posekit exited {process.returncode} before {what}\n{out}\n{err}")
        if time.monotonic() > deadline:
            raise Fail(f"no {what} ({path}) after {timeout} s")
        time.sleep(0.02)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def touch(path):
    with open(path, "w") as f:
        f.write("go\n")


class Display:
    """An Xvfb of our own on a free display number (Xvfb picks it: -displayfd). -noreset: an X
    server resets when its last client disconnects and refuses connections meanwhile, so an
    xdotool call just after posekit quit failed with "Can't open display" (seen in CI)."""

    def __init__(self):
        read_end, write_end = os.pipe()
        self.process = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", SCREEN, "-nolisten", "tcp",
                                         "-noreset"],
                                        pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        os.close(write_end)
        number = b""
        with os.fdopen(read_end, "rb") as f:
            while not number.endswith(b"\n"):
                chunk = f.read(1)
                if not chunk:
                    break
                number += chunk
        if not number.strip():
            err = self.process.communicate(timeout=10)[1].decode(errors="replace")
            raise Skip(f"Xvfb cannot run here:\n{err}")
        self.name = ":" + number.decode().strip()

    def close(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


class Window:
    """posekit running a script, and xdotool pointed at its window."""

    def __init__(self, posekit, display, work, script_text):
        self.display, self.work = display, work
        self.env = dict(os.environ, DISPLAY=display.name, POSEKIT_CONFIG_DIR=os.path.join(work, "config"))
        # As in e2e_test.py: Mesa's GLX driver leaks a few bytes LeakSanitizer cannot attribute.
        self.env["ASAN_OPTIONS"] = (self.env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
        script = os.path.join(work, "script.txt")
        with open(script, "w") as f:
            f.write(script_text)
        self.process = subprocess.Popen([posekit, "--script", script], env=self.env, stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True)
        self.window_id = None

    def xdotool(self, *args):
        for attempt in range(3):
            run = subprocess.run(["xdotool", *map(str, args)], env=self.env, capture_output=True, text=True, timeout=30)
            # A refused connection (an X server busy or resetting) is the display's failure, not posekit's.
            if run.returncode == 0 or "Can't open display" not in run.stderr:
                break
            time.sleep(0.5)
        if run.returncode != 0:
            raise Fail(f"xdotool {' '.join(map(str, args))} exited {run.returncode}: {run.stderr}")
        return run.stdout

    def find(self):
        """The posekit window's id (its title ends in "- posekit"), focused for the keyboard."""
        ids = self.xdotool("search", "--sync", "--onlyvisible", "--name", "posekit").split()
        if not ids:
            raise Fail("xdotool found no posekit window")
        self.window_id = ids[0]
        self.xdotool("windowfocus", "--sync", self.window_id)

    def move(self, x, y):
        # Window pixels, relative to the window's top-left corner, as the probe gives them.
        self.xdotool("mousemove", "--window", self.window_id, round(x), round(y))

    def sync(self, name):
        """Signals `name` and waits for the script's answer (sync_lines): the window has run two
        frames, taking every input sent before the signal, and saved the pose as NAME.json."""
        touch(os.path.join(self.work, name + ".flag"))
        wait_for(os.path.join(self.work, name + ".json"), self.process, f"the pose at {name}")

    def drag(self, start, end, button=1, before_release=None, ctrl=False, prefix=""):
        """Moves to `start`, presses (sync "pressed"), moves to `end` in STEPS steps as a hand
        would (sync "held"), calls before_release, releases (sync "released"); each sync name
        after `prefix`, so one script can hold several drags. The script runs drag_lines()."""
        self.move(*start)
        if ctrl:
            self.xdotool("keydown", "ctrl")
        self.xdotool("mousedown", button)
        self.sync(prefix + "pressed")
        for i in range(1, STEPS + 1):
            t = i / STEPS
            self.move(start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1]))
            time.sleep(STEP_SECONDS)
        self.sync(prefix + "held")
        if before_release:
            before_release()
        self.xdotool("mouseup", button)
        if ctrl:
            self.xdotool("keyup", "ctrl")
        self.sync(prefix + "released")

    def key(self, name, *keys):
        """Holds `keys` down in order, syncs `name` while they are down (an instant tap can fall
        between two frames and be missed), then lets go in reverse order."""
        for k in keys:
            self.xdotool("keydown", k)
        self.sync(name)
        for k in reversed(keys):
            self.xdotool("keyup", k)

    def tap(self, *keys):
        """Instant taps, as `xdotool key` sends them (down and up at once, no delay): often all
        between two frames, so a window reading only each key's state at the frame misses them."""
        self.xdotool("key", "--delay", "0", *keys)

    def screenshot(self, name):
        folder = os.environ.get("POSEKIT_E2E_SCREENSHOTS")
        if folder and shutil.which("import"):
            os.makedirs(folder, exist_ok=True)
            subprocess.run(["import", "-window", "root", os.path.join(folder, name + ".png")], env=self.env, timeout=30)

    def finish(self):
        try:
            out, err = self.process.communicate(timeout=120)
        except subprocess.TimeoutExpired:
            self.process.kill()
            out, err = self.process.communicate()
            raise Fail(f"posekit did not quit\n{out}\n{err}")
        if self.process.returncode != 0:
            raise Fail(f"posekit --script exited {self.process.returncode}\n{out}\n{err}")

    def kill(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.communicate()


# ---- geometry on the probe ----

def joint(probe, name):
    for j in probe["joints"]:
        if j["name"] == name:
            return j
    raise Fail(f"the probe has no joint {name}")


def ring(probe, dof):
    for r in probe["rings"]:
        if r["dof"] == dof:
            return r
    raise Fail(f"the probe has no ring {dof}; rings: {[r['dof'] for r in probe['rings']]}")


def distance_to_polyline(p, points):
    best = math.inf
    for a, b in zip(points, points[1:]):
        ax, ay, bx, by = a[0], a[1], b[0], b[1]
        dx, dy = bx - ax, by - ay
        length2 = dx * dx + dy * dy
        t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / length2))
        best = min(best, math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy))
    return best


def grab_point(probe, dof, prefer):
    """A point on ring `dof`, at least 12 window pixels from every other ring (so the press can
    only pick this one), the best by `prefer(point)`."""
    others = [r["points"] for r in probe["rings"] if r["dof"] != dof]
    candidates = [p for p in ring(probe, dof)["points"] if all(distance_to_polyline(p, o) > 12 for o in others)]
    if not candidates:
        raise Fail(f"every point of ring {dof} is within 12 px of another ring")
    return max(candidates, key=prefer)


def mat_vec(m, v):
    """Column-major 4x4 times a 4-vector."""
    return [sum(m[4 * c + r] * v[c] for c in range(4)) for r in range(4)]


def ray(probe, x, y):
    """The camera's ray through the centre of window pixel (x, y), as the app aims it: origin and
    unit direction, world space."""
    vp = probe["viewport"]
    ndc = [(x + 0.5 - vp["x"]) / vp["width"] * 2 - 1, 1 - (y + 0.5 - vp["y"]) / vp["height"] * 2]
    far = mat_vec(probe["camera"]["worldFromClip"], [ndc[0], ndc[1], 1.0, 1.0])
    far = [c / far[3] for c in far[:3]]
    eye = probe["camera"]["eye"]
    d = [f - e for f, e in zip(far, eye)]
    n = math.sqrt(sum(c * c for c in d))
    return eye, [c / n for c in d]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(a, s):
    return [x * s for x in a]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def ray_box(origin, direction, box):
    """Distance along the ray to where it enters `box` (worldFromBox, rigid; size), or None."""
    m, size = box["worldFromBox"], box["size"]
    axes = [m[0:3], m[4:7], m[8:11]]  # columns: the box's axes in world space, unit length
    local_origin = [dot(sub(origin, m[12:15]), a) for a in axes]
    local_dir = [dot(direction, a) for a in axes]
    near, far = -math.inf, math.inf
    for o, d, half in zip(local_origin, local_dir, [s / 2 for s in size]):
        if abs(d) < 1e-12:
            if abs(o) > half:
                return None
            continue
        t1, t2 = (-half - o) / d, (half - o) / d
        near, far = max(near, min(t1, t2)), min(far, max(t1, t2))
    return near if near <= far and far > 0 else None


def pick(probe, x, y):
    """The joint whose box the ray through (x, y) enters first, and the world point it enters at."""
    origin, direction = ray(probe, x, y)
    hits = [(t, j["name"]) for j in probe["joints"] if j["box"] for t in [ray_box(origin, direction, j["box"])] if t]
    if not hits:
        return None, None
    t, name = min(hits)
    return name, add(origin, scale(direction, t))


def camera_forward(probe):
    vp = probe["viewport"]
    return ray(probe, vp["x"] + vp["width"] / 2 - 0.5, vp["y"] + vp["height"] / 2 - 0.5)[1]  # the view's centre


def on_plane(probe, x, y, point, normal):
    """Where the ray through (x, y) meets the plane through `point` facing `normal`."""
    origin, direction = ray(probe, x, y)
    t = dot(sub(point, origin), normal) / dot(direction, normal)
    return add(origin, scale(direction, t))


# ---- pose files ----

def pose_values(path):
    return read_json(path)["values"]


def changed(start, end):
    """Every (joint, dof, before, after) that differs between two saved poses."""
    out = []
    for j in sorted(set(start) | set(end)):
        a, b = start.get(j, {}), end.get(j, {})
        for d in sorted(set(a) | set(b)):
            if a.get(d) != b.get(d):
                out.append((j, d, a.get(d), b.get(d)))
    return out


# ---- the cases ----

def sync_lines(work, *names):
    """The script's side of Window.sync: for each name, wait for its flag, let two frames take
    the input sent before it, and save the pose as NAME.json."""
    return "".join(f"wait-file {work}/{n}.flag\nwait 2\nsave-pose {work}/{n}.json\n" for n in names)


def drag_lines(work, prefix=""):
    return sync_lines(work, prefix + "pressed", prefix + "held", prefix + "released")


def script(rig, work, body, setup=""):
    return f"""wait 2
open {rig}
camera {CAMERA}
{setup}
wait 3
save-pose {work}/start.json
probe {work}/probe.json
{body}
quit
"""


def ring_case(posekit, rig, display, work, dof_name):
    dof = f"upper_arm_l.{dof_name}"
    win = Window(posekit, display, work, script(rig, work, drag_lines(work) + f"probe {work}/end-probe.json",
                                                setup="select upper_arm_l"))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        if probe["window"]["pixelRatio"] != 1:
            log(f"note: pixel ratio {probe['window']['pixelRatio']}")
        centre = joint(probe, "upper_arm_l")["window"]
        if dof_name == "rz":
            # rz turns the arm (along +x) up towards +y. The ring faces the camera: grab it on
            # the arm's side (rightmost on screen) and drag it 40 px up.
            start = grab_point(probe, dof, lambda p: p[0])
            end = (start[0], start[1] - 40)
        else:
            # ry turns about +y, taking +z (the near side, lowest on screen from above) towards
            # +x (screen right from this camera). Grab the near side and drag it 40 px right.
            start = grab_point(probe, dof, lambda p: p[1])
            end = (start[0] + 40, start[1])
        log(f"{dof}: press at ({start[0]:.1f}, {start[1]:.1f}), ring centre ({centre[0]:.1f}, {centre[1]:.1f}), "
            f"drag to ({end[0]:.1f}, {end[1]:.1f})")
        win.drag(start, end, before_release=lambda: win.screenshot(f"ring-{dof_name}-before-release"))
        win.finish()
    finally:
        win.kill()

    start_values = pose_values(f"{work}/start.json")
    if changed(start_values, pose_values(f"{work}/pressed.json")):
        raise Fail(f"pressing on the ring alone changed {changed(start_values, pose_values(f'{work}/pressed.json'))}")
    diffs = changed(start_values, pose_values(f"{work}/released.json"))
    if [(j, d) for j, d, _, _ in diffs] != [("upper_arm_l", dof_name)]:
        raise Fail(f"dragging ring {dof} should change exactly {dof}; changed: {diffs}")
    held = changed(start_values, pose_values(f"{work}/held.json"))
    if held != diffs:
        raise Fail(f"the release should keep the value shown before it: held {held}, released {diffs}")
    _, _, before, after = diffs[0]
    turn = after - before
    # 40 px at the grab point of an 80 px ring: about atan(40 / 80) = 27 degrees on a ring that
    # faces the camera, 40 / 80 rad = 29 degrees along the tangent of one seen edge-on; either way,
    # perspective and the grab point's place on the ring keep it well within 8..50.
    if not 8 <= turn <= 50:
        raise Fail(f"{dof} turned by {turn:.2f} degrees for a 40 px drag; expected a positive 8..50")
    # The sign, from where the elbow went (FK of the saved pose, not the gizmo's maths).
    elbow0 = joint(probe, "elbow_l")["world"]
    elbow1 = joint(read_json(f"{work}/end-probe.json"), "elbow_l")["world"]
    if dof_name == "rz" and not elbow1[1] > elbow0[1] + 0.02:
        raise Fail(f"raising rz should lift the elbow: y {elbow0[1]:.4f} -> {elbow1[1]:.4f}")
    if dof_name == "ry" and not elbow1[2] < elbow0[2] - 0.02:
        raise Fail(f"raising ry should swing the elbow back (-z): z {elbow0[2]:.4f} -> {elbow1[2]:.4f}")
    log(f"ok: only {dof} changed, {before} -> {after} degrees; elbow {elbow0} -> {elbow1}")


def undo_case(posekit, rig, display, work):
    win = Window(posekit, display, work, script(rig, work, drag_lines(work) + sync_lines(work, "ctrl-z", "undone"),
                                                setup="select upper_arm_l"))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        start = grab_point(probe, "upper_arm_l.rz", lambda p: p[0])
        win.drag(start, (start[0], start[1] - 40))
        win.key("ctrl-z", "ctrl", "z")
        win.sync("undone")
        win.finish()
    finally:
        win.kill()
    start_values = pose_values(f"{work}/start.json")
    dragged = changed(start_values, pose_values(f"{work}/released.json"))
    if not dragged:
        raise Fail("the drag changed nothing, so undo has nothing to show")
    back = changed(start_values, pose_values(f"{work}/undone.json"))
    if back:
        raise Fail(f"after ctrl+z the pose should be the start pose exactly; differs in {back}")
    log(f"ok: the drag changed {dragged}; ctrl+z restored every value exactly")


def escape_case(posekit, rig, display, work):
    win = Window(posekit, display, work, script(rig, work, sync_lines(work, "pressed", "held", "escape", "released"),
                                                setup="select upper_arm_l"))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        start = grab_point(probe, "upper_arm_l.rz", lambda p: p[0])

        def escape_while_held():
            win.screenshot("escape-before-esc")
            win.key("escape", "Escape")

        win.drag(start, (start[0], start[1] - 40), before_release=escape_while_held)
        win.finish()
    finally:
        win.kill()
    start_values = pose_values(f"{work}/start.json")
    held = changed(start_values, pose_values(f"{work}/held.json"))
    if [(j, d) for j, d, _, _ in held] != [("upper_arm_l", "rz")]:
        raise Fail(f"mid-drag, exactly upper_arm_l.rz should have changed; changed: {held}")
    for name in ("escape", "released"):
        after = changed(start_values, pose_values(f"{work}/{name}.json"))
        if after:
            raise Fail(f"Esc during the drag should restore the values; at {name} the pose differs in {after}")
    log(f"ok: mid-drag {held}; with Esc down and after the release, every value is the start's")


def require_feature(posekit, work):
    """Skips unless the script language knows `pin` (the IK drag and pins land together)."""
    probe_script = os.path.join(work, "feature.txt")
    with open(probe_script, "w") as f:
        f.write("pin ankle_l\nquit\n")
    # Without a display the window cannot open, but the script is parsed before it would.
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env["POSEKIT_CONFIG_DIR"] = os.path.join(work, "feature-config")
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    run = subprocess.run([posekit, "--script", probe_script], env=env, capture_output=True, text=True, timeout=120)
    if 'unknown command "pin"' in run.stderr:
        raise Skip("the window has no IK drag or pins yet (`pin` is not a script command); "
                   "this case switches on when they land")


def box_local(world_from_box, point):
    """`point` (world) in the frame of a rigid column-major 4x4: R^T (point - t)."""
    m = world_from_box
    d = sub(point, m[12:15])
    return [sum(m[4 * c + r] * d[r] for r in range(3)) for c in range(3)]


def box_point(world_from_box, local):
    """A point of the frame of a rigid column-major 4x4, in the world: R local + t."""
    m = world_from_box
    return [sum(m[4 * c + r] * local[c] for c in range(3)) + m[12 + r] for r in range(3)]


def ik_case(posekit, rig, display, work):
    require_feature(posekit, work)
    win = Window(posekit, display, work, script(rig, work, drag_lines(work) + f"probe {work}/end-probe.json"))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        wrist = joint(probe, "wrist_l")
        # Press on the hand's box near the wrist: a third of the way from the wrist's pixel to the
        # hand tip's, and check (by a ray-box test here) that it is the hand's box we press.
        tip = joint(probe, "hand_tip_l")["window"]
        press = (wrist["window"][0] + (tip[0] - wrist["window"][0]) / 3, wrist["window"][1] + (tip[1] - wrist["window"][1]) / 3)
        grabbed_joint, grabbed = pick(probe, round(press[0]), round(press[1]))
        if grabbed_joint != "wrist_l":
            raise Fail(f"the press at {press} would grab {grabbed_joint}'s box, not wrist_l's")
        # Up and in towards the body: the T-pose arm is stretched, so outwards is out of reach.
        release = (round(press[0]) - 50, round(press[1]) - 60)
        win.drag((round(press[0]), round(press[1])), release, ctrl=True,
                 before_release=lambda: win.screenshot("ik-before-release"))
        win.finish()
    finally:
        win.kill()
    # The contract this checks: the grabbed point G (where the press's ray enters the wrist's box)
    # is the IK effector, a point fixed in the wrist's frame, and it ends on the camera-facing
    # plane through G under the release point. The box's frame rides with the wrist's, so G is
    # carried from the start frame to the end frame through the box's worldFromBox.
    forward = camera_forward(probe)
    target = on_plane(probe, release[0], release[1], grabbed, forward)
    end_wrist = joint(read_json(f"{work}/end-probe.json"), "wrist_l")
    carried = box_point(end_wrist["box"]["worldFromBox"], box_local(wrist["box"]["worldFromBox"], grabbed))
    miss = norm(sub(carried, target))
    pixel = wrist["metresPerPixel"]  # one window pixel at the wrist's depth
    if miss > pixel:
        raise Fail(f"the grabbed point ended {miss * 1000:.2f} mm from the dragged point, more than a pixel's worth "
                   f"({pixel * 1000:.2f} mm): at {carried}, expected {target}")
    log(f"ok: the grabbed point ended {miss * 1000:.2f} mm from the dragged point (a pixel is {pixel * 1000:.2f} mm there)")


def pin_case(posekit, rig, display, work):
    require_feature(posekit, work)
    # The foot is pinned as a user pins it: selected, then P.
    win = Window(posekit, display, work, script(rig, work, sync_lines(work, "pin") + f"probe {work}/pin-probe.json\n" +
                                                drag_lines(work) + f"probe {work}/end-probe.json", setup="select ankle_l"))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        if probe["pinned"]:
            raise Fail(f"joints are pinned before P: {probe['pinned']}")
        win.key("pin", "p")
        wait_for(f"{work}/pin-probe.json", win.process, "the probe after P")
        pinned = read_json(f"{work}/pin-probe.json")["pinned"]
        if pinned != ["ankle_l"]:
            raise Fail(f"P with ankle_l selected should pin ankle_l alone; pinned: {pinned}")
        hips = joint(probe, "hips")
        press = (round(hips["window"][0]), round(hips["window"][1]))
        grabbed_joint, _ = pick(probe, *press)
        if grabbed_joint != "hips":
            raise Fail(f"the press at {press} would grab {grabbed_joint}'s box, not the hips'")
        win.drag(press, (press[0] + 25, press[1] + 30), ctrl=True,
                 before_release=lambda: win.screenshot("pin-before-release"))
        win.finish()
    finally:
        win.kill()
    end = read_json(f"{work}/end-probe.json")
    hips_moved = norm(sub(joint(end, "hips")["world"], hips["world"]))
    if hips_moved < 10 * hips["metresPerPixel"]:
        raise Fail(f"the hips moved only {hips_moved * 1000:.2f} mm for a 39 px drag")
    foot0, foot1 = joint(probe, "ankle_l")["world"], joint(end, "ankle_l")["world"]
    slip = norm(sub(foot1, foot0))
    if slip > 1e-4:
        raise Fail(f"the pinned foot moved {slip * 1000:.3f} mm (allowed 0.1 mm): {foot0} -> {foot1}")
    log(f"ok: the hips moved {hips_moved * 1000:.1f} mm, the pinned foot {slip * 1000:.4f} mm")


def taps_case(posekit, rig, display, work):
    body = (f"set upper_arm_l.rz 30\nwait 2\nsave-pose {work}/set.json\n" + sync_lines(work, "ctrl-z") +
            "".join(f"frame {f}\nwait 1\nsave-pose {work}/at-{f}.json\n" + sync_lines(work, f"key-{f}") for f in (5, 10, 15)) +
            f"save-anim {work}/keys.json\n" + sync_lines(work, "rotate"))
    win = Window(posekit, display, work, script(rig, work, body, setup="select upper_arm_l"))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        wait_for(f"{work}/set.json", win.process, "the pose after set")
        win.tap("ctrl+z")
        win.sync("ctrl-z")
        for frame, key in ((5, "k"), (10, "i"), (15, "k")):
            wait_for(f"{work}/at-{frame}.json", win.process, f"the playhead at frame {frame}")
            win.tap(key)
            win.sync(f"key-{frame}")
        # R needs the cursor over the 3D view: low in its middle, between the feet.
        vp = probe["viewport"]
        win.move(vp["x"] + vp["width"] / 2, vp["y"] + vp["height"] * 0.9)
        # One xdotool call: the five taps mostly land between the same two frames.
        win.tap("r", "x", "3", "0", "Return")
        win.sync("rotate")
        win.finish()
    finally:
        win.kill()

    # Every check runs (a failure names each missed tap), the set's first: without it nothing is shown.
    start = pose_values(f"{work}/start.json")
    set_diff = changed(start, pose_values(f"{work}/set.json"))
    if [(j, d) for j, d, _, _ in set_diff] != [("upper_arm_l", "rz")]:
        raise Fail(f"`set upper_arm_l.rz 30` should change that DOF alone; changed: {set_diff}")
    missed = []
    undone = changed(start, pose_values(f"{work}/ctrl-z.json"))
    if undone:
        missed.append(f"an instant ctrl+z after the set should give back the start pose; differs in {undone}")

    channels = [c for c in read_json(f"{work}/keys.json")["channels"] if c["joint"] == "upper_arm_l"]
    if not channels:
        missed.append("the instant K / I / K taps keyed nothing on upper_arm_l")
    for c in channels:
        frames = [k["frame"] for k in c["keys"]]
        if frames != [5, 10, 15]:
            missed.append(f"upper_arm_l.{c['dof']} should have keys at frames 5, 10, 15 (K, I, K tapped there); has {frames}")

    before = pose_values(f"{work}/ctrl-z.json")  # R's check stands apart from ctrl+z's
    turned = changed(before, pose_values(f"{work}/rotate.json"))
    rx = pose_values(f"{work}/rotate.json").get("upper_arm_l", {}).get("rx", 0) - before.get("upper_arm_l", {}).get("rx", 0)
    if not turned or any(j != "upper_arm_l" for j, _, _, _ in turned) or abs(abs(rx) - 30) > 0.01:
        missed.append(f"R X 30 Enter tapped should turn upper_arm_l alone, 30 degrees about its own x (rx); "
                      f"rx moved {rx}; changed: {turned}")
    if missed:
        raise Fail("\n".join(missed))
    log(f"ok: ctrl+z undid the set; K / I / K keyed {[c['dof'] for c in channels]} at 5, 10, 15; R X 30 Enter: {turned}")


def resize_case(posekit, rig, display, work):
    # Up to DOUBLE_TRIES double-clicks, 230 ms apart: a frame under llvmpipe on a loaded machine
    # can take over 100 ms, and ImGui sees two instant clicks as a double-click only when a frame
    # between them sees the button up and they land in frames under 0.3 s apart.
    body = (drag_lines(work) + f"probe {work}/dragged.json\n" +
            "".join(sync_lines(work, f"double-{i}") + f"probe {work}/reset-{i}.json\n" for i in range(DOUBLE_TRIES)) +
            sync_lines(work, "pressed-2", "released-2") + f"probe {work}/dragged-2.json\n")
    win = Window(posekit, display, work, script(rig, work, body))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        bar = probe["panels"]["splitters"]["hierarchy"]
        centre = (bar["x"] + bar["width"] / 2, bar["y"] + bar["height"] / 2)
        log(f"hierarchy splitter at x {bar['x']}..{bar['x'] + bar['width']}; 3D view x {probe['viewport']['x']}")
        win.drag((round(centre[0]), round(centre[1])), (round(centre[0]) + 80, round(centre[1])),
                 before_release=lambda: win.screenshot("resize-dragged"))
        wait_for(f"{work}/dragged.json", win.process, "the probe after the drag")
        dragged = read_json(f"{work}/dragged.json")
        reset = None
        for i in range(DOUBLE_TRIES):
            if reset is None:
                moved = read_json(f"{work}/dragged.json" if i == 0 else f"{work}/reset-{i - 1}.json")["panels"]["splitters"]["hierarchy"]
                win.move(moved["x"] + moved["width"] / 2, centre[1])
                time.sleep(0.2)
                win.xdotool("click", "--repeat", 2, "--delay", 230, 1)
            win.sync(f"double-{i}")
            wait_for(f"{work}/reset-{i}.json", win.process, "the probe after the double-click")
            after = read_json(f"{work}/reset-{i}.json")
            if reset is None and after["panels"]["hierarchy"]["width"] != dragged["panels"]["hierarchy"]["width"]:
                reset = after
                log(f"the double-click took at try {i + 1}")
                win.screenshot("resize-reset")
        if reset is None:
            reset = read_json(f"{work}/reset-{DOUBLE_TRIES - 1}.json")
        # A second drag, 40 px left, that stays for the next window.
        win.move(*centre)
        win.xdotool("mousedown", 1)
        win.sync("pressed-2")
        for i in range(1, STEPS + 1):
            win.move(centre[0] - 40 * i / STEPS, centre[1])
            time.sleep(STEP_SECONDS)
        time.sleep(0.1)
        win.xdotool("mouseup", 1)
        win.sync("released-2")
        win.finish()
    finally:
        win.kill()
    dragged_2 = read_json(f"{work}/dragged-2.json")
    failures = []
    for name, after, dx in (("the drag", dragged, 80), ("the double-click", reset, 0), ("the second drag", dragged_2, -40)):
        vp0, vp1 = probe["viewport"], after["viewport"]
        if abs(vp1["x"] - vp0["x"] - dx) > 1 or abs(vp1["width"] - vp0["width"] + dx) > 1:
            failures.append(f"after {name} the 3D view should start {dx} px from {vp0['x']} with its right edge kept; "
                            f"it is at x {vp1['x']}, {vp1['width']} wide (was {vp0['width']})")
        if abs(after["panels"]["hierarchy"]["width"] - probe["panels"]["hierarchy"]["width"] - dx) > 1:
            failures.append(f"after {name} the hierarchy should be {dx} px wider than {probe['panels']['hierarchy']['width']}; "
                            f"it is {after['panels']['hierarchy']['width']}")
    with open(os.path.join(work, "config", "settings.ini")) as f:
        saved = [line.strip() for line in f if line.startswith("panel_hierarchy=")]
    expected_width = probe["panels"]["hierarchy"]["width"] - 40
    if len(saved) != 1 or abs(float(saved[0].split("=")[1]) - expected_width) > 1:
        failures.append(f"settings.ini should hold panel_hierarchy={expected_width:g}; has {saved}")
    if failures:
        raise Fail("\n".join(failures))

    # The next window opens with the saved width.
    os.remove(f"{work}/probe.json")
    win = Window(posekit, display, work, f"wait 2\nopen {rig}\nwait 3\nprobe {work}/probe.json\nquit\n")
    try:
        wait_for(f"{work}/probe.json", win.process, "the second window's probe")
        win.finish()
    finally:
        win.kill()
    again = read_json(f"{work}/probe.json")
    if abs(again["panels"]["hierarchy"]["width"] - expected_width) > 1 or abs(again["viewport"]["x"] - dragged_2["viewport"]["x"]) > 1:
        raise Fail(f"the next window should open with the hierarchy {expected_width:g} wide and the 3D view at x "
                   f"{dragged_2['viewport']['x']}; has {again['panels']['hierarchy']['width']} and {again['viewport']['x']}")
    log(f"ok: the 3D view moved 80 px with the drag ({probe['viewport']['x']} -> {dragged['viewport']['x']}), back with "
        f"the double-click, and the 40 px drag left is saved ({saved[0]}) and reopened")


def follow_case(posekit, rig, display, work):
    walk = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "real", "bvh",
                        "cmu_02_02_dazfriendly.bvh")
    text = (f"wait 2\nopen {walk}\ncamera {CAMERA}\nwait 3\nprobe {work}/probe.json\n" + sync_lines(work, "follow") +
            f"frame 290\nwait 2\nprobe {work}/followed.json\n" + sync_lines(work, "whole") +
            f"probe {work}/whole.json\nquit\n")
    win = Window(posekit, display, work, text)
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        vp = probe["viewport"]
        win.move(vp["x"] + vp["width"] / 2, vp["y"] + vp["height"] / 2)  # viewport keys: the cursor off the panels
        win.key("follow", "shift", "f")
        wait_for(f"{work}/followed.json", win.process, "the probe at frame 290")
        win.key("whole", "shift", "Home")
        win.finish()
    finally:
        win.kill()
    followed, whole = read_json(f"{work}/followed.json"), read_json(f"{work}/whole.json")
    start_root, followed_root = joint(probe, "hip"), joint(followed, "hip")
    walked = norm(sub(followed_root["world"], start_root["world"]))
    if walked < 2.0:
        raise Fail(f"the walk's root moved only {walked:.2f} m from frame 0 to 290; the case needs it to walk away")
    moved = norm(sub(followed_root["window"], start_root["window"]))
    if moved > 1.0:
        raise Fail(f"with Follow (shift+F) the root should stay on its window pixel; it moved {moved:.1f} px "
                   f"({start_root['window']} to {followed_root['window']})")

    def inside(j, p):
        v = p["viewport"]
        return v["x"] <= j["window"][0] <= v["x"] + v["width"] and v["y"] <= j["window"][1] <= v["y"] + v["height"]

    back = norm(sub(whole["camera"]["eye"], followed["camera"]["eye"]))
    if back < 0.5 or not inside(joint(whole, "hip"), whole):
        raise Fail(f"shift+Home (Frame whole animation) should move the camera ({back:.2f} m) and keep the root "
                   f"in the viewport (at {joint(whole, 'hip')['window']})")
    log(f"ok: the root walked {walked:.2f} m and stayed within {moved:.2f} px with Follow; "
        f"Frame whole animation moved the eye {back:.2f} m")


ALIGN_KEYS = (5, 12, 30)
PAN_PIXELS = 120


def axis_x(axis, frame):
    """Where the probed time axis puts `frame` (window x)."""
    return axis["x0"] + (frame - axis["f0"]) * (axis["x1"] - axis["x0"]) / (axis["f1"] - axis["f0"])


def check_aligned(axis, what):
    """Every key frame's mark sits at the same x in the ruler, the dope sheet and the curve view,
    within a pixel, and there the axis says; the playhead's line runs through all three at its
    frame's x. Returns the problems found."""
    problems = []
    for part in ("ruler", "dopeSheet", "curves"):
        if not axis[part]:
            return [f"{what}: the {part} is not shown"]
    for frame in ALIGN_KEYS:
        if not axis["f0"] <= frame <= axis["f1"]:
            continue
        expected = axis_x(axis, frame)
        for part in ("ruler", "dopeSheet", "curves"):
            xs = [x for f, x, *_ in axis[part]["keys"] if abs(f - frame) < 1e-6]
            if not xs:
                problems.append(f"{what}: the {part} drew no key mark at frame {frame}; it drew {axis[part]['keys']}")
            elif any(abs(x - expected) > 1.0 for x in xs):
                problems.append(f"{what}: the {part} drew frame {frame} at x {xs}, the axis puts it at {expected:.2f}")
    line = axis["playheadLine"]
    if not line:
        problems.append(f"{what}: no playhead line (playhead {axis['playhead']}, view {axis['f0']}..{axis['f1']})")
    else:
        if abs(line["x"] - axis_x(axis, axis["playhead"])) > 1.0:
            problems.append(f"{what}: the playhead line is at x {line['x']:.2f}, frame {axis['playhead']} is at "
                            f"{axis_x(axis, axis['playhead']):.2f}")
        if line["top"] > axis["ruler"]["top"] + 1 or line["bottom"] < axis["curves"]["bottom"] - 1:
            problems.append(f"{what}: the playhead line runs {line['top']}..{line['bottom']}, not from the ruler's top "
                            f"({axis['ruler']['top']}) to the curve view's bottom ({axis['curves']['bottom']})")
    return problems


def align_case(posekit, rig, display, work):
    setup = ("select upper_arm_l\ndope-sheet on\n" +
             "".join(f"frame {f}\nset upper_arm_l.rz {v}\nset upper_arm_l.rx {v / 2}\nkey\n"
                     for f, v in zip(ALIGN_KEYS, (10, 40, -20))) + "frame 20")
    body = (sync_lines(work, "clicked") + f"probe {work}/clicked.probe.json\n" +
            drag_lines(work) + f"probe {work}/dragged.probe.json\n" +
            sync_lines(work, "zoomed") + f"probe {work}/zoomed.probe.json\n" +
            drag_lines(work, "pan-") + f"probe {work}/panned.probe.json\n" +
            sync_lines(work, "home") + f"probe {work}/home.probe.json\n" +
            sync_lines(work, "close") + f"probe {work}/close.probe.json\n" +
            sync_lines(work, "jumped") + f"probe {work}/jumped.probe.json\n" + sync_lines(work, "end"))
    win = Window(posekit, display, work, script(rig, work, body, setup=setup))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        win.screenshot("align-start")
        axis = read_json(f"{work}/probe.json")["timeAxis"]
        problems = check_aligned(axis, "at the start")
        ruler_y = (axis["ruler"]["top"] + axis["ruler"]["bottom"]) / 2
        click_x = axis_x(axis, 27)
        win.move(click_x, ruler_y)
        win.xdotool("click", 1)
        win.sync("clicked")
        win.drag((click_x, ruler_y), (axis_x(axis, 8), ruler_y))
        # Zoom in two wheel notches with ctrl, about frame 12's key.
        zoom_x = axis_x(axis, 12)
        win.move(zoom_x, ruler_y)
        win.xdotool("keydown", "ctrl")
        win.xdotool("click", 4)
        win.xdotool("click", 4)
        win.xdotool("keyup", "ctrl")
        win.sync("zoomed")
        win.screenshot("align-zoomed")
        # Pan: a middle drag 120 px right over the dope sheet (its rows keep their place).
        wait_for(f"{work}/zoomed.probe.json", win.process, "the probe after the zoom")
        zoomed = read_json(f"{work}/zoomed.probe.json")["timeAxis"]
        dope_y = (zoomed["dopeSheet"]["top"] + zoomed["dopeSheet"]["bottom"]) / 2
        pan_x = axis_x(zoomed, 10)
        win.drag((pan_x, dope_y), (pan_x + PAN_PIXELS, dope_y), button=2, prefix="pan-")
        win.screenshot("align-panned")
        # Home over the ruler: the playback range again.
        win.move(axis_x(zoomed, 10), ruler_y)
        win.key("home", "Home")
        win.screenshot("align-home")
        # Zoom in close about frame 10 (ten notches: under 9 frames across), then shift+right
        # jumps to the last key, 30, out of that view: the view follows it.
        win.xdotool("keydown", "ctrl")
        for _ in range(10):
            win.xdotool("click", 4)
        win.xdotool("keyup", "ctrl")
        win.sync("close")
        win.key("jumped", "shift", "Right")
        win.screenshot("align-jumped")
        win.sync("end")
        win.finish()
    finally:
        win.kill()
    clicked = read_json(f"{work}/clicked.probe.json")["timeAxis"]
    if clicked["playhead"] != 27:
        problems.append(f"a click on the ruler at frame 27's x (x {click_x:.1f}) put the playhead at {clicked['playhead']}")
    problems += check_aligned(clicked, "after the click")
    dragged = read_json(f"{work}/dragged.probe.json")["timeAxis"]
    if dragged["playhead"] != 8:
        problems.append(f"a drag along the ruler to frame 8's x put the playhead at {dragged['playhead']}")
    zoomed = read_json(f"{work}/zoomed.probe.json")["timeAxis"]
    if not zoomed["f1"] - zoomed["f0"] < 0.9 * (axis["f1"] - axis["f0"]):
        problems.append(f"ctrl+wheel up over the ruler should zoom in: {axis['f0']}..{axis['f1']} -> "
                        f"{zoomed['f0']}..{zoomed['f1']}")
    if abs(axis_x(zoomed, 12) - zoom_x) > 1.0:
        problems.append(f"the zoom should keep frame 12 under the cursor (x {zoom_x:.1f}); it is at {axis_x(zoomed, 12):.1f}")
    problems += check_aligned(zoomed, "zoomed in")
    panned = read_json(f"{work}/panned.probe.json")["timeAxis"]
    # The frame under the press ends under the release: the view moved PAN_PIXELS worth of frames left.
    moved = (zoomed["f0"] - panned["f0"]) / (zoomed["f1"] - zoomed["f0"]) * (zoomed["x1"] - zoomed["x0"])
    if abs(moved - PAN_PIXELS) > 2.0 or abs((panned["f1"] - panned["f0"]) - (zoomed["f1"] - zoomed["f0"])) > 1e-6:
        problems.append(f"a {PAN_PIXELS} px middle drag should pan the view by as many pixels, keeping the zoom: "
                        f"{zoomed['f0']}..{zoomed['f1']} -> {panned['f0']}..{panned['f1']} ({moved:.2f} px)")
    problems += check_aligned(panned, "panned")
    home = read_json(f"{work}/home.probe.json")["timeAxis"]
    # The playback range is the new document's 0..48; Home shows it with a margin under 2 frames a side.
    if not (-2.0 < home["f0"] <= 0.0 and 48.0 <= home["f1"] < 50.0):
        problems.append(f"Home over the ruler should frame the playback range 0..48; it shows {home['f0']}..{home['f1']}")
    problems += check_aligned(home, "after Home")
    close = read_json(f"{work}/close.probe.json")["timeAxis"]
    jumped = read_json(f"{work}/jumped.probe.json")["timeAxis"]
    if not close["f1"] < 30:
        problems.append(f"ten ctrl+wheel notches about frame 10 should leave frame 30 out of view; it shows "
                        f"{close['f0']}..{close['f1']}")
    elif jumped["playhead"] != 30 or not jumped["f0"] <= 30 <= jumped["f1"]:
        problems.append(f"shift+right should jump to the last key, 30, and the view follow it: playhead "
                        f"{jumped['playhead']}, view {jumped['f0']}..{jumped['f1']}")
    elif abs((jumped["f1"] - jumped["f0"]) - (close["f1"] - close["f0"])) > 1e-6:
        problems.append(f"following the playhead should keep the zoom: {close['f0']}..{close['f1']} -> "
                        f"{jumped['f0']}..{jumped['f1']}")
    problems += check_aligned(jumped, "after the jump")
    if problems:
        raise Fail("\n".join(problems))
    log(f"ok: keys {ALIGN_KEYS} at the same x (within 1 px) in ruler, dope sheet and curve view, before and after a "
        f"zoom to {zoomed['f0']:.1f}..{zoomed['f1']:.1f}, a pan to {panned['f0']:.1f}..{panned['f1']:.1f} and Home "
        f"({home['f0']:.1f}..{home['f1']:.1f}); the ruler click went to 27, the drag to 8; the view followed a jump "
        f"to 30 ({jumped['f0']:.1f}..{jumped['f1']:.1f})")


def anim_frames(path, joint_name):
    """{dof: [(frame, value), ...]} of a saved animation's channels of one joint."""
    return {c["dof"]: [(k["frame"], k["value"]) for k in c["keys"]]
            for c in read_json(path)["channels"] if c["joint"] == joint_name}


def curves_case(posekit, rig, display, work):
    setup = ("select upper_arm_l\ndope-sheet on\n" +
             "".join(f"frame {f}\nset upper_arm_l.rz {v}\nset upper_arm_l.rx {v / 2}\nkey\n"
                     for f, v in zip(ALIGN_KEYS, (10, 40, -20))) + f"frame 20\nsave-anim {work}/keyed.anim.json")
    body = (drag_lines(work, "box-") + f"probe {work}/boxed.probe.json\n" + drag_lines(work) +
            f"save-anim {work}/moved.anim.json\n" + sync_lines(work, "deleted") + f"save-anim {work}/deleted.anim.json\n" +
            sync_lines(work, "undeleted") + f"save-anim {work}/undeleted.anim.json\n" +
            sync_lines(work, "undone") + f"save-anim {work}/undone.anim.json\n")
    win = Window(posekit, display, work, script(rig, work, body, setup=setup))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        axis = read_json(f"{work}/probe.json")["timeAxis"]
        curves = axis["curves"]
        if not curves:
            raise Fail("the curve view is not shown")
        at12 = [(x, y) for f, x, y, _ in curves["keys"] if f == 12]
        if len(at12) != 3:
            raise Fail(f"the curve view should draw upper_arm_l's rx, ry and rz keys at frame 12; it drew {curves['keys']}")
        # A box on empty space from between frames 8 and 9 to between 15 and 16, over the curves'
        # whole height: it holds the three keys at 12 and no others.
        top, bottom = curves["top"] + 10, curves["bottom"] - 10
        win.drag((axis_x(axis, 8.5), top), (axis_x(axis, 15.5), bottom), prefix="box-",
                 before_release=lambda: win.screenshot("curves-box"))
        wait_for(f"{work}/boxed.probe.json", win.process, "the probe after the box")
        boxed = read_json(f"{work}/boxed.probe.json")["timeAxis"]["curves"]["keys"]
        selected = sorted((f, round(y)) for f, _, y, on in boxed if on)
        if selected != sorted((12, round(y)) for _, y in at12):
            raise Fail(f"the box should select the three keys at frame 12 and no others; selected (frame, y) {selected}")
        win.screenshot("curves-boxed")
        # Drag one of them (the topmost) 3.3 frames right, level: whole frames, so all to 15.
        x, y = min(at12, key=lambda p: p[1])
        win.drag((round(x), round(y)), (round(x + axis_x(axis, 15.3) - axis_x(axis, 12)), round(y)),
                 before_release=lambda: win.screenshot("curves-drag"))
        win.screenshot("curves-moved")
        # Each save-anim line runs a frame after its sync's pose file appears: wait for the file
        # before the next key, or the key can land before the save (it did under ASan).
        wait_for(f"{work}/moved.anim.json", win.process, "the animation after the move")
        win.key("deleted", "Delete")  # the three moved keys are still selected, the mouse over the curves
        win.screenshot("curves-deleted")
        wait_for(f"{work}/deleted.anim.json", win.process, "the animation after Delete")
        win.key("undeleted", "ctrl", "z")
        wait_for(f"{work}/undeleted.anim.json", win.process, "the animation after the first ctrl+z")
        win.key("undone", "ctrl", "z")
        win.finish()
    finally:
        win.kill()
    keyed = anim_frames(f"{work}/keyed.anim.json", "upper_arm_l")
    moved = anim_frames(f"{work}/moved.anim.json", "upper_arm_l")
    deleted = anim_frames(f"{work}/deleted.anim.json", "upper_arm_l")
    undeleted = anim_frames(f"{work}/undeleted.anim.json", "upper_arm_l")
    undone = anim_frames(f"{work}/undone.anim.json", "upper_arm_l")
    if sorted(keyed) != ["rx", "ry", "rz"]:
        raise Fail(f"the setup should key upper_arm_l's rx, ry, rz; keyed {sorted(keyed)}")
    problems = []
    for dof, keys in keyed.items():
        expected = [(15 if f == 12 else f, v) for f, v in keys]
        if moved.get(dof) != expected:
            problems.append(f"upper_arm_l.{dof}: the key at 12 should move to 15 with its value, the others stay: "
                            f"expected {expected}, got {moved.get(dof)}")
        remaining = [(f, v) for f, v in keys if f != 12]
        if deleted.get(dof) != remaining:
            problems.append(f"upper_arm_l.{dof}: Delete should remove the selected key (moved to 15), the others stay: "
                            f"expected {remaining}, got {deleted.get(dof)}")
    if undeleted != moved:
        problems.append(f"one ctrl+z should undo the whole delete: moved {moved}, after undo {undeleted}")
    if undone != keyed:
        problems.append(f"a second ctrl+z should undo the whole move: keyed {keyed}, after undo {undone}")
    if problems:
        raise Fail("\n".join(problems))
    log("ok: the box selected rx, ry, rz at 12; the drag moved all three to 15 with their values; Delete removed them; "
        "ctrl+z brought them back, a second put them at 12")


CASES = {
    "ring-rz": lambda p, r, d, w: ring_case(p, r, d, w, "rz"),
    "ring-ry": lambda p, r, d, w: ring_case(p, r, d, w, "ry"),
    "undo": undo_case,
    "escape": escape_case,
    "ik": ik_case,
    "pin": pin_case,
    "taps": taps_case,
    "resize": resize_case,
    "follow": follow_case,
    "align": align_case,
    "curves": curves_case,
}


def run_case(label, run, posekit, rig, work_prefix, keep_work=False):
    """Runs `run(posekit, rig, display, work)` on its own Xvfb display, in a fresh work folder:
    0 when it passes (the folder removed, unless `keep_work`: then named, for its screenshots),
    1 on a Fail (the folder kept and named), SKIP (77) when Xvfb or xdotool is missing or the
    case skips. Every e2e test file's main() ends here."""
    for tool, package in (("Xvfb", "xvfb"), ("xdotool", "xdotool")):
        if shutil.which(tool) is None:
            print(f"{label}: SKIP: {tool} is not installed (scripts/setup installs {package})")
            return SKIP
    work = tempfile.mkdtemp(prefix=work_prefix)
    if keep_work:
        print(f"{label}: work directory {work}", flush=True)
    display = None
    try:
        display = Display()
        run(posekit, rig, display, work)
    except Skip as skip:
        print(f"{label}: SKIP: {skip}")
        shutil.rmtree(work)
        return SKIP
    except Fail as failure:
        print(f"{label}: FAIL: {failure}\n(files kept in {work})")
        return 1
    finally:
        if display:
            display.close()
    if keep_work:
        print(f"{label}: ok", flush=True)
    else:
        shutil.rmtree(work)
    return 0


def main():
    if len(sys.argv) != 4 or sys.argv[3] not in CASES:
        print(f"usage: e2e_mouse_test.py POSEKIT RIG CASE   (CASE: {', '.join(CASES)})")
        return 2
    posekit, rig, case = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    return run_case("e2e-mouse", CASES[case], posekit, rig, f"posekit_e2e_mouse_{case}_")


if __name__ == "__main__":
    sys.exit(main())
