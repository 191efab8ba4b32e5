#!/usr/bin/env python3
"""End-to-end: the Poses panel in the real window under Xvfb, clicked with xdotool.

The window opens with the Poses panel shown (settings.ini's [pose_library] block), makes the
bundled poses' thumbnails with its own GL context (cached as PNGs in CONFIG/thumbnails), and a
real left click on the "reaching" thumbnail applies that pose: the pose the window then saves
holds reaching.json's values and every other DOF at its default. A screenshot of the window
(poses.png in the work directory it prints) is kept to look at.

usage: e2e_pose_library_test.py POSEKIT RIG POSES_DIR
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb or xdotool is missing.
"""

import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from e2e_mouse_test import Fail, Window, read_json, run_case, wait_for  # noqa: E402


def log(message):
    print(f"e2e pose library: {message}", flush=True)


def check_pose(saved, expected):
    """Every DOF of the saved pose equals the pose file's value, or 0 (the human's defaults) where
    the file lists none."""
    problems = []
    for joint, dofs in saved.items():
        for dof, value in dofs.items():
            want = expected.get(joint, {}).get(dof, 0.0)
            if abs(value - want) > 1e-3:
                problems.append(f"{joint}.{dof} is {value}, the pose has {want}")
    return problems


def run(posekit, rig, poses, display, work):
    config = os.path.join(work, "config")
    os.makedirs(config)
    with open(os.path.join(config, "settings.ini"), "w") as f:
        f.write("[pose_library]\npose_library_show=1\npose_library_blend=1\n")
    window = Window(posekit, display, work, f"""wait 2
open {rig}
camera 35,15,4.5
wait 40
save-pose {work}/before.json
probe {work}/probe.json
wait-file {work}/clicked.flag
wait 3
save-pose {work}/applied.json
screenshot {work}/poses.png
quit
""")
    try:
        wait_for(os.path.join(work, "probe.json"), window.process, "the probe")
        probe = read_json(os.path.join(work, "probe.json"))
        tiles = probe.get("pose_tiles", {})
        log(f"tiles: {sorted(tiles)}")
        if sorted(tiles) != ["a-pose", "reaching", "sitting", "t-pose", "walk-contact"]:
            raise Fail(f"the Poses panel should show the five bundled poses, shows {sorted(tiles)}")
        tile = tiles["reaching"]
        window.find()
        window.move(tile["x"] + tile["width"] / 2, tile["y"] + tile["height"] / 2)
        window.xdotool("click", 1)
        with open(os.path.join(work, "clicked.flag"), "w") as f:
            f.write("go\n")
        window.finish()
    finally:
        window.kill()

    before = read_json(os.path.join(work, "before.json"))["values"]
    applied = read_json(os.path.join(work, "applied.json"))["values"]
    expected = read_json(os.path.join(poses, "reaching.json"))["values"]
    if check_pose(before, {}):
        raise Fail("the pose before the click should be the rest pose")
    problems = check_pose(applied, expected)
    if problems:
        raise Fail("the click did not apply reaching.json:\n  " + "\n  ".join(problems))
    # The thumbnails the window made, cached for the read-only bundled folder in CONFIG/thumbnails.
    cached = sorted(os.path.basename(p).split(".")[0] for p in glob.glob(os.path.join(config, "thumbnails", "*.png")))
    if cached != ["a-pose", "reaching", "sitting", "t-pose", "walk-contact"]:
        raise Fail(f"CONFIG/thumbnails should hold one PNG per bundled pose, holds {cached}")
    log(f"the screenshot: {work}/poses.png")


def main():
    posekit, rig, poses = sys.argv[1], sys.argv[2], sys.argv[3]
    return run_case("e2e pose library", lambda posekit_, rig_, display, work: run(posekit_, rig_, poses, display, work),
                    posekit, rig, "posekit_e2e_library_", keep_work=True)


if __name__ == "__main__":
    sys.exit(main())
