// The 2D overlay's tessellation (what the GL renderer draws for the gizmo): polylines become
// quads of the asked width, closed ones wrap, polygons become fans, in drawing order.

#include <cmath>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "scene/overlay.hpp"

using namespace posekit;
using scene::OverlayVertex;

namespace {

float triangleArea(const OverlayVertex& a, const OverlayVertex& b, const OverlayVertex& c) {
  const glm::vec2 u = b.position - a.position, v = c.position - a.position;
  return 0.5f * std::abs(u.x * v.y - u.y * v.x);
}

float totalArea(const std::vector<OverlayVertex>& triangles) {
  float area = 0.0f;
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) area += triangleArea(triangles[i], triangles[i + 1], triangles[i + 2]);
  return area;
}

}  // namespace

TEST_CASE("overlay: a straight polyline becomes a quad as wide as asked, spanning its length") {
  scene::Overlay overlay;
  const glm::vec2 line[] = {{10, 20}, {50, 20}};
  overlay.addPolyline(line, {1, 0, 0, 1}, 4.0f, false);
  std::vector<OverlayVertex> triangles;
  scene::tessellateOverlay(overlay, triangles);
  REQUIRE(triangles.size() == 6);
  CHECK(totalArea(triangles) == doctest::Approx(40.0f * 4.0f));
  for (const OverlayVertex& v : triangles) {
    CHECK(std::abs(v.position.y - 20.0f) == doctest::Approx(2.0f));
    CHECK((v.position.x == doctest::Approx(10.0f) || v.position.x == doctest::Approx(50.0f)));
    CHECK(v.color == glm::vec4(1, 0, 0, 1));
  }
}

TEST_CASE("overlay: a closed square outline has four mitred segments covering its band") {
  scene::Overlay overlay;
  const glm::vec2 square[] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  overlay.addPolyline(square, {0, 1, 0, 1}, 2.0f, true);
  std::vector<OverlayVertex> triangles;
  scene::tessellateOverlay(overlay, triangles);
  CHECK(triangles.size() == 4 * 6);
  // The band between the 12 x 12 outer and 8 x 8 inner squares (1 px each side of the outline),
  // mitred corners and all.
  CHECK(totalArea(triangles) == doctest::Approx(12.0f * 12.0f - 8.0f * 8.0f).epsilon(1e-4));
  // An open one has three segments.
  overlay.clear();
  overlay.addPolyline(square, {0, 1, 0, 1}, 2.0f, false);
  scene::tessellateOverlay(overlay, triangles);
  CHECK(triangles.size() == 3 * 6);
}

TEST_CASE("overlay: a convex polygon becomes a fan of its area, after the shapes drawn before it") {
  scene::Overlay overlay;
  const glm::vec2 line[] = {{0, 0}, {0, 30}};
  const glm::vec2 hexagon[] = {{0, 0}, {2, -1}, {4, 0}, {4, 2}, {2, 3}, {0, 2}};
  overlay.addPolyline(line, {1, 1, 1, 1}, 1.0f, false);
  overlay.addPolygon(hexagon, {0, 0, 1, 0.5f});
  REQUIRE(overlay.shapes().size() == 2);
  std::vector<OverlayVertex> triangles;
  scene::tessellateOverlay(overlay, triangles);
  REQUIRE(triangles.size() == 6 + 4 * 3);
  CHECK(triangles[0].color == glm::vec4(1, 1, 1, 1));
  CHECK(triangles[6].color == glm::vec4(0, 0, 1, 0.5f));
  const std::vector<OverlayVertex> fan(triangles.begin() + 6, triangles.end());
  CHECK(totalArea(fan) == doctest::Approx(4.0f * 2.0f + 2.0f * 0.5f * 4.0f * 1.0f));
  // Clearing keeps nothing; tessellating again reuses the output's memory.
  const auto* data = triangles.data();
  overlay.clear();
  CHECK(overlay.empty());
  scene::tessellateOverlay(overlay, triangles);
  CHECK(triangles.empty());
  CHECK(triangles.data() == data);
}
