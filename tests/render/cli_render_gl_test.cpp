// `posekit render`, run in-process through cli::run: the PNG it writes, and its exit codes
// (0 written, 1 a bad file, 2 a bad command line).

#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <doctest/doctest.h>

#include "support/cli_run.hpp"

#include "cli/cli.hpp"
#include "offscreen/offscreen_renderer.hpp"
#include "scene/image.hpp"
#include "support/image_compare.hpp"
#include "support/render_scene.hpp"

using namespace posekit;
namespace fs = std::filesystem;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";

using Run = test::CliRun;

Run run(const std::vector<std::string>& args) { return test::runCli(args); }

// A fresh path in the test output folder (an old file of that name is removed first).
std::string outputFile(const std::string& name) {
  const fs::path path = test::outputPath("cli/" + name);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  fs::remove(path, ec);
  return path.string();
}

}  // namespace

TEST_CASE("cli render: writes a PNG of the requested --size that readPng reads back") {
  const struct { const char* size; int width; int height; const char* camera; } kRows[] = {
      {"320x240", 320, 240, "three-quarter"},
      {"100x180", 100, 180, "front"},
      {"64x64", 64, 64, "30,10,5"},
  };
  for (const auto& row : kRows) {
    CAPTURE(row.size);
    CAPTURE(row.camera);
    const std::string out = outputFile(std::string("human-") + row.size + ".png");
    const Run r = run({"render", kHumanRig, "--pose", std::string(POSEKIT_SOURCE_DIR) + "/assets/poses/reaching.json",
                       "--size", row.size, "--camera", row.camera, "--select", "elbow_l", "--out", out});
    INFO(r.err);
    REQUIRE(r.code == cli::kExitOk);
    CHECK(r.err.empty());
    std::string error;
    const auto image = scene::readPng(out, &error);
    REQUIRE_MESSAGE(image.has_value(), error);
    CHECK(image->width == row.width);
    CHECK(image->height == row.height);
    // Not a blank frame: the figure's boxes differ from the background at the centre of the
    // image, so more than one colour appears.
    const std::uint8_t* corner = image->pixel(0, 0);
    int differentFromCorner = 0;
    for (int y = 0; y < image->height; ++y) {
      for (int x = 0; x < image->width; ++x) {
        const std::uint8_t* p = image->pixel(x, y);
        if (std::abs(int(p[0]) - int(corner[0])) + std::abs(int(p[1]) - int(corner[1])) +
                std::abs(int(p[2]) - int(corner[2])) > 60) {
          ++differentFromCorner;
        }
      }
    }
    CHECK(differentFromCorner > image->width * image->height / 50);
  }
}

TEST_CASE("cli render: the PNG holds the same pixels as the in-process renderer") {
  const std::string out = outputFile("human-tpose-front.png");
  const std::string size = std::to_string(test::kImageSize) + "x" + std::to_string(test::kImageSize);
  const Run r = run({"render", kHumanRig, "--camera", "front", "--size", size, "--out", out});
  INFO(r.err);
  REQUIRE(r.code == cli::kExitOk);
  const auto written = scene::readPng(out);
  REQUIRE(written.has_value());

  Skeleton human = test::loadRig("human");
  Pose pose = defaultPose(human);
  const test::Scene scene(std::move(human), std::move(pose), scene::CameraPreset::Front);
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image direct = scene.render(renderer);
  CHECK(*written == direct);
}

TEST_CASE("cli render: bad --size, --camera or --select exit 2 with the usage line") {
  const struct { const char* name; std::vector<std::string> args; const char* message; } kBad[] = {
      {"size without x", {"--size", "256"}, "posekit render: --size 256: expected WIDTHxHEIGHT, e.g. 1280x720\n"},
      {"size zero", {"--size", "0x10"}, "posekit render: --size 0x10: expected WIDTHxHEIGHT, e.g. 1280x720\n"},
      {"size negative", {"--size", "-5x10"}, "posekit render: --size -5x10: expected WIDTHxHEIGHT, e.g. 1280x720\n"},
      {"size too large", {"--size", "20000x10"},
       "posekit render: --size 20000x10: expected WIDTHxHEIGHT, e.g. 1280x720\n"},
      {"size junk", {"--size", "12x3px"}, "posekit render: --size 12x3px: expected WIDTHxHEIGHT, e.g. 1280x720\n"},
      {"size missing", {"--size"}, "posekit render: --size needs a value\n"},
      {"camera unknown", {"--camera", "sideways"},
       "posekit render: --camera sideways: expected front, back, left, right, side, top, three-quarter or "
       "YAW,PITCH,DIST\n"},
      {"camera two numbers", {"--camera", "30,10"},
       "posekit render: --camera 30,10: expected front, back, left, right, side, top, three-quarter or "
       "YAW,PITCH,DIST\n"},
      {"camera zero distance", {"--camera", "30,10,0"},
       "posekit render: --camera 30,10,0: expected front, back, left, right, side, top, three-quarter or "
       "YAW,PITCH,DIST\n"},
      {"select unknown", {"--select", "elbow_x"}, "posekit render: --select: unknown joint \"elbow_x\"\n"},
      {"select missing", {"--select"}, "posekit render: --select needs a value\n"},
      {"gizmo unknown", {"--select", "hips", "--gizmo", "world"},
       "posekit render: --gizmo world: expected gimbal, local or none\n"},
      {"gizmo missing", {"--gizmo"}, "posekit render: --gizmo needs a value\n"},
  };
  for (const auto& row : kBad) {
    CAPTURE(row.name);
    const std::string out = outputFile(std::string("bad-") + row.name + ".png");
    std::vector<std::string> args = {"render", kHumanRig, "--out", out};
    args.insert(args.end(), row.args.begin(), row.args.end());
    const Run r = run(args);
    CHECK(r.code == cli::kExitUsage);
    CHECK(r.err.starts_with(row.message));
    CHECK(r.err.find("usage: posekit render RIG") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("cli render: a missing rig exits 1 naming the file, and writes nothing") {
  const std::string missing = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/no-such-rig.json";
  const std::string out = outputFile("missing-rig.png");
  const Run r = run({"render", missing, "--out", out});
  CHECK(r.code == cli::kExitBadFile);
  CHECK(r.err.find("no-such-rig.json") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}
