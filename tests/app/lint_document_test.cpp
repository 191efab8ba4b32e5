// File > Lint in the session layer: the open document's problems, and "go to" one.
#include <string>

#include <doctest/doctest.h>

#include "editor/lint_document.hpp"
#include "support/human_session.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

TEST_CASE("lint document: the pose's problem, and go to selects its joint") {
  auto session = test::humanSession();
  CHECK(editor::lintDocument(session).empty());  // the human at rest is clean
  const test::TempDir dir("posekit-lint-doc");
  const std::string pose = dir.write("p.json", R"({"format": "posekit-pose", "version": 1, "rig": "human",
      "values": {"upper_arm_l": {"ry": -88}}})");
  REQUIRE(session.openPose(pose));
  const auto problems = editor::lintDocument(session);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].toString() ==
        "upper_arm_l.ry: warning: -88 deg is 2 deg from gimbal lock at +-90 deg (order XYZ: rx and rz turn about nearly one axis)");
  editor::goToProblem(session, problems[0]);
  CHECK(session.editor().selected() == session.editor().skeleton().findJoint("upper_arm_l"));
}

TEST_CASE("lint document: the animation's problem, and go to moves the playhead to its frame") {
  auto session = test::humanSession();
  const test::TempDir dir("posekit-lint-doc");
  // ry = -80 - 2 f deg: within 5 deg of -90 for frames 3 to 7, exactly -90 at frame 5.
  const std::string anim = dir.write("a.json", R"({"format": "posekit-anim", "version": 1, "rig": "human",
      "fps": 24, "start": 0, "end": 10, "channels": [{"joint": "upper_arm_l", "dof": "ry", "keys": [
      {"frame": 0, "value": -80}, {"frame": 10, "value": -100}]}]})");
  REQUIRE(session.openAnimation(anim));
  const auto problems = editor::lintDocument(session);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].toString() ==
        "upper_arm_l.ry frame 5: warning: -90 deg is 0 deg from gimbal lock at +-90 deg (order XYZ: rx and rz turn about "
        "nearly one axis) (frames 3 to 7)");
  editor::goToProblem(session, problems[0]);
  CHECK(session.editor().frame() == 5.0);
  CHECK(session.editor().selected() == session.editor().skeleton().findJoint("upper_arm_l"));
}
