// The pose library: the model behind the Poses panel (save, rename, delete, filter, partial
// poses) and applying its poses through the Editor (whole, to the selected joints, blended,
// mirrored), checked as world transforms against FK of the expected pose.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "editor/pose_library.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/pose/blend.hpp"
#include "posekit/pose/mirror.hpp"
#include "scene/thumbnail.hpp"
#include "support/fixtures.hpp"
#include "support/human_session.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;
using editor::LibraryFolder;
using editor::PoseLibrary;

namespace {

const std::filesystem::path kBundled = POSEKIT_SOURCE_DIR "/assets/poses";

std::vector<glm::mat4> worldOf(const Skeleton& skeleton, const Pose& pose) {
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, pose, fk);
  return fk.world;
}

float worldDifference(const std::vector<glm::mat4>& a, const std::vector<glm::mat4>& b) {
  REQUIRE(a.size() == b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, test::maxDifference(a[i], b[i]));
  return worst;
}

glm::mat4 reflectX(const glm::mat4& m) {
  glm::mat4 s(1.0f);
  s[0][0] = -1.0f;
  return s * m * s;
}

Pose loadBundled(const Skeleton& skeleton, const char* name) {
  auto pose = io::loadPoseFile(kBundled / name, skeleton);
  REQUIRE(pose.ok());
  return pose.value();
}

std::vector<std::string> names(const PoseLibrary& library, const std::vector<std::size_t>& shown) {
  std::vector<std::string> out;
  for (std::size_t i : shown) out.push_back(library.entries()[i].name);
  return out;
}

}  // namespace

TEST_CASE("pose library: apply a pose is one undo step giving the pose's world transforms") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const Pose reaching = loadBundled(skeleton, "reaching.json");
  const Pose before = editor.pose();
  const auto depth = editor.undoDepth();
  CHECK(editor.applyPoseBlend(reaching, {}, {}, 1.0f, false, "Pose reaching"));
  CHECK(editor.undoDepth() == depth + 1);
  CHECK(editor.undoLabel() == "Pose reaching");
  CHECK(worldDifference(worldOf(skeleton, editor.pose()), worldOf(skeleton, reaching)) < 1e-5f);
  editor.undo();
  CHECK(editor.pose() == before);
}

TEST_CASE("pose library: shift-click applies the pose to the selected joints only") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const Pose sitting = loadBundled(skeleton, "sitting.json");
  const Pose reaching = loadBundled(skeleton, "reaching.json");
  editor.applyPose(sitting, "start");
  const std::vector<JointIndex> selection = {*skeleton.findJoint("upper_arm_l"), *skeleton.findJoint("elbow_l")};
  CHECK(editor.applyPoseBlend(reaching, {}, selection, 1.0f, false, "Pose reaching (selection)"));
  Pose expected = sitting;
  for (JointIndex j : selection) {
    const JointDesc& joint = skeleton.joint(j);
    for (int p = joint.firstParam; p < joint.firstParam + joint.paramCount(); ++p) expected.params[p] = reaching.params[p];
  }
  CHECK(worldDifference(worldOf(skeleton, editor.pose()), worldOf(skeleton, expected)) < 1e-5f);
  // The right arm, which reaching also sets, keeps its sitting values.
  const JointIndex otherArm = *skeleton.findJoint("upper_arm_r");
  CHECK(worldDifference({worldOf(skeleton, editor.pose())[otherArm]}, {worldOf(skeleton, sitting)[otherArm]}) < 1e-6f);
}

TEST_CASE("pose library: apply mirrored gives each joint its counterpart's mirror image") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const Pose reaching = loadBundled(skeleton, "reaching.json");
  CHECK(editor.applyPoseBlend(reaching, {}, {}, 1.0f, true, "Pose reaching (mirrored)"));
  const auto mirrored = worldOf(skeleton, editor.pose());
  CHECK(worldDifference(mirrored, worldOf(skeleton, mirrorPose(skeleton, reaching, MirrorMode::Flip))) < 1e-5f);
  // Independently of mirrorPose: the figure is the reflection of the pose across x = 0.
  const auto plain = worldOf(skeleton, reaching);
  for (const char* name : {"hand_tip_l", "hand_tip_r", "toe_l", "head"}) {
    CAPTURE(name);
    const JointIndex j = *skeleton.findJoint(name);
    CHECK(test::maxDifference(mirrored[skeleton.mirror(j)], reflectX(plain[j])) < 1e-4f);
  }
}

TEST_CASE("pose library: the blend slider applies a pose partway, by slerp") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const Pose start = editor.pose();
  const Pose reaching = loadBundled(skeleton, "reaching.json");
  CHECK(editor.applyPoseBlend(reaching, {}, {}, 0.5f, false, "Pose reaching 50%"));
  // The shoulder (spherical) turns to the slerp midpoint of its two orientations: the normalised
  // sum of the two quaternions (taken on the same side), built here from glm's own conversion.
  const JointDesc& shoulder = skeleton.joint(*skeleton.findJoint("upper_arm_l"));
  const auto angles = [&](const Pose& p) {
    const int first = shoulder.eulerParam();
    return glm::vec3(p.params[first], p.params[first + 1], p.params[first + 2]);
  };
  const glm::quat qa = glm::quat_cast(eulerToMatrix(shoulder.order, angles(start)));
  glm::quat qb = glm::quat_cast(eulerToMatrix(shoulder.order, angles(reaching)));
  if (glm::dot(qa, qb) < 0.0f) qb = -qb;
  REQUIRE(std::abs(glm::dot(qa, qb)) < 0.999f);  // the pose really turns the shoulder
  const glm::mat3 midpoint = glm::mat3_cast(glm::normalize(qa + qb));
  CHECK(test::maxDifference(eulerToMatrix(shoulder.order, angles(editor.pose())), midpoint) < 1e-5f);
  // The elbow (revolute) is halfway in angle.
  const int elbow = skeleton.joint(*skeleton.findJoint("elbow_l")).firstParam;
  CHECK(editor.pose().params[elbow] == doctest::Approx(0.5f * (start.params[elbow] + reaching.params[elbow])));
  CHECK_FALSE(editor.applyPoseBlend(reaching, {}, {}, 0.0f, false, "nothing"));  // 0: no change, no step
}

TEST_CASE("pose library: with Ignore limits on, a pose's values outside the limits are kept") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  const int elbow = skeleton.joint(*skeleton.findJoint("elbow_l")).firstParam;
  Pose beyond = editor.pose();
  beyond.params[elbow] = skeleton.paramLimit(elbow).max + 0.5f;
  editor.setIgnoreLimits(true);
  CHECK(editor.applyPoseBlend(beyond, {}, {}, 1.0f, false, "Pose beyond"));
  CHECK(editor.pose().params[elbow] == beyond.params[elbow]);
  editor.undo();
  editor.setIgnoreLimits(false);
  CHECK(editor.applyPoseBlend(beyond, {}, {}, 1.0f, false, "Pose beyond"));
  CHECK(editor.pose().params[elbow] == skeleton.paramLimit(elbow).max);
}

TEST_CASE("pose library: File > Open of a partial pose changes its joints only and does not become the pose's file") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  test::TempDir dir;
  PoseLibrary library(posekit::editor::defaultLibraryFolders(kBundled, dir.path()));
  const Pose reaching = loadBundled(skeleton, "reaching.json");
  const JointIndex elbow = *skeleton.findJoint("elbow_l");
  const std::vector<JointIndex> only = {elbow};
  REQUIRE_FALSE(library.save("elbow", skeleton, reaching, only));
  const std::filesystem::path file = library.entries()[*library.findUserPose("elbow")].path;
  const Pose sitting = loadBundled(skeleton, "sitting.json");
  editor.applyPose(sitting, "start");
  REQUIRE(session.openPose(file));
  Pose expected = sitting;
  expected.params[skeleton.joint(elbow).firstParam] = reaching.params[skeleton.joint(elbow).firstParam];
  CHECK(editor.pose().params == expected.params);
  CHECK(session.document().posePath != file);  // Ctrl+S will not write the whole figure over it
}

TEST_CASE("pose library: a selection of fixed joints only is not saved (it would read back as a whole pose)") {
  test::TempDir dir;
  auto session = test::humanSession();
  const Skeleton& skeleton = session.editor().skeleton();
  PoseLibrary library(posekit::editor::defaultLibraryFolders(kBundled, dir.path()));
  const std::vector<JointIndex> tips = {*skeleton.findJoint("hand_tip_l"), *skeleton.findJoint("head_end")};
  const auto error = library.save("tips", skeleton, session.editor().pose(), tips);
  REQUIRE(error);
  CHECK(error->find("none of the selected joints has a value") != std::string::npos);
  CHECK_FALSE(library.findUserPose("tips"));
}

TEST_CASE("pose library: save a selection as a partial pose, which applies to those joints only") {
  auto session = test::humanSession();
  editor::Editor& editor = session.editor();
  const Skeleton& skeleton = editor.skeleton();
  test::TempDir dir;
  PoseLibrary library(posekit::editor::defaultLibraryFolders(kBundled, dir.path()));
  const Pose reaching = loadBundled(skeleton, "reaching.json");
  const std::vector<JointIndex> arm = {*skeleton.findJoint("upper_arm_l"), *skeleton.findJoint("elbow_l")};
  REQUIRE_FALSE(library.save("left arm", skeleton, reaching, arm));
  const auto saved = library.findUserPose("left arm");
  REQUIRE(saved);
  std::vector<JointIndex> listed;
  auto pose = io::loadPoseFile(library.entries()[*saved].path, skeleton, &listed);
  REQUIRE(pose.ok());
  CHECK(listed == arm);
  std::vector<JointIndex> whole = {0};
  REQUIRE(io::loadPoseFile(kBundled / "reaching.json", skeleton, &whole).ok());
  CHECK(whole.empty());  // a whole pose: every joint

  const Pose sitting = loadBundled(skeleton, "sitting.json");
  editor.applyPose(sitting, "start");
  CHECK(editor.applyPoseBlend(pose.value(), listed, {}, 1.0f, false, "Pose left arm"));
  Pose expected = sitting;
  for (JointIndex j : arm) {
    const JointDesc& joint = skeleton.joint(j);
    for (int p = joint.firstParam; p < joint.firstParam + joint.paramCount(); ++p) expected.params[p] = reaching.params[p];
  }
  CHECK(worldDifference(worldOf(skeleton, editor.pose()), worldOf(skeleton, expected)) < 1e-5f);
  // Mirrored, the saved left arm lands on the right arm.
  editor.applyPose(sitting, "start again");
  CHECK(editor.applyPoseBlend(pose.value(), listed, {}, 1.0f, true, "Pose left arm (mirrored)"));
  const auto world = worldOf(skeleton, editor.pose());
  const auto source = worldOf(skeleton, expected);
  const JointIndex tip = *skeleton.findJoint("elbow_l");
  // The right arm hangs from the sitting clavicle: compare the two saved joints (upper arm and
  // elbow) relative to their clavicle.
  const JointIndex clavicle = *skeleton.findJoint("clavicle_l");
  const glm::mat4 leftLocal = glm::inverse(source[clavicle]) * source[tip];
  const glm::mat4 rightLocal = glm::inverse(world[skeleton.mirror(clavicle)]) * world[skeleton.mirror(tip)];
  const glm::mat4 sittingRight = glm::inverse(worldOf(skeleton, sitting)[skeleton.mirror(clavicle)]) * worldOf(skeleton, sitting)[skeleton.mirror(tip)];
  CHECK(test::maxDifference(rightLocal, reflectX(leftLocal)) < 1e-4f);
  CHECK(test::maxDifference(rightLocal, sittingRight) > 1e-2f);  // it did move
}

TEST_CASE("pose library: lists both folders, filters by name, saves, renames and deletes user poses") {
  test::TempDir dir;
  auto session = test::humanSession();
  const Skeleton& skeleton = session.editor().skeleton();
  PoseLibrary library(posekit::editor::defaultLibraryFolders(kBundled, dir.path()));
  REQUIRE(library.folders().size() == 2);
  CHECK_FALSE(library.folders()[0].writable);
  CHECK(library.folders()[0].cache == dir.path() / "thumbnails");
  CHECK(library.folders()[1].path == dir.path() / "poses");
  CHECK(library.folders()[1].cache == dir.path() / "poses" / ".thumbnails");
  CHECK(names(library, library.filtered("")) == std::vector<std::string>{"a-pose", "reaching", "sitting", "t-pose", "walk-contact"});

  const Pose pose = loadBundled(skeleton, "walk-contact.json");
  CHECK_FALSE(library.save("Stride", skeleton, pose));
  CHECK(std::filesystem::exists(dir.path() / "poses" / "Stride.json"));
  CHECK(names(library, library.filtered("pose,stri")) == std::vector<std::string>{"a-pose", "t-pose", "Stride"});
  CHECK(names(library, library.filtered("-pose")) == std::vector<std::string>{"reaching", "sitting", "walk-contact", "Stride"});

  // Never overwrite without asking: the panel asks, then passes overwrite.
  const auto original = std::filesystem::last_write_time(dir.path() / "poses" / "Stride.json");
  const auto refused = library.save("Stride", skeleton, defaultPose(skeleton));
  REQUIRE(refused);
  CHECK(refused->find("exists already") != std::string::npos);
  CHECK(io::loadPoseFile(dir.path() / "poses" / "Stride.json", skeleton).value() == pose);
  CHECK_FALSE(library.save("Stride", skeleton, defaultPose(skeleton), {}, true));
  CHECK(io::loadPoseFile(dir.path() / "poses" / "Stride.json", skeleton).value() == defaultPose(skeleton));
  (void)original;

  for (const char* bad : {"", ".hidden", "a/b", "a\\b", " padded", "tab\there"}) {
    CAPTURE(bad);
    CHECK(library.save(bad, skeleton, pose));
  }

  // Rename: the thumbnails of the old name go; a name in use is refused.
  CHECK_FALSE(library.save("Other", skeleton, pose));
  const std::filesystem::path cache = dir.path() / "poses" / ".thumbnails";
  std::filesystem::create_directories(cache);
  const auto thumb = scene::thumbnailPath(cache, dir.path() / "poses" / "Stride.json", 0x1234);
  { std::ofstream(thumb) << "png"; }
  const auto stride = library.findUserPose("Stride");
  REQUIRE(stride);
  CHECK(library.rename(*stride, "Other"));  // taken
  CHECK_FALSE(library.rename(*stride, "Long stride"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "poses" / "Stride.json"));
  CHECK(std::filesystem::exists(dir.path() / "poses" / "Long stride.json"));
  CHECK_FALSE(std::filesystem::exists(thumb));
  CHECK(library.findUserPose("Long stride"));

  // Bundled poses are read-only.
  const auto bundled = library.filtered("reaching");
  REQUIRE(bundled.size() == 1);
  CHECK(library.rename(bundled[0], "mine"));
  CHECK(library.remove(bundled[0]));
  CHECK(std::filesystem::exists(kBundled / "reaching.json"));

  // Delete.
  const auto other = library.findUserPose("Other");
  REQUIRE(other);
  CHECK_FALSE(library.remove(*other));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "poses" / "Other.json"));
  CHECK_FALSE(library.findUserPose("Other"));
  CHECK(library.entries().size() == 6);
}

TEST_CASE("pose library: a thumbnail's key changes with the pose, the rig and the size") {
  const auto a = scene::thumbnailKey("pose A", "rig", 256, 256);
  CHECK(a == scene::thumbnailKey("pose A", "rig", 256, 256));
  CHECK(a != scene::thumbnailKey("pose B", "rig", 256, 256));
  CHECK(a != scene::thumbnailKey("pose A", "rig 2", 256, 256));
  CHECK(a != scene::thumbnailKey("pose A", "rig", 128, 128));
  CHECK(a != scene::thumbnailKey("pose Ar", "ig", 256, 256));  // the parts do not run together
  const auto path = scene::thumbnailPath("/cache", "/poses/t-pose.json", 0xabcull);
  CHECK(path == std::filesystem::path("/cache/t-pose.0000000000000abc.png"));
}
