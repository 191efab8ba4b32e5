// `posekit render --anim ... --trails JOINTS` draws motion trails over the figure, as the window's
// View > Motion trails does: a golden of the bundled wave at frame 20 with the left wrist's and
// elbow's trails, and properties that need no golden (nothing without --trails, more with more
// frames, errors for a bad joint or a missing --anim).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "cli/cli.hpp"
#include "scene/image.hpp"
#include "support/cli_run.hpp"
#include "support/image_compare.hpp"
#include "support/render_scene.hpp"

using namespace posekit;
namespace fs = std::filesystem;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kWave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";

scene::Image renderWave(const std::string& name, std::vector<std::string> extra) {
  const fs::path path = test::outputPath("trails/" + name + ".png");
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  const std::string size = std::to_string(test::kImageSize) + "x" + std::to_string(test::kImageSize);
  std::vector<std::string> args = {"render", kHumanRig, "--anim", kWave, "--frame", "20", "--camera", "front",
                                   "--size", size, "--out", path.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const test::CliRun r = test::runCli(args);
  INFO(r.err);
  REQUIRE(r.code == cli::kExitOk);
  std::string error;
  auto image = scene::readPng(path.string(), &error);
  REQUIRE_MESSAGE(image.has_value(), error);
  return std::move(*image);
}

// Pixels whose colour differs by more than 30 (summed over RGB) between two images of one size.
int differingPixels(const scene::Image& a, const scene::Image& b) {
  int count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) ++count;
    }
  }
  return count;
}

}  // namespace

TEST_CASE("render: posekit render --trails wrist_l,elbow_l draws the wave's trails and matches its golden") {
  const scene::Image image = renderWave("human-wave-trails", {"--trails", "wrist_l,elbow_l"});
  const test::GoldenCheck check =
      test::checkGolden("human-wave-trails", image, test::GoldenMode::FromEnvironment, {}, test::glDescription());
  if (test::updatingGoldens()) MESSAGE(check.message);
  CHECK_MESSAGE(check.passed, check.message);
}

TEST_CASE("render: --trails adds drawing, and the whole range adds more than +-2 frames") {
  const scene::Image plain = renderWave("plain", {});
  const scene::Image narrow = renderWave("narrow", {"--trails", "wrist_l", "--trail-frames", "2"});
  const scene::Image whole = renderWave("whole", {"--trails", "wrist_l", "--trail-frames", "all"});
  const int few = differingPixels(plain, narrow);
  const int many = differingPixels(plain, whole);
  CHECK(few > 20);
  CHECK(many > 3 * few);
}

TEST_CASE("render: --trails refuses an unknown joint and needs --anim") {
  const test::CliRun unknown = test::runCli({"render", kHumanRig, "--anim", kWave, "--frame", "0", "--trails", "wrist_l,nose",
                                             "--out", test::outputPath("trails/unknown.png").string()});
  CHECK(unknown.code == cli::kExitUsage);
  CHECK(unknown.err.find("--trails: unknown joint \"nose\"") != std::string::npos);
  const test::CliRun noAnim = test::runCli({"render", kHumanRig, "--trails", "wrist_l", "--out",
                                            test::outputPath("trails/no-anim.png").string()});
  CHECK(noAnim.code == cli::kExitUsage);
  CHECK(noAnim.err.find("--trails needs --anim") != std::string::npos);
}
