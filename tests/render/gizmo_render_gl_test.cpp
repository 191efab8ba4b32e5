// `posekit render --select JOINT` draws the joint's gizmo over the figure: goldens for a
// spherical joint (rings, view ring, trackball), a revolute joint (one ring) and a free joint
// (rings, arrows and planes), and properties that need no golden (the gizmo stays near the joint,
// is drawn over the boxes, and `--gizmo none` or `local` changes it).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "cli/cli.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "scene/gizmo.hpp"
#include "scene/image.hpp"
#include "support/cli_run.hpp"
#include "support/image_compare.hpp"
#include "support/render_scene.hpp"

using namespace posekit;
namespace fs = std::filesystem;

namespace {

const std::string kHumanRig = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kReaching = std::string(POSEKIT_SOURCE_DIR) + "/assets/poses/reaching.json";

// `posekit render` of the human at the test size, read back.
scene::Image renderCli(const std::string& name, std::vector<std::string> extra) {
  const fs::path path = test::outputPath("gizmo/" + name + ".png");
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  const std::string size = std::to_string(test::kImageSize) + "x" + std::to_string(test::kImageSize);
  std::vector<std::string> args = {"render", kHumanRig, "--pose", kReaching, "--size", size, "--out", path.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const test::CliRun r = test::runCli(args);
  INFO(r.err);
  REQUIRE(r.code == cli::kExitOk);
  std::string error;
  auto image = scene::readPng(path.string(), &error);
  REQUIRE_MESSAGE(image.has_value(), error);
  return std::move(*image);
}

void checkCliAgainstGolden(const std::string& caseName, std::vector<std::string> extra) {
  const scene::Image image = renderCli(caseName, std::move(extra));
  const test::GoldenCheck check = test::checkGolden(caseName, image, test::GoldenMode::FromEnvironment, {}, test::glDescription());
  if (test::updatingGoldens()) MESSAGE(check.message);
  CHECK_MESSAGE(check.passed, check.message);
}

int differingPixels(const scene::Image& a, const scene::Image& b, std::vector<glm::vec2>* where = nullptr) {
  int count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t* p = a.pixel(x, y);
      const std::uint8_t* q = b.pixel(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) {
        ++count;
        if (where) where->emplace_back(static_cast<float>(x), static_cast<float>(y));
      }
    }
  }
  return count;
}

}  // namespace

TEST_CASE("render: posekit render --select upper_arm_l draws its gimbal rings, view ring and trackball and matches its golden") {
  checkCliAgainstGolden("human-upper-arm-l-gizmo", {"--select", "upper_arm_l", "--camera", "front"});
}

TEST_CASE("render: posekit render --select elbow_l draws its one ring and matches its golden") {
  checkCliAgainstGolden("human-elbow-l-gizmo", {"--select", "elbow_l", "--camera", "three-quarter"});
}

TEST_CASE("render: posekit render --select hips draws rings, arrows and planes and matches its golden") {
  checkCliAgainstGolden("human-hips-gizmo", {"--select", "hips", "--camera", "three-quarter"});
}

TEST_CASE("render: posekit render --select thigh_l --limits draws its swing cone and twist arc and matches its golden") {
  checkCliAgainstGolden("human-thigh-l-limits", {"--select", "thigh_l", "--limits", "--gizmo", "none", "--camera", "right"});
}

TEST_CASE("render: --limits draws nothing more for a joint without swing-twist limits") {
  const scene::Image plain = renderCli("elbow-plain", {"--select", "elbow_l", "--gizmo", "none"});
  const scene::Image limits = renderCli("elbow-limits", {"--select", "elbow_l", "--gizmo", "none", "--limits"});
  CHECK(differingPixels(plain, limits) == 0);
  const scene::Image thigh = renderCli("thigh-plain", {"--select", "thigh_l", "--gizmo", "none"});
  const scene::Image cone = renderCli("thigh-limits", {"--select", "thigh_l", "--gizmo", "none", "--limits"});
  CHECK(differingPixels(thigh, cone) > 200);
}

TEST_CASE("render: the gizmo is drawn around its joint, over the boxes, and --gizmo none leaves it out") {
  const scene::Image none = renderCli("hips-none", {"--select", "hips", "--gizmo", "none"});
  const scene::Image gimbal = renderCli("hips-gimbal", {"--select", "hips"});
  const scene::Image local = renderCli("hips-local", {"--select", "hips", "--gizmo", "local"});
  std::vector<glm::vec2> changed;
  CHECK(differingPixels(none, gimbal, &changed) > 200);
  // Every changed pixel lies within the arrows' reach of the hips' origin as the CLI's camera
  // sees it (the same framing as test::framedCamera on the posed figure).
  Skeleton human = test::loadRig("human");
  Pose pose = test::loadPose(human, "reaching");
  FkBuffers fk(human);
  computeForwardKinematics(human, pose, fk);
  const scene::OrbitCamera camera = test::framedCamera(scene::CameraPreset::ThreeQuarter, human, fk);
  const glm::vec2 size(static_cast<float>(test::kImageSize), static_cast<float>(test::kImageSize));
  const glm::vec2 hips = scene::projectToScreen(camera, size, glm::vec3(fk.world[0][3]));
  const float radius = scene::kGizmoRadiusPixels * size.y / 720.0f;
  float farthest = 0.0f;
  for (const glm::vec2& p : changed) farthest = std::max(farthest, glm::length(p - hips));
  CHECK(farthest < radius * scene::kArrowHeadEnd + 4.0f);
  CHECK(farthest > radius);  // the view ring and arrows reach past the rings
  // The hips' own box is under the gizmo, and the gizmo still shows there: pixels inside the
  // box's projection changed too.
  int nearCenter = 0;
  for (const glm::vec2& p : changed) nearCenter += glm::length(p - hips) < 0.6f * radius;
  CHECK(nearCenter > 10);
  // Local mode draws a gizmo too (here the same rings: the hips are not turned in this pose).
  CHECK(differingPixels(none, local) > 200);
}
