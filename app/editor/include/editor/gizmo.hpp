#pragma once
// The gizmo's drags, with no UI in it. Its geometry and drawing are scene::Gizmo
// (scene/gizmo.hpp: rings, view ring, trackball, arrows, planes, sized in screen pixels);
// here they meet the editor: locks, the drag state machine the UI feeds with cursor positions
// (begin, update, commit or cancel; every drag is one undo step), and the value readout.
// The older ring-only API (gizmoRings, RingDrag: Maya's "gimbal" mode, ring k changing exactly
// DOF k) stays for scripts and probes.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "editor/editor.hpp"
#include "editor/view.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/gizmo.hpp"

namespace posekit::editor {

inline constexpr float kGizmoRadiusPixels = scene::kGizmoRadiusPixels;  // the rings' radius on screen
inline constexpr float kGizmoPickPixels = scene::kGizmoPickPixels;      // how near the cursor must be to grab a ring

// One ring: the DOF it turns, its axis in world space and where it sits.
struct GizmoRing {
  int param = 0;
  int axis = 0;            // 0, 1, 2: x, y, z of the Euler triple (the ring's colour); the axis index for revolute
  glm::vec3 center{0.0f};  // the joint's origin, world space
  glm::vec3 normal{0.0f};  // the rotation axis, world space, unit length
  float radius = 1.0f;     // world units
  bool enabled = true;     // false when the DOF is locked or the joint follows another (mimic)
};

// A point in the viewport, pixels from its top-left corner, from a world position.
glm::vec2 projectToViewport(const scene::OrbitCamera& camera, const ViewportRect& viewport, const glm::vec3& point);
// How many viewport pixels one world unit spans at `point` (across the screen).
float pixelsPerUnit(const scene::OrbitCamera& camera, const ViewportRect& viewport, const glm::vec3& point);

// The rings of `joint` (none for fixed and prismatic joints), `radiusPixels` across on screen.
std::vector<GizmoRing> gizmoRings(const Editor& editor, std::span<const glm::mat4> world, JointIndex joint,
                                  const scene::OrbitCamera& camera, const ViewportRect& viewport,
                                  float radiusPixels = kGizmoRadiusPixels);

// The ring points as the screen shows them (`segments` + 1 points, closed).
std::vector<glm::vec2> ringOnScreen(const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                                    int segments = 64);

// The index of the enabled ring nearest `cursor` (viewport pixels) within kGizmoPickPixels.
std::optional<std::size_t> pickRing(std::span<const GizmoRing> rings, const scene::OrbitCamera& camera,
                                    const ViewportRect& viewport, glm::vec2 cursor);

// The turn of a cursor dragged around a ring, from where it was grabbed. Where the ring faces
// the camera enough, the turn is the angle, about the ring's centre, of where the cursor's ray
// meets the ring's plane; seen nearly edge-on, the cursor's travel along the ring's tangent where
// it was grabbed, one ring radius being one radian.
class RingAngle {
 public:
  void begin(const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport, glm::vec2 cursor);
  float step(glm::vec2 cursor);  // radians turned since the last call (or begin), right-handed about the normal

 private:
  GizmoRing ring_;
  scene::OrbitCamera camera_;
  ViewportRect viewport_;
  bool onPlane_ = false;
  float lastPlaneAngle_ = 0.0f;
  glm::vec2 tangent_{1.0f, 0.0f};
  float radiusPixels_ = 1.0f;
  glm::vec2 lastCursor_{0.0f};
};

// A drag of one ring. Where the ring faces the camera enough, the grabbed point follows the
// cursor: the turn is the angle, about the ring's centre, of where the cursor's ray meets the
// ring's plane. Seen nearly edge-on, the turn follows the cursor along the ring's tangent where it
// was grabbed, one ring radius of travel being one radian. Fine mode turns ten times slower,
// snapping rounds the value to 5 degrees. Limits and locks apply as for every edit.
class RingDrag {
 public:
  // Starts dragging `ring` from `cursor`; the editor's drag begins (one undo step).
  void begin(Editor& editor, const GizmoRing& ring, const scene::OrbitCamera& camera, const ViewportRect& viewport,
             glm::vec2 cursor);
  // Sets the DOF from where the cursor is now.
  void update(Editor& editor, glm::vec2 cursor, bool fine, bool snap);
  void commit(Editor& editor);  // the drag becomes one undo step
  void cancel(Editor& editor);  // the values go back to where they were; no step
  bool active() const { return active_; }
  int param() const { return ring_.param; }
  const GizmoRing& ring() const { return ring_; }
  float startValue() const { return startValue_; }

 private:
  bool active_ = false;
  GizmoRing ring_;
  RingAngle turn_;
  float startValue_ = 0.0f;
  float angle_ = 0.0f;  // the turn so far, each stretch of travel scaled by its fine mode
};

// --- the full gizmo ---

// The gizmo of `joint` with the editor's pose and locks (mimic followers disabled too).
scene::Gizmo editorGizmo(const Editor& editor, std::span<const glm::mat4> world, JointIndex joint, scene::GizmoMode mode,
                         const scene::OrbitCamera& camera, const ViewportRect& viewport,
                         float radiusPixels = kGizmoRadiusPixels);

// What a handle moves, for readouts and probes: "upper_arm_l.rx" (a DOF), "hips.ty+tz" (a plane),
// "upper_arm_l local x", "upper_arm_l view", "upper_arm_l trackball".
std::string handleLabel(const Skeleton& skeleton, const scene::Gizmo& gizmo, std::size_t handle);

// The selected joint's handles as the screen shows them, each with its label (for probes and
// end-to-end tests); empty when nothing is selected.
struct HandleOnScreen {
  std::string label;
  scene::GizmoHandleKind kind;
  bool enabled;
  scene::GizmoShape shape;  // viewport pixels
};
std::vector<HandleOnScreen> gizmoOnScreen(const Editor& editor, std::span<const glm::mat4> world, scene::GizmoMode mode,
                                          const scene::OrbitCamera& camera, const ViewportRect& viewport,
                                          float radiusPixels = kGizmoRadiusPixels);

// A drag of any handle. A DOF ring (gimbal mode, revolute) turns its DOF as RingDrag does. A
// local ring turns about the joint frame's axis, the view ring about the view axis (the cursor's
// angle about the centre), the trackball about the screen axis across the cursor's motion (one
// ring radius of travel a radian); these turns apply to the joint's orientation at the start and
// are re-solved each step into the Euler triple nearest the previous step's (rotateJoint), so
// nothing jumps by a turn. An arrow moves its DOF by the travel of the cursor's ray along it; a
// plane its two DOFs by where the ray meets it. Fine mode moves a tenth as far; snapping rounds
// angles to 5 degrees (the trackball: each Euler angle) and distances to 1 cm. Limits and locks
// apply as for every edit; the whole drag is one undo step.
class GizmoDrag {
 public:
  // Starts dragging handle `handle` of `gizmo` (built from the editor's pose; `world` is its FK).
  void begin(Editor& editor, std::span<const glm::mat4> world, const scene::Gizmo& gizmo, std::size_t handle,
             const scene::OrbitCamera& camera, const ViewportRect& viewport, glm::vec2 cursor);
  void update(Editor& editor, glm::vec2 cursor, bool fine, bool snap);
  void commit(Editor& editor);  // one undo step
  void cancel(Editor& editor);  // the pose it started from; no step
  bool active() const { return active_; }
  std::size_t handleIndex() const { return index_; }
  const scene::GizmoHandle& handle() const { return handle_; }
  JointIndex joint() const { return joint_; }
  // The values being dragged: "elbow_l.angle 42.0 deg", "hips.tx 0.120 m", "hips ty 0.050 tz -0.010 m",
  // "upper_arm_l rx 10.0 ry 2.0 rz -5.0 deg" (local, view and trackball show the three Euler values).
  std::string readout(const Editor& editor) const;

 private:
  void rotateBy(Editor& editor, const glm::mat3& turn, bool snapAngles);
  std::optional<float> alongArrow(glm::vec2 cursor) const;
  std::optional<glm::vec3> onPlane(glm::vec2 cursor) const;

  bool active_ = false;
  std::size_t index_ = 0;
  scene::GizmoHandle handle_;
  JointIndex joint_ = 0;
  glm::vec3 center_{0.0f};
  float radius_ = 1.0f;  // world units of the rings
  float radiusPixels_ = 1.0f;
  scene::OrbitCamera camera_;
  ViewportRect viewport_;
  std::vector<glm::mat4> world_;  // FK at the start (the joint's parent does not move during the drag)
  Pose start_;
  RingAngle turn_;
  float angle_ = 0.0f;          // rings: the turn so far
  glm::mat3 trackball_{1.0f};   // trackball: the turn so far, world space
  glm::vec2 lastCursor_{0.0f};
  float lastAlong_ = 0.0f;      // arrow: where the ray met its line last
  glm::vec3 lastHit_{0.0f};     // plane: where the ray met it last
  glm::vec3 moved_{0.0f};       // arrows and planes: the travel so far (arrow: .x), metres
  bool screenFallback_ = false; // arrow seen end-on: the cursor's travel along its screen direction
};

}  // namespace posekit::editor
