#!/usr/bin/env python3
"""End-to-end: multi-select with the real mouse and keyboard (xdotool) in the posekit window
under its own Xvfb, sharing e2e_mouse_test.py's start-up code (Display, Window, the probe's
geometry).

The script opens the bundled human, looks from a fixed camera, selects knee_l, and after each
signal writes a probe (which joints are selected, where every joint is on the screen). The test:
  1. ctrl+clicks elbow_l's box: while the button is held nothing changes; released, elbow_l joins
     the selection and is the active joint;
  2. ctrl+clicks it again: it leaves, knee_l is active again;
  3. presses B and drags a box round the left arm's joints: exactly the joints whose origins
     the probe puts inside the box are selected (a plain box replaces the selection), and the
     active one has DOFs;
  4. presses B and ctrl-drags a box round the right leg: those joints are added, the active
     joint stays;
  5. presses K: every selected joint with DOFs is keyed (the saved animation's channels).
Screenshots of each step go to POSEKIT_E2E_SCREENSHOTS (when set; ImageMagick's `import`).

usage: e2e_multiselect_test.py POSEKIT RIG
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb or xdotool is missing.
"""

import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import e2e_mouse_test as m  # noqa: E402


def probe_lines(work, *names):
    """The script's side of sync: for each name, wait for its flag, let two frames take the input
    sent before it, write the probe as NAME-probe.json, then the pose as NAME.json (sync waits for it)."""
    return "".join(f"wait-file {work}/{n}.flag\nwait 2\nprobe {work}/{n}-probe.json\nsave-pose {work}/{n}.json\n"
                   for n in names)


def selection(work, name):
    probe = m.read_json(f"{work}/{name}-probe.json")
    return probe["selected"], sorted(probe["selection"])


def box_point(probe, name, child):
    """A window pixel whose pick is joint `name`'s box: searched outwards from between its origin
    and its child's (the middle of its bone, where its box is)."""
    a, b = m.joint(probe, name)["window"], m.joint(probe, child)["window"]
    cx, cy = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
    for r in range(0, 30):
        for dx in range(-r, r + 1):
            for dy in (-r, r) if abs(dx) != r else range(-r, r + 1):
                if m.pick(probe, cx + dx, cy + dy)[0] == name:
                    return cx + dx, cy + dy
    raise m.Fail(f"no pixel near ({cx:.0f}, {cy:.0f}) picks {name}'s box")


def inside(probe, lo, hi):
    return sorted(j["name"] for j in probe["joints"]
                  if lo[0] <= j["window"][0] <= hi[0] and lo[1] <= j["window"][1] <= hi[1])


def around(probe, names, margin=8):
    xs = [m.joint(probe, n)["window"][0] for n in names]
    ys = [m.joint(probe, n)["window"][1] for n in names]
    return (min(xs) - margin, min(ys) - margin), (max(xs) + margin, max(ys) + margin)


def box_drag(win, lo, hi, name, ctrl=False):
    """B, then a left press at `lo` (synced) and a drag to `hi` in small steps; ctrl held through it when asked."""
    win.key(name + "-armed", "b")
    if ctrl:
        win.xdotool("keydown", "ctrl")
    win.move(*lo)
    win.xdotool("mousedown", 1)
    win.sync(name + "-pressed")  # the press seen where it happened, before the cursor moves on
    for i in range(1, m.STEPS + 1):
        t = i / m.STEPS
        win.move(lo[0] + t * (hi[0] - lo[0]), lo[1] + t * (hi[1] - lo[1]))
        time.sleep(m.STEP_SECONDS)
    win.sync(name + "-held")
    win.screenshot(f"multiselect-{name}-held")
    win.xdotool("mouseup", 1)
    win.sync(name)
    if ctrl:
        win.xdotool("keyup", "ctrl")
    win.screenshot(f"multiselect-{name}")


def ctrl_click(win, point, name):
    """Ctrl held, the button down (sync NAME-down: the window has seen both), up, ctrl up."""
    win.move(*point)
    win.xdotool("keydown", "ctrl")
    win.xdotool("mousedown", 1)
    win.sync(name + "-down")
    win.xdotool("mouseup", 1)
    win.sync(name)
    win.xdotool("keyup", "ctrl")
    win.screenshot(f"multiselect-{name}")


def run(posekit, rig, display, work):
    steps = ["ctrl1-down", "ctrl1", "ctrl2-down", "ctrl2", "arm-armed", "arm-pressed", "arm-held", "arm", "leg-armed", "leg-pressed", "leg-held", "leg", "keyed"]
    body = probe_lines(work, *steps) + f"save-anim {work}/keyed.posekit-anim.json\n"
    win = m.Window(posekit, display, work, m.script(rig, work, body, setup="select knee_l"))
    try:
        m.wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = m.read_json(f"{work}/probe.json")
        if probe["selected"] != "knee_l":
            raise m.Fail(f"the script selected knee_l, the probe says {probe['selected']}")

        ctrl_click(win, box_point(probe, "elbow_l", "forearm_twist_l"), "ctrl1")
        ctrl_click(win, box_point(probe, "elbow_l", "forearm_twist_l"), "ctrl2")

        arm = ["upper_arm_l", "elbow_l", "forearm_twist_l", "wrist_l", "hand_tip_l"]
        arm_lo, arm_hi = around(probe, arm)
        box_drag(win, arm_lo, arm_hi, "arm")
        leg = ["thigh_r", "knee_r", "ankle_r", "toe_r"]
        leg_lo, leg_hi = around(probe, leg)
        box_drag(win, leg_lo, leg_hi, "leg", ctrl=True)
        win.key("keyed", "k")
        win.finish()
    finally:
        win.kill()

    start = m.read_json(f"{work}/probe.json")
    checks = []
    got = selection(work, "ctrl1-down")
    checks.append(("a held ctrl+press changes nothing yet (no IK drag selecting elbow_l alone)", got == ("knee_l", ["knee_l"]), got))
    got = selection(work, "ctrl1")
    checks.append(("ctrl+click adds elbow_l and makes it active", got == ("elbow_l", ["elbow_l", "knee_l"]), got))
    got = selection(work, "ctrl2")
    checks.append(("a second ctrl+click takes it out; knee_l active again", got == ("knee_l", ["knee_l"]), got))
    in_arm = inside(start, arm_lo, arm_hi)
    got = selection(work, "arm")
    checks.append((f"box select takes the joints inside the box ({in_arm}), replacing the selection",
                   got[1] == in_arm and set(arm) <= set(in_arm) and "knee_l" not in got[1], got))
    with open(rig) as f:
        fixed = {j["name"] for j in json.load(f)["joints"] if j["type"] == "fixed"}
    checks.append(("the box's active joint has DOFs (not a fixed tip)", got[0] not in fixed and got[0] in got[1], got[0]))
    arm_active = got[0]
    in_leg = inside(start, leg_lo, leg_hi)
    got = selection(work, "leg")
    checks.append((f"ctrl+box adds {in_leg}", got[1] == sorted(set(in_arm) | set(in_leg)) and set(leg) <= set(in_leg), got))
    checks.append(("ctrl+box keeps the active joint", got[0] == arm_active, got[0]))
    if m.changed(m.pose_values(f"{work}/start.json"), m.pose_values(f"{work}/leg.json")):
        checks.append(("clicks and boxes change no value", False, m.changed(m.pose_values(f"{work}/start.json"),
                                                                              m.pose_values(f"{work}/leg.json"))))
    with open(f"{work}/keyed.posekit-anim.json") as f:
        anim = json.load(f)
    keyed = sorted({c["joint"] for c in anim.get("channels", [])})
    movable = sorted(n for n in got[1] if n not in fixed)  # fixed joints have nothing to key
    checks.append((f"K keys every selected joint with DOFs ({movable})", keyed == movable, keyed))
    failed = [c for c in checks if not c[1]]
    for what, ok, value in checks:
        m.log(f"{'ok' if ok else 'FAIL'}: {what}: {value}")
    if failed:
        raise m.Fail("; ".join(f"{what}: got {value}" for what, _, value in failed))


def main():
    if len(sys.argv) != 3:
        print("usage: e2e_multiselect_test.py POSEKIT RIG")
        return 2
    return m.run_case("e2e-multiselect", run, sys.argv[1], os.path.abspath(sys.argv[2]), "posekit_e2e_multiselect_")


if __name__ == "__main__":
    sys.exit(main())
