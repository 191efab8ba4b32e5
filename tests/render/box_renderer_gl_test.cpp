// The shaded frame through OSMesa, against tests/golden/<case>.png (regenerate on purpose with
// scripts/update-goldens), and the properties of a frame that need no golden: repeatable output,
// an empty pose file drawing the default pose, and a moved box failing the comparison.
//
// Each case makes its own OffscreenRenderer; every call makes the renderer's own OSMesa context
// current first, so cases that run the CLI (which makes renderers of its own) can come between.

#include <cstdint>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/vec3.hpp>

#include "offscreen/offscreen_renderer.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/io/pose_json.hpp"
#include "render/box_renderer.hpp"
#include "support/image_compare.hpp"
#include "support/render_scene.hpp"

using namespace posekit;
using scene::CameraPreset;

namespace {


// Renders the scene and checks it against its golden, with the GL renderer in any failure.
void checkSceneAgainstGolden(const std::string& caseName, const test::Scene& scene) {
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image image = scene.render(renderer);
  REQUIRE(image.width == test::kImageSize);
  REQUIRE(image.height == test::kImageSize);
  const test::GoldenCheck check = test::checkGolden(caseName, image, test::GoldenMode::FromEnvironment, {},
                                                    test::glDescription());
  if (test::updatingGoldens()) MESSAGE(check.message);
  CHECK_MESSAGE(check.passed, check.message);
}

test::Scene humanTPoseFront() {
  Skeleton human = test::loadRig("human");
  Pose pose = defaultPose(human);
  return test::Scene(std::move(human), std::move(pose), CameraPreset::Front);
}

}  // namespace

TEST_CASE("render: human T-pose from the front matches its golden") {
  checkSceneAgainstGolden("human-tpose-front", humanTPoseFront());
}

TEST_CASE("render: human walk-contact pose from three-quarter view matches its golden") {
  Skeleton human = test::loadRig("human");
  Pose pose = test::loadPose(human, "walk-contact");
  checkSceneAgainstGolden("human-walk-three-quarter", test::Scene(std::move(human), std::move(pose),
                                                                  CameraPreset::ThreeQuarter));
}

TEST_CASE("render: robot arm from three-quarter view matches its golden") {
  Skeleton arm = test::loadRig("robot_arm");
  Pose pose = defaultPose(arm);
  checkSceneAgainstGolden("robot-arm-three-quarter", test::Scene(std::move(arm), std::move(pose),
                                                                 CameraPreset::ThreeQuarter));
}

TEST_CASE("render: selected elbow_l close up shows its highlight and local axes and matches its golden") {
  // Close up, so losing either the highlight or the axes fails the comparison (here 1.2% and
  // 4.4% of the pixels change). Framed on the whole figure, the axes change only 0.25%: under
  // the 0.5% allowed, so they could vanish unnoticed.
  Skeleton human = test::loadRig("human");
  Pose pose = defaultPose(human);
  test::setParam(human, pose, "elbow_l", "angle", degreesToRadians(45.0f));  // axes off the world axes
  test::Scene scene(std::move(human), std::move(pose), CameraPreset::ThreeQuarter);
  const auto elbow = scene.skeleton.findJoint("elbow_l");
  REQUIRE(elbow.has_value());
  scene.options.selected = scene.options.axesJoint = *elbow;
  // The elbow's box and its axes (a third of a metre each: x and z forward to either side, y up).
  const glm::vec3 elbowPosition(scene.fk.world[*elbow][3]);
  scene.camera.frame(Bounds{elbowPosition + glm::vec3(-0.2f, -0.06f, -0.06f), elbowPosition + glm::vec3(0.2f, 0.3f, 0.2f)},
                     1.0f);
  checkSceneAgainstGolden("human-elbow-l-selected-close-up", scene);
}

TEST_CASE("render: only the selected joint's box takes the selection colour") {
  // Independent of any golden: the ID pass says which pixels show elbow_l; in the shaded frame
  // those are orange (red well above blue) when it is selected, and the left side's blue when not.
  Skeleton human = test::loadRig("human");
  Pose pose = defaultPose(human);
  test::Scene scene(std::move(human), std::move(pose), CameraPreset::Front);
  const auto elbow = scene.skeleton.findJoint("elbow_l");
  const auto forearm = scene.skeleton.findJoint("forearm_twist_l");
  REQUIRE(elbow.has_value());
  REQUIRE(forearm.has_value());
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image ids = scene.renderIds(renderer);
  const auto orangeShare = [&](const scene::Image& shaded, JointIndex joint) {
    int pixels = 0, orange = 0;
    for (int y = 0; y < ids.height; ++y) {
      for (int x = 0; x < ids.width; ++x) {
        const std::uint8_t* id = ids.pixel(x, y);
        if (render::decodePickId(id[0], id[1], id[2]) != static_cast<unsigned>(joint + 1)) continue;
        ++pixels;
        const std::uint8_t* p = shaded.pixel(x, y);
        if (int(p[0]) > int(p[2]) + 60) ++orange;
      }
    }
    REQUIRE(pixels > 20);
    return double(orange) / pixels;
  };
  const scene::Image plain = scene.render(renderer);
  scene.options.selected = *elbow;
  const scene::Image selected = scene.render(renderer);
  CHECK(orangeShare(plain, *elbow) < 0.05);
  CHECK(orangeShare(selected, *elbow) > 0.8);  // edge pixels blend with the neighbours
  CHECK(orangeShare(selected, *forearm) < 0.05);
}

TEST_CASE("render: moving a box makes the T-pose golden comparison fail") {
  // The image tests are only worth having if a box that moves shows up as a failure.
  test::Scene scene = humanTPoseFront();
  test::setParam(scene.skeleton, scene.pose, "elbow_l", "angle", degreesToRadians(90.0f));
  scene.update();
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image moved = scene.render(renderer);

  std::string error;
  const auto golden = scene::readPng(test::goldenPath("human-tpose-front"), &error);
  REQUIRE_MESSAGE(golden.has_value(), error << " (run scripts/update-goldens to create it)");
  const test::ImageComparison comparison = test::compareImages(moved, *golden);
  INFO(comparison.summary());
  CHECK(comparison.sameSize);
  CHECK_FALSE(comparison.withinTolerance);
  CHECK(comparison.differingFraction > comparison.tolerance.differingFraction);

  // The full check reports it too, and leaves actual and diff images behind for a person to see.
  const test::GoldenCheck check = test::checkGolden("human-tpose-front", moved, test::GoldenMode::CompareOnly,
                                                    "human-tpose-front.elbow-l-bent");
  INFO(check.message);
  CHECK_FALSE(check.passed);
  const auto actualPath = test::outputPath("human-tpose-front.elbow-l-bent.actual.png");
  const auto diffPath = test::outputPath("human-tpose-front.elbow-l-bent.diff.png");
  CHECK(check.message.find(actualPath.string()) != std::string::npos);
  CHECK(check.message.find(diffPath.string()) != std::string::npos);
  const auto diff = scene::readPng(diffPath);
  REQUIRE(diff.has_value());
  // Red marks exactly the differing pixels: count them back.
  int red = 0;
  for (int y = 0; y < diff->height; ++y) {
    for (int x = 0; x < diff->width; ++x) {
      const std::uint8_t* p = diff->pixel(x, y);
      if (p[0] == 255 && p[1] == 0 && p[2] == 0) ++red;
    }
  }
  CHECK(red == comparison.differingPixels);
}

TEST_CASE("render: the shaded frame is byte-identical across two runs") {
  Skeleton human = test::loadRig("human");
  Pose pose = test::loadPose(human, "walk-contact");
  test::Scene scene(std::move(human), std::move(pose), CameraPreset::ThreeQuarter);
  scene::Image first, second, third;
  {
    offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
    first = scene.render(renderer);
    second = scene.render(renderer);
  }
  CHECK(first == second);
  // A fresh renderer (a new context, shaders and buffers) draws the same bytes as well.
  {
    offscreen::OffscreenRenderer fresh(test::kImageSize, test::kImageSize);
    third = scene.render(fresh);
  }
  CHECK(first == third);
}

TEST_CASE("render: an empty pose file renders identically to the default pose") {
  Skeleton human = test::loadRig("human");
  const auto empty = io::readPose(R"({"format": "posekit-pose", "version": 1, "values": {}})", "empty.json", human);
  REQUIRE_MESSAGE(empty.ok(), (empty.ok() ? std::string() : empty.error().toString()));
  const Pose defaults = defaultPose(human);
  CHECK(empty.value() == defaults);

  const test::Scene fromFile(human, empty.value(), CameraPreset::ThreeQuarter);
  const test::Scene fromDefaults(human, defaults, CameraPreset::ThreeQuarter);
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  CHECK(fromFile.render(renderer) == fromDefaults.render(renderer));
  CHECK(fromFile.renderIds(renderer) == fromDefaults.renderIds(renderer));
}

TEST_CASE("image compare: the per-pixel, fraction and mean limits each decide as documented") {
  // No GL here: the arithmetic every golden case above relies on.
  const auto filled = [](int width, int height, std::uint8_t value) {
    return scene::Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, value)};
  };
  const scene::Image base = filled(100, 100, 100);

  scene::Image edge = base;  // 8/255 off everywhere: no pixel differs, but the mean (8) is too high
  for (auto& byte : edge.rgba) byte = 108;
  test::ImageComparison c = test::compareImages(edge, base);
  CHECK(c.differingPixels == 0);
  CHECK(c.maxChannelDifference == 8);
  CHECK(c.meanDifference == doctest::Approx(8.0));
  CHECK_FALSE(c.withinTolerance);

  scene::Image slight = base;  // 2/255 off everywhere: within both limits
  for (auto& byte : slight.rgba) byte = 102;
  CHECK(test::compareImages(slight, base).withinTolerance);

  scene::Image few = base;  // 50 pixels (0.5%) with one channel 9 off: exactly at the limit
  for (int i = 0; i < 50; ++i) few.rgba[std::size_t(i) * 4 + 1] = 109;
  c = test::compareImages(few, base);
  CHECK(c.differingPixels == 50);
  CHECK(c.withinTolerance);
  few.rgba[50 * 4 + 3] = 91;  // one more, in alpha: now over
  c = test::compareImages(few, base);
  CHECK(c.differingPixels == 51);
  CHECK_FALSE(c.withinTolerance);

  const scene::Image diff = test::diffImage(few, base, 8);
  CHECK(diff.pixel(0, 0)[0] == 255);
  CHECK(diff.pixel(0, 0)[1] == 0);
  CHECK(diff.pixel(99, 99)[0] == diff.pixel(99, 99)[1]);  // a dimmed grey where nothing differs
  CHECK(diff.pixel(99, 99)[0] < 100);

  CHECK_FALSE(test::compareImages(filled(100, 99, 100), base).sameSize);
  CHECK_FALSE(test::compareImages(filled(100, 99, 100), base).withinTolerance);
}
