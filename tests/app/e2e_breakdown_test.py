#!/usr/bin/env python3
"""End-to-end: the joint panel's breakdown slider driven with the real mouse (xdotool) under Xvfb.

The script keys elbow_l at 40 deg (frame 0) and 100 deg (frame 20), puts the playhead at frame
10, turns auto-key on and waits for the mouse (the start-up and the Window helper are
e2e_mouse_test.py's). Then:
  1. a press at the slider's middle sets 50 % (the elbow halfway, 70 deg), a drag past its right
     end 150 % (the overshoot: 40 + 1.5 * 60 = 130 deg), live while the button is held; the
     release keys the elbow at frame 10 (auto-key), and one ctrl+z takes pose and key back;
  2. a drag held with Esc pressed puts the values back, and its release changes nothing.

usage: e2e_breakdown_test.py POSEKIT RIG
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb or xdotool is missing.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from e2e_mouse_test import (Fail, Window, drag_lines, pose_values, read_json, run_case,  # noqa: E402
                            script, sync_lines, wait_for)

SETUP = """select elbow_l
set elbow_l.angle 40
key
frame 20
set elbow_l.angle 100
key
frame 10
auto-key on"""


def log(message):
    print(f"e2e-breakdown: {message}", flush=True)


def elbow(path):
    return pose_values(path)["elbow_l"]["angle"]


def elbow_keys(path):
    for channel in read_json(path)["channels"]:
        if channel["joint"] == "elbow_l" and channel["dof"] == "angle":
            return [(k["frame"], k["value"]) for k in channel["keys"]]
    return []


def near(a, b, tolerance):
    return abs(a - b) <= tolerance


def keys_are(keys, expected):
    """The same frames, and values within a float's rounding of the degrees written."""
    return len(keys) == len(expected) and all(f == g and near(v, w, 1e-4) for (f, v), (g, w) in zip(keys, expected))


def run(posekit, rig, display, work):
    body = (drag_lines(work, "a-") + f"save-anim {work}/keyed.json\n" + sync_lines(work, "ctrl-z") +
            f"save-anim {work}/undone.json\n" + sync_lines(work, "e-pressed", "e-held", "escape", "e-released") +
            f"save-anim {work}/end.json\n")
    win = Window(posekit, display, work, script(rig, work, body, setup=SETUP))
    try:
        wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = read_json(f"{work}/probe.json")
        slider = probe.get("breakdown", {}).get("slider")
        if not slider:
            raise Fail(f"the probe shows no breakdown slider: {probe.get('breakdown')}")
        y = slider["y"] + slider["height"] / 2
        middle = (slider["x"] + slider["width"] / 2, y)
        win.drag(middle, (slider["x"] + slider["width"] + 40, y), prefix="a-")
        # The save-anim after a sync runs a frame after its pose file: wait for it before the next key.
        wait_for(f"{work}/keyed.json", win.process, "the animation after the drag")
        win.key("ctrl-z", "ctrl", "z")
        wait_for(f"{work}/undone.json", win.process, "the animation after ctrl+z")
        quarter = (slider["x"] + slider["width"] * 0.375, y)  # 25 % of -50 .. 150
        win.drag(quarter, (slider["x"] + slider["width"] * 0.875, y), prefix="e-",
                 before_release=lambda: win.key("escape", "Escape"))
        win.finish()
    finally:
        win.kill()

    start = elbow(f"{work}/start.json")
    if not near(start, 70, 1e-3):
        raise Fail(f"the elbow at frame 10 should sample the cubic halfway, 70 deg; it is {start}")
    pressed, held, released = (elbow(f"{work}/a-{n}.json") for n in ("pressed", "held", "released"))
    log(f"drag: pressed {pressed}, held {held}, released {released}")
    # The press lands at the slider's middle: 50 % within the slider grab's few pixels (2 % of 60 deg each way).
    if not near(pressed, 70, 2.5):
        raise Fail(f"a press at the middle of the slider should give 50 % (70 deg); the elbow is at {pressed}")
    if not near(held, 130, 1e-3):
        raise Fail(f"held past the slider's right end (150 %) the elbow should overshoot to 130 deg, live; it is {held}")
    if not near(released, 130, 1e-3):
        raise Fail(f"after the release the elbow should stay at 130 deg; it is {released}")
    keys = elbow_keys(f"{work}/keyed.json")
    if len(keys) != 3 or keys[1][0] != 10 or not near(keys[1][1], 130, 1e-3):
        raise Fail(f"auto-key should key the elbow at frame 10 to 130 deg: keys {keys}")
    undone = elbow(f"{work}/ctrl-z.json")
    if undone != start or not keys_are(elbow_keys(f"{work}/undone.json"), [(0, 40), (20, 100)]):
        raise Fail(f"one ctrl+z should take back the drag and its key: elbow {undone} (start {start}), "
                   f"keys {elbow_keys(f'{work}/undone.json')}")

    e_held, e_escaped, e_released = (elbow(f"{work}/{n}.json") for n in ("e-held", "escape", "e-released"))
    log(f"escape: held {e_held}, after Esc {e_escaped}, released {e_released}")
    if not near(e_held, 40 + 1.25 * 60, 2.5):  # 125 %, at 0.875 of the slider
        raise Fail(f"held at 125 % the elbow should be near 115 deg; it is {e_held}")
    if e_escaped != start or e_released != start:
        raise Fail(f"Esc should put the elbow back to {start} and the release keep it: {e_escaped}, {e_released}")
    if not keys_are(elbow_keys(f"{work}/end.json"), [(0, 40), (20, 100)]):
        raise Fail(f"a cancelled drag keys nothing: keys {elbow_keys(f'{work}/end.json')}")
    log("ok: the slider's press, overshoot, auto-key, undo and Esc all did what they should")


def main():
    if len(sys.argv) != 3:
        print("usage: e2e_breakdown_test.py POSEKIT RIG")
        return 2
    return run_case("e2e-breakdown", run, sys.argv[1], os.path.abspath(sys.argv[2]), "posekit_e2e_breakdown_")


if __name__ == "__main__":
    sys.exit(main())
