#include "scene/gizmo.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"

namespace posekit::scene {
namespace {

constexpr float kTwoPi = 2.0f * kPiF;
constexpr float kArrowHeadHalfWidth = 6.0f;  // pixels

float distanceToPolyline(glm::vec2 p, std::span<const glm::vec2> points, bool closed) {
  float best = 1e30f;
  const std::size_t n = points.size();
  if (n == 1) return glm::length(p - points[0]);
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) best = std::min(best, distanceToSegment(p, points[i], points[(i + 1) % n]));
  return best;
}

bool insideConvex(glm::vec2 p, std::span<const glm::vec2> polygon) {
  if (polygon.size() < 3) return false;
  float sign = 0.0f;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const float cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (std::abs(cross) < 1e-9f) continue;
    if (sign == 0.0f) sign = cross;
    else if ((cross > 0.0f) != (sign > 0.0f)) return false;
  }
  return sign != 0.0f;
}

int dominantAxis(const glm::vec3& v) {
  const glm::vec3 a = glm::abs(v);
  return a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
}

glm::vec3 unitAxis(int axis) {
  glm::vec3 unit(0.0f);
  unit[axis] = 1.0f;
  return unit;
}

// Towards the camera from `point`: along the view ray through it (perspective), or the view's
// own back direction (orthographic).
glm::vec3 towardsCamera(const OrbitCamera& camera, const glm::vec3& point) {
  if (!camera.orthographic) {
    const glm::vec3 d = camera.eye() - point;
    if (glm::length(d) > 1e-6f) return glm::normalize(d);
  }
  return glm::normalize(glm::transpose(glm::mat3(camera.viewFromWorld()))[2]);
}

std::vector<glm::vec2> screenCircle(glm::vec2 center, float radius, int segments) {
  std::vector<glm::vec2> points;
  points.reserve(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    points.emplace_back(center.x + radius * std::cos(t), center.y + radius * std::sin(t));
  }
  return points;
}

}  // namespace

std::string_view toString(GizmoMode mode) { return mode == GizmoMode::Gimbal ? "gimbal" : "local"; }

std::optional<GizmoMode> parseGizmoMode(std::string_view text) {
  if (text == "gimbal") return GizmoMode::Gimbal;
  if (text == "local") return GizmoMode::Local;
  return std::nullopt;
}

glm::vec4 gizmoAxisColor(int axis) {
  switch (axis) {
    case 0: return {0.92f, 0.31f, 0.27f, 1.0f};
    case 1: return {0.43f, 0.82f, 0.31f, 1.0f};
    case 2: return {0.31f, 0.55f, 1.0f, 1.0f};
    default: return {0.85f, 0.85f, 0.85f, 0.85f};
  }
}

glm::vec3 perpendicular(const glm::vec3& n) {
  const glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(n, other));
}

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

glm::vec2 projectToScreen(const OrbitCamera& camera, glm::vec2 size, const glm::vec3& point) {
  const glm::vec4 clip = camera.clipFromWorld(size.x / std::max(size.y, 1.0f)) * glm::vec4(point, 1.0f);
  const float w = std::abs(clip.w) > 1e-9f ? clip.w : 1e-9f;
  return {(clip.x / w * 0.5f + 0.5f) * size.x, (0.5f - clip.y / w * 0.5f) * size.y};
}

float screenPixelsPerUnit(const OrbitCamera& camera, glm::vec2 size, const glm::vec3& point) {
  // One unit along the camera's up vector at that depth, as the screen shows it.
  const glm::vec2 a = projectToScreen(camera, size, point);
  const glm::vec2 b = projectToScreen(camera, size, point + camera.up());
  return std::max(glm::length(b - a), 1e-6f);
}

Gizmo buildGizmo(const Skeleton& skeleton, const Pose& pose, std::span<const glm::mat4> world, JointIndex joint,
                 GizmoMode mode, const OrbitCamera& camera, glm::vec2 size, float radiusPixels,
                 const std::function<bool(int)>& locked) {
  const JointDesc& desc = skeleton.joint(joint);
  Gizmo gizmo;
  gizmo.joint = joint;
  gizmo.mode = mode;
  gizmo.center = glm::vec3(world[joint][3]);
  gizmo.radiusPixels = radiusPixels;
  gizmo.radius = radiusPixels / screenPixelsPerUnit(camera, size, gizmo.center);
  const bool follows = desc.mimic.has_value();
  const auto free = [&](int param) { return !follows && !(locked && locked(param)); };
  // The joint's rest frame in world space: the parent's world, then the rest offset T0.
  const glm::mat3 parent = desc.parent == kNoParent ? glm::mat3(1.0f) : glm::mat3(world[desc.parent]);
  const glm::mat3 rest = parent * desc.parentFromRest.rotation;
  const auto add = [&](GizmoHandleKind kind, int axis, const glm::vec3& direction, int param0, int param1, bool enabled) {
    GizmoHandle handle;
    handle.kind = kind;
    handle.axis = axis;
    handle.direction = glm::normalize(direction);
    handle.params[0] = param0;
    handle.params[1] = param1;
    handle.enabled = enabled;
    gizmo.handles.push_back(handle);
    return gizmo.handles.size() - 1;
  };

  switch (desc.type) {
    case JointType::Fixed: break;
    case JointType::Revolute: {
      const glm::vec3 axis = rest * desc.axis;
      add(GizmoHandleKind::Ring, dominantAxis(desc.axis), axis, desc.firstParam, -1, free(desc.firstParam));
      break;
    }
    case JointType::Prismatic: {
      const glm::vec3 axis = rest * desc.axis;
      add(GizmoHandleKind::Arrow, dominantAxis(desc.axis), axis, desc.firstParam, -1, free(desc.firstParam));
      break;
    }
    case JointType::Spherical:
    case JointType::Free: {
      const int first = desc.eulerParam();
      const bool rotationFree = free(first) && free(first + 1) && free(first + 2);
      const glm::vec3 toCamera = towardsCamera(camera, gizmo.center);
      add(GizmoHandleKind::Trackball, -1, toCamera, -1, -1, rotationFree);
      add(GizmoHandleKind::ViewRing, -1, toCamera, -1, -1, rotationFree);
      if (mode == GizmoMode::Gimbal) {
        // R = R(last) R(middle) R(first): DOF k's axis stands turned by the rotations applied after it.
        const glm::vec3 angles(pose.params[first], pose.params[first + 1], pose.params[first + 2]);
        const bool nearLock = gimbalLockDistance(desc.order, angles) < kGimbalWarningRadians;
        glm::mat3 outer = rest;
        for (int step = 2; step >= 0; --step) {
          const int axis = eulerAxis(desc.order, step);
          const std::size_t h = add(GizmoHandleKind::Ring, axis, outer * unitAxis(axis), first + axis, -1, free(first + axis));
          gizmo.handles[h].gimbalWarning = step == 1 && nearLock;
          outer = outer * axisRotation(axis, pose.params[first + axis]);
        }
      } else {
        const glm::mat3 frame(world[joint]);
        for (int axis = 0; axis < 3; ++axis) add(GizmoHandleKind::Ring, axis, frame[axis], -1, -1, rotationFree);
      }
      if (desc.type == JointType::Free) {
        const int t = desc.firstParam;  // tx ty tz, in the rest frame
        for (int normal = 0; normal < 3; ++normal) {
          const int a = (normal + 1) % 3, b = (normal + 2) % 3;
          const std::size_t h = add(GizmoHandleKind::Plane, normal, rest[normal], t + a, t + b, free(t + a) && free(t + b));
          gizmo.handles[h].u = glm::normalize(rest[a]);
          gizmo.handles[h].v = glm::normalize(rest[b]);
        }
        for (int axis = 0; axis < 3; ++axis) add(GizmoHandleKind::Arrow, axis, rest[axis], t + axis, -1, free(t + axis));
      }
      break;
    }
  }
  return gizmo;
}

GizmoShape handleShape(const Gizmo& gizmo, std::size_t index, const OrbitCamera& camera, glm::vec2 size, int segments) {
  const GizmoHandle& handle = gizmo.handles.at(index);
  const auto project = [&](const glm::vec3& p) { return projectToScreen(camera, size, p); };
  const glm::vec2 center = project(gizmo.center);
  const float r = gizmo.radius;
  GizmoShape shape;
  switch (handle.kind) {
    case GizmoHandleKind::Ring: {
      const glm::vec3 u = perpendicular(handle.direction);
      const glm::vec3 v = glm::cross(handle.direction, u);
      shape.closed = true;
      shape.line.reserve(static_cast<std::size_t>(segments));
      for (int i = 0; i < segments; ++i) {
        const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
        shape.line.push_back(project(gizmo.center + r * (std::cos(t) * u + std::sin(t) * v)));
      }
      break;
    }
    case GizmoHandleKind::ViewRing:
      shape.closed = true;
      shape.line = screenCircle(center, kViewRingScale * gizmo.radiusPixels, segments);
      break;
    case GizmoHandleKind::Trackball: shape.fill = screenCircle(center, gizmo.radiusPixels, segments); break;
    case GizmoHandleKind::Arrow: {
      const glm::vec2 start = project(gizmo.center + kArrowStart * r * handle.direction);
      const glm::vec2 end = project(gizmo.center + kArrowEnd * r * handle.direction);
      const glm::vec2 tip = project(gizmo.center + kArrowHeadEnd * r * handle.direction);
      shape.line = {start, end};
      const glm::vec2 along = tip - end;
      const float length = glm::length(along);
      const glm::vec2 side = length > 1e-6f ? glm::vec2(-along.y, along.x) / length * kArrowHeadHalfWidth : glm::vec2(0.0f);
      shape.fill = {end + side, tip, end - side};
      break;
    }
    case GizmoHandleKind::Plane: {
      const glm::vec3 u = handle.u * r, v = handle.v * r;
      shape.fill = {project(gizmo.center + kPlaneNear * u + kPlaneNear * v), project(gizmo.center + kPlaneFar * u + kPlaneNear * v),
                    project(gizmo.center + kPlaneFar * u + kPlaneFar * v), project(gizmo.center + kPlaneNear * u + kPlaneFar * v)};
      shape.line = shape.fill;
      shape.closed = true;
      break;
    }
  }
  return shape;
}

std::optional<std::size_t> pickGizmoHandle(const Gizmo& gizmo, const OrbitCamera& camera, glm::vec2 size, glm::vec2 cursor) {
  // Each pass takes the nearest handle of its kinds within reach; an earlier pass wins.
  const auto nearest = [&](std::initializer_list<GizmoHandleKind> kinds) -> std::optional<std::size_t> {
    std::optional<std::size_t> best;
    float bestDistance = kGizmoPickPixels;
    for (std::size_t h = 0; h < gizmo.handles.size(); ++h) {
      const GizmoHandle& handle = gizmo.handles[h];
      if (!handle.enabled || std::find(kinds.begin(), kinds.end(), handle.kind) == kinds.end()) continue;
      const GizmoShape shape = handleShape(gizmo, h, camera, size);
      float d = shape.line.empty() ? 1e30f : distanceToPolyline(cursor, shape.line, shape.closed);
      if (insideConvex(cursor, shape.fill)) d = 0.0f;
      if (d <= bestDistance) {
        bestDistance = d;
        best = h;
      }
    }
    return best;
  };
  if (auto h = nearest({GizmoHandleKind::Arrow, GizmoHandleKind::Plane})) return h;
  if (auto h = nearest({GizmoHandleKind::Ring})) return h;
  if (auto h = nearest({GizmoHandleKind::ViewRing})) return h;
  const float fromCenter = glm::length(cursor - projectToScreen(camera, size, gizmo.center));
  for (std::size_t h = 0; h < gizmo.handles.size(); ++h) {
    const GizmoHandle& handle = gizmo.handles[h];
    if (handle.kind == GizmoHandleKind::Trackball && handle.enabled && fromCenter < gizmo.radiusPixels) return h;
  }
  return std::nullopt;
}

void drawGizmo(const Gizmo& gizmo, const OrbitCamera& camera, glm::vec2 size, std::optional<std::size_t> highlighted,
               Overlay& out) {
  const auto drawOne = [&](std::size_t h, bool lit) {
    const GizmoHandle& handle = gizmo.handles[h];
    const GizmoShape shape = handleShape(gizmo, h, camera, size);
    glm::vec4 color = handle.gimbalWarning ? kGizmoGimbalColor : gizmoAxisColor(handle.axis);
    if (lit) color = kGizmoActiveColor;
    if (!handle.enabled) color = kGizmoDisabledColor;
    switch (handle.kind) {
      case GizmoHandleKind::Ring: out.addPolyline(shape.line, color, lit ? 3.5f : 2.0f, true); break;
      case GizmoHandleKind::ViewRing: out.addPolyline(shape.line, color, lit ? 3.0f : 1.5f, true); break;
      case GizmoHandleKind::Trackball:
        out.addPolygon(shape.fill, lit ? glm::vec4(glm::vec3(kGizmoActiveColor), 0.16f) : glm::vec4(1.0f, 1.0f, 1.0f, 0.05f));
        break;
      case GizmoHandleKind::Arrow:
        out.addPolyline(shape.line, color, lit ? 3.5f : 2.5f, false);
        out.addPolygon(shape.fill, color);
        break;
      case GizmoHandleKind::Plane:
        out.addPolygon(shape.fill, glm::vec4(glm::vec3(color), lit ? 0.7f : 0.4f));
        out.addPolyline(shape.line, color, 1.0f, true);
        break;
    }
  };
  for (std::size_t h = 0; h < gizmo.handles.size(); ++h) {
    if (highlighted != h) drawOne(h, false);
  }
  if (highlighted && *highlighted < gizmo.handles.size()) drawOne(*highlighted, gizmo.handles[*highlighted].enabled);
}

}  // namespace posekit::scene
