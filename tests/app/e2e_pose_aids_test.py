#!/usr/bin/env python3
"""End-to-end: the pose aids in the real window under Xvfb, driven by --script.

Randomize with a seed in the window gives the same pose as `posekit randomize` with that seed
and scope. With Ignore limits on, the elbow goes to 170 deg (its maximum is 150): the saved pose
keeps 170 and `posekit lint` reports it. The screenshot shows the hierarchy with its gimbal
meters, the upper arm near gimbal lock (its meter orange), the elbow's row in orange, and the
Joint panel's elbow slider in orange; the test finds those colours inside the panels' rectangles
and keeps the screenshot (hierarchy.png, in the work directory it prints) to look at.

usage: e2e_pose_aids_test.py POSEKIT RIG
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb cannot run here.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from png import read_png  # noqa: E402


def fail(message):
    print(f"e2e pose aids: FAIL: {message}")
    sys.exit(1)


def count_colour(rows, rect, scale, want, tolerance=12):
    """Pixels within `tolerance` per channel of RGB `want` inside window rectangle `rect`."""
    x0, y0 = int(rect["x"] * scale), int(rect["y"] * scale)
    x1, y1 = int((rect["x"] + rect["width"]) * scale), int((rect["y"] + rect["height"]) * scale)
    n = 0
    for y in range(max(0, y0), min(len(rows), y1)):
        row = rows[y]
        for x in range(max(0, x0), min(len(row) // 4, x1)):
            if all(abs(row[4 * x + c] - want[c]) <= tolerance for c in range(3)):
                n += 1
    return n


def main():
    posekit, rig = sys.argv[1], sys.argv[2]
    if shutil.which("xvfb-run") is None:
        print("e2e pose aids: SKIP: xvfb-run is not installed (scripts/setup installs xvfb)")
        return 77
    work = tempfile.mkdtemp(prefix="posekit_e2e_aids_")
    print(f"e2e pose aids: work directory {work}")
    script = os.path.join(work, "aids.txt")
    with open(script, "w") as f:
        f.write(f"""wait 2
open {rig}
save-pose {work}/base.json
select upper_arm_l
randomize 42 subtree
save-pose {work}/randomized.json
reset
set upper_arm_l.ry -85
set spine.ry 30
ignore-limits on
set elbow_l.angle 170
select elbow_l
wait 3
probe {work}/probe.json
screenshot {work}/hierarchy.png
save-pose {work}/outside.json
quit
""")
    env = dict(os.environ, POSEKIT_CONFIG_DIR=os.path.join(work, "config"))
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", posekit, "--script", script],
                         env=env, capture_output=True, text=True, timeout=300)
    if "Xvfb failed" in run.stderr or "xvfb-run: error" in run.stderr:
        print(f"e2e pose aids: SKIP: Xvfb cannot run here:\n{run.stderr}")
        return 77
    if run.returncode != 0:
        fail(f"posekit --script exited {run.returncode}\n{run.stdout}\n{run.stderr}")

    # The window's Randomize and the command line agree, byte for byte.
    cli_out = os.path.join(work, "cli.json")
    cli = subprocess.run([posekit, "randomize", rig, "--seed", "42", "--joint", "upper_arm_l", "--subtree",
                          "--pose", os.path.join(work, "base.json"), "--pose-out", cli_out],
                         capture_output=True, text=True, timeout=60)
    if cli.returncode != 0:
        fail(f"posekit randomize exited {cli.returncode}: {cli.stderr}")
    with open(cli_out) as a, open(os.path.join(work, "randomized.json")) as b:
        cli_text, window_text = a.read(), b.read()
    if cli_text != window_text:
        fail(f"the window's randomize 42 subtree differs from posekit randomize:\n{window_text}\n---\n{cli_text}")
    randomized = json.loads(window_text)["values"]
    base = json.loads(open(os.path.join(work, "base.json")).read())["values"]
    if randomized["upper_arm_l"] == base.get("upper_arm_l") or randomized.get("spine") != base.get("spine"):
        fail(f"randomize 42 subtree should change upper_arm_l and leave the spine: {randomized}")

    # Ignore limits: the saved pose keeps 170 deg, and lint reports it.
    outside = json.loads(open(os.path.join(work, "outside.json")).read())["values"]
    if outside["elbow_l"]["angle"] != 170 or outside["upper_arm_l"]["ry"] != -85:
        fail(f"the saved pose should hold elbow_l.angle 170 and upper_arm_l.ry -85: {outside}")
    lint = subprocess.run([posekit, "lint", rig, "--pose", os.path.join(work, "outside.json")],
                          capture_output=True, text=True, timeout=60)
    if lint.returncode != 1 or "elbow_l.angle: error:" not in lint.stdout or "upper_arm_l" not in lint.stdout:
        fail(f"lint should report the elbow outside its limits and the arm near gimbal lock (exit 1):\n{lint.stdout}{lint.stderr}")

    # The colours: the meters' orange (255, 190, 50) and the warning text (255, 191, 51) in the
    # hierarchy, the out-of-limits slider frame (115, 71, 13) in the Joint panel.
    probe = json.loads(open(os.path.join(work, "probe.json")).read())
    scale = probe.get("framebufferScale", 1.0) if isinstance(probe.get("framebufferScale"), (int, float)) else 1.0
    _, _, rows = read_png(os.path.join(work, "hierarchy.png"))
    hierarchy, joint = probe["panels"]["hierarchy"], probe["panels"]["joint"]
    orange = count_colour(rows, hierarchy, scale, (255, 190, 50))
    meter_blue = count_colour(rows, hierarchy, scale, (120, 170, 220), tolerance=4)
    slider = count_colour(rows, joint, scale, (115, 71, 13), tolerance=6)
    print(f"e2e pose aids: hierarchy orange {orange} px, meter blue {meter_blue} px, joint slider {slider} px")
    if orange < 40:
        fail(f"the hierarchy shows {orange} orange pixels: no warning meter or highlighted row")
    if meter_blue < 10:
        fail(f"the hierarchy shows {meter_blue} pixels of the meters' fill: no gimbal meters")
    if slider < 200:
        fail(f"the Joint panel shows {slider} pixels of the out-of-limits slider colour")
    print("e2e pose aids: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
