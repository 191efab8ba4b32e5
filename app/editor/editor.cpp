#include "editor/editor.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "posekit/animation/breakdown.hpp"
#include "posekit/animation/euler_tools.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/pose/blend.hpp"
#include "posekit/pose/randomize.hpp"
#include "posekit/pose/slerp_joint.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"
#include "posekit/text/number_text.hpp"

namespace posekit::editor {
namespace {

const std::string kEmpty;

// Two frames are one key's frame when they are this close.
bool sameFrame(double a, double b) { return std::abs(a - b) < kFrameTolerance; }

// "12", or "12.5" for a fractional frame.
std::string formatFrame(double frame) { return formatForMessage(frame); }

// Puts `key` into frame-sorted `keys`, after any key on the same frame.
void insertSorted(std::vector<Key>& keys, const Key& key) {
  keys.insert(std::upper_bound(keys.begin(), keys.end(), key.frame, [](double f, const Key& k) { return f < k.frame; }), key);
}

// A curve's keys to edit: a sampled curve's samples become Linear keys here, so an edit of a
// sampled curve converts it to keys in the same undo step.
std::vector<Key> editableKeys(const Curve& curve) {
  if (!curve.isSampled()) return {curve.keys().begin(), curve.keys().end()};
  std::vector<Key> keys;
  keys.reserve(curve.keyCount());
  for (std::size_t i = 0; i < curve.keyCount(); ++i) keys.push_back(curve.key(i));
  return keys;
}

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
  if (!document.animation) document.animation = Animation(*document.skeleton, 24.0, 0.0, 48.0);
  if (document.animation->paramCount() != document.skeleton->paramCount()) {
    throw std::invalid_argument("Editor: the animation does not fit the skeleton");
  }
  document_ = std::move(document);
  savedPose_ = document_.pose;
  savedAnimation_ = document_.animation;
  savedSkeleton_ = openedSkeleton_ = document_.skeleton;
  frame_ = document_.animation->start();
  selected_.reset();
  selection_.clear();
  clickOrder_.clear();
  locked_.assign(document_.skeleton->paramCount(), 0);
  pinned_.assign(document_.skeleton->jointCount(), 0);
  undo_.clear();
  redo_.clear();
  undoBytes_ = 0;
  snapshot_.reset();
  dragBefore_.reset();
  ignoreLimits_ = false;
  dragScratch_.assign(document_.pose.params.size(), 0.0f);
  changed_ = true;
}

void Editor::restoreRig(std::shared_ptr<const Skeleton> skeleton) {
  if (!skeleton || skeleton->jointCount() != this->skeleton().jointCount() || skeleton->paramCount() != this->skeleton().paramCount()) {
    throw std::invalid_argument("Editor::restoreRig: the rig does not fit the document");
  }
  document_.skeleton = std::move(skeleton);
  changed_ = true;
}

void Editor::markSaved(const std::filesystem::path& path) {
  document_.posePath = path;
  savedPose_ = document_.pose;
}

bool Editor::isSelected(JointIndex joint) const {
  return std::binary_search(selection_.begin(), selection_.end(), joint);
}

void Editor::select(std::optional<JointIndex> joint) {
  if (joint && (*joint < 0 || *joint >= skeleton().jointCount())) joint.reset();
  if (joint) setSelection(std::span<const JointIndex>(&*joint, 1), joint);
  else setSelection({}, std::nullopt);
}

void Editor::toggleSelect(JointIndex joint) {
  if (joint < 0 || joint >= skeleton().jointCount()) return;
  std::vector<JointIndex> order = clickOrder_;
  if (isSelected(joint)) {
    std::erase(order, joint);
    // The active joint is the last of the click order: taking it out makes the one before active.
    setSelection(order, order.empty() ? std::nullopt : std::optional(order.back()));
  } else {
    order.push_back(joint);
    setSelection(order, joint);
  }
}

void Editor::addToSelection(JointIndex joint) {
  if (joint < 0 || joint >= skeleton().jointCount()) return;
  std::vector<JointIndex> order = clickOrder_;
  std::erase(order, joint);
  order.push_back(joint);
  setSelection(order, joint);
}

void Editor::setSelection(std::span<const JointIndex> joints, std::optional<JointIndex> active) {
  std::vector<JointIndex> order;
  for (JointIndex joint : joints) {
    if (joint < 0 || joint >= skeleton().jointCount()) continue;
    if (std::find(order.begin(), order.end(), joint) == order.end()) order.push_back(joint);
  }
  if (active && std::find(order.begin(), order.end(), *active) != order.end()) {
    std::erase(order, *active);
    order.push_back(*active);
  }
  const std::optional<JointIndex> nextActive = order.empty() ? std::nullopt : std::optional(order.back());
  std::vector<JointIndex> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  if (selected_ != nextActive || selection_ != sorted) changed_ = true;
  selected_ = nextActive;
  selection_ = std::move(sorted);
  clickOrder_ = std::move(order);
}

std::vector<int> Editor::sharedParams(int param) const {
  std::vector<int> params{param};
  if (!selected_ || param < 0 || param >= skeleton().paramCount() || skeleton().jointOfParam(param) != *selected_) return params;
  const JointDesc& active = skeleton().joint(*selected_);
  const int offset = param - active.firstParam;
  for (JointIndex joint : selection_) {
    const JointDesc& desc = skeleton().joint(joint);
    if (joint == *selected_ || desc.type != active.type || desc.mimic) continue;
    params.push_back(desc.firstParam + offset);
  }
  return params;
}

std::string Editor::sharedParamLabel(int param) const {
  const std::vector<int> params = sharedParams(param);
  if (params.size() == 1) return "Set " + paramLabel(skeleton(), param);
  const JointDesc& desc = skeleton().joint(skeleton().jointOfParam(param));
  return "Set " + std::string(desc.paramName(param - desc.firstParam)) + " on " + std::to_string(params.size()) + " joints";
}

void Editor::setSharedParam(int param, float value) {
  const std::vector<int> params = sharedParams(param);
  if (params.size() == 1) return setParam(param, value);
  Pose next = document_.pose;
  const float delta = value - document_.pose.params.at(static_cast<std::size_t>(param));
  for (int p : params) next.params[static_cast<std::size_t>(p)] += delta;
  commit(std::move(next), sharedParamLabel(param));
}

void Editor::dragSharedParam(int param, float value) {
  const std::vector<int> params = sharedParams(param);
  if (params.size() == 1) return dragParam(param, value);
  if (!dragBefore_) beginDrag(sharedParamLabel(param));
  // From the drag's start: a joint held at its limit for part of the drag does not lose the
  // rest of the motion, and each frame's result depends only on the slider's value.
  const Pose& start = *dragBefore_;
  const float delta = value - start.params.at(static_cast<std::size_t>(param));
  Pose next = document_.pose;
  for (int p : params) next.params[static_cast<std::size_t>(p)] = start.params[static_cast<std::size_t>(p)] + delta;
  enforce(next);
  if (next != document_.pose) {
    document_.pose = std::move(next);
    changed_ = true;
  }
}

void Editor::enforce(Pose& next) const {
  for (int p = 0; p < skeleton().paramCount(); ++p) {
    if (locked_[p]) next.params[p] = document_.pose.params[p];
  }
  limitEdited(document_.pose.params, next.params);
}

void Editor::limitEdited(std::span<const float> before, std::span<float> next) const {
  // A DOF the edit leaves alone keeps its value, even one outside its limits (left there while
  // they were ignored): turning limits back on does not move joints nobody touched.
  clampEdited(skeleton(), before, next, ignoreLimits_);
}

bool Editor::outOfLimits(int param) const {
  const ParamLimit& limit = skeleton().paramLimit(param);
  const float value = document_.pose.params.at(static_cast<std::size_t>(param));
  return !(value >= limit.min && value <= limit.max);
}

bool Editor::jointOutOfLimits(JointIndex joint) const {
  const JointDesc& desc = skeleton().joint(joint);
  for (int p = 0; p < desc.paramCount(); ++p) {
    if (outOfLimits(desc.firstParam + p)) return true;
  }
  return false;
}

bool Editor::randomize(std::uint32_t seed, std::optional<JointIndex> joint, bool subtree) {
  Pose next = document_.pose;
  randomizePose(skeleton(), seed, randomizeScope(skeleton(), joint, subtree), next);
  const std::string what = joint ? skeleton().joint(*joint).name + (subtree ? " and below" : "") : std::string("all");
  const Pose before = document_.pose;
  commit(std::move(next), "Randomize " + what + " (seed " + std::to_string(seed) + ")");
  return document_.pose != before;
}

namespace {

// Roughly what an animation's curves hold in memory, leaving out the sample buffers it shares
// with `previous` (the step's animation before; undo snapshots share unchanged sampled curves).
std::size_t animationBytes(const Animation& animation, const Animation* previous) {
  std::size_t bytes = sizeof(Animation);
  for (const Channel& channel : animation.channels()) {
    bytes += sizeof(Channel);
    if (channel.curve.isSampled()) {
      const Curve* before = previous != nullptr ? previous->curve(channel.param) : nullptr;
      if (before == nullptr || before->sampleBuffer() != channel.curve.sampleBuffer()) {
        bytes += channel.curve.keyCount() * sizeof(float);
      }
    } else {
      bytes += channel.curve.keys().size() * (sizeof(Key) + sizeof(double) + sizeof(float));
    }
  }
  return bytes;
}

}  // namespace

std::shared_ptr<const Animation> Editor::animationSnapshot() {
  if (!snapshot_) snapshot_ = std::make_shared<const Animation>(*document_.animation);
  return snapshot_;
}

void Editor::pushStep(UndoStep step) {
  if (step.animationAfter) step.bytes = animationBytes(*step.animationAfter, step.animationBefore.get());
  undoBytes_ += step.bytes;
  undo_.push_back(std::move(step));
  while (undo_.size() > kUndoLimit || (undoBytes_ > undoMemoryLimit_ && undo_.size() > 1)) {
    undoBytes_ -= undo_.front().bytes;
    undo_.pop_front();
  }
  redo_.clear();
}

std::vector<int> Editor::changedParams(const Pose& before, const Pose& after) const {
  std::vector<int> params;
  for (int p = 0; p < skeleton().paramCount(); ++p) {
    if (before.params[p] != after.params[p]) params.push_back(p);
  }
  return params;
}

void Editor::commit(Pose next, std::string label) {
  enforce(next);
  if (next == document_.pose) return;
  UndoStep step{std::move(label), document_.pose, next, nullptr, nullptr, 0, nullptr, nullptr};
  if (autoKey_) {
    step.animationBefore = animationSnapshot();
    document_.animation = withKeys(*document_.animation, next, changedParams(document_.pose, next));
    snapshot_.reset();
    step.animationAfter = animationSnapshot();
  }
  pushStep(std::move(step));
  document_.pose = std::move(next);
  changed_ = true;
}

void Editor::commitAnimation(Animation next, std::string label) {
  if (next == *document_.animation) return;
  UndoStep step{std::move(label), document_.pose, document_.pose, animationSnapshot(), nullptr, 0, nullptr, nullptr};
  document_.animation = std::move(next);
  snapshot_.reset();
  step.animationAfter = animationSnapshot();
  setFrame(frame_);  // the pose follows the new curves at the playhead
  step.after = document_.pose;
  pushStep(std::move(step));
  changed_ = true;
}

Animation Editor::withKeys(const Animation& animation, const Pose& pose, const std::vector<int>& params) const {
  Animation next = animation;
  for (int p : params) {
    std::vector<Key> keys;
    if (const Curve* curve = animation.curve(p)) keys = editableKeys(*curve);
    const Key key{frame_, pose.params[p], Interpolation::Cubic, {}, {}};
    const auto at = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return sameFrame(k.frame, frame_); });
    if (at != keys.end()) {
      at->value = key.value;  // keep the key's interpolation and handles, change its value
    } else {
      insertSorted(keys, key);
    }
    const Extrapolation extrapolation = animation.curve(p) ? animation.curve(p)->extrapolation() : Extrapolation::Hold;
    next.setCurve(p, Curve(std::move(keys), extrapolation));
  }
  return next;
}

Pose Editor::poseAt(double frame) const {
  Pose sampled = document_.pose;
  poseAt(frame, sampled.params);
  return sampled;
}

void Editor::poseAt(double frame, std::span<float> params) const {
  if (static_cast<int>(params.size()) != skeleton().paramCount()) {
    throw std::invalid_argument("Editor::poseAt: params has " + std::to_string(params.size()) + " values, the skeleton " +
                                std::to_string(skeleton().paramCount()));
  }
  const Animation& animation = *document_.animation;
  std::copy(document_.pose.params.begin(), document_.pose.params.end(), params.begin());
  if (animation.channels().empty() || !std::isfinite(frame)) return;
  // As an edit: the sampled values are clamped (unless limits are ignored), and a DOF the curves
  // leave alone keeps its value even when Ignore limits left it outside its limits.
  samplePlayheadPose(skeleton(), animation, frame, document_.pose.params, params, ignoreLimits_);
}

void Editor::setFrame(double frame) {
  if (!std::isfinite(frame)) return;
  frame_ = frame;
  if (document_.animation->channels().empty()) return;
  Pose sampled = poseAt(frame);
  if (sampled != document_.pose) {
    document_.pose = std::move(sampled);
    changed_ = true;
  }
}

void Editor::keyJoint(JointIndex joint) { keyJoints(std::span<const JointIndex>(&joint, 1)); }

void Editor::keySelection() { keyJoints(selection_); }

void Editor::keyJoints(std::span<const JointIndex> joints) {
  std::vector<int> params;
  int keyed = 0;
  for (JointIndex joint : joints) {
    const JointDesc& desc = skeleton().joint(joint);
    if (desc.paramCount() == 0) continue;
    ++keyed;
    for (int p = 0; p < desc.paramCount(); ++p) params.push_back(desc.firstParam + p);
  }
  if (params.empty()) return;
  const std::string what = keyed == 1 ? skeleton().joint(skeleton().jointOfParam(params.front())).name
                                      : std::to_string(keyed) + " joints";
  commitAnimation(withKeys(*document_.animation, document_.pose, params), "Key " + what + " at " + formatFrame(frame_));
}

void Editor::keyAll() {
  std::vector<int> params(skeleton().paramCount());
  for (int p = 0; p < skeleton().paramCount(); ++p) params[p] = p;
  commitAnimation(withKeys(*document_.animation, document_.pose, params), "Key all at " + formatFrame(frame_));
}

bool Editor::deleteKey(int param, double frame) {
  const Curve* curve = document_.animation->curve(param);
  if (!curve) return false;
  std::vector<Key> keys = editableKeys(*curve);
  const auto at = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return sameFrame(k.frame, frame); });
  if (at == keys.end()) return false;
  keys.erase(at);
  Animation next = *document_.animation;
  if (keys.empty()) next.removeCurve(param);
  else next.setCurve(param, Curve(std::move(keys), curve->extrapolation()));
  commitAnimation(std::move(next), "Delete key " + paramLabel(skeleton(), param) + " at " + formatFrame(frame));
  return true;
}


bool Editor::deleteCurveKeys(std::span<const KeyRef> keys) {
  Animation next = *document_.animation;
  std::size_t removed = 0;
  for (const Channel& channel : document_.animation->channels()) {
    if (std::none_of(keys.begin(), keys.end(), [&](const KeyRef& ref) { return ref.param == channel.param; })) continue;
    std::vector<Key> kept = editableKeys(channel.curve);
    const std::size_t before = kept.size();
    std::erase_if(kept, [&](const Key& k) {
      return std::any_of(keys.begin(), keys.end(), [&](const KeyRef& ref) { return ref.param == channel.param && sameFrame(k.frame, ref.frame); });
    });
    if (kept.size() == before) continue;
    removed += before - kept.size();
    if (kept.empty()) next.removeCurve(channel.param);
    else next.setCurve(channel.param, Curve(std::move(kept), channel.curve.extrapolation()));
  }
  if (removed == 0) return false;
  commitAnimation(std::move(next), "Delete " + std::to_string(removed) + (removed == 1 ? " key" : " keys"));
  return true;
}

bool Editor::inScope(int param, std::optional<JointIndex> joint, std::optional<int> onlyParam) const {
  if (onlyParam) return param == *onlyParam;
  return !joint || skeleton().jointOfParam(param) == *joint;
}

template <typename Edit>
bool Editor::editKeysAt(std::optional<JointIndex> joint, std::optional<int> onlyParam, double frame, const std::string& label,
                        Edit edit) {
  Animation next = *document_.animation;
  bool any = false;
  for (const Channel& channel : document_.animation->channels()) {
    if (!inScope(channel.param, joint, onlyParam)) continue;
    std::vector<Key> keys = editableKeys(channel.curve);
    const auto at = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return sameFrame(k.frame, frame); });
    if (at == keys.end()) continue;
    if (!edit(keys, at - keys.begin())) return false;
    any = true;
    if (keys.empty()) next.removeCurve(channel.param);
    else next.setCurve(channel.param, Curve(std::move(keys), channel.curve.extrapolation()));
  }
  if (!any) return false;
  commitAnimation(std::move(next), label);
  return true;
}

bool Editor::moveKeys(std::optional<JointIndex> joint, double from, double to, std::optional<int> onlyParam) {
  if (!std::isfinite(to) || sameFrame(from, to)) return false;
  return editKeysAt(joint, onlyParam, from, "Move keys to " + formatFrame(to), [&](std::vector<Key>& keys, std::ptrdiff_t i) {
    for (const Key& k : keys) {
      if (sameFrame(k.frame, to)) return false;  // would land on another key
    }
    Key moved = keys[i];
    moved.frame = to;
    keys.erase(keys.begin() + i);
    insertSorted(keys, moved);
    return true;
  });
}

bool Editor::deleteKeys(std::optional<JointIndex> joint, double frame, std::optional<int> onlyParam) {
  return editKeysAt(joint, onlyParam, frame, "Delete keys at " + formatFrame(frame), [](std::vector<Key>& keys, std::ptrdiff_t i) {
    keys.erase(keys.begin() + i);
    return true;
  });
}

bool Editor::setKeyInterpolation(std::optional<JointIndex> joint, double frame, Interpolation interp,
                                 std::optional<int> onlyParam) {
  return editKeysAt(joint, onlyParam, frame, "Set interpolation " + std::string(toString(interp)),
                    [&](std::vector<Key>& keys, std::ptrdiff_t i) {
                      keys[i].interp = interp;
                      return true;
                    });
}

bool Editor::setKey(int param, std::size_t index, const Key& key) {
  const Curve* curve = document_.animation->curve(param);
  if (!curve || index >= curve->keyCount() || !std::isfinite(key.frame) || !std::isfinite(key.value)) return false;
  std::vector<Key> keys = editableKeys(*curve);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k != index && sameFrame(keys[k].frame, key.frame)) return false;
  }
  if (keys[index] == key) return false;
  keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(index));
  insertSorted(keys, key);
  Animation next = *document_.animation;
  next.setCurve(param, Curve(std::move(keys), curve->extrapolation()));
  commitAnimation(std::move(next), "Edit key " + paramLabel(skeleton(), param) + " at " + formatFrame(key.frame));
  return true;
}

bool Editor::moveCurveKeys(std::span<const KeyRef> keys, double dframe, std::span<const float> dvalues) {
  if (dvalues.size() != keys.size()) {
    throw std::invalid_argument("Editor::moveCurveKeys: " + std::to_string(dvalues.size()) + " value changes for " +
                                std::to_string(keys.size()) + " keys");
  }
  if (keys.empty() || !std::isfinite(dframe)) return false;
  Animation next = *document_.animation;
  // Per curve: which of its keys move, and by how much in value.
  std::vector<int> params;
  for (const KeyRef& ref : keys) {
    if (std::find(params.begin(), params.end(), ref.param) == params.end()) params.push_back(ref.param);
  }
  bool changes = false;
  for (int param : params) {
    const Curve* curve = next.curve(param);
    if (!curve) return false;
    std::vector<Key> moved = editableKeys(*curve);
    std::vector<std::uint8_t> moves(moved.size(), 0);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i].param != param) continue;
      if (!std::isfinite(dvalues[i])) return false;
      const auto at = std::find_if(moved.begin(), moved.end(), [&](const Key& k) { return sameFrame(k.frame, keys[i].frame); });
      if (at == moved.end()) return false;
      const std::size_t k = static_cast<std::size_t>(at - moved.begin());
      if (moves[k]) continue;  // named twice
      moves[k] = 1;
      at->value += dvalues[i];
      changes = changes || dframe != 0.0 || dvalues[i] != 0.0f;
    }
    for (std::size_t k = 0; k < moved.size(); ++k) {
      if (moves[k]) moved[k].frame += dframe;
    }
    std::sort(moved.begin(), moved.end(), [](const Key& a, const Key& b) { return a.frame < b.frame; });
    for (std::size_t k = 1; k < moved.size(); ++k) {
      if (sameFrame(moved[k - 1].frame, moved[k].frame)) return false;  // two keys on one frame
    }
    next.setCurve(param, Curve(std::move(moved), curve->extrapolation()));
  }
  if (!changes) return false;
  const std::string label = keys.size() == 1 ? "Move key " + paramLabel(skeleton(), keys[0].param) + " at " + formatFrame(keys[0].frame)
                                             : "Move " + std::to_string(keys.size()) + " keys";
  commitAnimation(std::move(next), label);
  return true;
}

bool Editor::copyKeys(std::optional<JointIndex> joint, double frame, std::optional<int> onlyParam) {
  std::vector<std::pair<int, Key>> copied;
  for (const Channel& channel : document_.animation->channels()) {
    if (!inScope(channel.param, joint, onlyParam)) continue;
    for (std::size_t k = 0; k < channel.curve.keyCount(); ++k) {
      if (sameFrame(channel.curve.keyFrame(k), frame)) copied.emplace_back(channel.param, channel.curve.key(k));
    }
  }
  if (copied.empty()) return false;
  clipboard_.keys = std::move(copied);
  return true;
}

bool Editor::pasteKeys(double frame) {
  if (clipboard_.keys.empty() || !std::isfinite(frame)) return false;
  Animation next = *document_.animation;
  for (const auto& [param, copied] : clipboard_.keys) {
    if (param >= skeleton().paramCount()) return false;  // copied from another rig
    std::vector<Key> keys;
    if (const Curve* curve = next.curve(param)) keys = editableKeys(*curve);
    std::erase_if(keys, [&](const Key& k) { return sameFrame(k.frame, frame); });
    Key key = copied;
    key.frame = frame;
    insertSorted(keys, key);
    const Extrapolation extrapolation = next.curve(param) ? next.curve(param)->extrapolation() : Extrapolation::Hold;
    next.setCurve(param, Curve(std::move(keys), extrapolation));
  }
  commitAnimation(std::move(next), "Paste keys at " + formatFrame(frame));
  return true;
}

std::vector<double> Editor::keyFrames(std::optional<JointIndex> joint, std::optional<int> onlyParam) const {
  // Each curve's frames are sorted and distinct: merge them one curve at a time (linear in the
  // keys per curve, where sorting every key of a long imported clip each frame was not).
  std::vector<double> frames, merged, curveFrames;
  for (const Channel& channel : document_.animation->channels()) {
    if (!inScope(channel.param, joint, onlyParam)) continue;
    curveFrames.clear();
    if (channel.curve.isSampled()) {
      curveFrames.push_back(channel.curve.firstFrame());
      if (channel.curve.lastFrame() > channel.curve.firstFrame()) curveFrames.push_back(channel.curve.lastFrame());
    } else {
      for (const Key& key : channel.curve.keys()) curveFrames.push_back(key.frame);
    }
    if (frames.empty() || frames == curveFrames) {
      if (frames.empty()) frames.swap(curveFrames);
      continue;
    }
    merged.clear();
    std::set_union(frames.begin(), frames.end(), curveFrames.begin(), curveFrames.end(), std::back_inserter(merged));
    frames.swap(merged);
  }
  return frames;
}

std::optional<std::pair<double, double>> Editor::sampledRange(std::optional<JointIndex> joint,
                                                              std::optional<int> onlyParam) const {
  std::optional<std::pair<double, double>> range;
  for (const Channel& channel : document_.animation->channels()) {
    if (!channel.curve.isSampled() || !inScope(channel.param, joint, onlyParam)) continue;
    const double first = channel.curve.firstFrame(), last = channel.curve.lastFrame();
    range = range ? std::pair(std::min(range->first, first), std::max(range->second, last)) : std::pair(first, last);
  }
  return range;
}

int Editor::convertSampledCurves(std::span<const JointIndex> joints, std::optional<KeyTolerance> tolerance) {
  Animation next = *document_.animation;
  int changed = 0;
  for (const Channel& channel : document_.animation->channels()) {
    if (!channel.curve.isSampled()) continue;
    const JointIndex joint = skeleton().jointOfParam(channel.param);
    if (!joints.empty() && std::find(joints.begin(), joints.end(), joint) == joints.end()) continue;
    const JointDesc& desc = skeleton().joint(joint);
    const bool length = desc.paramKind(channel.param - desc.firstParam) == ParamKind::Length;
    next.setCurve(channel.param, tolerance ? channel.curve.reduced(length ? tolerance->length : tolerance->angle)
                                           : channel.curve.toKeyed());
    ++changed;
  }
  if (changed == 0) return 0;
  commitAnimation(std::move(next), (tolerance ? "Reduce keys " : "Convert to keys ") + jointsLabel(joints));
  return changed;
}

void Editor::replaceAnimation(Animation animation, std::filesystem::path path, std::string label, bool saved) {
  if (animation.paramCount() != skeleton().paramCount()) throw std::invalid_argument("Editor::replaceAnimation: wrong rig");
  const bool same = animation == *document_.animation;
  commitAnimation(std::move(animation), std::move(label));
  if (same) setFrame(frame_);
  document_.animationPath = std::move(path);
  if (saved) savedAnimation_ = document_.animation;
}

void Editor::markAnimationSaved(const std::filesystem::path& path) {
  document_.animationPath = path;
  savedAnimation_ = document_.animation;
}

void Editor::setFps(double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) return;
  Animation next = *document_.animation;
  next.setFps(fps);
  commitAnimation(std::move(next), "Set frame rate");
}

void Editor::setRange(double start, double end) {
  if (!(start <= end) || !std::isfinite(start) || !std::isfinite(end)) return;
  Animation next = *document_.animation;
  next.setRange(start, end);
  commitAnimation(std::move(next), "Set frame range");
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

bool Editor::applyPoseBlend(const Pose& pose, std::span<const JointIndex> listed, std::span<const JointIndex> only,
                            float amount, bool mirrored, std::string label) {
  if (pose.params.size() != document_.pose.params.size()) throw std::invalid_argument("Editor::applyPoseBlend: wrong size");
  const Skeleton& rig = skeleton();
  std::vector<JointIndex> joints;
  if (listed.empty()) {
    for (JointIndex j = 0; j < rig.jointCount(); ++j) joints.push_back(j);
  } else {
    joints.assign(listed.begin(), listed.end());
  }
  const Pose target = mirrored ? mirrorPose(rig, pose, MirrorMode::Flip) : pose;
  if (mirrored) {
    for (JointIndex& j : joints) j = rig.mirror(j);
  }
  if (!only.empty()) std::erase_if(joints, [&](JointIndex j) { return std::find(only.begin(), only.end(), j) == only.end(); });
  if (joints.empty()) return false;
  // Unclamped here: commit clamps what the blend changed, and keeps it with Ignore limits on.
  Pose next = blendPose(rig, document_.pose, target, amount, joints, false);
  const Pose before = document_.pose;
  commit(std::move(next), std::move(label));
  return document_.pose != before;
}

bool Editor::useAlternateEuler(JointIndex joint) {
  const JointDesc& desc = skeleton().joint(joint);
  if (!traits(desc.type).hasOrder) return false;
  const int first = desc.eulerParam();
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

bool Editor::setEulerOrder(JointIndex joint, EulerOrder order, bool resolveKeys, std::string* why) {
  if (joint < 0 || joint >= skeleton().jointCount()) return false;
  const JointDesc& desc = skeleton().joint(joint);
  if (!traits(desc.type).hasOrder || desc.order == order) return false;
  const auto refuse = [why](std::string reason) {
    if (why) *why = std::move(reason);
    return false;
  };
  if (dragBefore_) endDrag();
  std::shared_ptr<const Skeleton> next;
  try {
    next = std::make_shared<const Skeleton>(withEulerOrder(skeleton(), joint, order));
  } catch (const SkeletonError& e) {
    return refuse("The default angles of " + desc.name + " in " + std::string(toString(order)) +
                  " would lie outside its limits (" + e.detail() + ")");
  }
  Pose pose = document_.pose;
  reorderPose(skeleton(), *next, pose.params);
  if (!withinLimits(*next, pose)) {
    return refuse("The angles of " + desc.name + " in " + std::string(toString(order)) + " would lie outside its limits");
  }
  const std::string label = "Euler order " + desc.name + " " + std::string(toString(order));
  UndoStep step{label, document_.pose, pose, nullptr, nullptr, 0, document_.skeleton, next};
  if (resolveKeys) {
    Animation animation = *document_.animation;
    reorderAnimation(skeleton(), *next, animation);
    // A key outside the limits would be clamped when played: the joint would move.
    const int e = desc.eulerParam();
    for (int a = 0; a < 3; ++a) {
      const Curve* curve = animation.curve(e + a);
      if (!curve) continue;
      const ParamLimit& limit = next->paramLimit(e + a);
      for (std::size_t k = 0; k < curve->keyCount(); ++k) {
        const Key key = curve->key(k);
        if (key.value < limit.min || key.value > limit.max) {
          return refuse("The key of " + desc.name + " at frame " + formatFrame(key.frame) + " in " +
                        std::string(toString(order)) + " would lie outside its limits (without re-solving keys they stay as they are)");
        }
      }
    }
    if (animation != *document_.animation) {
      step.animationBefore = animationSnapshot();
      document_.animation = std::move(animation);
      snapshot_.reset();
      step.animationAfter = animationSnapshot();
    }
  }
  document_.skeleton = std::move(next);
  document_.pose = std::move(pose);
  if (step.animationAfter) setFrame(frame_);  // the pose follows the re-solved curves at the playhead
  step.after = document_.pose;
  pushStep(std::move(step));
  changed_ = true;
  return true;
}

int Editor::filterEulerCurves(std::optional<JointIndex> joint) {
  if (joint && (*joint < 0 || *joint >= skeleton().jointCount())) return 0;
  Animation next = *document_.animation;
  const EulerFilterResult result = filterEuler(skeleton(), next, joint);
  if (result.keysChanged == 0) return 0;
  commitAnimation(std::move(next), "Filter Euler " + (joint ? skeleton().joint(*joint).name : std::string("all joints")));
  return result.keysChanged;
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

void Editor::dragPose(const Pose& pose) {
  if (pose.params.size() != document_.pose.params.size()) {
    throw std::invalid_argument("Editor::dragPose: the pose has " + std::to_string(pose.params.size()) +
                                " values, the skeleton has " + std::to_string(document_.pose.params.size()) +
                                " parameters");
  }
  if (!dragBefore_) beginDrag("Edit pose");
  // In place, unlike enforce() on a copy: an IK drag calls this every frame.
  std::copy(document_.pose.params.begin(), document_.pose.params.end(), dragScratch_.begin());
  for (std::size_t p = 0; p < pose.params.size(); ++p) {
    if (locked_[p] != 0 || document_.pose.params[p] == pose.params[p]) continue;
    document_.pose.params[p] = pose.params[p];
  }
  limitEdited(dragScratch_, document_.pose.params);
  if (!std::equal(dragScratch_.begin(), dragScratch_.end(), document_.pose.params.begin())) changed_ = true;
}

bool Editor::anyPinned() const {
  return std::any_of(pinned_.begin(), pinned_.end(), [](std::uint8_t pin) { return pin != 0; });
}

void Editor::endDrag() {
  if (!dragBefore_) return;
  Pose before = std::move(*dragBefore_);
  dragBefore_.reset();
  std::vector<int> alsoKey;
  alsoKey.swap(dragKeyParams_);
  if (before == document_.pose && !(autoKey_ && !alsoKey.empty())) return;
  UndoStep step{std::move(dragLabel_), before, document_.pose, nullptr, nullptr, 0, nullptr, nullptr};
  if (autoKey_) {  // the drag's end value is keyed, in the same step
    std::vector<int> params = changedParams(before, document_.pose);
    params.insert(params.end(), alsoKey.begin(), alsoKey.end());
    std::sort(params.begin(), params.end());
    params.erase(std::unique(params.begin(), params.end()), params.end());
    Animation keyed = withKeys(*document_.animation, document_.pose, params);
    if (before == document_.pose && keyed == *document_.animation) return;  // keys already there: nothing to do
    step.animationBefore = animationSnapshot();
    document_.animation = std::move(keyed);
    snapshot_.reset();
    step.animationAfter = animationSnapshot();
  }
  pushStep(std::move(step));
  changed_ = true;
}

void Editor::cancelDrag() {
  dragKeyParams_.clear();
  if (!dragBefore_) return;
  if (document_.pose != *dragBefore_) {
    document_.pose = std::move(*dragBefore_);
    changed_ = true;
  }
  dragBefore_.reset();
}

std::string Editor::jointsLabel(std::span<const JointIndex> joints) const {
  if (joints.empty()) return "all joints";
  if (joints.size() == 1) return skeleton().joint(joints.front()).name;
  return std::to_string(joints.size()) + " joints";
}

bool Editor::canBreakdown(std::span<const JointIndex> joints, std::string* why) const {
  const auto between = [&](JointIndex j) { return breakdownKeys(skeleton(), animation(), j, frame_).has_value(); };
  if (joints.empty()) {
    for (JointIndex j = 0; j < skeleton().jointCount(); ++j) {
      if (between(j)) return true;
    }
  } else if (std::any_of(joints.begin(), joints.end(), between)) {
    return true;
  }
  if (why) {
    *why = "No key of " + (joints.empty() ? std::string("any joint") : jointsLabel(joints)) + " before and after frame " +
           formatFrame(frame_) + ": a breakdown blends the keys either side of the playhead";
  }
  return false;
}

void Editor::dragBreakdown(float t, std::span<const JointIndex> joints) {
  if (!std::isfinite(t)) return;
  if (!dragBefore_) beginDrag("Breakdown");
  dragLabel_ = "Breakdown " + formatForMessage(std::round(t * 1000.0f) / 10.0f) + " % " + jointsLabel(joints);
  const Pose blended = breakdownPose(skeleton(), animation(), *dragBefore_, frame_, t, joints, false);
  // With auto-key every DOF of each blended joint gets its key, even one the blend left alone.
  dragKeyParams_.clear();
  const auto keysOf = [&](JointIndex j) {
    if (!breakdownKeys(skeleton(), animation(), j, frame_)) return;
    const JointDesc& desc = skeleton().joint(j);
    for (int p = 0; p < desc.paramCount(); ++p) dragKeyParams_.push_back(desc.firstParam + p);
  };
  if (joints.empty()) {
    for (JointIndex j = 0; j < skeleton().jointCount(); ++j) keysOf(j);
  } else {
    for (const JointIndex j : joints) keysOf(j);
  }
  dragPose(blended);
}

bool Editor::breakdown(float t, std::span<const JointIndex> joints) {
  if (!std::isfinite(t) || !canBreakdown(joints)) return false;
  if (dragBefore_) endDrag();
  const Pose before = document_.pose;
  const std::shared_ptr<const Animation> keysBefore = animationSnapshot();
  dragBreakdown(t, joints);
  endDrag();
  return document_.pose != before || animationSnapshot() != keysBefore;  // a new snapshot: keyed
}

void Editor::dragPushRelax(float factor, std::span<const JointIndex> joints) {
  if (!std::isfinite(factor)) return;
  if (!dragBefore_) beginDrag("Push/relax");
  const std::string what = factor > 1.0f ? "Push " : "Relax ";
  dragLabel_ = what + formatForMessage(std::round(factor * 1000.0f) / 10.0f) + " % " + jointsLabel(joints);
  dragPose(pushRelaxPose(skeleton(), *dragBefore_, factor, joints, false));
}

bool Editor::pushRelax(float factor, std::span<const JointIndex> joints) {
  if (!std::isfinite(factor)) return false;
  if (dragBefore_) endDrag();
  const Pose before = document_.pose;
  dragPushRelax(factor, joints);
  endDrag();
  return document_.pose != before;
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
  undoBytes_ -= step.bytes;
  document_.pose = step.before;
  if (step.skeletonBefore) document_.skeleton = step.skeletonBefore;
  if (step.animationBefore) {
    document_.animation = *step.animationBefore;
    snapshot_ = step.animationBefore;
  }
  redo_.push_back(std::move(step));
  changed_ = true;
}

void Editor::redo() {
  if (dragBefore_) endDrag();  // the drag's edit is a step of its own, and it clears redo
  if (redo_.empty()) return;
  UndoStep step = std::move(redo_.back());
  redo_.pop_back();
  document_.pose = step.after;
  if (step.skeletonAfter) document_.skeleton = step.skeletonAfter;
  if (step.animationAfter) {
    document_.animation = *step.animationAfter;
    snapshot_ = step.animationAfter;
  }
  undoBytes_ += step.bytes;
  undo_.push_back(std::move(step));
  changed_ = true;
}

bool Editor::consumeChanged() {
  const bool was = changed_;
  changed_ = false;
  return was;
}

}  // namespace posekit::editor
