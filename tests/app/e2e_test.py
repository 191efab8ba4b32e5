#!/usr/bin/env python3
"""End-to-end: the real posekit window under Xvfb, driven by --script.

Second part: keys set in the window (elbow at frames 0 and 24), saved as an animation, rendered
headless at frame 12, agree with the window's own view of frame 12.

It raises the left arm and bends the elbow in the app, takes screenshots from the window's own
framebuffer and an ID pass of its viewport, saves the pose, and quits. Then `posekit render`
draws the same pose headless through OSMesa with the same camera, and the two ID passes must
agree: the posed arm is where the offscreen renderer puts it.

usage: e2e_test.py POSEKIT RIG
Exits 0 on success, 1 on a failed check, 77 (CTest's skip) when Xvfb cannot run here.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from png import pick_ids, read_png  # noqa: E402

CAMERA = "35,15,4.5"


def fail(message):
    print(f"e2e: FAIL: {message}")
    sys.exit(1)


def centroid(ids, target):
    xs = ys = n = 0
    for y, row in enumerate(ids):
        for x, value in enumerate(row):
            if value == target:
                xs, ys, n = xs + x, ys + y, n + 1
    return (xs / n, ys / n, n) if n else (None, None, 0)


def main():
    posekit, rig = sys.argv[1], sys.argv[2]
    if shutil.which("xvfb-run") is None:
        print("e2e: SKIP: xvfb-run is not installed (scripts/setup installs xvfb)")
        return 77
    work = tempfile.mkdtemp(prefix="posekit_e2e_")
    script = os.path.join(work, "pose-arm.txt")
    with open(script, "w") as f:
        f.write(f"""# raise the left arm, bend the elbow, look from three-quarter
wait 2
open {rig}
select upper_arm_l
set upper_arm_l.rz 60
set elbow_l.angle 45
camera {CAMERA}
wait 2
screenshot {work}/window.png
screenshot-viewport {work}/viewport.png
id-pass {work}/app_ids.png
save-pose {work}/pose.json
quit
""")
    env = dict(os.environ, POSEKIT_CONFIG_DIR=os.path.join(work, "config"))
    # Under AddressSanitizer, Mesa's GLX driver (loaded and unloaded with dlopen) leaks a few
    # bytes that LeakSanitizer can no longer attribute; our own code's leaks are checked by the
    # unit tests, so the window process runs without leak detection.
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", posekit, "--script", script],
                         env=env, capture_output=True, text=True, timeout=300)
    if "Xvfb failed" in run.stderr or "xvfb-run: error" in run.stderr:
        print(f"e2e: SKIP: Xvfb cannot run here:\n{run.stderr}")
        return 77
    if run.returncode != 0:
        fail(f"posekit --script exited {run.returncode}\n{run.stdout}\n{run.stderr}")

    with open(os.path.join(work, "pose.json")) as f:
        pose = json.load(f)
    if pose["values"]["upper_arm_l"]["rz"] != 60 or pose["values"]["elbow_l"]["angle"] != 45:
        fail(f"the saved pose does not hold the scripted values: {pose['values']['upper_arm_l']}, {pose['values']['elbow_l']}")

    window_w, window_h, _ = read_png(os.path.join(work, "window.png"))
    width, height, shaded = read_png(os.path.join(work, "viewport.png"))
    if not (0 < width < window_w and 0 < height < window_h):
        fail(f"viewport {width}x{height} should sit inside the window {window_w}x{window_h}")

    # The same pose and camera through OSMesa, as an ID pass of the viewport's size.
    cli_ids_path = os.path.join(work, "cli_ids.png")
    render = subprocess.run([posekit, "render", rig, "--pose", os.path.join(work, "pose.json"), "--camera", CAMERA,
                             "--size", f"{width}x{height}", "--ids", "--out", cli_ids_path],
                            capture_output=True, text=True, timeout=120)
    if render.returncode != 0:
        fail(f"posekit render exited {render.returncode}: {render.stderr}")

    fk = json.loads(subprocess.run([posekit, "fk", rig], capture_output=True, text=True, check=True).stdout)
    arm_id = [j["name"] for j in fk["joints"]].index("upper_arm_l") + 1

    aw, ah, app_ids = pick_ids(os.path.join(work, "app_ids.png"))
    cw, ch, cli_ids = pick_ids(cli_ids_path)
    if (aw, ah) != (cw, ch):
        fail(f"ID pass sizes differ: app {aw}x{ah}, offscreen {cw}x{ch}")
    same = sum(a == c for ra, rc in zip(app_ids, cli_ids) for a, c in zip(ra, rc))
    share = same / (aw * ah)
    # Both are exact ID passes of one scene; only rasterization of edge pixels may differ.
    if share < 0.995:
        fail(f"only {share:.2%} of ID-pass pixels agree between the window and the offscreen render (want 99.5%)")

    ax, ay, an = centroid(app_ids, arm_id)
    cx, cy, cn = centroid(cli_ids, arm_id)
    if an < 50 or cn < 50:
        fail(f"the left upper arm covers too few pixels to judge: app {an}, offscreen {cn}")
    if abs(ax - cx) > 1.0 or abs(ay - cy) > 1.0:
        fail(f"the left upper arm is at ({ax:.1f}, {ay:.1f}) in the window but ({cx:.1f}, {cy:.1f}) offscreen")

    # In the shaded screenshot the selected arm is drawn in the selection colour (orange).
    r, g, b = shaded[int(ay)][4 * int(ax):4 * int(ax) + 3]
    if not (r > 1.5 * b and r > g):
        fail(f"the selected arm's pixel at ({int(ax)}, {int(ay)}) is {r, g, b}, not the orange selection colour")

    print(f"e2e: ok: {share:.2%} of ID pixels agree; upper_arm_l at ({ax:.1f}, {ay:.1f}) in both "
          f"({an} px); window {window_w}x{window_h}, viewport {width}x{height}")

    # Keyframing in the window: key the elbow at 0 and 24, look at frame 12, save the animation;
    # the offscreen render of that animation at frame 12 must show the same figure.
    script = os.path.join(work, "key-elbow.txt")
    with open(script, "w") as f:
        f.write(f"""wait 2
select elbow_l
frame 0
set elbow_l.angle 10
key
frame 24
set elbow_l.angle 120
key
frame 12
camera {CAMERA}
wait 2
id-pass {work}/app_anim_ids.png
save-anim {work}/anim.json
quit
""")
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", posekit, "--script", script],
                         env=env, capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        fail(f"posekit --script (keyframing) exited {run.returncode}\n{run.stdout}\n{run.stderr}")
    with open(os.path.join(work, "anim.json")) as f:
        anim = json.load(f)
    keys = [(k["frame"], k["value"]) for c in anim["channels"] if c["joint"] == "elbow_l" for k in c["keys"]]
    if keys != [(0, 10), (24, 120)]:
        fail(f"the saved animation's elbow_l keys are {keys}, expected [(0, 10), (24, 120)]")
    aw, ah, _ = read_png(os.path.join(work, "app_anim_ids.png"))
    cli_anim_ids = os.path.join(work, "cli_anim_ids.png")
    render = subprocess.run([posekit, "render", rig, "--anim", os.path.join(work, "anim.json"), "--frame", "12",
                             "--camera", CAMERA, "--size", f"{aw}x{ah}", "--ids", "--out", cli_anim_ids],
                            capture_output=True, text=True, timeout=120)
    if render.returncode != 0:
        fail(f"posekit render --anim exited {render.returncode}: {render.stderr}")
    _, _, app_anim = pick_ids(os.path.join(work, "app_anim_ids.png"))
    _, _, cli_anim = pick_ids(cli_anim_ids)
    same = sum(a == c for ra, rc in zip(app_anim, cli_anim) for a, c in zip(ra, rc)) / (aw * ah)
    if same < 0.995:
        fail(f"frame 12 of the keyed animation: only {same:.2%} of ID pixels agree between window and offscreen")
    print(f"e2e: ok: keyed in the window, frame 12 agrees with posekit render --anim on {same:.2%} of pixels")

    # File > Import a BVH clip (made here from the bundled wave), then File > Export it as BVH and
    # PNG: the BVH must be what the command line's import + export writes, byte for byte, and the
    # PNG the 3D view's size with the figure in it.
    wave = os.path.join(os.path.dirname(rig), "..", "anims", "wave.json")
    clip = os.path.join(work, "clip.bvh")
    for args in (["export", rig, "--anim", wave, "--out", clip],
                 ["import", clip, "--rig-out", os.path.join(work, "clip.rig.json"), "--anim-out", os.path.join(work, "clip.anim.json")],
                 ["export", os.path.join(work, "clip.rig.json"), "--anim", os.path.join(work, "clip.anim.json"), "--out", os.path.join(work, "cli.bvh")]):
        run = subprocess.run([posekit] + args, capture_output=True, text=True, timeout=120)
        if run.returncode != 0:
            fail(f"posekit {' '.join(args)} exited {run.returncode}: {run.stderr}")
    script = os.path.join(work, "import-export.txt")
    with open(script, "w") as f:
        f.write(f"""wait 2
open {clip}
frame 10
camera {CAMERA}
wait 2
export {work}/app.bvh
export {work}/app.png
wait 2
screenshot-viewport {work}/import_viewport.png
quit
""")
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", posekit, "--script", script],
                         env=env, capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        fail(f"posekit --script (import, export) exited {run.returncode}\n{run.stdout}\n{run.stderr}")
    with open(os.path.join(work, "app.bvh"), "rb") as a, open(os.path.join(work, "cli.bvh"), "rb") as c:
        if a.read() != c.read():
            fail("File > Export BVH of the imported clip differs from posekit import + export")
    pw, ph, png = read_png(os.path.join(work, "app.png"))
    vw, vh, _ = read_png(os.path.join(work, "import_viewport.png"))
    if (pw, ph) != (vw, vh):
        fail(f"the exported PNG is {pw}x{ph}, the 3D view {vw}x{vh}")
    # The same frame drawn by `posekit render` (OSMesa): the two renderers share one code path, so
    # the pictures agree closely (multisampling may differ along edges).
    cli_png = os.path.join(work, "cli_frame10.png")
    render = subprocess.run([posekit, "render", os.path.join(work, "clip.rig.json"), "--anim", os.path.join(work, "clip.anim.json"),
                             "--frame", "10", "--camera", CAMERA, "--size", f"{pw}x{ph}", "--out", cli_png],
                            capture_output=True, text=True, timeout=120)
    if render.returncode != 0:
        fail(f"posekit render of the imported clip exited {render.returncode}: {render.stderr}")
    _, _, ref = read_png(cli_png)
    differing = sum(max(abs(a - b) for a, b in zip(r1[x * 4:x * 4 + 3], r2[x * 4:x * 4 + 3])) > 24
                    for r1, r2 in zip(png, ref) for x in range(pw))
    if differing > 0.01 * pw * ph:
        fail(f"the exported PNG differs from posekit render of the same frame in {differing} of {pw * ph} pixels")
    print(f"e2e: ok: a BVH opened in the window exports byte for byte as the command line does; "
          f"PNG {pw}x{ph}, {differing} pixels off posekit render")
    check_walk_grid(posekit, env, work)
    shutil.rmtree(work)
    return 0


def differing_pixels(a, b, width, limit):
    """Pixels where some RGB channel differs by more than `limit`."""
    return sum(max(abs(p - q) for p, q in zip(r1[x * 4:x * 4 + 3], r2[x * 4:x * 4 + 3])) > limit
               for r1, r2 in zip(a, b) for x in range(width))


def check_walk_grid(posekit, env, work):
    """The CMU walk (centimetres, auto scale) at frame 250, metres from the origin: the window's
    PNG export and `posekit render` of the same frame draw the same grid, sized to the figure and
    centred under its root (and the grid is a real share of the picture, so the check sees it)."""
    walk = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "real", "bvh",
                        "cmu_02_02_dazfriendly.bvh")
    rig, anim = os.path.join(work, "walk.rig.json"), os.path.join(work, "walk.anim.json")
    run = subprocess.run([posekit, "import", walk, "--scale", "auto", "--rig-out", rig, "--anim-out", anim],
                         capture_output=True, text=True, timeout=120)
    if run.returncode != 0:
        fail(f"posekit import --scale auto of the walk exited {run.returncode}: {run.stderr}")
    script = os.path.join(work, "walk-grid.txt")
    with open(script, "w") as f:
        f.write(f"""wait 2
open {walk}
frame 250
camera {CAMERA}
wait 2
export {work}/walk.png
wait 2
quit
""")
    run = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1600x900x24", posekit, "--script", script],
                         env=env, capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        fail(f"posekit --script (walk grid) exited {run.returncode}\n{run.stdout}\n{run.stderr}")
    pw, ph, app = read_png(os.path.join(work, "walk.png"))
    pictures = {}
    for name, extra in (("grid", []), ("bare", ["--no-grid"])):
        out = os.path.join(work, f"walk-cli-{name}.png")
        render = subprocess.run([posekit, "render", rig, "--anim", anim, "--frame", "250", "--camera", CAMERA,
                                 "--size", f"{pw}x{ph}", "--out", out] + extra,
                                capture_output=True, text=True, timeout=120)
        if render.returncode != 0:
            fail(f"posekit render of the walk exited {render.returncode}: {render.stderr}")
        pictures[name] = read_png(out)[2]
    grid_share = differing_pixels(pictures["grid"], pictures["bare"], pw, 8) / (pw * ph)
    off = differing_pixels(app, pictures["grid"], pw, 8)
    if grid_share < 0.02:
        fail(f"the grid changes only {grid_share:.2%} of posekit render's picture of the walk (want 2%)")
    if off > 0.001 * pw * ph:
        fail(f"the window's PNG of the walk at frame 250 differs from posekit render in {off} of {pw * ph} pixels")
    print(f"e2e: ok: the walk at frame 250, window and posekit render: {off} pixels differ; "
          f"the grid is {grid_share:.2%} of the picture")


if __name__ == "__main__":
    sys.exit(main())
