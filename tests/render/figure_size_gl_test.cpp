// A figure far from a person's size, drawn as the window draws it (the camera's clipping planes and
// the ground grid sized to the figure): the CMU walk read at scale 1, 150 m tall, and at 1e-4, 1.5 cm
// tall. Each matches its golden, and in each the grid shows: drawing it changes a fair share of
// the image.

#include <cstdlib>
#include <string>

#include <doctest/doctest.h>

#include "offscreen/offscreen_renderer.hpp"
#include "posekit/animation/animation.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/io/import_scale.hpp"
#include "posekit/io/interchange.hpp"
#include "scene/ground_grid.hpp"
#include "support/image_compare.hpp"
#include "support/render_scene.hpp"

using namespace posekit;

namespace {

// The walk at its frame 60, read at `scale`, framed from three-quarter view like a new figure.
test::Scene walkAt(double scale) {
  io::ImportOptions options;
  options.bvh.scale = scale;
  auto figure = io::importFigure(POSEKIT_SOURCE_DIR "/tests/data/real/bvh/cmu_02_02_dazfriendly.bvh", options);
  REQUIRE_MESSAGE(figure.ok(), (figure.ok() ? std::string() : figure.error().toString()));
  Skeleton skeleton = std::move(figure.value().skeleton);
  Pose pose = defaultPose(skeleton);
  sampleAnimation(skeleton, *figure.value().animation, 60.0, pose.params);
  clampToLimits(skeleton, pose);
  test::Scene scene(std::move(skeleton), std::move(pose), scene::CameraPreset::ThreeQuarter);
  const float height = static_cast<float>(io::restHeight(scene.skeleton));
  scene.camera.sceneSize = height;
  scene.camera.frame(proxyBounds(scene.skeleton, scene.fk.world), 1.0f);
  const glm::vec3 root(scene.fk.world.front()[3]);
  scene.options.gridLayout = scene::gridForFigure(height, root.x, root.z);
  return scene;
}

// Pixels that differ by more than 8/255 in some channel.
int differingPixels(const scene::Image& a, const scene::Image& b) {
  int count = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    bool differs = false;
    for (std::size_t c = 0; c < 3; ++c) differs = differs || std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > 8;
    count += differs ? 1 : 0;
  }
  return count;
}

void checkWalk(const std::string& caseName, double scale) {
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  test::Scene scene = walkAt(scale);
  const scene::Image image = scene.render(renderer);
  const test::GoldenCheck check = test::checkGolden(caseName, image, test::GoldenMode::FromEnvironment, {},
                                                    test::glDescription());
  if (test::updatingGoldens()) MESSAGE(check.message);
  CHECK_MESSAGE(check.passed, check.message);
  scene.options.grid = false;
  const scene::Image bare = scene.render(renderer);
  // With the grid, more than 2% of the frame changes: its lines show, neither too fine nor all off screen.
  CHECK(differingPixels(image, bare) > test::kImageSize * test::kImageSize / 50);
}

}  // namespace

TEST_CASE("render: a 150 m figure (centimetres read as metres) stands on a grid it can be seen on, and matches its golden") {
  checkWalk("walk-150m-three-quarter", 1.0);
}

TEST_CASE("render: a 1.5 cm figure stands on a grid it can be seen on, and matches its golden") {
  checkWalk("walk-15mm-three-quarter", 1e-4);
}
