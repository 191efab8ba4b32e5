#pragma once
// The IK drag, with no UI in it: grab a point on a joint's box and the chain from its chain root
// follows the cursor on a camera-facing plane through the grabbed point, solved every update with
// the core solver (posekit/ik/ik_solver.hpp). The chain root starts at autoChainRoot (the hand
// drags the arm from the shoulder) and can be lengthened or shortened during the drag. Pinned
// joints (Editor::pinned) stay where they were when the drag began. Locked DOFs do not move, and a
// dragged free joint (the hips) only translates, its pinned descendants' limbs bending. A
// drag is one undo step through the editor (auto-key keys what it changed), or cancelled with
// nothing changed. The window, the script line `ik` and the tests drive the same class.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "editor/editor.hpp"
#include "editor/view.hpp"
#include "posekit/ik/ik_solver.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"

namespace posekit::editor {

// Metres: the grabbed point and the pins are solved to within this.
inline constexpr float kIkDragTolerance = 1e-5f;

class IkDrag {
 public:
  // Starts dragging `joint` by `localPoint` (metres, in the joint's frame) from the editor's
  // pose; the editor's drag begins and the joint becomes the selection. Nothing is solved until
  // moveTo() or update(). Throws std::invalid_argument for a joint out of range.
  void begin(Editor& editor, JointIndex joint, const glm::vec3& localPoint);
  // Starts a drag of the box under `cursor` (viewport pixels) by the point the cursor's ray hit,
  // later updates following the cursor on the plane through that point facing the camera. False
  // (and nothing started) when the cursor is over no box.
  bool beginAtCursor(Editor& editor, const scene::OrbitCamera& camera, const ViewportRect& viewport, glm::vec2 cursor);

  // Moves the grabbed point's target to where the cursor's ray meets the drag plane, and solves.
  // Needs a drag begun with beginAtCursor. Each solve starts from the last one's pose pulled a
  // fifth of the way back to the start pose, so calling this every frame, cursor still or not,
  // lets the chain's redundant joints settle back towards their start (no drift), and the
  // cursor back at the grabbed point brings back the start pose.
  void update(Editor& editor, glm::vec2 cursor);
  // Moves the grabbed point's target to `target` (world, metres) and solves, as update does.
  void moveTo(Editor& editor, const glm::vec3& target);
  // One joint more or fewer in the chain (see lengthenChain, shortenChain), solved again for the
  // current target. False when the chain cannot change that way.
  bool lengthen(Editor& editor);
  bool shorten(Editor& editor);

  void commit(Editor& editor);  // the drag becomes one undo step
  void cancel(Editor& editor);  // the pose goes back to where it was; no step

  // False also once the editor's drag ended under it (an undo mid-drag) or its rig was replaced.
  bool active(const Editor& editor) const;
  JointIndex joint() const { return joint_; }
  JointIndex chainRoot() const { return chainRoot_; }
  // Per joint, 1 for the chain's joints (those strictly below the chain root on the way to the
  // grabbed joint), 0 for the rest.
  std::span<const std::uint8_t> chain() const { return chain_; }
  const glm::vec3& target() const { return target_; }
  // Metres from the grabbed point to its target after the last solve.
  float distance() const { return distance_; }
  // Every effector (the grabbed point and the pins) within kIkDragTolerance after the last solve.
  bool reached() const { return reached_; }
  const glm::vec3& localPoint() const { return localPoint_; }
  std::size_t pinCount() const { return effectors_.size() > 0 ? effectors_.size() - 1 : 0; }

 private:
  void setChainRoot(JointIndex root);
  void solve(Editor& editor);

  bool active_ = false;
  std::shared_ptr<const Skeleton> skeleton_;   // the rig the workspace is sized for
  std::unique_ptr<IkWorkspace> workspace_;     // one per rig, kept between drags
  JointIndex joint_ = kNoParent;
  JointIndex chainRoot_ = kNoParent;
  glm::vec3 localPoint_{0.0f};
  glm::vec3 grabbed_{0.0f};                    // the grabbed point in world space at the start
  glm::vec3 planeNormal_{0.0f, 0.0f, 1.0f};
  scene::OrbitCamera camera_;
  ViewportRect viewport_;
  bool hasPlane_ = false;
  glm::vec3 target_{0.0f};
  std::vector<IkEffector> effectors_;          // the grabbed point, then one per pin
  std::vector<std::uint8_t> chain_;
  std::vector<std::uint8_t> locked_;           // the editor's locks, and a free joint's rotation
  bool translatesOnly_ = false;                // the grabbed joint is free: it only translates
  Pose start_;                                 // the pose the drag began from
  Pose solution_;                              // the last solve's
  Pose trial_;                                 // the solve's scratch pose
  float distance_ = 0.0f;
  bool reached_ = true;
};

}  // namespace posekit::editor
