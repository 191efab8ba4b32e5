// posekit render with an animation: a frame sequence from a pattern, and a rendered frame of a
// keyed animation equal to the render of the pose sampled at that frame.

#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "scene/image.hpp"
#include "support/cli_run.hpp"
#include "support/image_compare.hpp"

namespace fs = std::filesystem;
using posekit::cli::kExitOk;
using posekit::cli::kExitUsage;

namespace {

const std::string kHuman = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kWave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";

fs::path freshDir(const std::string& name) {
  const fs::path dir = test::outputPath("anim/" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("anim render: --frames A:B writes one PNG per frame through the %d pattern") {
  const fs::path dir = freshDir("sequence");
  const auto r = test::runCli({"render", kHuman, "--anim", kWave, "--frames", "10:13", "--size", "96x64", "--out",
                               (dir / "f%04d.png").string()});
  REQUIRE(r.code == kExitOk);
  for (int frame = 10; frame <= 13; ++frame) {
    const fs::path file = dir / ("f00" + std::to_string(frame) + ".png");
    CAPTURE(file);
    const auto image = posekit::scene::readPng(file);
    REQUIRE(image.has_value());
    CHECK(image->width == 96);
    CHECK(image->height == 64);
  }
  CHECK(!fs::exists(dir / "f0009.png"));
  CHECK(!fs::exists(dir / "f0014.png"));
  // The arm rises between frame 10 and 13, so the frames differ.
  CHECK(*posekit::scene::readPng(dir / "f0010.png") != *posekit::scene::readPng(dir / "f0013.png"));
}

TEST_CASE("anim render: a rendered frame equals the render of the pose sampled at that frame") {
  const fs::path dir = freshDir("sampled");
  const std::string pose = (dir / "pose.json").string();
  REQUIRE(test::runCli({"sample", kHuman, "--anim", kWave, "--frame", "20", "--out", pose}).code == kExitOk);
  const std::string fromAnimation = (dir / "anim-%d.png").string();
  REQUIRE(test::runCli({"render", kHuman, "--anim", kWave, "--frames", "20:20", "--size", "160x120", "--out", fromAnimation})
              .code == kExitOk);
  REQUIRE(test::runCli({"render", kHuman, "--pose", pose, "--size", "160x120", "--out", (dir / "pose.png").string()})
              .code == kExitOk);
  const auto a = posekit::scene::readPng(dir / "anim-20.png");
  const auto b = posekit::scene::readPng(dir / "pose.png");
  REQUIRE(a.has_value());
  REQUIRE(b.has_value());
  CHECK(*a == *b);  // same pose, same framing, deterministic renderer: identical bytes
}

TEST_CASE("anim render: --frames needs --anim and an output pattern with one %d") {
  const struct { const char* name; std::vector<std::string> args; const char* message; } rows[] = {
      {"no anim", {"render", kHuman, "--frames", "0:3", "--out", "f%d.png"}, "posekit render: --frames needs --anim\n"},
      {"no pattern", {"render", kHuman, "--anim", kWave, "--frames", "0:3", "--out", "f.png"},
       "posekit render: --out f.png: with --frames, give a pattern with one %d, e.g. 'frames/%04d.png'\n"},
      {"two patterns", {"render", kHuman, "--anim", kWave, "--frames", "0:3", "--out", "%d-%d.png"},
       "posekit render: --out %d-%d.png: with --frames, give a pattern with one %d, e.g. 'frames/%04d.png'\n"},
      {"backwards range", {"render", kHuman, "--anim", kWave, "--frames", "5:2", "--out", "f%d.png"},
       "posekit render: --frames 5:2: expected A:B, whole frames with A <= B\n"},
      {"with --frame", {"render", kHuman, "--anim", kWave, "--frames", "0:3", "--frame", "1", "--out", "f%d.png"},
       "posekit render: --frames cannot be combined with --frame or --time\n"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const auto r = test::runCli(row.args);
    CHECK(r.code == kExitUsage);
    CHECK(r.err.starts_with(row.message));
  }
}
