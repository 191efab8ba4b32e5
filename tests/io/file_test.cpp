// Whole-file reading and atomic writing, in a fresh temporary directory per case.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/temp_dir.hpp"

#include "posekit/io/file.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"

using namespace posekit;
namespace fs = std::filesystem;

namespace {

using test::TempDir;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void spit(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST_CASE("io: readTextFile gives the bytes exactly") {
  TempDir dir;
  const std::string bytes = std::string("line one\r\nline two\n\0binary\xff tail", 30);
  spit(dir / "data.bin", bytes);
  const auto result = io::readTextFile(dir / "data.bin");
  REQUIRE_MESSAGE(result.ok(), (result.ok() ? std::string() : result.error().toString()));
  CHECK(result.value() == bytes);

  spit(dir / "empty.json", "");
  const auto empty = io::readTextFile(dir / "empty.json");
  REQUIRE(empty.ok());
  CHECK(empty.value().empty());
}

TEST_CASE("io: readTextFile of a missing file names the path and the reason") {
  TempDir dir;
  const fs::path missing = dir / "missing.json";
  const auto result = io::readTextFile(missing);
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().toString() == missing.string() + ": cannot open: No such file or directory");
  CHECK(result.error().path == missing.string());
  CHECK(result.error().line == 0);
}

TEST_CASE("io: readTextFile of a directory is an error") {
  TempDir dir;
  const auto result = io::readTextFile(dir.path());
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().toString() == dir.path().string() + ": cannot read: is a directory");
}

TEST_CASE("io: writeTextFileAtomic writes, replaces, and leaves no temporary files") {
  TempDir dir;
  const fs::path target = dir / "rig.json";
  CHECK_FALSE(io::writeTextFileAtomic(target, "first version\n").has_value());
  CHECK(slurp(target) == "first version\n");
  CHECK(dir.entries() == std::vector<std::string>{"rig.json"});

  // A shorter replacement must not leave the old tail behind.
  CHECK_FALSE(io::writeTextFileAtomic(target, "2nd").has_value());
  CHECK(slurp(target) == "2nd");
  CHECK(dir.entries() == std::vector<std::string>{"rig.json"});

  const std::string big(1 << 20, 'x');
  CHECK_FALSE(io::writeTextFileAtomic(target, big).has_value());
  CHECK(slurp(target) == big);

  CHECK_FALSE(io::writeTextFileAtomic(target, "").has_value());
  CHECK(fs::file_size(target) == 0u);
  CHECK(dir.entries() == std::vector<std::string>{"rig.json"});
}

TEST_CASE("io: writeTextFileAtomic into a missing directory names the path") {
  TempDir dir;
  const fs::path target = dir / "no-such-dir" / "out.json";
  const auto error = io::writeTextFileAtomic(target, "text");
  REQUIRE(error.has_value());
  CHECK(*error == target.string() + ": cannot write: No such file or directory");
  CHECK(dir.entries().empty());
}

TEST_CASE("io: writeTextFileAtomic over a directory fails and cleans up its temporary file") {
  TempDir dir;
  fs::create_directory(dir / "taken");
  const fs::path target = dir / "taken";
  const auto error = io::writeTextFileAtomic(target, "text");
  REQUIRE(error.has_value());
  CHECK(error->starts_with(target.string() + ": cannot write: "));
  CHECK(dir.entries() == std::vector<std::string>{"taken"});
  CHECK(fs::is_directory(target));
}

TEST_CASE("io: saveRigFile and savePoseFile read back through loadRigFile and loadPoseFile") {
  TempDir dir;
  const auto rig = io::readRig(R"({"format": "posekit-rig", "version": 1, "name": "saved", "joints": [
    {"name": "root", "parent": null, "type": "revolute", "axis": [0, 1, 0],
     "dofs": [{"name": "angle", "min": -45, "max": 45}]}]})", "rig.json");
  REQUIRE(rig.ok());
  CHECK_FALSE(io::saveRigFile(dir / "saved.json", rig.value()).has_value());
  const auto loaded = io::loadRigFile(dir / "saved.json");
  REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? std::string() : loaded.error().toString()));
  CHECK(loaded.value().name() == "saved");
  CHECK(loaded.value().joint(0).limits[0] == rig.value().joint(0).limits[0]);

  Pose pose = defaultPose(rig.value());
  pose.params[0] = 0.5f;
  CHECK_FALSE(io::savePoseFile(dir / "pose.json", rig.value(), pose).has_value());
  const auto loadedPose = io::loadPoseFile(dir / "pose.json", loaded.value());
  REQUIRE_MESSAGE(loadedPose.ok(), (loadedPose.ok() ? std::string() : loadedPose.error().toString()));
  CHECK(loadedPose.value() == pose);
  CHECK(dir.entries() == std::vector<std::string>{"pose.json", "saved.json"});
}

TEST_CASE("io: loadRigFile and loadPoseFile errors name the path as given") {
  const std::string truncated = std::string(POSEKIT_TEST_DATA_DIR) + "/truncated.json";
  const auto rig = io::loadRigFile(truncated);
  REQUIRE_FALSE(rig.ok());
  CHECK(rig.error().toString() ==
        truncated + ":10:1: invalid JSON: syntax error while parsing object - unexpected end of input; expected '}'");

  TempDir dir;
  const auto missingRig = io::loadRigFile(dir / "nope.json");
  REQUIRE_FALSE(missingRig.ok());
  CHECK(missingRig.error().toString() == (dir / "nope.json").string() + ": cannot open: No such file or directory");

  const auto human = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json");
  REQUIRE(human.ok());
  const auto missingPose = io::loadPoseFile(dir / "nope.json", human.value());
  REQUIRE_FALSE(missingPose.ok());
  CHECK(missingPose.error().toString() == (dir / "nope.json").string() + ": cannot open: No such file or directory");
}
