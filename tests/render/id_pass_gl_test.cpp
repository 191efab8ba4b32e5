// The ID pass (each box in the colour of its joint index + 1, decoded by render::decodePickId)
// through OSMesa: claims about where joints land on screen that need no golden image.

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "offscreen/offscreen_renderer.hpp"
#include "posekit/math/conventions.hpp"
#include "render/box_renderer.hpp"
#include "support/render_scene.hpp"

using namespace posekit;
using scene::CameraPreset;

namespace {


unsigned idAt(const scene::Image& ids, int x, int y) {
  const std::uint8_t* p = ids.pixel(x, y);
  return render::decodePickId(p[0], p[1], p[2]);
}

struct Centroid {
  int pixels = 0;
  glm::vec2 position{0.0f};  // pixels, y down from the top row
};

Centroid centroidOf(const scene::Image& ids, JointIndex joint) {
  Centroid result;
  glm::dvec2 sum(0.0);
  for (int y = 0; y < ids.height; ++y) {
    for (int x = 0; x < ids.width; ++x) {
      if (idAt(ids, x, y) == static_cast<unsigned>(joint + 1)) {
        ++result.pixels;
        sum += glm::dvec2(x + 0.5, y + 0.5);
      }
    }
  }
  if (result.pixels > 0) result.position = glm::vec2(sum / double(result.pixels));
  return result;
}

// Where a world point lands in a width x height image, y down from the top row, as the renderer
// maps it: clipFromWorld, the perspective divide, then the viewport.
glm::vec2 project(const scene::OrbitCamera& camera, const glm::vec3& world, int width, int height) {
  const glm::vec4 animation = camera.clipFromWorld(float(width) / float(height)) * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(animation) / animation.w;
  return {(0.5f * ndc.x + 0.5f) * width, (0.5f - 0.5f * ndc.y) * height};
}

test::Scene humanTPoseFront() {
  Skeleton human = test::loadRig("human");
  Pose pose = defaultPose(human);
  return test::Scene(std::move(human), std::move(pose), CameraPreset::Front);
}

}  // namespace

TEST_CASE("id pass: raising the left upper arm moves its pixels up on screen") {
  test::Scene scene = humanTPoseFront();
  const auto arm = scene.skeleton.findJoint("upper_arm_l");
  const auto elbow = scene.skeleton.findJoint("elbow_l");
  REQUIRE(arm.has_value());
  REQUIRE(elbow.has_value());
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);

  const scene::Image before = scene.renderIds(renderer);
  const float elbowHeightBefore = scene.fk.world[*elbow][3].y;
  // In T-pose the arm lies along +x; rz turns +x towards +y, so +rz lifts it (the rig allows
  // -95..100 degrees, and the A-pose lowers the arm with rz -45).
  test::setParam(scene.skeleton, scene.pose, "upper_arm_l", "rz", degreesToRadians(60.0f));
  scene.update();
  const float elbowHeightAfter = scene.fk.world[*elbow][3].y;
  REQUIRE_MESSAGE(elbowHeightAfter > elbowHeightBefore + 0.2f, "FK: the elbow should rise when the arm is raised");
  const scene::Image after = scene.renderIds(renderer);

  const Centroid down = centroidOf(before, *arm);
  const Centroid up = centroidOf(after, *arm);
  CAPTURE(down.pixels);
  CAPTURE(up.pixels);
  CAPTURE(down.position.y);
  CAPTURE(up.position.y);
  REQUIRE(down.pixels > 50);
  REQUIRE(up.pixels > 50);
  // Smaller y is higher on screen; 60 degrees lifts the box centre about 0.12 m, ~15 pixels here.
  CHECK(up.position.y < down.position.y - 5.0f);
}

TEST_CASE("id pass: each box centre in the front T-pose picks its own joint") {
  test::Scene scene = humanTPoseFront();
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image ids = scene.renderIds(renderer);

  // Boxes that another box legitimately covers from the front, so the pixel over their centre
  // belongs to the box in front:
  //   clavicle_l, clavicle_r: each lies wholly inside the chest box (x 0.02..0.17 against the
  //                           chest's +-0.18, y 0.165..0.215 against 0..0.25).
  //   neck:                   its centre is behind the jaw, which juts forward under the head.
  //   head_end:               a 2 cm slab on top of the head, set 2 cm back from the head's
  //                           front face; the camera looks up at it from chest height, so the
  //                           ray to its centre meets the head's front face first.
  const std::set<std::string> covered = {"clavicle_l", "clavicle_r", "neck", "head_end"};

  int boxes = 0, checked = 0;
  for (JointIndex i = 0; i < scene.skeleton.jointCount(); ++i) {
    const JointDesc& joint = scene.skeleton.joint(i);
    if (joint.proxy.size.x <= 0.0f || joint.proxy.size.y <= 0.0f || joint.proxy.size.z <= 0.0f) continue;
    ++boxes;
    const glm::vec3 centre = glm::vec3(scene.fk.world[i] * glm::vec4(joint.proxy.center, 1.0f));
    const glm::vec2 pixel = project(scene.camera, centre, ids.width, ids.height);
    const int x = static_cast<int>(std::floor(pixel.x));
    const int y = static_cast<int>(std::floor(pixel.y));
    CAPTURE(joint.name);
    CAPTURE(x);
    CAPTURE(y);
    REQUIRE(x >= 0);
    REQUIRE(x < ids.width);
    REQUIRE(y >= 0);
    REQUIRE(y < ids.height);
    const unsigned id = idAt(ids, x, y);
    const std::string seen = id == 0 ? std::string("the background")
                                     : (int(id) <= scene.skeleton.jointCount() ? scene.skeleton.joint(int(id) - 1).name
                                                                               : "id " + std::to_string(id));
    CAPTURE(seen);
    if (covered.count(joint.name)) {
      CHECK(id != static_cast<unsigned>(i + 1));  // if this starts holding, the exclusion is stale
      CHECK(id != 0);
    } else {
      CHECK(id == static_cast<unsigned>(i + 1));
      ++checked;
    }
  }
  // Every one of the human's 27 joints has a box; all but the covered ones were checked.
  CHECK(boxes == 27);
  CHECK(checked == boxes - static_cast<int>(covered.size()));
}

TEST_CASE("id pass: every pixel is the background or a joint with a box") {
  test::Scene scene = humanTPoseFront();
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image ids = scene.renderIds(renderer);
  std::set<unsigned> seen;
  for (int y = 0; y < ids.height; ++y) {
    for (int x = 0; x < ids.width; ++x) seen.insert(idAt(ids, x, y));
  }
  CHECK(seen.count(0u) == 1);
  for (const unsigned id : seen) {
    if (id == 0) continue;
    CAPTURE(id);
    REQUIRE(int(id) <= scene.skeleton.jointCount());
    const ProxyBox& box = scene.skeleton.joint(int(id) - 1).proxy;
    CHECK(box.size.x > 0.0f);
  }
  // The corners are far from the figure.
  CHECK(idAt(ids, 0, 0) == 0);
  CHECK(idAt(ids, ids.width - 1, ids.height - 1) == 0);
}

TEST_CASE("id pass: output is byte-identical across two runs") {
  Skeleton human = test::loadRig("human");
  Pose pose = test::loadPose(human, "reaching");
  test::Scene scene(std::move(human), std::move(pose), CameraPreset::ThreeQuarter);
  offscreen::OffscreenRenderer renderer(test::kImageSize, test::kImageSize);
  const scene::Image first = scene.renderIds(renderer);
  const scene::Image second = scene.renderIds(renderer);
  CHECK(first == second);
}
