#pragma once
// Flat 2D drawing over the 3D view, in viewport pixels from its top-left corner: polylines with a
// colour and a width, and filled convex polygons, kept in drawing order. The window draws them
// with ImGui's draw list, the GL renderer as triangles (tessellateOverlay: GL 3.3 core has no wide
// lines). Reused frame after frame: clear() keeps the capacity.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace posekit::scene {

struct OverlayShape {
  enum class Kind : std::uint8_t { Polyline, ClosedPolyline, Polygon };
  Kind kind = Kind::Polyline;
  std::uint32_t first = 0;  // into Overlay::points()
  std::uint32_t count = 0;
  glm::vec4 color{1.0f};    // RGBA, 0..1, as the palette's
  float width = 1.0f;       // pixels; polylines only
};

class Overlay {
 public:
  void clear() {
    shapes_.clear();
    points_.clear();
  }
  // A polyline through `points` (closed: back to the first), `width` pixels wide.
  void addPolyline(std::span<const glm::vec2> points, const glm::vec4& color, float width, bool closed);
  // A filled convex polygon.
  void addPolygon(std::span<const glm::vec2> points, const glm::vec4& color);

  std::span<const OverlayShape> shapes() const { return shapes_; }
  std::span<const glm::vec2> points() const { return points_; }
  std::span<const glm::vec2> points(const OverlayShape& shape) const {
    return std::span<const glm::vec2>(points_).subspan(shape.first, shape.count);
  }
  bool empty() const { return shapes_.empty(); }

 private:
  std::vector<OverlayShape> shapes_;
  std::vector<glm::vec2> points_;
};

struct OverlayVertex {
  glm::vec2 position;  // viewport pixels, y down
  glm::vec4 color;
};

// The overlay as triangles (three vertices each, in drawing order) into `out`, which is cleared
// first and keeps its capacity. A polyline becomes one quad per segment, mitred at its joints
// (a mitre longer than twice the half width is cut to that), so widths hold at any angle.
void tessellateOverlay(const Overlay& overlay, std::vector<OverlayVertex>& out);

}  // namespace posekit::scene
