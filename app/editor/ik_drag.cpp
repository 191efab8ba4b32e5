#include "editor/ik_drag.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "posekit/geometry/ray_box.hpp"

namespace posekit::editor {
namespace {

// How far each solve's start is pulled from the last solution back to the drag's start pose.
constexpr float kPullToStart = 0.2f;

// The chain root is the world, `joint` itself or one of its ancestors.
bool isUnder(const Skeleton& skeleton, JointIndex root, JointIndex joint) {
  return root == kNoParent || root == joint || skeleton.isAncestor(root, joint);
}

}  // namespace

void IkDrag::begin(Editor& editor, JointIndex joint, const glm::vec3& localPoint) {
  const Skeleton& skeleton = editor.skeleton();
  if (joint < 0 || joint >= skeleton.jointCount()) {
    throw std::invalid_argument("IkDrag::begin: joint " + std::to_string(joint) + ", skeleton has " +
                                std::to_string(skeleton.jointCount()) + " joints");
  }
  if (editor.dragging()) editor.endDrag();  // another tool's drag ends as its own step
  int pins = 0;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) pins += editor.pinned(j) && j != joint ? 1 : 0;
  // One workspace per rig, grown only when more pins than before are set: a drag's updates
  // allocate nothing.
  if (skeleton_ != editor.document().skeleton || !workspace_ || workspace_->maxEffectors() < 1 + pins) {
    skeleton_ = editor.document().skeleton;
    workspace_ = std::make_unique<IkWorkspace>(skeleton, std::max(1 + pins, 8));
  }
  computeForwardKinematics(skeleton, editor.pose(), workspace_->fk);
  const std::span<const glm::mat4> world = workspace_->fk.world;

  active_ = true;
  hasPlane_ = false;
  joint_ = joint;
  localPoint_ = localPoint;
  grabbed_ = glm::vec3(world[joint] * glm::vec4(localPoint, 1.0f));
  target_ = grabbed_;
  start_ = editor.pose();
  solution_ = start_;
  trial_ = start_;
  distance_ = 0.0f;
  reached_ = true;
  effectors_.clear();
  IkEffector grab;
  grab.joint = joint;
  grab.localPoint = localPoint;
  grab.targetPosition = grabbed_;
  effectors_.push_back(grab);
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    if (editor.pinned(j) && j != joint) effectors_.push_back(pinEffector(world, j, false, j));
  }
  // A free joint (the hips) dragged moves by its translation only: the point under the cursor
  // follows it all the same, and the figure does not tip over to keep a pinned foot still (from
  // a straight leg, turning the hips is the solver's first-order way to lower them; bending the
  // knee is second-order).
  const std::span<const std::uint8_t> locked = editor.lockedParams();
  locked_.assign(locked.begin(), locked.end());
  const JointDesc& desc = skeleton.joint(joint);
  translatesOnly_ = desc.type == JointType::Free;
  if (translatesOnly_) {
    for (int a = 0; a < 3; ++a) locked_[static_cast<std::size_t>(desc.eulerParam() + a)] = 1;
  }
  chain_.assign(static_cast<std::size_t>(skeleton.jointCount()), 0);
  setChainRoot(autoChainRoot(skeleton, joint));
  editor.select(joint);
  editor.beginDrag("IK " + skeleton.joint(joint).name);
}

bool IkDrag::beginAtCursor(Editor& editor, const scene::OrbitCamera& camera, const ViewportRect& viewport,
                           glm::vec2 cursor) {
  const Skeleton& skeleton = editor.skeleton();
  FkBuffers fk(skeleton);  // once per drag; the updates reuse the workspace's
  computeForwardKinematics(skeleton, editor.pose(), fk);
  const Ray ray = camera.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport.width),
                                         static_cast<float>(viewport.height));
  const auto hit = pickJoint(skeleton, fk.world, ray);
  if (!hit) return false;
  const glm::vec3 point = ray.origin + hit->t * ray.direction;
  const glm::vec3 local(glm::inverse(fk.world[hit->joint]) * glm::vec4(point, 1.0f));
  begin(editor, hit->joint, local);
  camera_ = camera;
  viewport_ = viewport;
  planeNormal_ = glm::normalize(camera.target - camera.eye());
  hasPlane_ = true;
  return true;
}

void IkDrag::setChainRoot(JointIndex root) {
  const Skeleton& skeleton = *skeleton_;
  chainRoot_ = root;
  std::fill(chain_.begin(), chain_.end(), std::uint8_t{0});
  for (JointIndex j = joint_; j != kNoParent && j != root; j = skeleton.parents()[j]) chain_[j] = 1;
  effectors_[0].chainRoot = root;
  // A pin under the chain root may move the joints above it, up to the chain root, to stay put
  // (a planted foot bends the leg while the hips move); any other pin nothing moves, so it holds
  // itself (chain root = the pin) and costs nothing.
  for (std::size_t e = 1; e < effectors_.size(); ++e) {
    const JointIndex pin = effectors_[e].joint;
    effectors_[e].chainRoot = isUnder(skeleton, root, pin) ? root : pin;
    // Below a free joint that translates only, the pin's own limb keeps it (the leg bends).
    if (translatesOnly_ && skeleton.isAncestor(joint_, pin)) effectors_[e].chainRoot = joint_;
  }
}

void IkDrag::update(Editor& editor, glm::vec2 cursor) {
  if (!active(editor) || !hasPlane_) return;
  const Ray ray = camera_.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport_.width),
                                          static_cast<float>(viewport_.height));
  const float along = glm::dot(ray.direction, planeNormal_);
  if (std::abs(along) < 1e-6f * glm::length(ray.direction)) return;  // the camera faces the plane: never
  moveTo(editor, ray.origin + ray.direction * (glm::dot(grabbed_ - ray.origin, planeNormal_) / along));
}

void IkDrag::moveTo(Editor& editor, const glm::vec3& target) {
  if (!active(editor)) return;
  target_ = target;
  solve(editor);
}

void IkDrag::solve(Editor& editor) {
  effectors_[0].targetPosition = target_;
  IkSettings settings;
  settings.positionTolerance = kIkDragTolerance;
  settings.locked = locked_;
  // From the last solution (the nearest start, so the figure moves smoothly), pulled part of the
  // way back to the drag's start pose: the redundant joints (an elbow's swing) settle back towards
  // where they began instead of drifting as the cursor circles, and with the cursor back at the
  // grabbed point the pose returns to the start pose within a few updates.
  for (std::size_t p = 0; p < trial_.params.size(); ++p) {
    trial_.params[p] = solution_.params[p] + kPullToStart * (start_.params[p] - solution_.params[p]);
  }
  // (A start with a limb held straight by its limit gets solveIk's retry off the limit.)
  const IkResult result = solveIk(*skeleton_, effectors_, trial_.params, *workspace_, settings);
  distance_ = result.residuals[0].distance;
  reached_ = result.converged;
  std::copy(trial_.params.begin(), trial_.params.end(), solution_.params.begin());
  editor.dragPose(trial_);
}

bool IkDrag::lengthen(Editor& editor) {
  if (!active(editor) || chainRoot_ == kNoParent) return false;
  setChainRoot(lengthenChain(*skeleton_, chainRoot_));
  solve(editor);
  return true;
}

bool IkDrag::shorten(Editor& editor) {
  if (!active(editor) || chainRoot_ == skeleton_->parents()[joint_]) return false;
  setChainRoot(shortenChain(*skeleton_, chainRoot_, joint_));
  // The joints that left the chain go back to where the drag found them.
  for (JointIndex j = 0; j < skeleton_->jointCount(); ++j) {
    if (chain_[j] != 0) continue;
    const JointDesc& desc = skeleton_->joint(j);
    for (int k = 0; k < desc.paramCount(); ++k) solution_.params[desc.firstParam + k] = start_.params[desc.firstParam + k];
  }
  solve(editor);
  return true;
}

void IkDrag::commit(Editor& editor) {
  const bool was = active(editor);
  active_ = false;
  if (was) editor.endDrag();
}

void IkDrag::cancel(Editor& editor) {
  const bool was = active(editor);
  active_ = false;
  if (was) editor.cancelDrag();
}

bool IkDrag::active(const Editor& editor) const {
  return active_ && editor.dragging() && editor.document().skeleton == skeleton_;
}

}  // namespace posekit::editor
