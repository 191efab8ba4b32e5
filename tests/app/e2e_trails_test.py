#!/usr/bin/env python3
"""End-to-end: motion trails in the real window under its own Xvfb, with xdotool's keys and mouse.

The bundled human with the wave clip at frame 20, wrist_l selected, from e2e_mouse_test's fixed
camera. M (a real key press) turns View > Motion trails on: the probe's `trails` then covers frames
0..44 (+-24 frames, 1 s at 24 fps, clipped at 0) with key dots at the keys above the wrist
(0 12 18 24 30 36). A click on the key dot furthest from the wrist (outside the gizmo's rings)
moves the playhead to that dot's frame, and the selection stays (the click was the dot's, not a
box pick's). M again turns them off.

usage: e2e_trails_test.py POSEKIT RIG
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb or xdotool is missing.
POSEKIT_E2E_SCREENSHOTS=DIR saves the screen with the trails on into DIR (ImageMagick's `import`).
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import e2e_mouse_test as m  # noqa: E402  (Window, Display, sync_lines, ...)

WAVE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets", "anims", "wave.json")
EXPECTED_KEYS = [0, 12, 18, 24, 30, 36]


def run(posekit, rig, display, work):
    body = (m.sync_lines(work, "on") + f"probe {work}/on.probe.json\n" +
            m.sync_lines(work, "pressed", "clicked") + f"probe {work}/clicked.probe.json\n" +
            m.sync_lines(work, "off") + f"probe {work}/off.probe.json\n")
    setup = f"open-anim {os.path.abspath(WAVE)}\nframe 20\nselect wrist_l"
    win = m.Window(posekit, display, work, m.script(rig, work, body, setup=setup))
    try:
        m.wait_for(f"{work}/probe.json", win.process, "the probe")
        win.find()
        probe = m.read_json(f"{work}/probe.json")
        vp = probe["viewport"]
        win.move(vp["x"] + vp["width"] * 0.8, vp["y"] + vp["height"] * 0.8)  # viewport keys: the cursor off the panels
        win.key("on", "m")
        m.wait_for(f"{work}/on.probe.json", win.process, "the probe with trails on")
        on = m.read_json(f"{work}/on.probe.json")
        win.screenshot("trails-on")
        keys = on["trails"]["keys"]
        wrist = m.joint(on, "wrist_l")["window"]

        def inside(p, margin=30):
            return (vp["x"] + margin <= p[0] <= vp["x"] + vp["width"] - margin and
                    vp["y"] + margin <= p[1] <= vp["y"] + vp["height"] - margin)

        def alone(k):
            return all(math.dist(k["window"], o["window"]) > 10 for o in keys if o is not k)

        candidates = [k for k in keys if k["frame"] != 20 and inside(k["window"]) and alone(k)]
        if not candidates:
            raise m.Fail(f"no key dot to click, clear of the others and inside the viewport: {keys}")
        target = max(candidates, key=lambda k: math.dist(k["window"], wrist))
        if math.dist(target["window"], wrist) < 60:
            raise m.Fail(f"every key dot is within the gizmo's rings round the wrist ({wrist}): {keys}")
        win.move(*target["window"])
        win.xdotool("mousedown", 1)
        win.sync("pressed")
        win.xdotool("mouseup", 1)
        win.sync("clicked")
        win.key("off", "m")
        win.finish()
    finally:
        win.kill()

    clicked, off = m.read_json(f"{work}/clicked.probe.json"), m.read_json(f"{work}/off.probe.json")
    problems = []
    if probe["trails"]["on"] or probe["trails"]["keys"]:
        problems.append(f"trails should start off, with no key dots: {probe['trails']}")
    t = on["trails"]
    if not t["on"] or (t["first"], t["last"], t["count"]) != (0, 44, 1):
        problems.append(f"after M: one trail over frames 0..44 expected, got {t['on']}, {t['first']}..{t['last']}, {t['count']}")
    frames = sorted(k["frame"] for k in keys)
    if frames != EXPECTED_KEYS:
        problems.append(f"key dots at {EXPECTED_KEYS} expected, got {frames}")
    if clicked["timeAxis"]["playhead"] != target["frame"]:
        problems.append(f"a click on the key dot of frame {target['frame']} at {target['window']} should move the playhead "
                        f"there; it is at {clicked['timeAxis']['playhead']}")
    if clicked["selected"] != "wrist_l":
        problems.append(f"the click on the dot should not pick a box: the selection is {clicked['selected']}")
    if clicked["trails"]["first"] != max(0, target["frame"] - 24):
        problems.append(f"the trail should follow the playhead: it starts at {clicked['trails']['first']}")
    if off["trails"]["on"] or off["trails"]["keys"]:
        problems.append(f"M again should turn the trails off: {off['trails']}")
    if problems:
        raise m.Fail("\n".join(problems))
    m.log(f"ok: M turned trails on (frames 0..44, keys {frames}); a click on frame {target['frame']}'s dot moved the "
          f"playhead there; M turned them off")


def main():
    if len(sys.argv) != 3:
        print("usage: e2e_trails_test.py POSEKIT RIG")
        return 2
    return m.run_case("e2e trails", run, sys.argv[1], os.path.abspath(sys.argv[2]), "posekit_e2e_trails_")


if __name__ == "__main__":
    sys.exit(main())
