#include "editor/gizmo.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "editor/manipulate.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/math/transform.hpp"

namespace posekit::editor {
namespace {

constexpr float kSnap = degreesToRadians(5.0f);

using scene::distanceToSegment;
using scene::perpendicular;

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

glm::vec2 viewportSize(const ViewportRect& viewport) {
  return {static_cast<float>(viewport.width), static_cast<float>(viewport.height)};
}

// The ring is open enough on screen for the plane hit to be steady.
constexpr float kMinFacing = 0.25f;  // |cos| between the ring's normal and the view ray

}  // namespace

glm::vec2 projectToViewport(const scene::OrbitCamera& camera, const ViewportRect& viewport, const glm::vec3& point) {
  return scene::projectToScreen(camera, viewportSize(viewport), point);
}

float pixelsPerUnit(const scene::OrbitCamera& camera, const ViewportRect& viewport, const glm::vec3& point) {
  return scene::screenPixelsPerUnit(camera, viewportSize(viewport), point);
}

std::vector<GizmoRing> gizmoRings(const Editor& editor, std::span<const glm::mat4> world, JointIndex joint,
                                  const scene::OrbitCamera& camera, const ViewportRect& viewport, float radiusPixels) {
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& desc = skeleton.joint(joint);
  const glm::vec3 center(world[joint][3]);
  const float radius = radiusPixels / pixelsPerUnit(camera, viewport, center);
  // The joint's rest frame in world space: the parent's world, then the rest offset T0.
  const glm::mat3 rest = restFrameRotation(skeleton, world, joint);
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

void RingAngle::begin(const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                      glm::vec2 cursor) {
  ring_ = ring;
  camera_ = camera;
  viewport_ = viewport;
  lastCursor_ = cursor;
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
}

float RingAngle::step(glm::vec2 cursor) {
  float step = glm::dot(cursor - lastCursor_, tangent_) / radiusPixels_;
  if (onPlane_) {
    const auto angle = planeAngle(ring_, camera_, viewport_, cursor);
    step = 0.0f;
    if (angle) {
      step = std::remainder(*angle - lastPlaneAngle_, static_cast<float>(2.0 * kPi));  // across the +-pi seam too
      lastPlaneAngle_ = *angle;
    }
  }
  lastCursor_ = cursor;
  return step;
}

void RingDrag::begin(Editor& editor, const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                     glm::vec2 cursor) {
  ring_ = ring;
  active_ = true;
  angle_ = 0.0f;
  startValue_ = editor.pose().params[ring.param];
  turn_.begin(ring, camera, viewport, cursor);
  editor.beginDrag("Rotate " + paramLabel(editor.skeleton(), ring.param));
}

void RingDrag::update(Editor& editor, glm::vec2 cursor, bool fine, bool snap) {
  if (!active_) return;
  angle_ += turn_.step(cursor) * (fine ? 0.1f : 1.0f);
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

// --- the full gizmo ---

namespace {

constexpr float kSnapMetres = 0.01f;

using scene::GizmoHandleKind;

float snapTo(float value, float step) { return std::round(value / step) * step; }

// The joint's world orientation for the Euler triple of `pose` (rest frame x R(order, angles)).
glm::mat3 eulerOrientation(const JointDesc& desc, const glm::mat3& rest, const Pose& pose) {
  const int first = desc.eulerParam();
  return rest * eulerToMatrix(desc.order, glm::vec3(pose.params[first], pose.params[first + 1], pose.params[first + 2]));
}

}  // namespace

scene::Gizmo editorGizmo(const Editor& editor, std::span<const glm::mat4> world, JointIndex joint, scene::GizmoMode mode,
                         const scene::OrbitCamera& camera, const ViewportRect& viewport, float radiusPixels) {
  return scene::buildGizmo(editor.skeleton(), editor.pose(), world, joint, mode, camera, viewportSize(viewport), radiusPixels,
                           [&editor](int param) { return editor.locked(param); });
}

std::string handleLabel(const Skeleton& skeleton, const scene::Gizmo& gizmo, std::size_t index) {
  const scene::GizmoHandle& handle = gizmo.handles.at(index);
  const std::string& joint = skeleton.joint(gizmo.joint).name;
  switch (handle.kind) {
    case GizmoHandleKind::Trackball: return joint + " trackball";
    case GizmoHandleKind::ViewRing: return joint + " view";
    case GizmoHandleKind::Plane: {
      const std::string b = paramLabel(skeleton, handle.params[1]);
      return paramLabel(skeleton, handle.params[0]) + "+" + b.substr(b.find('.') + 1);
    }
    case GizmoHandleKind::Ring:
      if (handle.params[0] < 0) return joint + " local " + std::string(1, "xyz"[handle.axis]);
      [[fallthrough]];
    case GizmoHandleKind::Arrow: return paramLabel(skeleton, handle.params[0]);
  }
  return joint;
}

std::vector<HandleOnScreen> gizmoOnScreen(const Editor& editor, std::span<const glm::mat4> world, scene::GizmoMode mode,
                                          const scene::OrbitCamera& camera, const ViewportRect& viewport, float radiusPixels) {
  std::vector<HandleOnScreen> handles;
  if (!editor.selected()) return handles;
  const scene::Gizmo gizmo = editorGizmo(editor, world, *editor.selected(), mode, camera, viewport, radiusPixels);
  for (std::size_t h = 0; h < gizmo.handles.size(); ++h) {
    handles.push_back({handleLabel(editor.skeleton(), gizmo, h), gizmo.handles[h].kind, gizmo.handles[h].enabled,
                       scene::handleShape(gizmo, h, camera, viewportSize(viewport))});
  }
  return handles;
}

void GizmoDrag::begin(Editor& editor, std::span<const glm::mat4> world, const scene::Gizmo& gizmo, std::size_t handle,
                      const scene::OrbitCamera& camera, const ViewportRect& viewport, glm::vec2 cursor) {
  index_ = handle;
  handle_ = gizmo.handles.at(handle);
  joint_ = gizmo.joint;
  center_ = gizmo.center;
  radius_ = gizmo.radius;
  radiusPixels_ = gizmo.radiusPixels;
  camera_ = camera;
  viewport_ = viewport;
  world_.assign(world.begin(), world.end());
  start_ = editor.pose();
  angle_ = 0.0f;
  trackball_ = glm::mat3(1.0f);
  lastCursor_ = cursor;
  moved_ = glm::vec3(0.0f);
  screenFallback_ = false;
  active_ = true;
  switch (handle_.kind) {
    case GizmoHandleKind::Ring:
      turn_.begin({handle_.params[0], handle_.axis, center_, handle_.direction, radius_, true}, camera, viewport, cursor);
      break;
    case GizmoHandleKind::ViewRing:
      turn_.begin({-1, -1, center_, handle_.direction, radius_ * scene::kViewRingScale, true}, camera, viewport, cursor);
      break;
    case GizmoHandleKind::Trackball: break;
    case GizmoHandleKind::Arrow: {
      const auto along = alongArrow(cursor);
      screenFallback_ = !along;
      lastAlong_ = along.value_or(0.0f);
      break;
    }
    case GizmoHandleKind::Plane: lastHit_ = onPlane(cursor).value_or(center_); break;
  }
  editor.beginDrag((handle_.kind == GizmoHandleKind::Arrow || handle_.kind == GizmoHandleKind::Plane ? "Move " : "Rotate ") +
                   handleLabel(editor.skeleton(), gizmo, handle));
}

std::optional<float> GizmoDrag::alongArrow(glm::vec2 cursor) const {
  // The point of the arrow's line nearest the cursor's ray, as a distance from the centre.
  const Ray ray = camera_.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport_.width), static_cast<float>(viewport_.height));
  const glm::vec3 r = glm::normalize(ray.direction);
  const glm::vec3& d = handle_.direction;
  const float b = glm::dot(d, r);
  if (1.0f - b * b < 0.02f) return std::nullopt;  // the arrow points along the view ray
  const glm::vec3 w = center_ - ray.origin;
  return (b * glm::dot(r, w) - glm::dot(d, w)) / (1.0f - b * b);
}

std::optional<glm::vec3> GizmoDrag::onPlane(glm::vec2 cursor) const {
  const Ray ray = camera_.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport_.width), static_cast<float>(viewport_.height));
  const glm::vec3 r = glm::normalize(ray.direction);
  const float along = glm::dot(r, handle_.direction);
  if (std::abs(along) < 0.05f) return std::nullopt;  // edge-on
  return ray.origin + r * (glm::dot(center_ - ray.origin, handle_.direction) / along);
}

void GizmoDrag::rotateBy(Editor& editor, const glm::mat3& turn, bool snapAngles) {
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& desc = skeleton.joint(joint_);
  const glm::mat3 rest = restFrameRotation(skeleton, world_, joint_);
  // The orientation wanted, and the turn from where the last step left the joint to it; the
  // re-solve then stays nearest the last step's angles.
  const glm::mat3 target = turn * eulerOrientation(desc, rest, start_);
  const Pose& previous = editor.pose();
  const glm::mat3 step = target * glm::transpose(eulerOrientation(desc, rest, previous));
  Pose next = rotateJoint(skeleton, world_, previous, joint_, step, !editor.ignoreLimits());
  if (snapAngles) {
    const int first = desc.eulerParam();
    for (int a = 0; a < 3; ++a) next.params[first + a] = snapTo(next.params[first + a], kSnap);
  }
  editor.dragPose(next);
}

void GizmoDrag::update(Editor& editor, glm::vec2 cursor, bool fine, bool snap) {
  if (!active_) return;
  const float scale = fine ? 0.1f : 1.0f;
  switch (handle_.kind) {
    case GizmoHandleKind::Ring:
    case GizmoHandleKind::ViewRing: {
      angle_ += turn_.step(cursor) * scale;
      const float angle = snap ? snapTo(angle_, kSnap) : angle_;
      if (handle_.params[0] >= 0) {  // a DOF ring
        editor.dragParam(handle_.params[0], snap ? snapTo(start_.params[handle_.params[0]] + angle_, kSnap)
                                                 : start_.params[handle_.params[0]] + angle_);
      } else {
        rotateBy(editor, axisAngleRotation(handle_.direction, angle), false);
      }
      break;
    }
    case GizmoHandleKind::Trackball: {
      const glm::vec2 delta = (cursor - lastCursor_) * scale;
      const float length = glm::length(delta);
      if (length > 0.0f) {
        // Dragging right turns the near side right (about the screen's up), down turns it down
        // (about the screen's right); screen y grows downwards.
        const glm::mat3 worldFromView = glm::transpose(glm::mat3(camera_.viewFromWorld()));
        const glm::vec3 axis = glm::normalize(worldFromView[1] * delta.x + worldFromView[0] * delta.y);
        trackball_ = axisAngleRotation(axis, length / radiusPixels_) * trackball_;
      }
      rotateBy(editor, trackball_, snap);
      break;
    }
    case GizmoHandleKind::Arrow: {
      if (screenFallback_) {
        // End-on: the travel along the arrow's (short) screen direction.
        const glm::vec2 a = projectToViewport(camera_, viewport_, center_);
        const glm::vec2 b = projectToViewport(camera_, viewport_, center_ + radius_ * handle_.direction);
        const glm::vec2 screen = b - a;
        const float length2 = std::max(glm::dot(screen, screen), 1.0f);
        moved_.x += glm::dot(cursor - lastCursor_, screen) / length2 * radius_ * scale;
      } else if (const auto along = alongArrow(cursor)) {
        moved_.x += (*along - lastAlong_) * scale;
        lastAlong_ = *along;
      }
      const int p = handle_.params[0];
      const float value = start_.params[p] + moved_.x;
      editor.dragParam(p, snap ? snapTo(value, kSnapMetres) : value);
      break;
    }
    case GizmoHandleKind::Plane: {
      if (const auto hit = onPlane(cursor)) {
        moved_ += (*hit - lastHit_) * scale;
        lastHit_ = *hit;
      }
      Pose next = editor.pose();
      const float du = glm::dot(moved_, handle_.u), dv = glm::dot(moved_, handle_.v);
      const int a = handle_.params[0], b = handle_.params[1];
      next.params[a] = start_.params[a] + du;
      next.params[b] = start_.params[b] + dv;
      if (snap) {
        next.params[a] = snapTo(next.params[a], kSnapMetres);
        next.params[b] = snapTo(next.params[b], kSnapMetres);
      }
      editor.dragPose(next);
      break;
    }
  }
  lastCursor_ = cursor;
}

void GizmoDrag::commit(Editor& editor) {
  if (!active_) return;
  active_ = false;
  editor.endDrag();
}

void GizmoDrag::cancel(Editor& editor) {
  if (!active_) return;
  active_ = false;
  editor.cancelDrag();
}

std::string GizmoDrag::readout(const Editor& editor) const {
  const Skeleton& skeleton = editor.skeleton();
  const auto& params = editor.pose().params;
  char text[160];
  switch (handle_.kind) {
    case GizmoHandleKind::Arrow:
      std::snprintf(text, sizeof text, "%s %.3f m", paramLabel(skeleton, handle_.params[0]).c_str(),
                    static_cast<double>(params[handle_.params[0]]));
      return text;
    case GizmoHandleKind::Plane: {
      const auto dof = [&](int p) { const std::string l = paramLabel(skeleton, p); return l.substr(l.find('.') + 1); };
      std::snprintf(text, sizeof text, "%s %s %.3f %s %.3f m", skeleton.joint(joint_).name.c_str(), dof(handle_.params[0]).c_str(),
                    static_cast<double>(params[handle_.params[0]]), dof(handle_.params[1]).c_str(),
                    static_cast<double>(params[handle_.params[1]]));
      return text;
    }
    case GizmoHandleKind::Ring:
      if (handle_.params[0] >= 0) {
        std::snprintf(text, sizeof text, "%s %.1f deg", paramLabel(skeleton, handle_.params[0]).c_str(),
                      static_cast<double>(radiansToDegrees(params[handle_.params[0]])));
        return text;
      }
      [[fallthrough]];
    case GizmoHandleKind::ViewRing:
    case GizmoHandleKind::Trackball: {
      const int first = skeleton.joint(joint_).eulerParam();
      std::snprintf(text, sizeof text, "%s rx %.1f ry %.1f rz %.1f deg", skeleton.joint(joint_).name.c_str(),
                    static_cast<double>(radiansToDegrees(params[first])), static_cast<double>(radiansToDegrees(params[first + 1])),
                    static_cast<double>(radiansToDegrees(params[first + 2])));
      return text;
    }
  }
  return {};
}

}  // namespace posekit::editor
