#pragma once
// The rotate gizmo's geometry and its drag, with no UI in it: rings drawn at the selected
// joint's origin, sized in screen pixels, one per rotational DOF on the joint's own Euler axes
// (Maya's "gimbal" mode: dragging ring k changes exactly DOF k), or the axis of a revolute
// joint. The drag is a small state machine the UI feeds with cursor positions: begin, update,
// commit or cancel; every drag is one undo step through the editor.

#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "editor/editor.hpp"
#include "editor/view.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"

namespace posekit::editor {

inline constexpr float kGizmoRadiusPixels = 80.0f;  // the rings' radius on screen
inline constexpr float kGizmoPickPixels = 7.0f;      // how near the cursor must be to grab a ring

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
  scene::OrbitCamera camera_;
  ViewportRect viewport_;
  bool onPlane_ = false;           // the turn from the ray's hit on the ring's plane
  float lastPlaneAngle_ = 0.0f;
  glm::vec2 tangent_{1.0f, 0.0f};  // else: the screen direction of a positive turn at the grab point
  float radiusPixels_ = 1.0f;
  float startValue_ = 0.0f;
  glm::vec2 lastCursor_{0.0f};
  float angle_ = 0.0f;  // the turn so far, each stretch of travel scaled by its fine mode
};

}  // namespace posekit::editor
