// The onion skin drawn: posekit render --ghosts against a golden, the ghosts' tints on each side
// of the arm in the picture, the ID pass ignoring them, and --ghosts' bad command lines.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "offscreen/offscreen_renderer.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "render/box_renderer.hpp"
#include "render/offscreen_target.hpp"
#include "scene/image.hpp"
#include "scene/onion_skin.hpp"
#include "support/cli_run.hpp"
#include "support/image_compare.hpp"
#include "support/render_scene.hpp"

using namespace posekit;
namespace fs = std::filesystem;

namespace {

const std::string kHuman = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json";
const std::string kWave = std::string(POSEKIT_SOURCE_DIR) + "/assets/anims/wave.json";

std::string outputFile(const std::string& name) {
  const fs::path path = test::outputPath("ghosts/" + name);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  fs::remove(path, ec);
  return path.string();
}

scene::Image renderCli(const std::vector<std::string>& extra, const std::string& name,
                       const std::string& camera = "front") {
  const std::string out = outputFile(name);
  std::vector<std::string> args = {"render", kHuman, "--anim", kWave, "--frame", "8", "--camera", camera,
                                   "--size", "256x256", "--out", out};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = test::runCli(args);
  INFO(r.err);
  REQUIRE(r.code == cli::kExitOk);
  auto image = scene::readPng(out);
  REQUIRE(image.has_value());
  return std::move(*image);
}

// Pixels where `ghosted` differs from `plain` and is warmer (red above blue) or cooler.
struct TintCount {
  int warm = 0;
  int cool = 0;
  int minX = 1 << 30, maxX = -1;
};
TintCount tintsChanged(const scene::Image& ghosted, const scene::Image& plain, int x0, int x1) {
  TintCount count;
  for (int y = 0; y < ghosted.height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* g = ghosted.pixel(x, y);
      const std::uint8_t* p = plain.pixel(x, y);
      const int change = std::abs(g[0] - p[0]) + std::abs(g[1] - p[1]) + std::abs(g[2] - p[2]);
      if (change < 24) continue;
      if (g[0] > g[2] + 20) ++count.warm;
      if (g[2] > g[0] + 20) ++count.cool;
      count.minX = std::min(count.minX, x);
      count.maxX = std::max(count.maxX, x);
    }
  }
  return count;
}

}  // namespace

TEST_CASE("onion skin: posekit render --ghosts of the rising arm matches its golden") {
  const scene::Image image = renderCli({"--ghosts", "3", "--ghost-step", "2"}, "human-wave-ghosts.png");
  const test::GoldenCheck check =
      test::checkGolden("human-wave-ghosts", image, test::GoldenMode::FromEnvironment, {}, test::glDescription());
  CHECK_MESSAGE(check.passed, check.message);
}

TEST_CASE("onion skin: the ghosts show warm and cool around the arm, and only there") {
  const scene::Image plain = renderCli({}, "plain.png");
  const scene::Image ghosted = renderCli({"--ghosts", "3", "--ghost-step", "2"}, "ghosted.png");
  REQUIRE(plain.width == ghosted.width);
  // Seen from the front the figure's left arm is on the image's right: the ghosts of the rising
  // arm lie there, before it (warm: frames 2, 4, 6, lower) and after it (cool: 10, 12, 14, higher).
  const TintCount right = tintsChanged(ghosted, plain, ghosted.width / 2, ghosted.width);
  CHECK(right.warm > 30);
  CHECK(right.cool > 30);
  // The right arm, legs and head move only with the spine's small turn (4 degrees over the clip):
  // on the other half the ghosts show as thin edges, far fewer pixels than around the left arm.
  const TintCount left = tintsChanged(ghosted, plain, 0, ghosted.width / 2 - 20);
  MESSAGE("left arm side: ", right.warm, " warm, ", right.cool, " cool; other side ", left.warm + left.cool);
  CHECK(5 * (left.warm + left.cool) < right.warm + right.cool);
  // The live figure is drawn solid over its ghosts: the middle of the live upper arm is the same pixel.
  CHECK(std::equal(plain.pixel(150, 45), plain.pixel(150, 45) + 3, ghosted.pixel(150, 45)));

  // Keys mode: the nearest keys are frames 0 and 12 (the upper arm's and elbow's keys), one each side.
  const scene::Image keys = renderCli({"--ghosts", "1", "--ghost-mode", "keys"}, "keys.png");
  const TintCount k = tintsChanged(keys, plain, keys.width / 2, keys.width);
  CHECK(k.warm > 30);
  CHECK(k.cool > 30);
  CHECK(keys != ghosted);
}

TEST_CASE("onion skin: a ghost all but coplanar with the live chest does not show through it") {
  // Seen three-quarter, the spine's ghosts (it turns 4 degrees over the clip) lie within a
  // hair of the live chest's faces. Without the ghosts' depth offset they z-fought it: 691 of
  // this rectangle's pixels changed, a stipple over the chest's front and side.
  const scene::Image plain = renderCli({}, "three-quarter-plain.png", "three-quarter");
  const scene::Image ghosted = renderCli({"--ghosts", "3", "--ghost-step", "2"}, "three-quarter-ghosted.png",
                                         "three-quarter");
  REQUIRE(plain.width == 256);
  // The chest below the shoulders in the 256x256 three-quarter frame, clear of the arm's ghosts.
  const int x0 = 92, x1 = 128, y0 = 70, y1 = 126;
  int changed = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* g = ghosted.pixel(x, y);
      const std::uint8_t* p = plain.pixel(x, y);
      if (std::abs(g[0] - p[0]) + std::abs(g[1] - p[1]) + std::abs(g[2] - p[2]) >= 24) ++changed;
    }
  }
  MESSAGE(changed, " of ", (x1 - x0) * (y1 - y0), " chest pixels changed by the ghosts");
  CHECK(changed < 40);
  // And the arm's ghosts still show beside it.
  CHECK(tintsChanged(ghosted, plain, x1 + 4, ghosted.width).warm > 30);
}

TEST_CASE("onion skin: the ID pass never shows the ghosts") {
  auto rig = io::loadRigFile(kHuman);
  REQUIRE(rig.ok());
  const Skeleton skeleton = std::move(rig).value();
  auto anim = io::loadAnimationFile(kWave, skeleton);
  REQUIRE(anim.ok());
  const Animation animation = std::move(anim).value();
  FkBuffers fk(skeleton);
  const Pose pose = samplePose(skeleton, animation, 8.0);
  computeForwardKinematics(skeleton, pose, fk);

  scene::DrawList list;
  list.boxes.addFigure(skeleton, fk.world, scene::SceneOptions{});
  scene::OnionSkin onion;
  onion.build(skeleton, animation, 8.0, pose, {.enabled = true, .before = 3, .after = 3, .step = 2},
              scene::darkPalette(), list.ghosts);
  REQUIRE(list.ghosts.boxes().size() > 50);
  scene::DrawList figureOnly;
  figureOnly.boxes.addFigure(skeleton, fk.world, scene::SceneOptions{});

  offscreen::OffscreenRenderer renderer(160, 160);  // its context stays current for what follows
  scene::OrbitCamera camera;
  camera.applyPreset(scene::CameraPreset::Front);
  camera.frame(proxyBounds(skeleton, fk.world), 1.0f);
  render::FrameSettings frame;
  frame.width = frame.height = 160;
  frame.grid = false;
  scene::Image shaded, shadedWithout;
  renderer.render(list, camera, frame, shaded);  // the shaded frame does show them
  renderer.render(figureOnly, camera, frame, shadedWithout);
  CHECK(shaded != shadedWithout);

  // The ID pass (what a click in the window reads) of a list holding ghosts: the figure's ids only.
  render::BoxRenderer boxes;
  render::OffscreenTarget target(160, 160, 0);
  scene::Image ids, idsWithout;
  target.bind();
  boxes.drawIds(list, camera, 160, 160);
  target.readPixels(ids);
  target.bind();
  boxes.drawIds(figureOnly, camera, 160, 160);
  target.readPixels(idsWithout);
  CHECK(ids == idsWithout);
}

TEST_CASE("onion skin: --ghosts refuses bad command lines with the reason") {
  const struct { const char* name; std::vector<std::string> args; const char* message; } rows[] = {
      {"no anim", {"render", kHuman, "--ghosts", "3", "--out", "g.png"}, "posekit render: --ghosts needs --anim\n"},
      {"zero", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghosts", "0", "--out", "g.png"},
       "posekit render: --ghosts 0: expected N (1..10) or BEFORE,AFTER (0..10 each)\n"},
      {"eleven", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghosts", "11", "--out", "g.png"},
       "posekit render: --ghosts 11: expected N (1..10) or BEFORE,AFTER (0..10 each)\n"},
      {"both zero", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghosts", "0,0", "--out", "g.png"},
       "posekit render: --ghosts 0,0: expected N (1..10) or BEFORE,AFTER (0..10 each)\n"},
      {"bad mode", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghosts", "2", "--ghost-mode", "key", "--out", "g.png"},
       "posekit render: --ghost-mode key: expected frames or keys\n"},
      {"bad step", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghosts", "2", "--ghost-step", "0.5", "--out", "g.png"},
       "posekit render: --ghost-step 0.5: expected a whole number of frames, 1..100\n"},
      {"step alone", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghost-step", "2", "--out", "g.png"},
       "posekit render: --ghost-mode and --ghost-step need --ghosts\n"},
      {"with ids", {"render", kHuman, "--anim", kWave, "--frame", "8", "--ghosts", "2", "--ids", "--out", "g.png"},
       "posekit render: --ghosts cannot be combined with --ids (ghosts are never picked)\n"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const auto r = test::runCli(row.args);
    CHECK(r.code == cli::kExitUsage);
    CHECK(r.err.substr(0, r.err.find('\n') + 1) == row.message);
  }
}
