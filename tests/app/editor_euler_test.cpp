// The editor's Euler commands on the human figure: an Euler order change that keeps the
// orientation (pose and keys) as one undo step, the continuity filter on the curves, and a
// changed rig in the unsaved-changes flow and the recovery file.

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "editor/app_files.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/conventions.hpp"
#include "support/fixtures.hpp"
#include "support/human_session.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;
using editor::SaveStep;
using editor::Session;

namespace {

std::vector<glm::mat4> worldOf(const Skeleton& skeleton, std::span<const float> params) {
  FkBuffers buffers(skeleton);
  computeForwardKinematics(skeleton, params, buffers);
  return buffers.world;
}

float worstDifference(const std::vector<glm::mat4>& a, const std::vector<glm::mat4>& b) {
  REQUIRE(a.size() == b.size());
  float worst = 0.0f;
  for (std::size_t j = 0; j < a.size(); ++j) worst = std::max(worst, test::maxDifference(a[j], b[j]));
  return worst;
}

// Keys the hips' three angles (a free joint, limited to +-180 degrees: wide turns fit) at frames
// 0, 12, 24 and 36 along a random walk: the animation the order changes below must keep.
void animate(Session& session, std::mt19937& rng) {
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const int hips = skeleton.joint(*skeleton.findJoint("hips")).eulerParam();
  std::uniform_real_distribution<float> start(-1.5f, 1.5f), step(-0.3f, 0.3f);
  glm::vec3 angles(start(rng), start(rng), start(rng));
  for (double frame : {0.0, 12.0, 24.0, 36.0}) {
    editor.setFrame(frame);
    for (int a = 0; a < 3; ++a) editor.setParam(hips + a, angles[a]);
    editor.keyJoint(*skeleton.findJoint("hips"));
    angles += glm::vec3(step(rng), step(rng), step(rng));
  }
}

}  // namespace

TEST_CASE("editor euler: a new order keeps the figure in the pose and at every key, as one undo step") {
  Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  std::mt19937 rng(21);
  animate(session, rng);
  editor.setFrame(18);  // between keys
  const JointIndex hips = *editor.skeleton().findJoint("hips");
  const int e = editor.skeleton().joint(hips).eulerParam();
  const std::shared_ptr<const Skeleton> before = editor.document().skeleton;
  const Animation oldAnimation = editor.animation();
  const Pose oldPose = editor.pose();
  const std::size_t depth = editor.undoDepth();
  REQUIRE_FALSE(editor.rigDirty());

  REQUIRE(editor.setEulerOrder(hips, EulerOrder::ZXY));
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Euler order hips ZXY");
  CHECK((editor.skeleton().joint(hips).order == EulerOrder::ZXY));
  CHECK(editor.rigDirty());
  CHECK(session.unsaved());
  // At every key the whole figure is where it was.
  for (double frame : {0.0, 12.0, 24.0, 36.0}) {
    CAPTURE(frame);
    CHECK(worstDifference(worldOf(*before, samplePose(*before, oldAnimation, frame).params),
                          worldOf(editor.skeleton(), samplePose(editor.skeleton(), editor.animation(), frame).params)) < 1e-4f);
  }
  // The re-solved keys are continuous: no step of a turn or more between neighbours.
  for (int a = 0; a < 3; ++a) {
    const Curve* curve = editor.animation().curve(e + a);
    REQUIRE(curve != nullptr);
    const auto keys = curve->keys();
    REQUIRE(keys.size() == 4);
    for (std::size_t k = 1; k < keys.size(); ++k) CHECK(std::abs(keys[k].value - keys[k - 1].value) < test::kPiF);
  }
  // The pose follows the new curves at the playhead (between keys the curves interpolate in the
  // new order), within the limits.
  Pose expected = samplePose(editor.skeleton(), editor.animation(), 18.0);
  clampToLimits(editor.skeleton(), expected);
  CHECK(editor.pose() == expected);

  editor.undo();
  CHECK(editor.document().skeleton == before);
  CHECK(editor.animation() == oldAnimation);
  CHECK(editor.pose() == oldPose);
  CHECK_FALSE(editor.rigDirty());
  editor.redo();
  CHECK((editor.skeleton().joint(hips).order == EulerOrder::ZXY));
  CHECK(editor.rigDirty());
  CHECK(editor.animation() != oldAnimation);
}

TEST_CASE("editor euler: without re-solving keys, only the pose is re-solved; other joints and types are refused") {
  Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& human = editor.skeleton();
  const JointIndex arm = *human.findJoint("upper_arm_l");
  const int e = human.joint(arm).eulerParam();
  editor.setParam(e, degreesToRadians(30.0f));
  editor.setParam(e + 1, degreesToRadians(-40.0f));
  editor.setParam(e + 2, degreesToRadians(50.0f));
  editor.keyJoint(arm);
  editor.setLocked(e + 1, true);  // a lock stops edits, not an order change: the arm must not move
  session.refresh();
  const std::vector<glm::mat4> world = session.fk().world;
  const Animation oldAnimation = editor.animation();
  const Pose oldPose = editor.pose();

  REQUIRE(editor.setEulerOrder(arm, EulerOrder::YZX, false));
  CHECK(editor.animation() == oldAnimation);  // keys as they were
  CHECK(editor.pose() != oldPose);
  session.refresh();
  CHECK(worstDifference(world, session.fk().world) < 1e-4f);

  const std::size_t depth = editor.undoDepth();
  std::string why = "untouched";
  CHECK_FALSE(editor.setEulerOrder(arm, EulerOrder::YZX, true, &why));  // the order it has
  CHECK_FALSE(editor.setEulerOrder(*editor.skeleton().findJoint("elbow_l"), EulerOrder::ZXY, true, &why));
  CHECK_FALSE(editor.setEulerOrder(*editor.skeleton().findJoint("head_end"), EulerOrder::ZXY, true, &why));
  CHECK(why == "untouched");  // refusals without a reason to give
  CHECK(editor.undoDepth() == depth);
}

TEST_CASE("editor euler: an order whose angles leave the joint's limits is refused, with the reason") {
  Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const JointIndex spine = *editor.skeleton().findJoint("spine");
  const int e = editor.skeleton().joint(spine).eulerParam();
  // The spine at its rx, ry, rz maxima (45, 35, 30 degrees, XYZ) is (24.2, 50.6, 26.7) in ZXY
  // (the other solution has rx 155.8): ry past its 35.
  editor.keyJoint(spine);  // frame 0: at rest
  editor.setFrame(24);
  editor.setParam(e, degreesToRadians(45.0f));
  editor.setParam(e + 1, degreesToRadians(35.0f));
  editor.setParam(e + 2, degreesToRadians(30.0f));
  editor.keyJoint(spine);
  const std::size_t depth = editor.undoDepth();
  const Pose pose = editor.pose();
  session.refresh();
  const std::vector<glm::mat4> world = session.fk().world;
  std::string why;
  CHECK_FALSE(editor.setEulerOrder(spine, EulerOrder::ZXY, true, &why));
  CHECK(why == "The angles of spine in ZXY would lie outside its limits");
  editor.setFrame(0);  // the pose fits; the key at 24 does not
  CHECK_FALSE(editor.setEulerOrder(spine, EulerOrder::ZXY, true, &why));
  CHECK(why == "The key of spine at frame 24 in ZXY would lie outside its limits (without re-solving keys they stay as they "
               "are)");
  CHECK(editor.undoDepth() == depth);
  CHECK((editor.skeleton().joint(spine).order == EulerOrder::XYZ));
  CHECK(editor.setEulerOrder(spine, EulerOrder::ZXY, false, &why));  // keys kept as they are: allowed
  editor.setFrame(24);
  CHECK(editor.pose() == pose);  // the same values, which now compose in ZXY: the chest moved
  session.refresh();
  CHECK(worstDifference(world, session.fk().world) > 0.01f);
}

TEST_CASE("editor euler: the continuity filter takes the flips out of a joint's curves as one undo step") {
  Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& human = editor.skeleton();
  const JointIndex spine = *human.findJoint("spine");
  const int e = human.joint(spine).eulerParam();
  // The spine turning about its last axis (z) past 180 degrees, stored as an exporter writes it:
  // principal angles in (-180, 180], and at frame 10 the alternate solution.
  const glm::vec3 at10 = alternateEuler(EulerOrder::XYZ, {0.1f, 0.2f, 2.0f});
  Animation animation = editor.animation();
  const auto key = [](double frame, float value) { return Key{frame, value, Interpolation::Linear, {}, {}}; };
  animation.setCurve(e, Curve({key(0, 0.1f), key(10, at10.x), key(20, 0.1f), key(30, 0.1f)}));
  animation.setCurve(e + 1, Curve({key(0, 0.2f), key(10, at10.y), key(20, 0.2f), key(30, 0.2f)}));
  animation.setCurve(e + 2, Curve({key(0, 1.5f), key(10, at10.z), key(20, 3.0f), key(30, -3.0f)}));
  editor.replaceAnimation(animation, {}, "Plant");
  const Animation planted = editor.animation();
  const std::size_t depth = editor.undoDepth();

  CHECK(editor.filterEulerCurves(*human.findJoint("chest")) == 0);  // nothing to filter there
  CHECK(editor.undoDepth() == depth);
  const int changed = editor.filterEulerCurves(spine);
  CHECK(changed == 4);  // frame 10 back to the principal angles (3), frame 30 a turn up (1)
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Filter Euler spine");
  for (int a = 0; a < 3; ++a) {
    const auto keys = editor.animation().curve(e + a)->keys();
    for (std::size_t k = 1; k < keys.size(); ++k) CHECK(std::abs(keys[k].value - keys[k - 1].value) < test::kPiF);
  }
  CHECK(editor.animation().curve(e + 2)->keys()[3].value == doctest::Approx(2 * test::kPiF - 3.0f));
  for (double frame : {0.0, 10.0, 20.0, 30.0}) {
    CAPTURE(frame);
    CHECK(worstDifference(worldOf(human, samplePose(human, planted, frame).params),
                          worldOf(human, samplePose(human, editor.animation(), frame).params)) < 1e-5f);
  }
  CHECK(editor.filterEulerCurves(std::nullopt) == 0);  // filtered curves have nothing left
  editor.undo();
  CHECK(editor.animation() == planted);
}

TEST_CASE("editor euler: a changed rig is saved through the unsaved-changes flow and kept by the recovery file") {
  test::TempDir dir;
  Session session = test::humanSession();
  editor::Editor& editor = session.editor();
  const JointIndex chest = *editor.skeleton().findJoint("chest");
  const int e = editor.skeleton().joint(chest).eulerParam();
  editor.setParam(e, 0.4f);
  editor.setParam(e + 2, -0.7f);
  REQUIRE(editor.setEulerOrder(chest, EulerOrder::ZYX));
  session.refresh();
  const std::vector<glm::mat4> world = session.fk().world;

  // The recovery file carries the changed rig: restored, the chest has the new order and the figure the same pose.
  const std::filesystem::path recoveryFile = dir.path() / "recovery.txt";
  REQUIRE_FALSE(editor::writeRecovery(recoveryFile, editor).has_value());
  const auto recovery = editor::readRecovery(recoveryFile);
  REQUIRE(recovery.has_value());
  CHECK_FALSE(recovery->rigJson.empty());
  Session restored = test::humanSession();
  REQUIRE(restored.restoreRecovery(*recovery));
  CHECK((restored.skeleton().joint(chest).order == EulerOrder::ZYX));
  CHECK(restored.editor().rigDirty());
  restored.refresh();
  CHECK(worstDifference(world, restored.fk().world) < 1e-5f);

  // Quitting asks; saving asks for the rig's name last and writes it.
  session.requestQuit();
  REQUIRE(session.pending() == editor::PendingAction::Quit);
  REQUIRE(session.saveThenContinue() == SaveStep::NeedPosePath);
  REQUIRE(session.saveAs(dir.path() / "pose.json") == SaveStep::NeedRigPath);
  CHECK_FALSE(session.quitting());
  CHECK(session.saveAs(dir.path() / "rig.json") == SaveStep::Done);
  CHECK(session.quitting());
  CHECK_FALSE(editor.rigDirty());
  const auto written = io::loadRigFile(dir.path() / "rig.json");
  REQUIRE(written.ok());
  CHECK((written.value().joint(chest).order == EulerOrder::ZYX));
  // The rig still differs from the file it was opened from: the recovery file keeps it.
  REQUIRE_FALSE(editor::writeRecovery(recoveryFile, editor).has_value());
  CHECK_FALSE(editor::readRecovery(recoveryFile)->rigJson.empty());
}
