#include "scene/overlay.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace posekit::scene {
namespace {

void pushShape(std::vector<OverlayShape>& shapes, std::vector<glm::vec2>& points, std::span<const glm::vec2> add,
               OverlayShape::Kind kind, const glm::vec4& color, float width) {
  if (add.empty()) return;
  shapes.push_back({kind, static_cast<std::uint32_t>(points.size()), static_cast<std::uint32_t>(add.size()), color, width});
  points.insert(points.end(), add.begin(), add.end());
}

glm::vec2 normalOf(glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float length = glm::length(d);
  return length > 1e-6f ? glm::vec2(-d.y, d.x) / length : glm::vec2(0.0f);
}

// The offset of the strip's edge at a joint between segments with unit normals n0 and n1.
glm::vec2 mitre(glm::vec2 n0, glm::vec2 n1, float halfWidth) {
  if (n0 == glm::vec2(0.0f)) return n1 * halfWidth;
  if (n1 == glm::vec2(0.0f)) return n0 * halfWidth;
  const glm::vec2 sum = n0 + n1;
  const float length = glm::length(sum);
  if (length < 1e-3f) return n0 * halfWidth;  // a full turn back
  const glm::vec2 m = sum / length;
  const float scale = std::min(1.0f / std::max(glm::dot(m, n0), 1e-3f), 2.0f);
  return m * (halfWidth * scale);
}

void pushQuad(std::vector<OverlayVertex>& out, glm::vec2 a0, glm::vec2 a1, glm::vec2 b0, glm::vec2 b1,
              const glm::vec4& color) {
  // a0 a1 on one edge, b0 b1 on the other, a0 facing b0.
  out.push_back({a0, color});
  out.push_back({b0, color});
  out.push_back({b1, color});
  out.push_back({a0, color});
  out.push_back({b1, color});
  out.push_back({a1, color});
}

void tessellatePolyline(std::span<const glm::vec2> p, bool closed, float width, const glm::vec4& color,
                        std::vector<OverlayVertex>& out) {
  const std::size_t n = p.size();
  if (n < 2) return;
  const float half = 0.5f * width;
  const std::size_t segments = closed ? n : n - 1;
  // The normal of segment i (from p[i] to p[i + 1], wrapping when closed).
  const auto segmentNormal = [&](std::size_t i) { return normalOf(p[i % n], p[(i + 1) % n]); };
  const auto offsetAt = [&](std::size_t vertex) {
    const glm::vec2 before = (vertex > 0 || closed) ? segmentNormal((vertex + n - 1) % n) : glm::vec2(0.0f);
    const glm::vec2 after = (vertex + 1 < n || closed) ? segmentNormal(vertex % n) : glm::vec2(0.0f);
    return mitre(before, after, half);
  };
  glm::vec2 previous = offsetAt(0);
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j = (i + 1) % n;
    const glm::vec2 next = offsetAt(j);
    pushQuad(out, p[i] + previous, p[j] + next, p[i] - previous, p[j] - next, color);
    previous = next;
  }
}

}  // namespace

void Overlay::addPolyline(std::span<const glm::vec2> points, const glm::vec4& color, float width, bool closed) {
  pushShape(shapes_, points_, points, closed ? OverlayShape::Kind::ClosedPolyline : OverlayShape::Kind::Polyline, color,
            width);
}

void Overlay::addPolygon(std::span<const glm::vec2> points, const glm::vec4& color) {
  pushShape(shapes_, points_, points, OverlayShape::Kind::Polygon, color, 0.0f);
}

void tessellateOverlay(const Overlay& overlay, std::vector<OverlayVertex>& out) {
  out.clear();
  for (const OverlayShape& shape : overlay.shapes()) {
    const auto p = overlay.points(shape);
    if (shape.kind == OverlayShape::Kind::Polygon) {
      for (std::size_t i = 1; i + 1 < p.size(); ++i) {  // a fan: the polygon is convex
        out.push_back({p[0], shape.color});
        out.push_back({p[i], shape.color});
        out.push_back({p[i + 1], shape.color});
      }
    } else {
      tessellatePolyline(p, shape.kind == OverlayShape::Kind::ClosedPolyline, shape.width, shape.color, out);
    }
  }
}

}  // namespace posekit::scene
