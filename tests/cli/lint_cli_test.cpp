// posekit lint, run in-process on files the test writes: each row plants one problem in a pose or
// animation for a small rig whose geometry is simple enough to work out by hand (the numbers in
// the expected lines are), and the bundled assets lint clean.
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace {

const std::string kAssets = std::string(POSEKIT_SOURCE_DIR) + "/assets/";

// base: a 1 x 0.2 x 1 slab at the origin. post: a revolute joint about y at the slab's top, its
// box a 1 m column; collar, a fixed joint at the column's top (y = 1.1) without a box. arm:
// revolute about z at the collar, its box 1.2 m along x, 0.1 thick: at -90 deg it hangs straight
// down to y = -0.1, 0.2 m into the slab (three links from the base: checked), more than half its
// 0.1 m thickness. wrist: spherical XYZ at the arm's end, slider: prismatic; both without a box.
// At rest nothing touches and nothing is near gimbal lock.
std::string lintbotRig(const std::string& postAxis = "[0, 1, 0]", const std::string& extraJoints = "") {
  return R"({"format": "posekit-rig", "version": 1, "name": "lintbot", "units": {"length": "m", "angle": "deg"}, "up": "y",
  "joints": [
    {"name": "base", "parent": null, "type": "fixed", "proxy": {"center": [0, 0, 0], "size": [1, 0.2, 1]}},
    {"name": "post", "parent": "base", "type": "revolute", "axis": )" + postAxis + R"(, "offset": {"translation": [0, 0.1, 0]},
     "dofs": [{"name": "angle", "min": -120, "max": 120, "default": 0}], "proxy": {"center": [0, 0.5, 0], "size": [0.2, 1, 0.2]}},
    {"name": "collar", "parent": "post", "type": "fixed", "offset": {"translation": [0, 1, 0]}, "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}},
    {"name": "arm", "parent": "collar", "type": "revolute", "axis": [0, 0, 1],
     "dofs": [{"name": "angle", "min": -100, "max": 100, "default": 0}], "proxy": {"center": [0.6, 0, 0], "size": [1.2, 0.1, 0.1]}},
    {"name": "wrist", "parent": "arm", "type": "spherical", "order": "XYZ", "offset": {"translation": [1.2, 0, 0]},
     "dofs": [{"name": "rx", "min": -180, "max": 180, "default": 0}, {"name": "ry", "min": -180, "max": 180, "default": 0},
              {"name": "rz", "min": -180, "max": 180, "default": 0}], "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}},
    {"name": "slider", "parent": "base", "type": "prismatic", "axis": [0, 1, 0], "offset": {"translation": [0.4, 0.1, 0.4]},
     "dofs": [{"name": "distance", "min": 0, "max": 0.5, "default": 0}], "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}})" +
         extraJoints + R"(
  ]})";
}

std::string pose(const std::string& values) {
  return R"({"format": "posekit-pose", "version": 1, "rig": "lintbot", "values": )" + values + "}";
}

std::string anim(const std::string& channels, const std::string& header = R"("fps": 24, "start": 0, "end": 10)") {
  return R"({"format": "posekit-anim", "version": 1, "rig": "lintbot", )" + header + R"(, "channels": )" + channels + "}";
}

std::string postKeys(const std::string& keys) { return R"([{"joint": "post", "dof": "angle", "keys": )" + keys + "}]"; }

enum class Kind { None, Pose, Anim };

struct Row {
  const char* name;
  Kind kind;
  std::string file;
  std::string expected;  // stdout: the lines, each ending in \n
  int code;
  std::string rig = lintbotRig();
};

// A ball joint with a 30 deg swing cone about its bone (y) and +-20 deg of twist.
const std::string kConeRig = lintbotRig("[0, 1, 0]", R"(,
    {"name": "ball", "parent": "base", "type": "spherical", "order": "XYZ", "offset": {"translation": [-0.4, 0.1, 0]},
     "dofs": [{"name": "rx", "default": 0}, {"name": "ry", "default": 0}, {"name": "rz", "default": 0}],
     "swing": {"axis": [0, 1, 0], "limits": [30, 30]}, "twist": [-20, 20], "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}})");

const char* kNull = "null is not a number (JSON writers put null for NaN and infinities)";

std::vector<Row> rows() {
  return {
      {"rest pose: clean", Kind::None, "", "", 0},
      {"a pose within everything: clean", Kind::Pose, pose(R"({"post": {"angle": 120}, "arm": {"angle": -45}, "wrist": {"ry": 84}})"), "", 0},
      {"pose above a maximum", Kind::Pose, pose(R"({"post": {"angle": 130}})"),
       "post.angle: error: 130 deg is above the maximum 120 deg\n", 1},
      {"pose below a minimum, in metres", Kind::Pose, pose(R"({"slider": {"distance": -0.1}})"),
       "slider.distance: error: -0.1 m is below the minimum 0 m\n", 1},
      {"pose value null (JSON's NaN)", Kind::Pose, pose(R"({"post": {"angle": null}})"),
       std::string("post.angle: error: ") + kNull + "\n", 1},
      {"pose value beyond float", Kind::Pose, pose(R"({"slider": {"distance": 1e39}})"),
       "slider.distance: error: 1e+39 m is beyond the range of a float\n", 1},
      {"pose angle beyond the readers' bound", Kind::Pose, pose(R"({"post": {"angle": 3.1e38}})"),
       "post.angle: error: 3.1e+38 deg is beyond the range of a float\n", 1},
      {"pose near gimbal lock", Kind::Pose, pose(R"({"wrist": {"ry": 88}})"),
       "wrist.ry: warning: 88 deg is 2 deg from gimbal lock at +-90 deg (order XYZ: rx and rz turn about nearly one axis)\n", 0},
      {"pose near gimbal lock below", Kind::Pose, pose(R"({"wrist": {"ry": -87}})"),
       "wrist.ry: warning: -87 deg is 3 deg from gimbal lock at +-90 deg (order XYZ: rx and rz turn about nearly one axis)\n", 0},
      {"pose with the arm down into the base", Kind::Pose, pose(R"({"arm": {"angle": -90}})"),
       "base: warning: its box runs 200 mm into the box of arm\n", 0},
      {"animation key above a maximum", Kind::Anim,
       anim(postKeys(R"([{"frame": 0, "value": 0}, {"frame": 5, "value": 130}, {"frame": 10, "value": 0}])")),
       "post.angle frame 5: error: key value 130 deg is above the maximum 120 deg\n", 1},
      {"frames between two bad keys are the keys' doing", Kind::Anim,
       anim(postKeys(R"([{"frame": 0, "value": 150}, {"frame": 10, "value": 150}])")),
       "post.angle frame 0: error: key value 150 deg is above the maximum 120 deg\n"
       "post.angle frame 10: error: key value 150 deg is above the maximum 120 deg\n",
       1},
      // Control points (0, 0), (5, 200), (5, 200), (10, 0): value 600 u (1 - u) deg at frame
      // 15 u (1 - u) + 10 u^3, so 150 at frame 5, 138 at frames 4 and 6, 117 at 3 and 7.
      {"a Bezier overshoot between good keys", Kind::Anim,
       anim(postKeys(R"([{"frame": 0, "value": 0, "interp": "bezier", "out": [5, 200]}, {"frame": 10, "value": 0, "in": [-5, 200]}])")),
       "post.angle frame 5: error: sampled value 150 deg is above the maximum 120 deg between keys (frames 4 to 6)\n", 1},
      {"a sampled curve's samples past a limit are one run, not a line per frame", Kind::Anim,
       anim(R"([{"joint": "post", "dof": "angle", "sample_start": 0, "samples": [0, 100, 125, 140, 130, 110, 90, 121, 0, 0, 0]}])"),
       "post.angle frame 3: error: sample 140 deg is above the maximum 120 deg (frames 2 to 4)\n"
       "post.angle frame 7: error: sample 121 deg is above the maximum 120 deg\n",
       1},
      {"animation key value null", Kind::Anim,
       anim(postKeys(R"([{"frame": 0, "value": 0}, {"frame": 5, "value": null}, {"frame": 10, "value": 0}])")),
       std::string("post.angle frame 5: error: key value ") + kNull + "\n", 1},
      {"animation key frame null", Kind::Anim,
       anim(postKeys(R"([{"frame": 0, "value": 0}, {"frame": null, "value": 10}])")),
       std::string("post.angle: error: keys[1].frame: ") + kNull + "\n", 1},
      {"animation handle beyond float", Kind::Anim,
       anim(postKeys(R"([{"frame": 0, "value": 0, "interp": "bezier", "out": [1, 1e39]}, {"frame": 10, "value": 0}])")),
       "post.angle frame 0: error: the out handle's value offset 1e+39 deg is beyond the range of a float\n", 1},
      {"fps below 1", Kind::Anim, anim(postKeys(R"([{"frame": 0, "value": 0}])"), R"("fps": 0.5, "start": 0, "end": 10)"),
       "fps: warning: 0.5 fps is below 1 frame a second\n", 0},
      {"fps above 1000", Kind::Anim, anim(postKeys(R"([{"frame": 0, "value": 0}])"), R"("fps": 2000, "start": 0, "end": 10)"),
       "fps: warning: 2000 fps is above 1000 frames a second\n", 0},
      {"one frame", Kind::Anim, anim(postKeys(R"([{"frame": 0, "value": 0}])"), R"("fps": 24, "start": 0, "end": 0)"),
       "range: warning: start and end are both frame 0: the animation is one frame\n", 0},
      {"start between frames", Kind::Anim, anim(postKeys(R"([{"frame": 1, "value": 0}])"), R"("fps": 24, "start": 0.5, "end": 10.5)"),
       "range: warning: start 0.5 is not a whole frame: exports write frames 0.5, 1.5, ...\n", 0},
      {"a range of part of a frame", Kind::Anim, anim(postKeys(R"([{"frame": 1, "value": 0}])"), R"("fps": 24, "start": 0, "end": 10.5)"),
       "range: warning: frames 0 to 10.5 are not a whole number of frames apart: exports stop at frame 10\n", 0},
      {"key after the end", Kind::Anim, anim(postKeys(R"([{"frame": 0, "value": 0}, {"frame": 12, "value": 10}])")),
       "post.angle frame 12: warning: key outside the range 0 to 10 (only the range plays and exports)\n", 0},
      // ry = 80 + 2 f deg: within 5 deg of 90 for frames 3 to 7, exactly 90 at frame 5.
      {"gimbal lock over frames", Kind::Anim,
       anim(R"([{"joint": "wrist", "dof": "ry", "keys": [{"frame": 0, "value": 80}, {"frame": 10, "value": 100}]}])"),
       "wrist.ry frame 5: warning: 90 deg is 0 deg from gimbal lock at +-90 deg (order XYZ: rx and rz turn about nearly one "
       "axis) (frames 3 to 7)\n",
       0},
      {"the arm held down for frames 4 to 6", Kind::Anim,
       anim(R"([{"joint": "arm", "dof": "angle", "keys": [{"frame": 0, "value": 0, "interp": "step"},
                {"frame": 4, "value": -90, "interp": "step"}, {"frame": 7, "value": 0}]}])"),
       "base frame 4: warning: its box runs 200 mm into the box of arm (frames 4 to 6)\n", 0},
      {"pose with a ball joint tipped out of its swing cone", Kind::Pose, pose(R"({"ball": {"rx": 50}})"),
       "ball: error: outside its swing cone or twist range\n", 1, kConeRig},
      {"pose with a ball joint inside its cone", Kind::Pose, pose(R"({"ball": {"rx": 20, "ry": 10}})"), "", 0, kConeRig},
      // rx 5.5 deg a frame: past the 30 deg cone from frame 6 (33 deg) on, worst at 10 (55 deg).
      {"a ball joint swung out of its cone for frames 6 to 10", Kind::Anim,
       anim(R"([{"joint": "ball", "dof": "rx", "keys": [{"frame": 0, "value": 0}, {"frame": 10, "value": 55}]}])"),
       "ball frame 10: error: outside its swing cone or twist range (frames 6 to 10)\n", 1, kConeRig},
      {"rig: a rest rotation BVH bakes in", Kind::None, "",
       "tip: warning: BVH export: no rest rotations in BVH; the rest rotation (0, 0, 90 deg, XYZ) is baked into its "
       "rotation channels, which then are not its DOF values\n",
       0,
       lintbotRig("[0, 1, 0]", R"(,
    {"name": "tip", "parent": "wrist", "type": "fixed", "offset": {"rotation": [0, 0, 90]}, "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}})")},
      {"rig: a revolute axis off x, y and z", Kind::None, "",
       "post: warning: BVH export: BVH turns about x, y and z only; the angle about the axis (0.6, 0.8, 0) is written as "
       "three rotation channels\n",
       0, lintbotRig("[0.6, 0.8, 0]")},
      {"rig: whitespace in names", Kind::None, "",
       "my tip: warning: BVH export: no whitespace in BVH names; written as \"my_tip\"\n"
       "my_tip: warning: BVH export: written as \"my_tip\", the name of joint my tip too\n",
       0,
       lintbotRig("[0, 1, 0]", R"(,
    {"name": "my tip", "parent": "wrist", "type": "fixed", "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}},
    {"name": "my_tip", "parent": "wrist", "type": "fixed", "proxy": {"center": [0, 0, 0], "size": [0, 0, 0]}})")},
  };
}

}  // namespace

TEST_CASE("lint: each planted problem is one exact line, errors exit 1 and warnings alone exit 0") {
  for (const Row& row : rows()) {
    const std::string name = row.name;
    CAPTURE(name);
    const test::TempDir dir("posekit-lint");
    std::vector<std::string> args = {"lint", dir.write("rig.json", row.rig)};
    if (row.kind == Kind::Pose) args.insert(args.end(), {"--pose", dir.write("pose.json", row.file)});
    if (row.kind == Kind::Anim) args.insert(args.end(), {"--anim", dir.write("anim.json", row.file)});
    const auto r = test::runCli(args);
    CAPTURE(r.err);
    CHECK(r.out == row.expected);
    CHECK(r.code == row.code);
  }
}

TEST_CASE("lint: the bundled rigs, poses and animation are clean") {
  const std::string human = kAssets + "rigs/human.json";
  std::vector<std::vector<std::string>> runs = {{"lint", human}, {"lint", human, "--anim", kAssets + "anims/wave.json"}};
  for (const char* p : {"t-pose", "a-pose", "walk-contact", "sitting", "reaching"}) {
    runs.push_back({"lint", human, "--pose", kAssets + "poses/" + p + ".json"});
  }
  for (const auto& args : runs) {
    CAPTURE(args.back());
    const auto r = test::runCli(args);
    CHECK(r.out == "");
    CHECK(r.err == "no problems\n");
    CHECK(r.code == 0);
  }
  // The robot arm's elbow and tool frames are turned at rest (URDF style), which BVH cannot say:
  // the two warnings are right, and nothing else is wrong with it.
  const auto r = test::runCli({"lint", kAssets + "rigs/robot_arm.json"});
  CHECK(r.out ==
        "elbow_pitch: warning: BVH export: no rest rotations in BVH; the rest rotation (90, 0, 0 deg, XYZ) is baked into "
        "its rotation channels, which then are not its DOF values\n"
        "tool_tip: warning: BVH export: no rest rotations in BVH; the rest rotation (-90, 0, 0 deg, XYZ) is baked into "
        "its rotation channels, which then are not its DOF values\n");
  CHECK(r.err == "0 errors, 2 warnings\n");
  CHECK(r.code == 0);
}

TEST_CASE("lint: bad files and command lines") {
  const test::TempDir dir("posekit-lint");
  const std::string rig = dir.write("rig.json", lintbotRig());
  const std::string posePath = dir.write("pose.json", pose(R"({"nope": {"angle": 1}})"));
  const auto r = test::runCli({"lint", rig, "--pose", posePath});
  CHECK(r.code == 1);
  CHECK(r.out == "");
  // The reader's own error: line 1, the column of the key "nope" (1-based).
  const std::string text = pose(R"({"nope": {"angle": 1}})");
  CHECK(r.err == posePath + ":1:" + std::to_string(text.find("\"nope\"") + 1) + ": values.nope: unknown joint \"nope\"\n");

  const auto both = test::runCli({"lint", rig, "--pose", posePath, "--anim", posePath});
  CHECK(both.code == 2);
  CHECK(both.err == "posekit lint: --pose and --anim cannot be combined\nusage: posekit lint RIG [--pose POSE | --anim ANIM]\n");
  const auto missing = test::runCli({"lint"});
  CHECK(missing.code == 2);
  CHECK(missing.err == "posekit lint: missing RIG\nusage: posekit lint RIG [--pose POSE | --anim ANIM]\n");
}
