#include "editor/gizmo.hpp"

#include <cmath>
#include <algorithm>

#include <glm/geometric.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

namespace posekit::editor {
namespace {

constexpr float kSnap = degreesToRadians(5.0f);

// Any unit vector at right angles to `n`.
glm::vec3 perpendicular(const glm::vec3& n) {
  const glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(n, other));
}

// The distance from `p` to the segment ab.
float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

// The angle about the ring's normal of where the cursor's ray meets the ring's plane; nullopt
// when the ray runs along the plane.
std::optional<float> planeAngle(const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                                glm::vec2 cursor) {
  const Ray ray = camera.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  const float along = glm::dot(ray.direction, ring.normal);
  if (std::abs(along) < 1e-6f * glm::length(ray.direction)) return std::nullopt;
  const glm::vec3 hit = ray.origin + ray.direction * (glm::dot(ring.center - ray.origin, ring.normal) / along);
  const glm::vec3 u = perpendicular(ring.normal);
  const glm::vec3 v = glm::cross(ring.normal, u);
  return std::atan2(glm::dot(hit - ring.center, v), glm::dot(hit - ring.center, u));
}

// The ring is open enough on screen for the plane hit to be steady.
constexpr float kMinFacing = 0.25f;  // |cos| between the ring's normal and the view ray

}  // namespace

glm::vec2 projectToViewport(const scene::OrbitCamera& camera, const ViewportRect& viewport, const glm::vec3& point) {
  const glm::vec4 animation = camera.clipFromWorld(viewport.aspect()) * glm::vec4(point, 1.0f);
  const float w = std::abs(animation.w) > 1e-9f ? animation.w : 1e-9f;
  return {(animation.x / w * 0.5f + 0.5f) * static_cast<float>(viewport.width),
          (0.5f - animation.y / w * 0.5f) * static_cast<float>(viewport.height)};
}

float pixelsPerUnit(const scene::OrbitCamera& camera, const ViewportRect& viewport, const glm::vec3& point) {
  // One unit along the camera's up vector at that depth, as the screen shows it.
  const glm::vec2 a = projectToViewport(camera, viewport, point);
  const glm::vec2 b = projectToViewport(camera, viewport, point + camera.up());
  return std::max(glm::length(b - a), 1e-6f);
}

std::vector<GizmoRing> gizmoRings(const Editor& editor, std::span<const glm::mat4> world, JointIndex joint,
                                  const scene::OrbitCamera& camera, const ViewportRect& viewport, float radiusPixels) {
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& desc = skeleton.joint(joint);
  const glm::vec3 center(world[joint][3]);
  const float radius = radiusPixels / pixelsPerUnit(camera, viewport, center);
  // The joint's rest frame in world space: the parent's world, then the rest offset T0.
  const glm::mat3 parent = desc.parent == kNoParent ? glm::mat3(1.0f) : glm::mat3(world[desc.parent]);
  const glm::mat3 rest = parent * desc.parentFromRest.rotation;
  const bool follows = desc.mimic.has_value();
  std::vector<GizmoRing> rings;
  const auto add = [&](int param, int axis, const glm::vec3& normal) {
    rings.push_back({param, axis, center, glm::normalize(normal), radius, !follows && !editor.locked(param)});
  };
  switch (desc.type) {
    case JointType::Fixed:
    case JointType::Prismatic: break;
    case JointType::Revolute: add(desc.firstParam, 0, rest * desc.axis); break;
    case JointType::Spherical:
    case JointType::Free: {
      // R = R(last) R(middle) R(first): DOF k's axis stands turned by the rotations applied after it.
      const int first = desc.eulerParam();
      const auto& params = editor.pose().params;
      glm::mat3 outer = rest;
      for (int step = 2; step >= 0; --step) {
        const int axis = eulerAxis(desc.order, step);
        glm::vec3 unit(0.0f);
        unit[axis] = 1.0f;
        add(first + axis, axis, outer * unit);
        outer = outer * axisRotation(axis, params[first + axis]);
      }
      break;
    }
  }
  return rings;
}

std::vector<glm::vec2> ringOnScreen(const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                                    int segments) {
  const glm::vec3 u = perpendicular(ring.normal);
  const glm::vec3 v = glm::cross(ring.normal, u);
  std::vector<glm::vec2> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const float t = static_cast<float>(2.0 * kPi) * static_cast<float>(i) / static_cast<float>(segments);
    points.push_back(projectToViewport(camera, viewport, ring.center + ring.radius * (std::cos(t) * u + std::sin(t) * v)));
  }
  return points;
}

std::optional<std::size_t> pickRing(std::span<const GizmoRing> rings, const scene::OrbitCamera& camera,
                                    const ViewportRect& viewport, glm::vec2 cursor) {
  std::optional<std::size_t> best;
  float bestDistance = kGizmoPickPixels;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (!rings[r].enabled) continue;
    const auto points = ringOnScreen(rings[r], camera, viewport);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const float d = distanceToSegment(cursor, points[i], points[i + 1]);
      if (d <= bestDistance) {
        bestDistance = d;
        best = r;
      }
    }
  }
  return best;
}

void RingDrag::begin(Editor& editor, const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                     glm::vec2 cursor) {
  ring_ = ring;
  camera_ = camera;
  viewport_ = viewport;
  active_ = true;
  lastCursor_ = cursor;
  angle_ = 0.0f;
  startValue_ = editor.pose().params[ring.param];
  radiusPixels_ = ring.radius * pixelsPerUnit(camera, viewport, ring.center);
  // The ring point nearest the cursor, and the way a positive turn (right-handed about the
  // normal) moves it on screen.
  const auto points = ringOnScreen(ring, camera, viewport);
  const glm::vec3 u = perpendicular(ring.normal);
  const glm::vec3 v = glm::cross(ring.normal, u);
  std::size_t nearest = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    if (glm::length(points[i] - cursor) < glm::length(points[nearest] - cursor)) nearest = i;
  }
  const float t = static_cast<float>(2.0 * kPi) * static_cast<float>(nearest) / static_cast<float>(points.size() - 1);
  const glm::vec3 onRing = ring.center + ring.radius * (std::cos(t) * u + std::sin(t) * v);
  const glm::vec3 turn = glm::cross(ring.normal, onRing - ring.center);  // tangent of a positive turn
  const glm::vec2 tangent = projectToViewport(camera, viewport, onRing + 0.05f * turn) - projectToViewport(camera, viewport, onRing);
  if (glm::length(tangent) > 0.01f * radiusPixels_) {
    tangent_ = glm::normalize(tangent);
  } else {
    // Seen end-on at that point: turn with the cursor's motion across the line to the centre.
    const glm::vec2 out = points[nearest] - projectToViewport(camera, viewport, ring.center);
    tangent_ = glm::length(out) > 0.0f ? glm::normalize(glm::vec2(out.y, -out.x)) : glm::vec2(1.0f, 0.0f);
  }
  const Ray ray = camera.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  const auto angle = planeAngle(ring, camera, viewport, cursor);
  onPlane_ = angle && std::abs(glm::dot(glm::normalize(ray.direction), ring.normal)) >= kMinFacing;
  if (onPlane_) lastPlaneAngle_ = *angle;
  editor.beginDrag("Rotate " + paramLabel(editor.skeleton(), ring.param));
}

void RingDrag::update(Editor& editor, glm::vec2 cursor, bool fine, bool snap) {
  if (!active_) return;
  float step = glm::dot(cursor - lastCursor_, tangent_) / radiusPixels_;
  if (onPlane_) {
    const auto angle = planeAngle(ring_, camera_, viewport_, cursor);
    step = 0.0f;
    if (angle) {
      step = std::remainder(*angle - lastPlaneAngle_, static_cast<float>(2.0 * kPi));  // across the +-pi seam too
      lastPlaneAngle_ = *angle;
    }
  }
  angle_ += step * (fine ? 0.1f : 1.0f);
  lastCursor_ = cursor;
  float value = startValue_ + angle_;
  if (snap) value = std::round(value / kSnap) * kSnap;
  editor.dragParam(ring_.param, value);
}

void RingDrag::commit(Editor& editor) {
  if (!active_) return;
  active_ = false;
  editor.endDrag();
}

void RingDrag::cancel(Editor& editor) {
  if (!active_) return;
  active_ = false;
  editor.cancelDrag();
}

}  // namespace posekit::editor
