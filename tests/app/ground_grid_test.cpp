// The ground grid sized to the figure, and the camera's clipping planes and zoom range following
// the figure's size: scene/ground_grid.hpp and scene::clipPlanes.

#include <algorithm>
#include <cmath>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "scene/camera.hpp"
#include "scene/ground_grid.hpp"

using namespace posekit;

namespace {

// The smallest non-zero distance between two parallel grid lines (the minor spacing drawn).
float smallestGap(const std::vector<scene::LineVertex>& lines) {
  std::vector<float> zs;
  for (const scene::LineVertex& v : lines) zs.push_back(v.position.z);
  std::sort(zs.begin(), zs.end());
  float gap = INFINITY;
  for (std::size_t i = 1; i < zs.size(); ++i) {
    if (zs[i] - zs[i - 1] > 1e-6f * std::abs(zs[i])) gap = std::min(gap, zs[i] - zs[i - 1]);
  }
  return gap;
}

// The points a camera framed on a figure must see: its top and feet, and the grid's far corner.
bool insideClipDepth(const scene::OrbitCamera& camera, const glm::vec3& world) {
  const glm::vec4 clip = camera.clipFromWorld(1.0f) * glm::vec4(world, 1.0f);
  return clip.w > 0.0f && clip.z > -clip.w && clip.z < clip.w;
}

}  // namespace

TEST_CASE("grid: major lines by the power of ten nearest the figure's height over 1.7 m") {
  CHECK(scene::gridForFigure(1.7f, 0, 0).major == 1.0f);  // a person: 1 m majors as before
  CHECK(scene::gridForFigure(1.8f, 0, 0).major == 1.0f);
  CHECK(scene::gridForFigure(5.0f, 0, 0).major == 1.0f);
  CHECK(scene::gridForFigure(25.26f, 0, 0).major == doctest::Approx(10.0f));  // CMU's unit read as metres
  CHECK(scene::gridForFigure(152.7f, 0, 0).major == doctest::Approx(100.0f));  // centimetres read as metres
  CHECK(scene::gridForFigure(0.02f, 0, 0).major == doctest::Approx(0.01f));
  CHECK(scene::gridForFigure(0.0f, 0, 0).major == 1.0f);  // no size to go by: a person's
  CHECK(scene::gridForFigure(NAN, 0, 0).major == 1.0f);
  const scene::GridLayout placed = scene::gridForFigure(1.7f, 3.25f, -8.5f);
  CHECK(placed.centerX == 3.25f);
  CHECK(placed.centerZ == -8.5f);
}

TEST_CASE("grid: lines fade from full strength at 4 major spacings from the figure to nothing at 6") {
  const scene::GridLayout layout = scene::gridForFigure(170.0f, 0, 0);  // 100 m majors
  CHECK(scene::gridFade(layout, 0.0f) == 1.0f);
  CHECK(scene::gridFade(layout, 400.0f) == 1.0f);
  CHECK(scene::gridFade(layout, 500.0f) == doctest::Approx(0.5f));
  CHECK(scene::gridFade(layout, 550.0f) < scene::gridFade(layout, 450.0f));
  CHECK(scene::gridFade(layout, 600.0f) == 0.0f);
  CHECK(scene::gridFade(layout, 5000.0f) == 0.0f);
}

TEST_CASE("grid: a person at the origin gets today's grid: 0.5 m minors, 1 m majors, the axes in red and blue") {
  const scene::Palette palette = scene::darkPalette();
  std::vector<scene::LineVertex> lines;
  scene::buildGridLines(scene::gridForFigure(1.7f, 0, 0), palette, lines);
  REQUIRE(!lines.empty());
  CHECK(lines.size() % 2 == 0);
  CHECK(smallestGap(lines) == doctest::Approx(0.5f));
  int axisX = 0, axisZ = 0, fullMajor = 0, fullMinor = 0;
  for (const scene::LineVertex& v : lines) {
    CHECK(v.position.y == 0.0f);
    CHECK(std::abs(v.position.x) <= 6.0f);
    CHECK(std::abs(v.position.z) <= 6.0f);
    const float r = std::hypot(v.position.x, v.position.z);
    if (glm::vec3(v.color) == glm::vec3(palette.axisX)) {
      ++axisX;
      CHECK(v.position.z == 0.0f);
    }
    if (glm::vec3(v.color) == glm::vec3(palette.axisZ)) {
      ++axisZ;
      CHECK(v.position.x == 0.0f);
    }
    if (r <= 4.0f && v.color == palette.gridMajor) ++fullMajor;
    if (r <= 4.0f && v.color == palette.gridMinor) ++fullMinor;
    if (r >= 6.0f) CHECK(v.color.a == 0.0f);
  }
  CHECK(axisX == 48);  // 24 half-metre segments, two vertices each
  CHECK(axisZ == 48);
  CHECK(fullMajor > 0);
  CHECK(fullMinor > 0);
}

TEST_CASE("grid: a 200 m figure far from the origin stands on 50 m minors around it, still on world multiples") {
  std::vector<scene::LineVertex> lines;
  const scene::GridLayout layout = scene::gridForFigure(200.0f, 1234.0f, -1567.0f);
  scene::buildGridLines(layout, scene::lightPalette(), lines);
  CHECK(smallestGap(lines) == doctest::Approx(50.0f));
  int strong = 0;
  for (const scene::LineVertex& v : lines) {
    CHECK(std::remainder(v.position.x, 50.0f) == doctest::Approx(0.0f).epsilon(1e-3));
    CHECK(std::remainder(v.position.z, 50.0f) == doctest::Approx(0.0f).epsilon(1e-3));
    const float r = std::hypot(v.position.x - 1234.0f, v.position.z + 1567.0f);
    CHECK(r <= 600.0f * std::sqrt(2.0f) + 100.0f);
    if (r < 200.0f && v.color.a > 0.2f) ++strong;  // lines at full strength right under the figure
  }
  CHECK(strong > 0);
  // No world axis passes within the grid, so none is drawn.
  for (const scene::LineVertex& v : lines) CHECK(glm::vec3(v.color) != glm::vec3(scene::lightPalette().axisX));
}

TEST_CASE("grid: the same figure moved by less than a major spacing keeps its lines where they were") {
  std::vector<scene::LineVertex> a, b;
  scene::buildGridLines(scene::gridForFigure(1.7f, 0.2f, 0.1f), scene::darkPalette(), a);
  scene::buildGridLines(scene::gridForFigure(1.7f, 0.4f, -0.3f), scene::darkPalette(), b);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i].position == b[i].position);
}

TEST_CASE("clip planes: a person keeps 0.01 to 200 m; both planes scale with the figure") {
  const scene::ClipPlanes person = scene::clipPlanes(4.0f, 1.7f);
  CHECK(person.near == doctest::Approx(0.01f));
  CHECK(person.far == doctest::Approx(200.0f));
  CHECK(scene::clipPlanes(80.0f, 1.7f).far == doctest::Approx(200.0f));
  const scene::ClipPlanes tiny = scene::clipPlanes(0.05f, 0.017f);
  CHECK(tiny.near == doctest::Approx(1e-4f));
  CHECK(tiny.far == doctest::Approx(2.0f));
  const scene::ClipPlanes huge = scene::clipPlanes(400.0f, 170.0f);
  CHECK(huge.near == doctest::Approx(1.0f));
  CHECK(huge.far == doctest::Approx(20000.0f));
  // Zoomed far out, the far plane stays beyond the figure and its grid.
  const scene::ClipPlanes out = scene::clipPlanes(1000.0f, 1.7f);
  CHECK(out.far > 1000.0f + 10.0f);
  CHECK(out.far / out.near == doctest::Approx(20000.0f));  // as a person's 200 m / 0.01 m
  // Zoomed right in, the near plane stays in front of what is looked at.
  CHECK(scene::clipPlanes(0.02f, 1.7f).near == doctest::Approx(0.002f));
  CHECK(scene::clipPlanes(4.0f, 0.0f).far == doctest::Approx(200.0f));  // no size: a person's
}

TEST_CASE("clip planes: a 2 cm and a 200 m figure, framed, have their top, feet and grid edge in depth range") {
  for (const float height : {0.02f, 200.0f}) {
    CAPTURE(height);
    scene::OrbitCamera camera;
    camera.sceneSize = height;
    camera.applyPreset(scene::CameraPreset::ThreeQuarter);
    const glm::vec3 half(0.15f * height, 0.5f * height, 0.1f * height);
    camera.frame(Bounds{glm::vec3(-half.x, 0, -half.z), glm::vec3(half.x, height, half.z)}, 1.0f);
    CHECK(insideClipDepth(camera, glm::vec3(0, height, 0)));
    CHECK(insideClipDepth(camera, glm::vec3(half.x, 0, half.z)));
    CHECK(insideClipDepth(camera, glm::vec3(-half.x, 0, -half.z)));
    const float edge = 6.0f * scene::gridForFigure(height, 0, 0).major;
    CHECK(insideClipDepth(camera, glm::vec3(-edge, 0, -edge)));  // the grid's far corner
    // Zoomed in to a tenth of the framing distance and out tenfold, the figure's middle stays in range.
    const float framed = camera.distance;
    camera.zoom(0.1f);
    CHECK(camera.distance == doctest::Approx(0.1f * framed));
    CHECK(insideClipDepth(camera, glm::vec3(0, 0.5f * height, 0)));
    camera.zoom(100.0f);
    CHECK(camera.distance == doctest::Approx(10.0f * framed));
    CHECK(insideClipDepth(camera, glm::vec3(0, 0.5f * height, 0)));
  }
}

TEST_CASE("camera: the zoom range scales with the figure: 0.05 to 150 m for a person") {
  scene::OrbitCamera camera;
  camera.zoom(1e-6f);
  CHECK(camera.distance == doctest::Approx(0.05f));
  camera.zoom(1e9f);
  CHECK(camera.distance == doctest::Approx(150.0f));
  camera.sceneSize = 0.017f;
  camera.zoom(1e-9f);
  CHECK(camera.distance == doctest::Approx(0.0005f));
  camera.sceneSize = 170.0f;
  camera.zoom(1e9f);
  CHECK(camera.distance == doctest::Approx(15000.0f));
}
