// The session layer without a window: crash-recovery restore, "save, then continue" before quit
// or open, the playback clock, and import / export as the window does them.

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include <doctest/doctest.h>

#include "editor/session.hpp"
#include "editor/view.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/import_scale.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;
using editor::PendingAction;
using editor::SaveStep;
using editor::Session;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const fs::path kHuman = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";
const fs::path kRobot = POSEKIT_SOURCE_DIR "/assets/rigs/robot_arm.json";

editor::Document document(const fs::path& rigPath) {
  auto figure = io::openFigureFile(rigPath);
  REQUIRE(figure.ok());
  return editor::makeDocument(std::move(figure).value(), rigPath);
}

int param(const Session& session, const char* joint, const char* dof) {
  const auto j = session.skeleton().findJoint(joint);
  REQUIRE(j.has_value());
  const auto p = session.skeleton().findParam(*j, dof);
  REQUIRE(p.has_value());
  return *p;
}

float value(const Session& session, const char* joint, const char* dof) {
  return session.editor().pose().params[param(session, joint, dof)];
}

// A two-joint BVH clip of three frames at 10 fps.
constexpr const char* kBvhText =
    "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT knee\n  {\n    OFFSET 0 -0.5 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 -0.5 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.1\n"
    "0 1 0 0 0 0 0 0 0\n0 1 0 0 0 0 10 0 0\n0 1 0 0 0 0 20 0 0\n";

}  // namespace

// --- crash recovery ---

TEST_CASE("session: a recovery file restores the rig, the pose and the animation together") {
  test::TempDir dir;
  Session before(document(kHuman));
  before.editor().setParam(param(before, "elbow_l", "angle"), 0.5f);
  before.editor().keyAll();
  REQUIRE(before.unsaved());
  REQUIRE_FALSE(editor::writeRecovery(dir / "recovery", before.editor()).has_value());
  const auto recovery = editor::readRecovery(dir / "recovery");
  REQUIRE(recovery.has_value());

  Session session(document(kRobot));
  REQUIRE(session.restoreRecovery(*recovery));
  CHECK(session.document().rigPath == fs::absolute(kHuman));
  CHECK(value(session, "elbow_l", "angle") == doctest::Approx(0.5f));
  CHECK(session.editor().animation().channels().size() == before.editor().animation().channels().size());
  CHECK(session.unsaved());  // restored work is not saved work
  CHECK_FALSE(session.status().error);
  CHECK(session.status().message == "Restored the unsaved pose and animation; save them to keep them");
  CHECK(session.fk().world.size() == static_cast<std::size_t>(session.skeleton().jointCount()));
}

TEST_CASE("session: a recovery whose pose does not read changes nothing and says why") {
  Session session(document(kRobot));
  session.editor().setParam(0, 0.25f);
  const Pose pose = session.editor().pose();
  editor::Recovery recovery{kHuman, std::nullopt, {}, "{\"format\": \"posekit-pose\", \"version\": 1,", {}, {}, {}, {}};
  CHECK_FALSE(session.restoreRecovery(recovery));
  CHECK(session.document().rigPath == kRobot);  // the rig was not replaced (the old half-restore)
  CHECK(session.editor().pose() == pose);
  CHECK(session.status().error);
  CHECK(session.status().message.starts_with("Could not restore the unsaved work: recovered pose:"));
}

TEST_CASE("session: a recovery whose animation does not read changes nothing, and the error stays shown") {
  Session donor(document(kHuman));
  donor.editor().setParam(param(donor, "elbow_l", "angle"), 0.5f);
  const std::string poseJson = io::writePose(donor.skeleton(), donor.editor().pose());
  editor::Recovery recovery{kHuman, std::nullopt, {}, poseJson, {}, "{\"format\": \"posekit-anim\"}", {}, {}};
  Session session(document(kRobot));
  CHECK_FALSE(session.restoreRecovery(recovery));
  CHECK(session.document().rigPath == kRobot);
  CHECK(session.status().error);
  CHECK(session.status().message.starts_with("Could not restore the unsaved work: recovered animation:"));
}

TEST_CASE("session: a recovery whose rig is gone changes nothing") {
  test::TempDir dir;
  Session session(document(kRobot));
  editor::Recovery recovery{dir / "missing.json", std::nullopt, {}, "{}", {}, {}, {}, {}};
  CHECK_FALSE(session.restoreRecovery(recovery));
  CHECK(session.document().rigPath == kRobot);
  CHECK(session.status().error);
}

TEST_CASE("session: the recovery file is written only after the interval, and removed after a save") {
  test::TempDir dir;
  Session session(document(kHuman), dir / "recovery");
  const auto start = editor::Clock::now();
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.75f);
  session.refresh();
  session.maybeWriteRecovery(start, 10s);  // the session began just now
  CHECK_FALSE(fs::exists(dir / "recovery"));
  session.maybeWriteRecovery(start + 11s, 10s);
  REQUIRE(fs::exists(dir / "recovery"));
  const auto recovery = editor::readRecovery(dir / "recovery");
  REQUIRE(recovery.has_value());
  auto pose = io::readPose(recovery->poseJson, "r", session.skeleton());
  REQUIRE(pose.ok());
  CHECK(pose.value() == session.editor().pose());
  REQUIRE(session.savePose(dir / "pose.json"));
  CHECK_FALSE(fs::exists(dir / "recovery"));
}

// --- unsaved changes: save, discard or cancel before quit or open ---

TEST_CASE("session: quit with nothing unsaved quits at once") {
  Session session(document(kHuman));
  session.requestQuit();
  CHECK(session.quitting());
  CHECK(session.pending() == PendingAction::None);
}

TEST_CASE("session: quit with an unsaved pose asks; cancel keeps working, discard quits") {
  Session session(document(kHuman));
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.5f);
  session.requestQuit();
  CHECK_FALSE(session.quitting());
  CHECK(session.pending() == PendingAction::Quit);
  session.cancelPending();
  CHECK(session.pending() == PendingAction::None);
  CHECK_FALSE(session.quitting());
  session.requestQuit();
  session.discardAndContinue();
  CHECK(session.quitting());
}

TEST_CASE("session: save-then-quit writes a pose that has a file name, then quits") {
  test::TempDir dir;
  Session session(document(kHuman));
  REQUIRE(session.savePose(dir / "pose.json"));
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.5f);
  session.requestQuit();
  CHECK(session.saveThenContinue() == SaveStep::Done);
  CHECK(session.quitting());
  auto saved = io::loadPoseFile(dir / "pose.json", session.skeleton());
  REQUIRE(saved.ok());
  CHECK(saved.value() == session.editor().pose());
}

TEST_CASE("session: save-then-quit asks for each missing file name in turn, then quits") {
  test::TempDir dir;
  Session session(document(kHuman));
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.5f);
  session.editor().keyAll();  // the animation is unsaved too, and untitled
  session.requestQuit();
  REQUIRE(session.saveThenContinue() == SaveStep::NeedPosePath);
  CHECK_FALSE(session.quitting());
  REQUIRE(session.saveAs(dir / "pose.json") == SaveStep::NeedAnimationPath);
  CHECK_FALSE(session.quitting());
  CHECK(session.saveAs(dir / "anim.json") == SaveStep::Done);
  CHECK(session.quitting());
  CHECK(io::loadPoseFile(dir / "pose.json", session.skeleton()).ok());
  CHECK(io::loadAnimationFile(dir / "anim.json", session.skeleton()).ok());
  CHECK_FALSE(session.unsaved());
}

TEST_CASE("session: a save that fails stops save-then-quit, and the work stays unsaved") {
  test::TempDir dir;
  Session session(document(kHuman));
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.5f);
  session.requestQuit();
  REQUIRE(session.saveThenContinue() == SaveStep::NeedPosePath);
  CHECK(session.saveAs(dir.path() / "no-such-folder" / "pose.json") == SaveStep::Stopped);
  CHECK_FALSE(session.quitting());
  CHECK(session.unsaved());
  CHECK(session.status().error);
  CHECK(session.pending() == PendingAction::None);
}

TEST_CASE("session: opening a pose over unsaved changes asks; save-then-open saves, then opens") {
  test::TempDir dir;
  Session session(document(kHuman));
  REQUIRE(session.savePose(dir / "mine.json"));
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.5f);
  const fs::path other = POSEKIT_SOURCE_DIR "/assets/poses/sitting.json";
  session.requestOpen(PendingAction::OpenPose, other);
  CHECK(session.pending() == PendingAction::OpenPose);
  CHECK(session.document().posePath == dir / "mine.json");
  CHECK(session.saveThenContinue() == SaveStep::Done);
  CHECK(session.document().posePath == other);
  auto mine = io::loadPoseFile(dir / "mine.json", session.skeleton());
  REQUIRE(mine.ok());
  CHECK(mine.value().params[param(session, "elbow_l", "angle")] == doctest::Approx(0.5f));
}

TEST_CASE("session: opening an animation does not ask about an unsaved pose") {
  Session session(document(kHuman));
  session.editor().setParam(param(session, "elbow_l", "angle"), 0.5f);
  session.requestOpen(PendingAction::OpenAnimation, POSEKIT_SOURCE_DIR "/assets/anims/wave.json");
  CHECK(session.pending() == PendingAction::None);
  CHECK(session.document().animationPath == fs::path(POSEKIT_SOURCE_DIR "/assets/anims/wave.json"));
}

// --- the playback clock ---

TEST_CASE("session: playback takes whole frames from the clock and skips rather than slows") {
  Session session(document(kHuman));  // a new animation: 24 fps, frames 0 to 48
  REQUIRE(session.editor().animation().fps() == 24.0);
  const auto t0 = editor::Clock::now();
  session.play(t0);
  CHECK(session.playing());
  session.advancePlayback(t0 + 100ms);  // 2.4 frames: frame 2
  CHECK(session.editor().frame() == 2.0);
  session.advancePlayback(t0 + 1000ms);  // one slow frame later: straight to frame 24
  CHECK(session.editor().frame() == 24.0);
}

TEST_CASE("session: playback loops over the range, or stops at its end") {
  Session session(document(kHuman));
  const auto t0 = editor::Clock::now();
  session.play(t0);
  session.advancePlayback(t0 + 2500ms);  // frame 60 of a 49-frame loop
  CHECK(session.editor().frame() == 11.0);
  CHECK(session.playing());
  session.setLoop(false);
  CHECK_FALSE(session.advancePlayback(t0 + 2500ms));
  CHECK(session.editor().frame() == 48.0);
  CHECK_FALSE(session.playing());
  session.play(t0);  // at the end: starts again from the start
  CHECK(session.editor().frame() == 0.0);
}

TEST_CASE("session: stopping rests the playhead on a whole frame") {
  Session session(document(kHuman));
  session.editor().setFrame(3.6);
  session.play(editor::Clock::now());
  session.stop();
  CHECK(session.editor().frame() == 4.0);
  CHECK_FALSE(session.playing());
}

// --- import and export as the window does them ---

TEST_CASE("session: importing a BVH replaces the document with its rig and motion") {
  test::TempDir dir;
  const std::string animation = dir.write("clip.bvh", kBvhText);
  Session session(document(kHuman));
  session.consumeRigOpened();
  REQUIRE(session.openRig(animation));
  CHECK(session.consumeRigOpened());
  CHECK(session.skeleton().findJoint("knee").has_value());
  CHECK(session.editor().animation().fps() == doctest::Approx(10.0));
  CHECK(session.status().message == "Imported " + animation + " at scale 1 (metres): 3 joints");
  CHECK_FALSE(session.unsaved());  // the clip is what its file holds
  CHECK(session.recentFiles().front() == fs::absolute(animation).lexically_normal().string());
}

// The clip's rest height (lowest to highest joint, any axis) at the scale it was imported.
double importedHeight(const Session& session) { return io::restHeight(session.skeleton()); }

const fs::path kRealBvh = POSEKIT_TEST_DATA_DIR "/real/bvh";

TEST_CASE("session: auto scale (the default) imports a centimetre clip at a person's size, and says the factor") {
  Session session(document(kHuman));
  REQUIRE(session.autoImportScale());
  const fs::path clip = kRealBvh / "cmu_02_02_dazfriendly.bvh";  // 152.7 units tall: centimetres
  REQUIRE(session.openRig(clip));
  CHECK(session.rigImportOptions().bvh.scale == 0.01);
  CHECK(importedHeight(session) == doctest::Approx(1.52686).epsilon(1e-4));
  CHECK(session.status().message == "Imported " + clip.string() + " at scale 0.01 (centimetres): " +
                                        std::to_string(session.skeleton().jointCount()) + " joints");
  CHECK(session.importOptions().bvh.scale == 1.0);  // the manual factor is left as it was
}

TEST_CASE("session: auto scale brings CMU's own unit to 1.7 m; a metre clip keeps scale 1") {
  test::TempDir dir;
  Session session(document(kHuman));
  REQUIRE(session.openRig(kRealBvh / "cmu_12_03.bvh"));  // 25.26 units tall, no common unit near
  CHECK(importedHeight(session) == doctest::Approx(1.7).epsilon(1e-3));
  CHECK(session.rigImportOptions().bvh.scale == doctest::Approx(1.7 / 25.26103).epsilon(1e-5));
  const std::string metres = dir.write("clip.bvh", kBvhText);  // 1 m from hips to the end site
  REQUIRE(session.openRig(metres));
  CHECK(session.rigImportOptions().bvh.scale == 1.0);
  CHECK(importedHeight(session) == doctest::Approx(1.0));
}

TEST_CASE("session: with auto scale off, the manual factor applies, even 1 to a centimetre clip") {
  Session session(document(kHuman));
  session.setAutoImportScale(false);
  const fs::path clip = kRealBvh / "cmu_02_02_dazfriendly.bvh";
  REQUIRE(session.openRig(clip));
  CHECK(importedHeight(session) == doctest::Approx(152.686).epsilon(1e-4));
  CHECK(session.status().message.find(" at scale 1 (metres): ") != std::string::npos);
  session.importOptions().bvh.scale = 0.0254;
  REQUIRE(session.openRig(clip));
  CHECK(importedHeight(session) == doctest::Approx(152.686 * 0.0254).epsilon(1e-4));
  CHECK(session.status().message.find(" at scale 0.0254 (inches): ") != std::string::npos);
}

TEST_CASE("session: the recovery file keeps the factor auto scale chose, and restores the clip at it") {
  test::TempDir dir;
  Session session(document(kHuman), dir / "recovery");
  REQUIRE(session.openRig(kRealBvh / "cmu_02_02_dazfriendly.bvh"));
  session.editor().setParam(0, 0.25f);
  session.refresh();
  session.maybeWriteRecovery(editor::Clock::now() + 1h, 1s);
  const auto recovery = editor::readRecovery(dir / "recovery");
  REQUIRE(recovery.has_value());
  REQUIRE(recovery->bvh.has_value());
  CHECK(recovery->bvh->scale == 0.01);
  Session restored(document(kHuman));
  restored.setAutoImportScale(false);  // restoring reads the clip at the saved factor, whatever the menu says
  restored.importOptions().bvh.scale = 5.0;
  REQUIRE(restored.restoreRecovery(*recovery));
  CHECK(restored.rigImportOptions().bvh.scale == 0.01);
  CHECK(importedHeight(restored) == doctest::Approx(1.52686).epsilon(1e-4));
  CHECK(restored.editor().pose() == session.editor().pose());
}

TEST_CASE("session: a broken file to import changes nothing and names its line") {
  test::TempDir dir;
  const std::string animation = dir.write("broken.bvh", "HIERARCHY\nROOT hips\n{\n  CHANNELS 3 Xrotation\n");
  Session session(document(kHuman));
  const Pose pose = session.editor().pose();
  CHECK_FALSE(session.openRig(animation));
  CHECK(session.document().rigPath == kHuman);
  CHECK(session.editor().pose() == pose);
  CHECK(session.status().error);
  CHECK(session.status().message.starts_with(animation + ":4:"));
}

TEST_CASE("session: export writes the animation when it has keys, the pose otherwise") {
  test::TempDir dir;
  Session session(document(kHuman));
  REQUIRE(session.exportFile(dir / "pose.bvh"));
  CHECK(session.status().message == "Exported the pose to " + (dir / "pose.bvh").string());
  session.editor().keyAll();
  REQUIRE(session.exportFile(dir / "anim.csv"));
  CHECK(session.status().message == "Exported the animation to " + (dir / "anim.csv").string());
  const auto text = io::readTextFile(dir / "anim.csv");
  REQUIRE(text.ok());
  CHECK(text.value().starts_with("frame,time,joint,x,y,z,qw,qx,qy,qz\n"));
  CHECK_FALSE(session.exportFile(dir / "pose.txt"));
  CHECK(session.status().error);
  CHECK_FALSE(fs::exists(dir / "pose.txt"));
}

TEST_CASE("session: setDof takes JOINT.DOF in degrees, and names what is wrong") {
  Session session(document(kHuman));
  REQUIRE(session.setDof("elbow_l.angle", 45.0));
  CHECK(value(session, "elbow_l", "angle") == doctest::Approx(0.7853982f));
  CHECK_FALSE(session.setDof("elbow_l.bend", 1.0));
  CHECK(session.status().message == "joint \"elbow_l\" has no DOF \"bend\"");
  CHECK_FALSE(session.setDof("nobody.angle", 1.0));
  CHECK(session.status().message == "no joint for \"nobody.angle\" (expected JOINT.DOF)");
}

// --- the view ---

TEST_CASE("view: framing puts the whole figure in front of the camera") {
  Session session(document(kHuman));
  editor::View view;
  view.viewport = {0, 0, 800, 600};
  view.camera.target = glm::vec3(50, 50, 50);
  editor::frameAll(view, session);
  // The human stands about 1.8 m tall at the origin: the camera looks at its middle.
  CHECK(view.camera.target.y == doctest::Approx(0.9f).epsilon(0.15));
  CHECK(std::abs(view.camera.target.x) < 0.3f);
  CHECK(view.camera.distance > 1.0f);
  CHECK(view.camera.distance < 10.0f);
}
