// Multi-select and selection sets, without a window: the selection model (toggle, add, replace,
// the active joint, the hierarchy's shift+click range), the joint panel's shared-DOF edit (a
// delta per joint, one undo step, each joint's own limits), keying every selected joint, box
// select's projection, the built-in sets from mirror names, and the named sets through
// settings.ini, a reopened rig and the recovery file.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "editor/app_files.hpp"
#include "editor/box_select.hpp"
#include "editor/editor.hpp"
#include "editor/gizmo.hpp"
#include "editor/hierarchy_rows.hpp"
#include "editor/selection_sets.hpp"
#include "editor/session.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/io/interchange.hpp"
#include "posekit/io/rig_json.hpp"
#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;
using editor::Editor;
using editor::SelectionSet;
using editor::Session;
namespace fs = std::filesystem;

namespace {

const fs::path kHuman = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";
const fs::path kRobot = POSEKIT_SOURCE_DIR "/assets/rigs/robot_arm.json";

editor::Document makeDocument(Skeleton skeleton) {
  auto shared = std::make_shared<const Skeleton>(std::move(skeleton));
  Pose pose = defaultPose(*shared);
  return editor::Document{std::move(shared), "rig.json", std::move(pose), {}, std::nullopt, {}};
}

editor::Document openDocument(const fs::path& rigPath) {
  auto figure = io::openFigureFile(rigPath);
  REQUIRE(figure.ok());
  return editor::makeDocument(std::move(figure).value(), rigPath);
}

JointIndex joint(const Skeleton& skeleton, const char* name) {
  const auto j = skeleton.findJoint(name);
  REQUIRE(j);
  return *j;
}

std::vector<std::string> names(const Skeleton& skeleton, std::span<const JointIndex> joints) {
  std::vector<std::string> out;
  for (JointIndex j : joints) out.push_back(skeleton.joint(j).name);
  return out;
}

using Names = std::vector<std::string>;

}  // namespace

// --- the selection model ---

TEST_CASE("multiselect: toggle adds and removes; the active joint is the last clicked") {
  Editor editor(makeDocument(test::makeHuman()));
  const Skeleton& rig = editor.skeleton();
  const JointIndex arm = joint(rig, "LeftArm"), leg = joint(rig, "LeftLeg"), head = joint(rig, "Head");
  editor.select(leg);
  editor.toggleSelect(arm);
  editor.toggleSelect(head);
  CHECK(editor.selected() == head);
  CHECK(names(rig, editor.selection()) == Names{"Head", "LeftArm", "LeftLeg"});  // ascending by index
  CHECK(editor.isSelected(arm));
  // Taking out the active joint makes the one clicked before it active.
  editor.toggleSelect(head);
  CHECK(editor.selected() == arm);
  CHECK(names(rig, editor.selection()) == Names{"LeftArm", "LeftLeg"});
  CHECK_FALSE(editor.isSelected(head));
  // A joint that is not active coming out leaves the active one.
  editor.toggleSelect(leg);
  CHECK(editor.selected() == arm);
  CHECK(names(rig, editor.selection()) == Names{"LeftArm"});
  editor.toggleSelect(arm);
  CHECK_FALSE(editor.selected().has_value());
  CHECK(editor.selection().empty());
}

TEST_CASE("multiselect: select replaces, add makes active, setSelection drops repeats and bad indices") {
  Editor editor(makeDocument(test::makeHuman()));
  const Skeleton& rig = editor.skeleton();
  const JointIndex arm = joint(rig, "LeftArm"), leg = joint(rig, "LeftLeg"), hips = joint(rig, "Hips");
  editor.setSelection(std::vector<JointIndex>{leg, arm, leg, 999, -1}, leg);
  CHECK(names(rig, editor.selection()) == Names{"LeftArm", "LeftLeg"});
  CHECK(editor.selected() == leg);
  editor.addToSelection(arm);  // already in: becomes active only
  CHECK(editor.selected() == arm);
  CHECK(editor.selection().size() == 2);
  editor.addToSelection(hips);
  CHECK(editor.selected() == hips);
  CHECK(editor.selection().size() == 3);
  // The active one omitted or absent: the last of the list.
  editor.setSelection(std::vector<JointIndex>{arm, leg}, hips);
  CHECK(editor.selected() == leg);
  editor.select(arm);
  CHECK(names(rig, editor.selection()) == Names{"LeftArm"});
  CHECK(editor.selected() == arm);
  editor.select(std::nullopt);
  CHECK(editor.selection().empty());
  // A new document clears the selection.
  editor.setSelection(std::vector<JointIndex>{arm, leg});
  editor.replaceDocument(makeDocument(test::makeHuman()));
  CHECK(editor.selection().empty());
  CHECK_FALSE(editor.selected().has_value());
}

TEST_CASE("multiselect: shift+click takes the rows between the active joint and the clicked one") {
  const Skeleton rig = test::makeHuman();
  const std::vector<editor::HierarchyRow> rows = editor::hierarchyRows(rig, {}, "");
  // Rows are depth first: ... LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase ...
  const auto range = editor::rowRange(rows, joint(rig, "LeftUpLeg"), joint(rig, "LeftToeBase"));
  CHECK(names(rig, range) == Names{"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"});
  // Upwards: from the anchor back to the clicked row, so the clicked joint is last.
  const auto up = editor::rowRange(rows, joint(rig, "LeftFoot"), joint(rig, "LeftUpLeg"));
  CHECK(names(rig, up) == Names{"LeftFoot", "LeftLeg", "LeftUpLeg"});
  // No anchor, or an anchor without a row (filtered out): the clicked joint alone.
  CHECK(names(rig, editor::rowRange(rows, std::nullopt, joint(rig, "Head"))) == Names{"Head"});
  const auto filtered = editor::hierarchyRows(rig, {}, "Right");
  CHECK(names(rig, editor::rowRange(filtered, joint(rig, "LeftLeg"), joint(rig, "RightLeg"))) == Names{"RightLeg"});

  Editor editor(makeDocument(test::makeHuman()));
  editor.select(joint(rig, "LeftUpLeg"));
  editor.setSelection(range, joint(rig, "LeftToeBase"));
  CHECK(editor.selected() == joint(rig, "LeftToeBase"));
  CHECK(editor.selection().size() == 4);
}

// --- the joint panel with several joints ---

TEST_CASE("multiselect: a shared DOF moves every selected joint of the type by the delta, in its own limits, one undo step") {
  Editor editor(makeDocument(test::makeHuman()));
  const Skeleton& rig = editor.skeleton();
  const int forearm = rig.joint(joint(rig, "LeftForeArm")).firstParam;  // [0, 2.6]
  const int leg = rig.joint(joint(rig, "LeftLeg")).firstParam;          // [0, 2.5]
  const int rightLeg = rig.joint(joint(rig, "RightLeg")).firstParam;
  const int hand = rig.joint(joint(rig, "LeftHand")).firstParam;        // spherical: not the same type
  editor.setParam(forearm, 2.4f);
  editor.setParam(leg, 1.0f);
  editor.setParam(rightLeg, 0.2f);
  editor.setParam(hand, 0.3f);
  const std::size_t depth = editor.undoDepth();
  editor.setSelection(std::vector<JointIndex>{joint(rig, "LeftForeArm"), joint(rig, "RightLeg"), joint(rig, "LeftHand"),
                                              joint(rig, "LeftLeg")},
                      joint(rig, "LeftLeg"));
  CHECK(editor.sharedParams(leg) == std::vector<int>{leg, forearm, rightLeg});
  CHECK(editor.sharedParamLabel(leg) == "Set angle on 3 joints");
  // The active joint goes to 1.5 (+0.5): the right leg follows to 0.7, the forearm stops at its 2.6.
  editor.setSharedParam(leg, 1.5f);
  CHECK(editor.pose().params[leg] == doctest::Approx(1.5f));
  CHECK(editor.pose().params[rightLeg] == doctest::Approx(0.7f));
  CHECK(editor.pose().params[forearm] == doctest::Approx(2.6f));
  CHECK(editor.pose().params[hand] == doctest::Approx(0.3f));  // another type: untouched
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Set angle on 3 joints");
  // -2.0 from 1.5: each clamps at its own minimum 0.
  editor.setSharedParam(leg, -0.5f);
  CHECK(editor.pose().params[leg] == doctest::Approx(0.0f));
  CHECK(editor.pose().params[rightLeg] == doctest::Approx(0.0f));
  CHECK(editor.pose().params[forearm] == doctest::Approx(0.6f));
  editor.undo();
  editor.undo();
  CHECK(editor.pose().params[leg] == doctest::Approx(1.0f));
  CHECK(editor.pose().params[rightLeg] == doctest::Approx(0.2f));
  CHECK(editor.pose().params[forearm] == doctest::Approx(2.4f));
  // A locked DOF among them keeps its value.
  editor.setLocked(rightLeg, true);
  editor.setSharedParam(leg, 1.2f);
  CHECK(editor.pose().params[rightLeg] == doctest::Approx(0.2f));
  CHECK(editor.pose().params[forearm] == doctest::Approx(2.6f));
}

TEST_CASE("multiselect: a slider drag over several joints is one undo step, its delta from the drag's start") {
  Editor editor(makeDocument(test::makeHuman()));
  const Skeleton& rig = editor.skeleton();
  const int forearm = rig.joint(joint(rig, "LeftForeArm")).firstParam;
  const int leg = rig.joint(joint(rig, "LeftLeg")).firstParam;
  editor.setParam(forearm, 2.4f);
  editor.setParam(leg, 1.0f);
  const std::size_t depth = editor.undoDepth();
  editor.setSelection(std::vector<JointIndex>{joint(rig, "LeftForeArm"), joint(rig, "LeftLeg")}, joint(rig, "LeftLeg"));
  editor.beginDrag(editor.sharedParamLabel(leg));
  editor.dragSharedParam(leg, 1.5f);  // the forearm held at 2.6 on the way ...
  CHECK(editor.pose().params[forearm] == doctest::Approx(2.6f));
  editor.dragSharedParam(leg, 0.8f);  // ... and back: 2.4 - 0.2, not 2.6 - 0.7
  CHECK(editor.pose().params[forearm] == doctest::Approx(2.2f));
  CHECK(editor.pose().params[leg] == doctest::Approx(0.8f));
  editor.endDrag();
  CHECK(editor.undoDepth() == depth + 1);
  editor.undo();
  CHECK(editor.pose().params[forearm] == doctest::Approx(2.4f));
  CHECK(editor.pose().params[leg] == doctest::Approx(1.0f));
  // One joint selected: a plain setParam.
  editor.select(joint(rig, "LeftLeg"));
  CHECK(editor.sharedParams(leg) == std::vector<int>{leg});
  CHECK(editor.sharedParamLabel(leg) == "Set LeftLeg.angle");
}

TEST_CASE("multiselect: keying keys every DOF of every selected joint, as one undo step") {
  Editor editor(makeDocument(test::makeHuman()));
  const Skeleton& rig = editor.skeleton();
  editor.setFrame(12);
  editor.setSelection(std::vector<JointIndex>{joint(rig, "LeftLeg"), joint(rig, "LeftHand"), joint(rig, "LeftToeBase")});
  const std::size_t depth = editor.undoDepth();
  editor.keySelection();
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Key 2 joints at 12");  // the toe is fixed: nothing to key
  std::vector<int> keyed;
  for (const Channel& channel : editor.animation().channels()) keyed.push_back(channel.param);
  std::vector<int> expected;
  for (const char* name : {"LeftLeg", "LeftHand"}) {
    const JointDesc& desc = rig.joint(joint(rig, name));
    for (int p = 0; p < desc.paramCount(); ++p) expected.push_back(desc.firstParam + p);
  }
  std::sort(keyed.begin(), keyed.end());
  std::sort(expected.begin(), expected.end());
  CHECK(keyed == expected);
  for (const Channel& channel : editor.animation().channels()) {
    REQUIRE(channel.curve.keys().size() == 1);
    CHECK(channel.curve.keys()[0].frame == 12.0);
  }
  editor.undo();
  CHECK(editor.animation().channels().empty());
}

// --- box select ---

TEST_CASE("multiselect: box select takes the joints whose origins project inside the box") {
  const Skeleton rig = test::makeHuman();
  FkBuffers fk(rig);
  computeForwardKinematics(rig, defaultPose(rig), fk);
  scene::OrbitCamera camera;
  const editor::ViewportRect viewport{0, 0, 800, 600};
  camera.frame(proxyBounds(rig, fk.world), viewport.aspect());
  // A box around where the left hand and forearm project: each origin's own pixel, widened by 2.
  const auto at = [&](const char* name) { return editor::projectToViewport(camera, viewport, glm::vec3(fk.world[joint(rig, name)][3])); };
  const glm::vec2 hand = at("LeftHand"), forearm = at("LeftForeArm");
  const glm::vec2 lo = glm::min(hand, forearm) - 2.0f, hi = glm::max(hand, forearm) + 2.0f;
  // The corners in either order give the same joints: exactly those two (the arm's origin is further in).
  CHECK(names(rig, editor::jointsInViewportBox(fk.world, camera, viewport, lo, hi)) == Names{"LeftForeArm", "LeftHand"});
  CHECK(names(rig, editor::jointsInViewportBox(fk.world, camera, viewport, hi, lo)) == Names{"LeftForeArm", "LeftHand"});
  // The whole viewport holds every joint; an empty corner none.
  CHECK(editor::jointsInViewportBox(fk.world, camera, viewport, {0, 0}, {800, 600}).size() ==
        static_cast<std::size_t>(rig.jointCount()));
  CHECK(editor::jointsInViewportBox(fk.world, camera, viewport, {0, 0}, {5, 5}).empty());
}

TEST_CASE("multiselect: a box keeps a poseable active joint; a fixed joint it catches never becomes active over one with DOFs") {
  Editor editor(openDocument(kHuman));
  const Skeleton& rig = editor.skeleton();
  const std::vector<JointIndex> hand = {joint(rig, "wrist_l"), joint(rig, "hand_tip_l")};  // ascending, as the box gives them

  // Adding (ctrl or shift): the active elbow stays active, the box's joints join it.
  editor.select(joint(rig, "elbow_l"));
  editor::applyBoxSelect(editor, hand, true);
  CHECK(names(rig, editor.selection()) == Names{"elbow_l", "wrist_l", "hand_tip_l"});
  REQUIRE(editor.selected());
  CHECK(rig.joint(*editor.selected()).name == "elbow_l");

  // The click order survives a box: with the knee, the clavicle and the elbow clicked in that
  // order (not the joints' index order), a box adding the hand keeps the elbow active, and
  // ctrl+clicking joints off hands the active role back through the order they were selected in:
  // the hand's, then the clavicle, clicked after the knee.
  editor.select(joint(rig, "knee_r"));
  editor.toggleSelect(joint(rig, "clavicle_l"));
  editor.toggleSelect(joint(rig, "elbow_l"));
  editor::applyBoxSelect(editor, hand, true);
  REQUIRE(editor.selected());
  CHECK(rig.joint(*editor.selected()).name == "elbow_l");
  for (const char* off : {"elbow_l", "hand_tip_l", "wrist_l"}) editor.toggleSelect(joint(rig, off));
  CHECK(names(rig, editor.selection()) == Names{"clavicle_l", "knee_r"});
  REQUIRE(editor.selected());
  CHECK(rig.joint(*editor.selected()).name == "clavicle_l");

  // Adding while a fixed joint is active: the last joint inside with DOFs takes over.
  editor.select(joint(rig, "hand_tip_r"));
  editor::applyBoxSelect(editor, hand, true);
  CHECK(names(rig, editor.selection()) == Names{"wrist_l", "hand_tip_l", "hand_tip_r"});
  REQUIRE(editor.selected());
  CHECK(rig.joint(*editor.selected()).name == "wrist_l");

  // Replacing: the elbow is not inside, so the wrist is active, not the fixed tip after it.
  editor.select(joint(rig, "elbow_l"));
  editor::applyBoxSelect(editor, hand, false);
  CHECK(names(rig, editor.selection()) == Names{"wrist_l", "hand_tip_l"});
  REQUIRE(editor.selected());
  CHECK(rig.joint(*editor.selected()).name == "wrist_l");

  // Only fixed joints inside: one of them is active (there is nothing else to show).
  const JointIndex tip = joint(rig, "hand_tip_l");
  editor::applyBoxSelect(editor, std::span<const JointIndex>(&tip, 1), false);
  CHECK(names(rig, editor.selection()) == Names{"hand_tip_l"});
  CHECK(editor.selected() == std::optional<JointIndex>(tip));

  // An empty box replaces the selection with nothing; adding nothing keeps it.
  editor.select(joint(rig, "elbow_l"));
  editor::applyBoxSelect(editor, {}, true);
  CHECK(names(rig, editor.selection()) == Names{"elbow_l"});
  editor::applyBoxSelect(editor, {}, false);
  CHECK(editor.selection().empty());
  CHECK_FALSE(editor.selected());
}

// --- built-in sets ---

TEST_CASE("multiselect: the human rig's built-in sets come from its _l/_r names and the hierarchy") {
  auto human = io::loadRigFile(kHuman.string());
  REQUIRE(human.ok());
  const std::vector<SelectionSet> sets = editor::builtinSelectionSets(human.value());
  const std::vector<SelectionSet> expected = {
      {"left arm", {"clavicle_l", "upper_arm_l", "elbow_l", "forearm_twist_l", "wrist_l", "hand_tip_l"}},
      {"right arm", {"clavicle_r", "upper_arm_r", "elbow_r", "forearm_twist_r", "wrist_r", "hand_tip_r"}},
      {"left leg", {"thigh_l", "knee_l", "ankle_l", "toe_l"}},
      {"right leg", {"thigh_r", "knee_r", "ankle_r", "toe_r"}},
      {"spine", {"hips", "spine", "chest"}},
      {"head", {"neck", "head", "head_end", "jaw"}},
  };
  REQUIRE(sets.size() == expected.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    CAPTURE(expected[i].name);
    CHECK(sets[i] == expected[i]);
  }
}

TEST_CASE("multiselect: Left/Right prefixes give the same sets; a rig without side names has none") {
  const std::vector<SelectionSet> sets = editor::builtinSelectionSets(test::makeHuman());
  REQUIRE(sets.size() == 6);
  CHECK(sets[0] == SelectionSet{"left arm", {"LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand"}});
  CHECK(sets[3] == SelectionSet{"right leg", {"RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"}});
  CHECK(sets[4] == SelectionSet{"spine", {"Hips", "Spine", "Chest"}});
  CHECK(sets[5] == SelectionSet{"head", {"Neck", "Head"}});
  CHECK(editor::builtinSelectionSets(test::makeChain(4, JointType::Revolute)).empty());
  auto robot = io::loadRigFile(kRobot.string());
  REQUIRE(robot.ok());
  CHECK(editor::builtinSelectionSets(robot.value()).empty());
}

// --- named sets: the session, settings.ini and the recovery file ---

TEST_CASE("multiselect: save a set, select it again (the same active joint), rename, delete") {
  Session session(openDocument(kHuman));
  Editor& editor = session.editor();
  const Skeleton& rig = session.skeleton();
  CHECK_FALSE(session.saveSelectionSet("knees"));  // nothing selected
  CHECK(session.status().error);
  editor.select(joint(rig, "knee_r"));
  editor.toggleSelect(joint(rig, "knee_l"));
  CHECK_FALSE(session.saveSelectionSet(" \t "));  // no name
  REQUIRE(session.saveSelectionSet("  knees\t"));
  REQUIRE(session.selectionSets().size() == 1);
  CHECK(session.selectionSets()[0] == SelectionSet{"knees", {"knee_r", "knee_l"}});
  editor.select(joint(rig, "head"));
  REQUIRE(session.selectSet(session.selectionSets()[0]));
  CHECK(names(rig, editor.selection()) == Names{"knee_l", "knee_r"});
  CHECK(editor.selected() == joint(rig, "knee_l"));
  // The same name again replaces the set.
  editor.select(joint(rig, "elbow_l"));
  REQUIRE(session.saveSelectionSet("arms"));
  editor.toggleSelect(joint(rig, "elbow_r"));
  REQUIRE(session.saveSelectionSet("arms"));
  REQUIRE(session.selectionSets().size() == 2);
  CHECK(session.selectionSets()[1].joints == Names{"elbow_l", "elbow_r"});
  CHECK_FALSE(session.renameSelectionSet(1, "knees"));  // taken
  CHECK_FALSE(session.renameSelectionSet(1, ""));
  CHECK_FALSE(session.renameSelectionSet(7, "x"));
  REQUIRE(session.renameSelectionSet(1, "elbows"));
  CHECK(session.selectionSets()[1].name == "elbows");
  REQUIRE(session.deleteSelectionSet(0));
  REQUIRE(session.selectionSets().size() == 1);
  CHECK(session.selectionSets()[0].name == "elbows");
  // Built-in sets by name, as the script's select-set does.
  REQUIRE(session.selectSet(std::string_view("left leg")));
  CHECK(names(rig, editor.selection()) == Names{"thigh_l", "knee_l", "ankle_l", "toe_l"});
  CHECK(editor.selected() == joint(rig, "toe_l"));
  // The arm ends in the fixed hand_tip_l: the wrist, the last joint with DOFs, is active.
  REQUIRE(session.selectSet(std::string_view("left arm")));
  CHECK(editor.selection().size() == 6);
  CHECK(editor.selected() == joint(rig, "wrist_l"));
  CHECK_FALSE(session.selectSet(std::string_view("tail")));
}

TEST_CASE("multiselect: sets belong to their rig: another rig has its own, and reopening brings them back") {
  Session session(openDocument(kHuman));
  session.editor().select(joint(session.skeleton(), "knee_l"));
  REQUIRE(session.saveSelectionSet("knee"));
  REQUIRE(session.openRig(kRobot));
  CHECK(session.selectionSets().empty());
  CHECK(session.builtinSets().empty());
  REQUIRE(session.openRig(kHuman));
  REQUIRE(session.selectionSets().size() == 1);
  CHECK(session.selectionSets()[0].name == "knee");
  CHECK(session.builtinSets().size() == 6);
}

TEST_CASE("multiselect: selection sets survive settings.ini (save, reload) into a new session") {
  test::TempDir dir;
  const fs::path file = dir.path() / "settings.ini";
  Session first(openDocument(kHuman));
  Editor& editor = first.editor();
  editor.select(joint(first.skeleton(), "elbow_l"));
  editor.toggleSelect(joint(first.skeleton(), "wrist_l"));
  REQUIRE(first.saveSelectionSet("left forearm"));
  editor.select(joint(first.skeleton(), "head"));
  REQUIRE(first.saveSelectionSet("head only"));
  editor::Settings settings;
  settings.selectionSets = first.allSelectionSets();
  settings.selectionSets["/elsewhere/other rig.json"] = {{"tip", {"link_3"}}};
  REQUIRE_FALSE(editor::saveSettings(file, settings).has_value());
  const editor::Settings loaded = editor::loadSettings(file);
  CHECK(loaded.selectionSets == settings.selectionSets);

  Session second(openDocument(kHuman));
  second.setAllSelectionSets(loaded.selectionSets);
  REQUIRE(second.selectionSets().size() == 2);
  CHECK(second.selectionSets()[0] == SelectionSet{"left forearm", {"elbow_l", "wrist_l"}});
  REQUIRE(second.selectSet(second.selectionSets()[0]));
  CHECK(second.editor().selected() == joint(second.skeleton(), "wrist_l"));
}

TEST_CASE("multiselect: settings.ini lines without a rig or a name are skipped") {
  test::TempDir dir;
  const std::string file = dir.write("settings.ini",
                                     "[selection_sets]\nselection_set=/r.json\tarms\telbow_l\telbow_r\n"
                                     "selection_set=\tnorig\telbow_l\nselection_set=/r.json\t\telbow_l\n"
                                     "selection_set=/r.json\nselection_set=/r.json\tempty\n");
  const editor::Settings loaded = editor::loadSettings(file);
  REQUIRE(loaded.selectionSets.size() == 1);
  const std::vector<SelectionSet> expected = {{"arms", {"elbow_l", "elbow_r"}}, {"empty", {}}};
  CHECK(loaded.selectionSets.at("/r.json") == expected);
}

TEST_CASE("multiselect: selection sets survive the recovery file, with the rest of the unsaved work") {
  test::TempDir dir;
  Session before(openDocument(kHuman), dir / "recovery");
  Editor& editor = before.editor();
  editor.select(joint(before.skeleton(), "thigh_l"));
  editor.toggleSelect(joint(before.skeleton(), "knee_l"));
  REQUIRE(before.saveSelectionSet("upper leg"));
  editor.setParam(before.skeleton().joint(joint(before.skeleton(), "knee_l")).firstParam, 0.7f);
  editor.keySelection();  // an unsaved animation too: its block comes before the sets
  before.refresh();
  before.maybeWriteRecovery(editor::Clock::now() + std::chrono::hours(1), std::chrono::seconds(0));
  const auto recovery = editor::readRecovery(dir / "recovery");
  REQUIRE(recovery.has_value());
  REQUIRE(recovery->selectionSets.has_value());
  CHECK(*recovery->selectionSets == std::vector<SelectionSet>{{"upper leg", {"thigh_l", "knee_l"}}});

  Session after(openDocument(kRobot));
  REQUIRE(after.restoreRecovery(*recovery));
  REQUIRE(after.selectionSets().size() == 1);
  CHECK(after.selectionSets()[0].name == "upper leg");
  CHECK(after.editor().pose().params[after.skeleton().joint(joint(after.skeleton(), "knee_l")).firstParam] ==
        doctest::Approx(0.7f));
  CHECK(after.editor().animation().channels().size() == before.editor().animation().channels().size());
}

TEST_CASE("multiselect: a recovery file without sets (an older one) keeps the sets settings.ini gave") {
  test::TempDir dir;
  Session before(openDocument(kHuman));
  before.editor().setParam(0, 0.1f);
  REQUIRE_FALSE(editor::writeRecovery(dir / "recovery", before.editor()).has_value());
  const auto recovery = editor::readRecovery(dir / "recovery");
  REQUIRE(recovery.has_value());
  CHECK_FALSE(recovery->selectionSets.has_value());
  Session after(openDocument(kHuman));
  after.setAllSelectionSets({{editor::selectionSetKey(kHuman), {{"kept", {"head"}}}}});
  REQUIRE(after.restoreRecovery(*recovery));
  REQUIRE(after.selectionSets().size() == 1);
  CHECK(after.selectionSets()[0].name == "kept");
}
