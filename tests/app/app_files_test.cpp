// The app's own files: settings.ini, the recovery file and where they live.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/temp_dir.hpp"

#include "editor/app_files.hpp"
#include "editor/editor.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/pose/pose.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using posekit::editor::Settings;
namespace fs = std::filesystem;

namespace {

// A fresh directory under the system temp dir, removed with everything in it at scope exit.
using test::TempDir;

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Sets (or, with nullopt, unsets) an environment variable and puts the old value back at scope exit.
class EnvGuard {
 public:
  EnvGuard(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~EnvGuard() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

void checkDefaults(const Settings& settings) {
  CHECK(settings.windowWidth == 1600);
  CHECK(settings.windowHeight == 900);
  CHECK(settings.lightTheme == false);
  CHECK(settings.grid == true);
  CHECK(settings.bones == false);
  CHECK(settings.localAxes == true);
  CHECK(settings.recentFiles.empty());
}

editor::Document humanDocument(fs::path rigPath) {
  auto result = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(result.ok());
  auto skeleton = std::make_shared<const Skeleton>(std::move(result).value());
  Pose pose = defaultPose(*skeleton);
  return editor::Document{std::move(skeleton), std::move(rigPath), std::move(pose), {}, std::nullopt, {}};
}

}  // namespace

TEST_CASE("app files: settings survive a save and a load") {
  TempDir dir;
  const fs::path file = dir.path() / "nested" / "config" / "settings.ini";  // directories are created
  Settings settings;
  settings.windowWidth = 1280;
  settings.windowHeight = 720;
  settings.lightTheme = true;
  settings.grid = false;
  settings.bones = true;
  settings.localAxes = false;
  settings.addRecent(dir.path() / "a.json");
  settings.addRecent(dir.path() / "b.json");
  settings.addRecent(dir.path() / "c.json");
  const std::vector<std::string> expectedRecent = {(dir.path() / "c.json").string(), (dir.path() / "b.json").string(),
                                                   (dir.path() / "a.json").string()};
  CHECK(settings.recentFiles == expectedRecent);

  REQUIRE_FALSE(editor::saveSettings(file, settings).has_value());
  const Settings loaded = editor::loadSettings(file);
  CHECK(loaded.windowWidth == 1280);
  CHECK(loaded.windowHeight == 720);
  CHECK(loaded.lightTheme == true);
  CHECK(loaded.grid == false);
  CHECK(loaded.bones == true);
  CHECK(loaded.localAxes == false);
  CHECK(loaded.recentFiles == expectedRecent);

  // The opposite booleans too, so neither value is a default that merely survived.
  Settings flipped;
  flipped.lightTheme = false;
  flipped.grid = true;
  flipped.bones = false;
  flipped.localAxes = true;
  flipped.windowWidth = 333;
  REQUIRE_FALSE(editor::saveSettings(file, flipped).has_value());
  const Settings reloaded = editor::loadSettings(file);
  CHECK(reloaded.lightTheme == false);
  CHECK(reloaded.grid == true);
  CHECK(reloaded.bones == false);
  CHECK(reloaded.localAxes == true);
  CHECK(reloaded.windowWidth == 333);
  CHECK(reloaded.recentFiles.empty());
}

TEST_CASE("app files: the view toggles, Import's auto scale and the motion trails' settings survive a save and a load") {
  TempDir dir;
  const fs::path file = dir.path() / "settings.ini";
  const Settings defaults;
  CHECK_FALSE(defaults.jointLimits);
  CHECK_FALSE(defaults.follow);
  CHECK_FALSE(defaults.showKeys);
  CHECK_FALSE(defaults.selectionSetsPanel);
  CHECK(defaults.autoImportScale);
  CHECK_FALSE(defaults.trails);
  CHECK_FALSE(defaults.trailFrames);

  Settings on;  // every one away from its default
  on.jointLimits = on.follow = on.showKeys = on.selectionSetsPanel = true;
  on.autoImportScale = false;
  on.trails = on.trailsAllJoints = on.trailsWholeRange = true;
  on.trailFrames = 36;
  REQUIRE_FALSE(editor::saveSettings(file, on).has_value());
  const Settings loaded = editor::loadSettings(file);
  CHECK(loaded.jointLimits);
  CHECK(loaded.follow);
  CHECK(loaded.showKeys);
  CHECK(loaded.selectionSetsPanel);
  CHECK_FALSE(loaded.autoImportScale);
  CHECK(loaded.trails);
  CHECK(loaded.trailsAllJoints);
  CHECK(loaded.trailsWholeRange);
  CHECK(loaded.trailFrames == std::optional<int>(36));

  // And back: the defaults written are the defaults read (no frames line: one second at the fps).
  REQUIRE_FALSE(editor::saveSettings(file, defaults).has_value());
  const Settings back = editor::loadSettings(file);
  CHECK_FALSE(back.jointLimits);
  CHECK_FALSE(back.follow);
  CHECK_FALSE(back.showKeys);
  CHECK_FALSE(back.selectionSetsPanel);
  CHECK(back.autoImportScale);
  CHECK_FALSE(back.trails);
  CHECK_FALSE(back.trailsAllJoints);
  CHECK_FALSE(back.trailsWholeRange);
  CHECK_FALSE(back.trailFrames);

  // Bad values keep the defaults; frames out of range are clamped.
  writeFile(file, "[view]\nfollow=maybe\nkeys=2\n[motion_trails]\nmotion_trails_frames=ten\n");
  const Settings bad = editor::loadSettings(file);
  CHECK_FALSE(bad.follow);
  CHECK_FALSE(bad.showKeys);
  CHECK_FALSE(bad.trailFrames);
  writeFile(file, "[motion_trails]\nmotion_trails_frames=-4\n");
  CHECK(editor::loadSettings(file).trailFrames == std::optional<int>(0));
  writeFile(file, "[motion_trails]\nmotion_trails_frames=9999999\n");
  CHECK(editor::loadSettings(file).trailFrames == std::optional<int>(100000));
}

TEST_CASE("app files: recent files are newest first, at most 10, and a reopened file moves to the front") {
  TempDir dir;
  Settings settings;
  for (int i = 0; i < 12; ++i) settings.addRecent(dir.path() / ("pose" + std::to_string(i) + ".json"));
  REQUIRE(settings.recentFiles.size() == 10);
  CHECK(Settings::kMaxRecent == 10);
  // Newest first: pose11 .. pose2; pose0 and pose1 fell off the end.
  for (int k = 0; k < 10; ++k) CHECK(settings.recentFiles[k] == (dir.path() / ("pose" + std::to_string(11 - k) + ".json")).string());

  // Reopening pose5 moves it to the front without duplicating it; the order of the rest is kept.
  settings.addRecent(dir.path() / "pose5.json");
  std::vector<std::string> expected = {(dir.path() / "pose5.json").string()};
  for (const int i : {11, 10, 9, 8, 7, 6, 4, 3, 2}) expected.push_back((dir.path() / ("pose" + std::to_string(i) + ".json")).string());
  CHECK(settings.recentFiles == expected);
  // The same file spelled another way is the same entry.
  settings.addRecent(dir.path() / "sub" / ".." / "pose3.json");
  CHECK(settings.recentFiles.size() == 10);
  CHECK(settings.recentFiles[0] == (dir.path() / "pose3.json").string());
  CHECK(std::count(settings.recentFiles.begin(), settings.recentFiles.end(), (dir.path() / "pose3.json").string()) == 1);
  // A relative path is stored absolute.
  settings.addRecent("relative/pose.json");
  CHECK(settings.recentFiles[0] == (fs::current_path() / "relative" / "pose.json").string());

  // The file keeps the order; a file listing more than 10 loads only the first 10.
  const fs::path file = dir.path() / "settings.ini";
  REQUIRE_FALSE(editor::saveSettings(file, settings).has_value());
  CHECK(editor::loadSettings(file).recentFiles == settings.recentFiles);
  std::string many = "[recent]\n";
  for (int i = 0; i < 14; ++i) many += "recent=/r/" + std::to_string(i) + ".json\n";
  writeFile(file, many);
  const Settings loaded = editor::loadSettings(file);
  REQUIRE(loaded.recentFiles.size() == 10);
  CHECK(loaded.recentFiles.front() == "/r/0.json");
  CHECK(loaded.recentFiles.back() == "/r/9.json");
}

TEST_CASE("app files: a missing settings file gives the defaults") {
  TempDir dir;
  checkDefaults(editor::loadSettings(dir.path() / "no-such-settings.ini"));
  checkDefaults(editor::loadSettings(dir.path()));  // a directory is not a readable file either
}

TEST_CASE("app files: junk lines and bad numbers keep the defaults") {
  TempDir dir;
  const fs::path file = dir.path() / "settings.ini";
  writeFile(file,
            "just some words\n"
            "\n"
            "# window_width=1000\n"
            "[window]\n"
            "window_width=wide\n"
            "window_height=\n"
            "=1200\n"
            "unknown_key=5\n"
            "window_height=99999999999999999999\n"
            "[recent\n");
  checkDefaults(editor::loadSettings(file));

  // Good lines among junk still count; sizes clamp to [320, 16384] x [240, 16384].
  writeFile(file, "junk\nwindow_width=100\nwindow_height=100000\nmore junk\nbones=true\ngrid=0\nrecent=/a/b=c.json\n");
  const Settings loaded = editor::loadSettings(file);
  CHECK(loaded.windowWidth == 320);
  CHECK(loaded.windowHeight == 16384);
  CHECK(loaded.bones == true);
  CHECK(loaded.grid == false);
  CHECK(loaded.recentFiles == std::vector<std::string>{"/a/b=c.json"});  // split at the first '='
  CHECK(loaded.localAxes == true);
}

TEST_CASE("app files: the recovery file of an imported BVH rig keeps how it was imported") {
  TempDir dir;
  editor::Editor editor(humanDocument("clip.bvh"));
  editor.setParam(0, 0.25f);
  const fs::path file = dir.path() / "recovery.txt";
  const io::BvhReadOptions imported{.scale = 0.0254, .positionsReplaceOffset = true};
  REQUIRE_FALSE(editor::writeRecovery(file, editor, &imported).has_value());
  const auto recovery = editor::readRecovery(file);
  REQUIRE(recovery.has_value());
  REQUIRE(recovery->bvh.has_value());
  CHECK(recovery->bvh->scale == 0.0254);  // written in its shortest exact form
  CHECK(recovery->bvh->positionsReplaceOffset);
  CHECK(io::readPose(recovery->poseJson, "recovery", editor.skeleton()).value() == editor.pose());

  REQUIRE_FALSE(editor::writeRecovery(file, editor).has_value());  // a posekit rig: no such line
  CHECK_FALSE(editor::readRecovery(file)->bvh.has_value());
}

TEST_CASE("app files: the recovery file holds the absolute rig path and a readable pose") {
  TempDir dir;
  editor::Editor editor(humanDocument("assets/rigs/../rigs/human.json"));  // relative on purpose
  const Skeleton& skeleton = editor.skeleton();
  const int elbow = *skeleton.findParam(*skeleton.findJoint("elbow_l"), "angle");
  const int hipsTy = *skeleton.findParam(*skeleton.findJoint("hips"), "ty");
  const int thighRx = *skeleton.findParam(*skeleton.findJoint("thigh_r"), "rx");
  editor.setParam(elbow, 1.2345678f);
  editor.setParam(hipsTy, -0.125f);
  editor.setParam(thighRx, -0.7f);

  const fs::path file = dir.path() / "state" / "recovery.txt";
  REQUIRE_FALSE(editor::writeRecovery(file, editor).has_value());
  const auto recovery = editor::readRecovery(file);
  REQUIRE(recovery.has_value());
  CHECK(recovery->rigPath.is_absolute());
  CHECK(recovery->rigPath == fs::current_path() / "assets/rigs/../rigs/human.json");
  CHECK(recovery->posePath.empty());
  const auto pose = io::readPose(recovery->poseJson, "recovery", skeleton);
  REQUIRE(pose.ok());
  CHECK(pose.warnings().empty());
  CHECK(pose.value() == editor.pose());  // writePose promises an exact round trip
  CHECK(pose.value().params[elbow] == doctest::Approx(1.2345678f).epsilon(1e-6));

  // After a save the pose path is recorded too, absolute.
  editor.markSaved("saved/pose.json");
  REQUIRE_FALSE(editor::writeRecovery(file, editor).has_value());
  const auto saved = editor::readRecovery(file);
  REQUIRE(saved.has_value());
  CHECK(saved->posePath == fs::current_path() / "saved/pose.json");
  CHECK(saved->rigPath == recovery->rigPath);
}

TEST_CASE("app files: a missing or malformed recovery file reads as nothing") {
  TempDir dir;
  CHECK_FALSE(editor::readRecovery(dir.path() / "missing.txt").has_value());
  const struct {
    const char* name;
    const char* text;
  } kBad[] = {
      {"empty", ""},
      {"one line", "rig=/rigs/human.json\n"},
      {"one line, no newline", "rig=/rigs/human.json"},
      {"no rig line", "pose=/p.json\nrig=/rigs/human.json\n{}\n"},
      {"misspelt pose line", "rig=/rigs/human.json\nposes=/p.json\n{}\n"},
      {"not a recovery file", "{\n  \"format\": \"posekit-pose\"\n}\n"},
  };
  for (const auto& row : kBad) {
    CAPTURE(row.name);
    const fs::path file = dir.path() / "recovery.txt";
    writeFile(file, row.text);
    CHECK_FALSE(editor::readRecovery(file).has_value());
  }
}

TEST_CASE("app files: configDirectory honours POSEKIT_CONFIG_DIR, then XDG_CONFIG_HOME, then HOME") {
  {
    EnvGuard config("POSEKIT_CONFIG_DIR", "/tmp/posekit-config-test");
    EnvGuard xdg("XDG_CONFIG_HOME", "/tmp/xdg-should-lose");
    CHECK(editor::configDirectory() == fs::path("/tmp/posekit-config-test"));
  }
  {
    EnvGuard config("POSEKIT_CONFIG_DIR", "");  // empty counts as unset
    EnvGuard xdg("XDG_CONFIG_HOME", "/tmp/xdg-home");
    CHECK(editor::configDirectory() == fs::path("/tmp/xdg-home/posekit"));
  }
  {
    EnvGuard config("POSEKIT_CONFIG_DIR", std::nullopt);
    EnvGuard xdg("XDG_CONFIG_HOME", std::nullopt);
    EnvGuard home("HOME", "/home/someone");
    CHECK(editor::configDirectory() == fs::path("/home/someone/.config/posekit"));
  }
}

TEST_CASE("app files: the recovery file carries an unsaved animation after the pose") {
  auto skeleton = std::make_shared<const Skeleton>(test::build(
      {test::spec("root", std::nullopt, JointType::Fixed), test::spec("elbow", "root", JointType::Revolute, {0.3f, 0, 0})},
      "recovery-rig"));
  editor::Editor editor(editor::Document{skeleton, "rig.json", defaultPose(*skeleton), {}, std::nullopt, {}});
  const fs::path file = fs::temp_directory_path() / "posekit_recovery_anim_test.posekit";
  // Saved animation: nothing after the pose.
  REQUIRE_FALSE(editor::writeRecovery(file, editor).has_value());
  REQUIRE(editor::readRecovery(file).has_value());
  CHECK(editor::readRecovery(file)->animationJson.empty());
  // A key makes it unsaved: it is written and reads back into the same animation.
  editor.setParam(0, 0.5f);
  editor.keyJoint(1);
  REQUIRE_FALSE(editor::writeRecovery(file, editor).has_value());
  const auto recovery = editor::readRecovery(file);
  REQUIRE(recovery.has_value());
  REQUIRE_FALSE(recovery->animationJson.empty());
  const auto animation = io::readAnimation(recovery->animationJson, "recovered", *skeleton);
  REQUIRE(animation.ok());
  CHECK(animation.value() == editor.animation());
  const auto pose = io::readPose(recovery->poseJson, "recovered", *skeleton);
  REQUIRE(pose.ok());
  CHECK(pose.value() == editor.pose());
  fs::remove(file);
}
