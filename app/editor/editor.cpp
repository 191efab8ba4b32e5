#include "editor/editor.hpp"

#include <algorithm>
#include <stdexcept>

#include "posekit/math/euler.hpp"

namespace posekit::editor {
namespace {

const std::string kEmpty;

}  // namespace

std::string paramLabel(const Skeleton& skeleton, int param) {
  const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(param));
  return joint.name + "." + std::string(joint.paramName(param - joint.firstParam));
}

Editor::Editor(Document document) { replaceDocument(std::move(document)); }

void Editor::replaceDocument(Document document) {
  if (!document.skeleton) throw std::invalid_argument("Editor: the document has no skeleton");
  if (static_cast<int>(document.pose.params.size()) != document.skeleton->paramCount()) {
    throw std::invalid_argument("Editor: the pose does not fit the skeleton");
  }
  document_ = std::move(document);
  savedPose_ = document_.pose;
  selected_.reset();
  locked_.assign(document_.skeleton->paramCount(), false);
  undo_.clear();
  redo_.clear();
  dragBefore_.reset();
  changed_ = true;
}

void Editor::markSaved(const std::filesystem::path& path) {
  document_.posePath = path;
  savedPose_ = document_.pose;
}

void Editor::select(std::optional<JointIndex> joint) {
  if (joint && (*joint < 0 || *joint >= skeleton().jointCount())) joint.reset();
  if (selected_ != joint) changed_ = true;
  selected_ = joint;
}

void Editor::enforce(Pose& next) const {
  for (int p = 0; p < skeleton().paramCount(); ++p) {
    if (locked_[p]) next.params[p] = document_.pose.params[p];
  }
  clampToLimits(skeleton(), next);
}

void Editor::commit(Pose next, std::string label) {
  enforce(next);
  if (next == document_.pose) return;
  undo_.push_back({std::move(label), document_.pose, next});
  if (undo_.size() > kUndoLimit) undo_.pop_front();
  redo_.clear();
  document_.pose = std::move(next);
  changed_ = true;
}

void Editor::setParam(int param, float value) {
  Pose next = document_.pose;
  next.params.at(param) = value;
  commit(std::move(next), "Set " + paramLabel(skeleton(), param));
}

void Editor::resetParam(int param) {
  Pose next = document_.pose;
  next.params.at(param) = skeleton().paramLimit(param).defaultValue;
  commit(std::move(next), "Reset " + paramLabel(skeleton(), param));
}

void Editor::resetJoint(JointIndex joint) {
  const JointDesc& desc = skeleton().joint(joint);
  Pose next = document_.pose;
  for (int p = 0; p < desc.paramCount(); ++p) next.params[desc.firstParam + p] = desc.limits[p].defaultValue;
  commit(std::move(next), "Reset " + desc.name);
}

void Editor::resetAll() { commit(defaultPose(skeleton()), "Reset pose"); }

void Editor::mirror(MirrorMode mode) {
  const char* label = mode == MirrorMode::LeftToRight ? "Mirror left to right"
                      : mode == MirrorMode::RightToLeft ? "Mirror right to left"
                                                        : "Flip pose";
  commit(mirrorPose(skeleton(), document_.pose, mode), label);
}

void Editor::applyPose(const Pose& pose, std::string label) {
  if (pose.params.size() != document_.pose.params.size()) throw std::invalid_argument("Editor::applyPose: wrong size");
  commit(pose, std::move(label));
}

bool Editor::useAlternateEuler(JointIndex joint) {
  const JointDesc& desc = skeleton().joint(joint);
  if (!traits(desc.type).hasOrder) return false;
  const int first = desc.firstParam + (desc.type == JointType::Free ? 3 : 0);
  const glm::vec3 angles(document_.pose.params[first], document_.pose.params[first + 1], document_.pose.params[first + 2]);
  const glm::vec3 alternate = alternateEuler(desc.order, angles);
  Pose next = document_.pose;
  for (int a = 0; a < 3; ++a) {
    const ParamLimit& limit = skeleton().paramLimit(first + a);
    if (locked_[first + a] || alternate[a] < limit.min || alternate[a] > limit.max) return false;
    next.params[first + a] = alternate[a];
  }
  commit(std::move(next), "Alternate angles " + desc.name);
  return true;
}

void Editor::beginDrag(std::string label) {
  if (dragBefore_) return;  // already started by the drag's first dragParam()
  dragBefore_ = document_.pose;
  dragLabel_ = std::move(label);
}

void Editor::dragParam(int param, float value) {
  if (!dragBefore_) beginDrag("Set " + paramLabel(skeleton(), param));
  Pose next = document_.pose;
  next.params.at(param) = value;
  enforce(next);
  if (next != document_.pose) {
    document_.pose = std::move(next);
    changed_ = true;
  }
}

void Editor::endDrag() {
  if (!dragBefore_) return;
  Pose before = std::move(*dragBefore_);
  dragBefore_.reset();
  if (before == document_.pose) return;
  undo_.push_back({std::move(dragLabel_), std::move(before), document_.pose});
  if (undo_.size() > kUndoLimit) undo_.pop_front();
  redo_.clear();
}

void Editor::copyJoint(JointIndex joint) {
  const JointDesc& desc = skeleton().joint(joint);
  const auto values = document_.pose.jointParams(desc);
  clipboard_.type = desc.type;
  clipboard_.jointValues.assign(values.begin(), values.end());
}

bool Editor::pasteJoint(JointIndex joint) {
  const JointDesc& desc = skeleton().joint(joint);
  if (clipboard_.jointValues.empty() || clipboard_.type != desc.type) return false;
  Pose next = document_.pose;
  std::copy(clipboard_.jointValues.begin(), clipboard_.jointValues.end(), next.params.begin() + desc.firstParam);
  commit(std::move(next), "Paste " + desc.name);
  return true;
}

void Editor::copyPose() {
  clipboard_.rigName = skeleton().name();
  clipboard_.poseValues = document_.pose.params;
}

bool Editor::pastePose() {
  if (clipboard_.poseValues.size() != document_.pose.params.size() || clipboard_.rigName != skeleton().name()) {
    return false;
  }
  commit(Pose{clipboard_.poseValues}, "Paste pose");
  return true;
}

const std::string& Editor::undoLabel() const { return undo_.empty() ? kEmpty : undo_.back().label; }
const std::string& Editor::redoLabel() const { return redo_.empty() ? kEmpty : redo_.back().label; }

void Editor::undo() {
  if (dragBefore_) endDrag();
  if (undo_.empty()) return;
  UndoStep step = std::move(undo_.back());
  undo_.pop_back();
  document_.pose = step.before;
  redo_.push_back(std::move(step));
  changed_ = true;
}

void Editor::redo() {
  if (dragBefore_) endDrag();  // the drag's edit is a step of its own, and it clears redo
  if (redo_.empty()) return;
  UndoStep step = std::move(redo_.back());
  redo_.pop_back();
  document_.pose = step.after;
  undo_.push_back(std::move(step));
  changed_ = true;
}

bool Editor::consumeChanged() {
  const bool was = changed_;
  changed_ = false;
  return was;
}

}  // namespace posekit::editor
