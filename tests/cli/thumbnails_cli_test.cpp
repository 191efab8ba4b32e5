// posekit thumbnails, in-process: one PNG per pose file, named by its cache key; a broken pose
// file reported with FILE:LINE:COL while the others are still drawn, and exit 1 at the end.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/io/rig_json.hpp"
#include "scene/image.hpp"
#include "scene/thumbnail.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

namespace {

const std::string kRig = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";
const std::filesystem::path kPoses = POSEKIT_SOURCE_DIR "/assets/poses";

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string rigText() {
  auto rig = io::loadRigFile(kRig);
  REQUIRE(rig.ok());
  return io::writeRig(rig.value());
}

// Pixels that differ from the top-left corner's (the background) by more than 16 in a channel.
int figurePixels(const scene::Image& image) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(int(image.rgba[i + c]) - int(image.rgba[c])) > 16) {
        ++n;
        break;
      }
    }
  }
  return n;
}

}  // namespace

TEST_CASE("posekit thumbnails: one PNG per pose, a broken file reported and the others still written, exit 1") {
  test::TempDir dir;
  const std::filesystem::path poses = dir.path() / "poses";
  std::filesystem::create_directories(poses);
  for (const char* name : {"reaching.json", "sitting.json", "t-pose.json"}) std::filesystem::copy_file(kPoses / name, poses / name);
  // An unknown joint on line 5, column 18 (its name's opening quote), between good files.
  std::ofstream(poses / "broken.json") << "{\n  \"format\": \"posekit-pose\",\n  \"version\": 1,\n  \"values\": {\n    \"spine\": {}, \"nobody\": {}\n  }\n}\n";
  std::ofstream(poses / "notes.txt") << "not a pose";

  const auto run = test::runCli({"thumbnails", poses.string(), "--rig", kRig, "--size", "128x96"});
  CAPTURE(run.err);
  CHECK(run.code == 1);
  CHECK(run.err.find((poses / "broken.json").string() + ":5:18: ") != std::string::npos);
  CHECK(run.err.find("unknown joint \"nobody\"") != std::string::npos);
  CHECK(run.err.find("3 of 4 thumbnails") != std::string::npos);

  const std::filesystem::path cache = poses / ".thumbnails";
  const std::string rig = rigText();
  std::vector<std::string> expected;
  for (const char* name : {"reaching.json", "sitting.json", "t-pose.json"}) {
    CAPTURE(name);
    const auto png = scene::thumbnailPath(cache, poses / name, scene::thumbnailKey(readFile(poses / name), rig, 128, 96));
    expected.push_back(png.filename().string());
    CHECK(run.out.find(png.string()) != std::string::npos);
    const auto image = scene::readPng(png);
    REQUIRE(image);
    CHECK(image->width == 128);
    CHECK(image->height == 96);
    CHECK(figurePixels(*image) > 500);  // the figure is in the picture
  }
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(cache)) found.push_back(entry.path().filename().string());
  std::sort(found.begin(), found.end());
  CHECK(found == expected);

  // A changed pose gets a new thumbnail and its old one goes; the others are drawn again in place.
  std::filesystem::remove(poses / "broken.json");
  std::ofstream(poses / "t-pose.json", std::ios::app) << "\n";
  const auto again = test::runCli({"thumbnails", poses.string(), "--rig", kRig, "--size", "128x96"});
  CHECK(again.code == 0);
  CHECK_FALSE(std::filesystem::exists(cache / expected[2]));
  CHECK(std::filesystem::exists(scene::thumbnailPath(cache, poses / "t-pose.json",
                                                    scene::thumbnailKey(readFile(poses / "t-pose.json"), rig, 128, 96))));
  CHECK(std::filesystem::exists(cache / expected[0]));
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(cache)) ++count;
  CHECK(count == 3);
}

TEST_CASE("posekit thumbnails: the command line") {
  CHECK(test::runCli({"thumbnails", "--rig", kRig}).code == 2);  // no DIR
  CHECK(test::runCli({"thumbnails", kPoses.string()}).code == 2);  // no --rig
  CHECK(test::runCli({"thumbnails", kPoses.string(), "--rig", kRig, "--size", "big"}).code == 2);
  const auto missingRig = test::runCli({"thumbnails", kPoses.string(), "--rig", "/nonexistent/rig.json"});
  CHECK(missingRig.code == 1);
  CHECK(missingRig.err.find("/nonexistent/rig.json") != std::string::npos);
  const auto help = test::runCli({"thumbnails", "--help"});
  CHECK(help.code == 0);
  CHECK(help.out.find("FILE:LINE:COL") != std::string::npos);
}
