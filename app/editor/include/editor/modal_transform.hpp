#pragma once
// Blender's R and G keys for the selected joint, with no UI in it: a modal transform the UI
// starts with a key, feeds with the cursor, constraint keys and typed characters, and ends with
// confirm or cancel. Every motion is applied from the pose it started from (so nothing drifts
// and cancel restores exactly), through rotateJoint / translateJoint (limits; the nearest Euler
// triple), and the editor's drag (locks; one undo step).
//
// R: with no constraint, about the view axis through the joint's origin, by the angle the cursor
// sweeps around the joint's screen position (counter-clockwise on screen is a positive turn
// about the axis towards the viewer). X, Y or Z: about the joint frame's own local axis; the same
// key again: the world axis; a third time: no constraint. Constrained turns keep the sweep's sense
// on screen (the angle's sign flips when the axis points away from the viewer). A revolute joint
// turns about its axis only. G: a free joint follows the cursor's ray on the view plane through
// its origin; X, Y, Z move along its translation axes (its rest frame: exactly one DOF moves),
// again along the world axis; a prismatic joint slides along its axis by the cursor's motion
// projected on the axis's screen direction. Typed numbers (degrees, metres) replace the mouse's
// value while any text is present. Fine: each stretch of motion counts a tenth; snap: the turn to
// 5 degrees, the move to 1 cm (per translation axis).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "editor/editor.hpp"
#include "editor/view.hpp"
#include "posekit/pose/pose.hpp"
#include "scene/camera.hpp"

namespace posekit::editor {

enum class ModalKind { Rotate, Move };

// Which axis the motion keeps to: none (the view axis or plane), the joint's own, or the world's.
enum class AxisSpace { None, Local, World };

class ModalTransform {
 public:
  static constexpr float kSnapDegrees = 5.0f;
  static constexpr float kSnapMetres = 0.01f;
  static constexpr float kFineFactor = 0.1f;

  // Starts turning (R) or moving (G) `joint` from `cursor` (viewport pixels); `world` is FK of
  // the editor's pose. The editor's drag begins (one undo step at confirm). Returns nullopt when
  // it started, else why it did not (for the status bar), changing nothing: a joint of a type
  // the key does not move, a mimic follower, every DOF it would move locked.
  std::optional<std::string> begin(ModalKind kind, Editor& editor, std::span<const glm::mat4> world, JointIndex joint,
                                   const scene::OrbitCamera& camera, const ViewportRect& viewport, glm::vec2 cursor);

  // X, Y, Z (0, 1, 2): local, then world, then none again; another axis starts at local. Ignored
  // (and the label says so) for revolute and prismatic joints. Takes effect at the next update().
  void setConstraint(int axis);
  // A typed character: digits and '.' append, '-' flips the sign; others are ignored (false).
  // Takes effect at the next update().
  bool typeChar(char c);
  void backspace();

  // Sets the joint from the cursor (viewport pixels) and the typed text. `fine` scales the motion
  // since the last update by a tenth, `snap` rounds the amount (not the typed value).
  void update(Editor& editor, glm::vec2 cursor, bool fine, bool snap);
  void confirm(Editor& editor);  // the transform becomes one undo step
  void cancel(Editor& editor);   // the values go back to where they were; no step

  bool active() const { return active_; }
  ModalKind kind() const { return kind_; }
  JointIndex joint() const { return joint_; }
  AxisSpace space() const { return space_; }
  int axis() const { return axis_; }  // 0, 1, 2 when space() is not None
  const std::string& typed() const { return text_; }
  // The joint's origin on screen when the transform began (viewport pixels).
  glm::vec2 pivotOnScreen() const { return pivotScreen_; }
  // What the transform does now, for the label beside the cursor:
  // "Rotate about local X: 32.5°" and, on a second line, the joint's DOF values.
  std::string label(const Editor& editor) const;

 private:
  void apply(Editor& editor, bool snap);
  std::optional<double> typedValue() const;  // nullopt without text; "-" and "." read as 0
  glm::vec3 axisVector() const;  // the world direction of the current constraint
  // The cursor's ray meeting the view plane through the pivot.
  glm::vec3 onViewPlane(glm::vec2 cursor) const;
  // The distance along `direction` (unit, world) the cursor's travel from the start stands for.
  float alongAxis(const glm::vec3& direction) const;
  // Where, as a distance from the pivot along `direction`, the ray through `onLine` (a point of
  // the axis's line on screen) meets the axis; nullopt when the ray runs along it.
  std::optional<float> axisPointUnder(const glm::vec3& direction, glm::vec2 onLine) const;

  bool active_ = false;
  ModalKind kind_ = ModalKind::Rotate;
  JointIndex joint_ = 0;
  JointType type_ = JointType::Fixed;
  Pose startPose_;
  std::vector<glm::mat4> startWorld_;
  scene::OrbitCamera camera_;
  ViewportRect viewport_;
  glm::mat3 rest_{1.0f};           // the joint's rest frame in world space (its translation axes)
  glm::mat3 jointRotation_{1.0f};  // the joint's own frame in world space (its local rotation axes)
  glm::vec3 jointAxis_{0.0f};      // a revolute or prismatic joint's axis, world space
  glm::vec3 pivot_{0.0f};
  glm::vec2 pivotScreen_{0.0f};
  glm::vec3 toViewer_{0.0f, 0.0f, 1.0f};
  glm::vec2 startCursor_{0.0f};
  glm::vec2 lastCursor_{0.0f};
  glm::vec2 travelCursor_{0.0f};  // the start plus the cursor's travel, each stretch scaled by its fine mode
  float lastAngle_ = 0.0f;        // the cursor's angle about the pivot on screen at the last update
  float sweep_ = 0.0f;            // the turn so far (radians), each stretch scaled by its fine mode
  AxisSpace space_ = AxisSpace::None;
  int axis_ = 0;
  bool constraintIgnored_ = false;  // an axis key was pressed for a one-axis joint
  std::string text_;
  float amount_ = 0.0f;                // the turn (radians) or distance (metres) applied last
  glm::vec3 moved_{0.0f};              // a free joint's translation change applied last, in its rest frame
};

}  // namespace posekit::editor
