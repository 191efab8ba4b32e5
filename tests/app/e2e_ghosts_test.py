#!/usr/bin/env python3
"""End-to-end: the onion skin in the real window under Xvfb, turned on with its key.

The window opens the human with the wave clip at frame 8 (the left arm rising), seen from the
front, and saves a screenshot of the 3D view and its ID pass. The test then presses O (xdotool,
as a user would) and the window saves both again. Checked:
  - the view changed, in warm (before the playhead) and cool (after) tints, and where the left
    arm moves: on the figure's left (the image's right of the hips), near the left shoulder;
  - the ID pass (what a click picks) is unchanged: ghosts are never pickable;
  - a click on a pixel only a ghost covers selects nothing (the click lands on empty space);
  - settings.ini keeps the onion skin on after quitting.
The screenshots stay in the work directory it prints (off.png, on.png) to look at.

usage: e2e_ghosts_test.py POSEKIT RIG WAVE_ANIM
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb or xdotool is missing.
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
from e2e_mouse_test import Fail, Window, joint, read_json, run_case, wait_for  # noqa: E402
from png import read_png  # noqa: E402


def log(message):
    print(f"e2e ghosts: {message}", flush=True)


def pixel(rows, x, y):
    row = rows[y]
    return row[4 * x], row[4 * x + 1], row[4 * x + 2]


def run(posekit, rig, wave, display, work):
    script = f"""wait 2
open {rig}
open-anim {wave}
camera front
frame 8
select-none
wait 3
probe {work}/probe.json
screenshot-viewport {work}/off.png
id-pass {work}/ids-off.png
wait-file {work}/on.flag
wait 2
save-pose {work}/on.json
screenshot-viewport {work}/on.png
id-pass {work}/ids-on.png
wait-file {work}/clicked.flag
wait 2
save-pose {work}/clicked.json
probe {work}/end-probe.json
quit
"""
    win = Window(posekit, display, work, script)
    try:
        wait_for(f"{work}/ids-off.png", win.process, "the first screenshots")
        win.find()
        win.key("on", "o")  # O held down while the window takes it
        wait_for(f"{work}/ids-on.png", win.process, "the screenshots with ghosts")
        probe = read_json(f"{work}/probe.json")
        vp = probe["viewport"]
        ratio = probe["window"]["pixelRatio"]
        w, h, off = read_png(f"{work}/off.png")
        w2, h2, on = read_png(f"{work}/on.png")
        if (w, h) != (w2, h2):
            raise Fail(f"the screenshots differ in size: {w}x{h}, {w2}x{h2}")
        _, _, ids_off = read_png(f"{work}/ids-off.png")
        _, _, ids_on = read_png(f"{work}/ids-on.png")
        if ids_off != ids_on:
            raise Fail("the ID pass changed with the ghosts on: ghosts must never be picked")

        # Window pixels to screenshot pixels (the screenshot starts at the viewport's corner).
        def to_image(p):
            return (p[0] - vp["x"]) * ratio, (p[1] - vp["y"]) * ratio

        hips_x = to_image(joint(probe, "hips")["window"])[0]
        left = to_image(joint(probe, "upper_arm_l")["window"])
        right = to_image(joint(probe, "upper_arm_r")["window"])
        warm = cool = changed = on_left_arm_side = 0
        ghost_only = None
        sum_x = sum_y = 0.0
        for y in range(h):
            for x in range(w):
                a, b = pixel(off, x, y), pixel(on, x, y)
                if sum(abs(p - q) for p, q in zip(a, b)) < 24:
                    continue
                changed += 1
                sum_x += x
                sum_y += y
                if b[0] > b[2] + 20:
                    warm += 1
                if b[2] > b[0] + 20:
                    cool += 1
                if (x > hips_x) == (left[0] > hips_x):
                    on_left_arm_side += 1
                if ghost_only is None and ids_on[y][4 * x:4 * x + 3] == b"\0\0\0" and 20 < x < w - 20 and 20 < y < h - 20:
                    ghost_only = (x, y)
        log(f"{changed} px changed: {warm} warm, {cool} cool, {on_left_arm_side} on the left arm's side of the hips")
        if changed < 300 or warm < 100 or cool < 100:
            raise Fail(f"O should show warm and cool ghosts: {changed} px changed, {warm} warm, {cool} cool")
        if on_left_arm_side < 0.9 * changed:
            raise Fail(f"only {on_left_arm_side} of {changed} changed pixels lie on the left arm's side")
        centre = (sum_x / changed, sum_y / changed)
        d_left = ((centre[0] - left[0]) ** 2 + (centre[1] - left[1]) ** 2) ** 0.5
        d_right = ((centre[0] - right[0]) ** 2 + (centre[1] - right[1]) ** 2) ** 0.5
        log(f"changes centred at ({centre[0]:.0f}, {centre[1]:.0f}); left shoulder {d_left:.0f} px away, right {d_right:.0f} px")
        if d_left > d_right:
            raise Fail("the changes centre nearer the right shoulder than the left")
        if ghost_only is None:
            raise Fail("no pixel shows a ghost alone (outside the figure's ID pass)")

        # A click there lands on empty space: nothing gets selected.
        win.move(ghost_only[0] / ratio + vp["x"], ghost_only[1] / ratio + vp["y"])
        win.xdotool("click", "1")
        win.sync("clicked")
        win.finish()
    finally:
        win.kill()
    end = read_json(f"{work}/end-probe.json")
    if end["selected"] is not None:
        raise Fail(f"a click on a ghost selected {end['selected']}")
    if read_json(f"{work}/clicked.json") != read_json(f"{work}/on.json"):
        raise Fail("the click on a ghost changed the pose")
    with open(os.path.join(work, "config", "settings.ini")) as f:
        settings = f.read()
    if "onion_skin=1" not in settings:
        raise Fail(f"settings.ini should keep the onion skin on:\n{settings}")


def main():
    if len(sys.argv) != 4:
        print("usage: e2e_ghosts_test.py POSEKIT RIG WAVE_ANIM")
        return 2
    wave = os.path.abspath(sys.argv[3])
    return run_case("e2e ghosts", lambda posekit, rig, display, work: run(posekit, rig, wave, display, work),
                    sys.argv[1], os.path.abspath(sys.argv[2]), "posekit_e2e_ghosts_", keep_work=True)


if __name__ == "__main__":
    sys.exit(main())
