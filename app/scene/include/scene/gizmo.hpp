#pragma once
// The gizmo of a selected joint, as geometry and as 2D drawing, with no editor or UI in it (the
// window and `posekit render --select` draw the same thing; the drags live in editor/gizmo.hpp).
// It sits at the joint's origin and is sized in screen pixels. Handles by joint type:
//   spherical, free: a ring per rotation (gimbal mode: on the joint's own Euler axes, ring k
//     turning DOF k; local mode: on the joint frame's x, y, z), a view ring (outer circle, about
//     the view axis) and a trackball (inside the rings);
//   free, as well: three arrows along its translation DOFs (the rest frame) and three plane
//     handles, each moving two of them;
//   revolute: one ring about its axis;  prismatic: one arrow along its axis;  fixed: nothing.
// A handle is disabled (drawn grey, never picked) when a DOF it moves is locked, or the joint
// follows another (mimic).

#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/overlay.hpp"

namespace posekit::scene {

inline constexpr float kGizmoRadiusPixels = 80.0f;  // the rings' radius on screen
inline constexpr float kGizmoPickPixels = 7.0f;      // how near the cursor must be to grab a line
// The other handles, in units of the ring radius.
inline constexpr float kViewRingScale = 1.2f;
inline constexpr float kArrowStart = 0.2f, kArrowEnd = 1.45f, kArrowHeadEnd = 1.75f;
inline constexpr float kPlaneNear = 0.3f, kPlaneFar = 0.55f;
// The middle Euler angle this close to +-90 degrees tints its ring (the joint panel's warning).
inline constexpr float kGimbalWarningRadians = 0.17453292f;  // 10 degrees

enum class GizmoMode { Gimbal, Local };
std::string_view toString(GizmoMode mode);
std::optional<GizmoMode> parseGizmoMode(std::string_view text);  // "gimbal", "local"

enum class GizmoHandleKind { Ring, ViewRing, Trackball, Arrow, Plane };

struct GizmoHandle {
  GizmoHandleKind kind = GizmoHandleKind::Ring;
  // Ring: its rotation axis; arrow: the way it moves; plane: its normal; view ring and trackball:
  // towards the camera. World space, unit length.
  glm::vec3 direction{0.0f, 0.0f, 1.0f};
  glm::vec3 u{1.0f, 0.0f, 0.0f}, v{0.0f, 1.0f, 0.0f};  // plane: its two axes (arrows' directions)
  int axis = 0;        // 0, 1, 2: x, y, z (the colour); a plane's normal; -1 for view ring and trackball
  int params[2] = {-1, -1};  // the DOFs it sets directly (ring in gimbal mode, revolute, arrow: [0];
                             // plane: both); -1 where the drag re-solves the Euler triple
  bool enabled = true;
  bool gimbalWarning = false;  // the middle Euler ring near gimbal lock
};

struct Gizmo {
  JointIndex joint = 0;
  GizmoMode mode = GizmoMode::Gimbal;
  glm::vec3 center{0.0f};  // the joint's origin, world space
  float radius = 1.0f;     // the rings' radius, world units (radiusPixels on screen)
  float radiusPixels = kGizmoRadiusPixels;
  std::vector<GizmoHandle> handles;
  bool empty() const { return handles.empty(); }
};

// Any unit vector at right angles to the unit `n` (a ring's first in-plane axis: every ring,
// drawn or dragged, is parameterized from it, so points on one ring match everywhere).
glm::vec3 perpendicular(const glm::vec3& n);
// The distance from `p` to the segment ab.
float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b);

// A point in a viewport of `size` pixels (from its top-left corner), from a world position.
glm::vec2 projectToScreen(const OrbitCamera& camera, glm::vec2 size, const glm::vec3& point);
// How many viewport pixels one world unit spans at `point` (across the screen).
float screenPixelsPerUnit(const OrbitCamera& camera, glm::vec2 size, const glm::vec3& point);

// The gizmo of `joint` posed by `pose` (`world` is FK of it). `locked(param)` says which DOFs
// are locked (none when empty).
Gizmo buildGizmo(const Skeleton& skeleton, const Pose& pose, std::span<const glm::mat4> world, JointIndex joint,
                 GizmoMode mode, const OrbitCamera& camera, glm::vec2 size, float radiusPixels = kGizmoRadiusPixels,
                 const std::function<bool(int)>& locked = {});

// One handle as the screen shows it: its outline (rings and circles closed, without the first
// point repeated; an arrow's shaft), and its filled part (arrow head, plane square, trackball
// disc), in viewport pixels.
struct GizmoShape {
  std::vector<glm::vec2> line;
  bool closed = false;
  std::vector<glm::vec2> fill;  // convex
};
GizmoShape handleShape(const Gizmo& gizmo, std::size_t handle, const OrbitCamera& camera, glm::vec2 size,
                       int segments = 64);

// The enabled handle under `cursor` (viewport pixels): arrows and planes first, then the nearest
// ring within kGizmoPickPixels, the view ring, and the trackball inside the rings.
std::optional<std::size_t> pickGizmoHandle(const Gizmo& gizmo, const OrbitCamera& camera, glm::vec2 size,
                                           glm::vec2 cursor);

// Appends the gizmo's drawing to `out`: each handle in its axis colour (grey when disabled,
// tinted near gimbal lock), `highlighted` (hovered or dragged) in the active colour, drawn last.
void drawGizmo(const Gizmo& gizmo, const OrbitCamera& camera, glm::vec2 size, std::optional<std::size_t> highlighted,
               Overlay& out);

// The colours, RGBA 0..1.
glm::vec4 gizmoAxisColor(int axis);  // x red, y green, z blue; -1 the view ring's grey
inline constexpr glm::vec4 kGizmoActiveColor{1.0f, 0.86f, 0.235f, 1.0f};
inline constexpr glm::vec4 kGizmoDisabledColor{0.5f, 0.5f, 0.5f, 0.55f};
inline constexpr glm::vec4 kGizmoGimbalColor{1.0f, 0.45f, 0.85f, 1.0f};  // the middle ring near lock

}  // namespace posekit::scene
