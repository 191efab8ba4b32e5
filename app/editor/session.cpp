#include "editor/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "posekit/io/anim_json.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/file_format.hpp"
#include "posekit/io/import_scale.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/text/number_text.hpp"

namespace posekit::editor {
namespace {

// " at scale 0.0254 (inches)": the factor a BVH clip was read at, and the unit it stands for.
std::string scaleNote(double scale) {
  const char* unit = scale == 1.0 ? "metres" : scale == 0.01 ? "centimetres" : scale == 0.0254 ? "inches"
                   : scale == 0.001 ? "millimetres" : nullptr;
  return " at scale " + formatForMessage(scale) + (unit ? std::string(" (") + unit + ")" : std::string());
}

}  // namespace

std::string warningSummary(const std::vector<std::string>& warnings) {
  return "warning: " + warnings.front() +
         (warnings.size() > 1 ? " (and " + std::to_string(warnings.size() - 1) + " more)" : "");
}

Document makeDocument(io::ImportedFigure figure, const std::filesystem::path& path) {
  auto skeleton = std::make_shared<const Skeleton>(std::move(figure.skeleton));
  Pose pose = defaultPose(*skeleton);
  if (figure.animation) {
    sampleAnimation(*skeleton, *figure.animation, figure.animation->start(), pose.params);
    clampToLimits(*skeleton, pose);
  }
  return Document{skeleton, path, std::move(pose), {}, std::move(figure.animation), {}};
}

Session::Session(Document document, std::filesystem::path recoveryPath)
    : editor_(std::move(document)), fk_(editor_.skeleton()), recoveryPath_(std::move(recoveryPath)) {
  builtinSets_ = builtinSelectionSets(editor_.skeleton());
  refresh();
}

std::string selectionSetKey(const std::filesystem::path& rigPath) {
  std::error_code ec;
  return std::filesystem::absolute(rigPath, ec).lexically_normal().string();
}

const std::vector<SelectionSet>& Session::selectionSets() const {
  static const std::vector<SelectionSet> kNone;
  const auto it = selectionSets_.find(selectionSetKey(document().rigPath));
  return it == selectionSets_.end() ? kNone : it->second;
}

std::vector<SelectionSet>& Session::currentSets() { return selectionSets_[selectionSetKey(document().rigPath)]; }

bool Session::saveSelectionSet(std::string_view name) {
  const std::string clean = cleanSetName(name);
  if (clean.empty()) {
    setStatus("A selection set needs a name", true);
    return false;
  }
  if (editor_.selection().empty()) {
    setStatus("Select joints to save as a set", true);
    return false;
  }
  // Click order, the active joint last, so selecting the set again makes the same joint active.
  std::vector<JointIndex> order(editor_.selection().begin(), editor_.selection().end());
  std::erase(order, *editor_.selected());
  order.push_back(*editor_.selected());
  SelectionSet set{clean, {}};
  for (JointIndex joint : order) set.joints.push_back(skeleton().joint(joint).name);
  std::vector<SelectionSet>& sets = currentSets();
  const auto same = std::find_if(sets.begin(), sets.end(), [&](const SelectionSet& s) { return s.name == clean; });
  if (same != sets.end()) *same = std::move(set);
  else sets.push_back(std::move(set));
  ++selectionSetsRevision_;
  setStatus("Saved the selection set \"" + clean + "\" (" + std::to_string(order.size()) + " joints)");
  return true;
}

bool Session::renameSelectionSet(std::size_t index, std::string_view name) {
  std::vector<SelectionSet>& sets = currentSets();
  const std::string clean = cleanSetName(name);
  if (index >= sets.size()) return false;
  if (clean.empty()) {
    setStatus("A selection set needs a name", true);
    return false;
  }
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (i != index && sets[i].name == clean) {
      setStatus("There is a selection set named \"" + clean + "\" already", true);
      return false;
    }
  }
  if (sets[index].name == clean) return true;
  sets[index].name = clean;
  ++selectionSetsRevision_;
  return true;
}

bool Session::deleteSelectionSet(std::size_t index) {
  std::vector<SelectionSet>& sets = currentSets();
  if (index >= sets.size()) return false;
  sets.erase(sets.begin() + static_cast<std::ptrdiff_t>(index));
  ++selectionSetsRevision_;
  return true;
}

bool Session::selectSet(const SelectionSet& set) {
  const std::vector<JointIndex> joints = selectionSetJoints(skeleton(), set);
  if (joints.empty()) {
    setStatus("The rig has none of the joints of \"" + set.name + "\"", true);
    return false;
  }
  // The last joint with DOFs is active (a built-in arm ends in a fixed hand tip, with nothing to pose).
  JointIndex active = joints.back();
  for (JointIndex joint : joints) {
    if (skeleton().joint(joint).paramCount() > 0) active = joint;
  }
  editor_.setSelection(joints, active);
  return true;
}

bool Session::selectSet(std::string_view name) {
  for (const std::vector<SelectionSet>* list : {&selectionSets(), static_cast<const std::vector<SelectionSet>*>(&builtinSets_)}) {
    for (const SelectionSet& set : *list) {
      if (set.name == name) return selectSet(set);
    }
  }
  setStatus("no selection set named \"" + std::string(name) + "\"", true);
  return false;
}

bool Session::refresh() {
  if (!editor_.consumeChanged()) return false;
  computeForwardKinematics(editor_.skeleton(), editor_.pose(), fk_);
  recoveryStale_ = unsaved();
  return true;
}

void Session::noteOpened(const std::filesystem::path& path) { addRecentFile(recentFiles_, path); }

bool Session::consumeRigOpened() {
  const bool opened = rigOpened_;
  rigOpened_ = false;
  return opened;
}

bool Session::openRig(const std::filesystem::path& path) {
  io::ImportOptions options = importOptions_;
  const bool bvh = io::importFormatOf(path) == io::ImportFormat::Bvh;
  if (bvh && autoImportScale_) {
    // Measured as the file says, from its hierarchy alone, then read once at the chosen scale (a
    // long clip read twice cost twice the time, and both copies were alive at once).
    options.bvh.scale = 1.0;
    if (const auto rig = io::loadBvhSkeleton(path, options.bvh)) {
      options.bvh.scale = io::chooseImportScale(io::restHeight(rig.value()));
    }
  }
  auto figure = io::openFigureFile(path, options);
  if (!figure) {
    setStatus(figure.error().toString(), true);
    return false;
  }
  const std::vector<std::string> warnings = figure.warnings();
  stop();
  rigImportOptions_ = options;
  editor_.replaceDocument(makeDocument(std::move(figure).value(), path));
  fk_ = FkBuffers(editor_.skeleton());
  builtinSets_ = builtinSelectionSets(editor_.skeleton());
  noteOpened(path);
  rigOpened_ = true;
  if (!warnings.empty()) {
    setStatus(warningSummary(warnings), true);
  } else {
    setStatus((io::importFormatOf(path) ? "Imported " : "Opened ") + path.string() +
              (bvh ? scaleNote(options.bvh.scale) : std::string()) + ": " +
              std::to_string(editor_.skeleton().jointCount()) + " joints");
  }
  refresh();
  return true;
}

bool Session::openPose(const std::filesystem::path& path) {
  std::vector<JointIndex> listed;
  auto pose = io::loadPoseFile(path, editor_.skeleton(), &listed);
  if (!pose) {
    setStatus(pose.error().toString(), true);
    return false;
  }
  if (!listed.empty()) {
    // A partial pose (the pose library's save of a selection) changes only the joints it lists,
    // and does not become the document's file: saving must not write the whole figure over it.
    editor_.applyPoseBlend(pose.value(), listed, {}, 1.0f, false, "Open " + path.filename().string());
    noteOpened(path);
    setStatus("Applied partial pose " + path.string() + " (" + std::to_string(listed.size()) + " joints)");
    return true;
  }
  editor_.applyPose(pose.value(), "Open " + path.filename().string());
  editor_.markSaved(path);
  noteOpened(path);
  if (pose.warnings().empty()) setStatus("Opened " + path.string());
  else setStatus("warning: " + pose.warnings().front(), true);
  return true;
}

bool Session::savePose(const std::filesystem::path& path) {
  if (const auto error = io::savePoseFile(path, editor_.skeleton(), editor_.pose())) {
    setStatus(*error, true);
    return false;
  }
  editor_.markSaved(path);
  noteOpened(path);
  if (!editor_.animationDirty() && !editor_.rigDirty()) removeRecovery();  // nothing left that only the recovery file holds
  setStatus("Saved " + path.string());
  return true;
}

bool Session::openAnimation(const std::filesystem::path& path) {
  auto animation = io::loadAnimationFile(path, editor_.skeleton());
  if (!animation) {
    setStatus(animation.error().toString(), true);
    return false;
  }
  const std::vector<std::string> warnings = animation.warnings();
  stop();
  editor_.replaceAnimation(std::move(animation).value(), path, "Open " + path.filename().string());
  editor_.setFrame(editor_.animation().start());
  noteOpened(path);
  if (warnings.empty()) setStatus("Opened " + path.string());
  else setStatus("warning: " + warnings.front(), true);
  return true;
}

bool Session::saveAnimation(const std::filesystem::path& path) {
  if (const auto error = io::saveAnimationFile(path, editor_.skeleton(), editor_.animation())) {
    setStatus(*error, true);
    return false;
  }
  editor_.markAnimationSaved(path);
  noteOpened(path);
  if (!editor_.dirty() && !editor_.rigDirty()) removeRecovery();
  setStatus("Saved " + path.string());
  return true;
}

bool Session::saveRig(const std::filesystem::path& path) {
  if (const auto error = io::saveRigFile(path, editor_.skeleton())) {
    setStatus(*error, true);
    return false;
  }
  editor_.markRigSaved();
  if (!unsaved()) removeRecovery();
  setStatus("Saved the rig to " + path.string());
  return true;
}

bool Session::exportFile(const std::filesystem::path& path) {
  const bool animated = !editor_.animation().channels().empty();
  if (const auto error = io::exportFigure(path, editor_.skeleton(), editor_.pose(), animated ? &editor_.animation() : nullptr)) {
    setStatus(*error, true);
    return false;
  }
  setStatus("Exported " + std::string(animated ? "the animation" : "the pose") + " to " + path.string());
  return true;
}

bool Session::selectJoint(std::string_view name) {
  const auto joint = editor_.skeleton().findJoint(name);
  if (!joint) {
    setStatus("no joint named \"" + std::string(name) + "\"", true);
    return false;
  }
  editor_.select(*joint);
  return true;
}

bool Session::setDof(std::string_view jointDotDof, double value) {
  const std::size_t dot = jointDotDof.rfind('.');
  const Skeleton& skeleton = editor_.skeleton();
  const auto joint = dot == std::string_view::npos ? std::nullopt : skeleton.findJoint(jointDotDof.substr(0, dot));
  if (!joint) {
    setStatus("no joint for \"" + std::string(jointDotDof) + "\" (expected JOINT.DOF)", true);
    return false;
  }
  const auto param = skeleton.findParam(*joint, jointDotDof.substr(dot + 1));
  if (!param) {
    setStatus("joint \"" + skeleton.joint(*joint).name + "\" has no DOF \"" + std::string(jointDotDof.substr(dot + 1)) + "\"",
              true);
    return false;
  }
  const JointDesc& desc = skeleton.joint(*joint);
  editor_.setParam(*param, io::paramFromFileUnits(desc.paramKind(*param - desc.firstParam), value));
  return true;
}

bool Session::setPinned(std::string_view joint, bool pinned) {
  const auto index = editor_.skeleton().findJoint(joint);
  if (!index) {
    setStatus("no joint named \"" + std::string(joint) + "\"", true);
    return false;
  }
  editor_.setPinned(*index, pinned);
  return true;
}

bool Session::ikTo(std::string_view joint, const glm::vec3& target) {
  const auto index = editor_.skeleton().findJoint(joint);
  if (!index) {
    setStatus("no joint named \"" + std::string(joint) + "\"", true);
    return false;
  }
  ikDrag_.begin(editor_, *index, glm::vec3(0.0f));
  // As the window does with the mouse held still: each solve goes on from the last one.
  ikDrag_.moveTo(editor_, target);
  for (int again = 0; again < 20 && !ikDrag_.reached(); ++again) ikDrag_.moveTo(editor_, target);
  const bool reached = ikDrag_.reached();
  const float distance = ikDrag_.distance();
  ikDrag_.commit(editor_);
  char text[200];
  if (reached) {
    std::snprintf(text, sizeof text, "IK %s: reached (%.3f mm from the target)", std::string(joint).c_str(),
                  1000.0 * static_cast<double>(distance));
  } else {
    std::snprintf(text, sizeof text,
                  "IK %s: not reached, %.3f mm from the target (tolerance %g mm); the closest pose found is applied",
                  std::string(joint).c_str(), 1000.0 * static_cast<double>(distance),
                  1000.0 * static_cast<double>(kIkDragTolerance));
  }
  setStatus(text, !reached);
  return reached;
}

void Session::requestQuit() {
  if (unsaved()) pending_ = PendingAction::Quit;
  else quit_ = true;
}

void Session::requestOpen(PendingAction action, const std::filesystem::path& path) {
  const bool losesWork = action == PendingAction::OpenRig    ? unsaved()
                         : action == PendingAction::OpenPose ? editor_.dirty()
                                                             : editor_.animationDirty();
  pending_ = action;
  pendingPath_ = path;
  if (!losesWork) runPending();
}

void Session::requestOpenRecent(const std::filesystem::path& path) {
  const auto text = io::readTextFile(path);
  if (!text) {
    setStatus(text.error().toString(), true);
    return;
  }
  const std::string format = io::sniffFormat(text.value()).format;
  requestOpen(format == "posekit-pose"   ? PendingAction::OpenPose
              : format == "posekit-anim" ? PendingAction::OpenAnimation
                                         : PendingAction::OpenRig,
              path);
}

void Session::runPending() {
  const PendingAction action = pending_;
  pending_ = PendingAction::None;
  switch (action) {
    case PendingAction::None: break;
    case PendingAction::Quit: quit_ = true; break;
    case PendingAction::OpenRig: openRig(pendingPath_); break;
    case PendingAction::OpenPose: openPose(pendingPath_); break;
    case PendingAction::OpenAnimation: openAnimation(pendingPath_); break;
  }
}

void Session::discardAndContinue() { runPending(); }

void Session::cancelPending() {
  pending_ = PendingAction::None;
  saving_ = PendingAction::None;
}

SaveStep Session::saveThenContinue() {
  saving_ = pending_;
  savingPath_ = pendingPath_;
  pending_ = PendingAction::None;
  const auto stopped = [this] {
    saving_ = PendingAction::None;
    return SaveStep::Stopped;
  };
  if (editor_.dirty()) {
    if (document().posePath.empty()) return SaveStep::NeedPosePath;
    if (!savePose(document().posePath)) return stopped();
  }
  if (editor_.animationDirty()) {
    if (document().animationPath.empty()) return SaveStep::NeedAnimationPath;
    if (!saveAnimation(document().animationPath)) return stopped();
  }
  if (editor_.rigDirty()) return SaveStep::NeedRigPath;
  pending_ = saving_;
  pendingPath_ = savingPath_;
  saving_ = PendingAction::None;
  runPending();
  return SaveStep::Done;
}

SaveStep Session::saveAs(const std::filesystem::path& path) {
  const bool saved = editor_.dirty()            ? savePose(path)
                     : editor_.animationDirty() ? saveAnimation(path)
                                                : saveRig(path);
  if (!saved) {
    saving_ = PendingAction::None;
    return SaveStep::Stopped;
  }
  // Go on with what is still unsaved, then the action.
  pending_ = saving_;
  pendingPath_ = savingPath_;
  return saveThenContinue();
}

void Session::play(Clock::time_point now) {
  const Animation& animation = editor_.animation();
  if (editor_.frame() >= animation.end()) editor_.setFrame(animation.start());
  playing_ = true;
  playStartTime_ = now;
  playStartFrame_ = editor_.frame();
}

void Session::stop() {
  if (!playing_) return;
  playing_ = false;
  editor_.setFrame(std::round(editor_.frame()));
}

bool Session::advancePlayback(Clock::time_point now) {
  if (!playing_) return false;
  const Animation& animation = editor_.animation();
  const double elapsed = std::chrono::duration<double>(now - playStartTime_).count();
  double frame = playStartFrame_ + std::floor(elapsed * animation.fps());
  const double length = animation.end() - animation.start();
  if (frame > animation.end()) {
    if (loop_ && length > 0) {
      frame = animation.start() + std::fmod(frame - animation.start(), length + 1.0);
    } else {
      frame = animation.end();
      playing_ = false;
    }
  }
  if (frame != editor_.frame()) editor_.setFrame(frame);
  return playing_;
}

void Session::goToFrame(double frame) {
  stop();
  editor_.setFrame(frame);
}

void Session::maybeWriteRecovery(Clock::time_point now, std::chrono::duration<double> interval) {
  if (!recoveryStale_ || recoveryPath_.empty()) return;
  if (now - lastRecoveryWrite_ < interval) return;
  lastRecoveryWrite_ = now;
  recoveryStale_ = false;
  const bool bvhRig = io::importFormatOf(document().rigPath) == io::ImportFormat::Bvh;
  if (const auto error = writeRecovery(recoveryPath_, editor_, bvhRig ? &rigImportOptions_.bvh : nullptr, &selectionSets())) {
    setStatus(*error, true);
  }
}

void Session::removeRecovery() {
  std::error_code ec;
  if (!recoveryPath_.empty()) std::filesystem::remove(recoveryPath_, ec);
  recoveryStale_ = false;
}

bool Session::restoreRecovery(const Recovery& recovery) {
  // Read everything first; the document changes only when all of it read.
  io::ImportOptions options = importOptions_;
  if (recovery.bvh) options.bvh = *recovery.bvh;  // the clip is read as it was imported
  const auto fail = [this](const std::string& why) {
    setStatus("Could not restore the unsaved work: " + why, true);
    return false;
  };
  auto figure = io::openFigureFile(recovery.rigPath, options);
  if (!figure) return fail(figure.error().toString());
  Document document = makeDocument(std::move(figure).value(), recovery.rigPath);
  std::shared_ptr<const Skeleton> changedRig;  // the unsaved rig: the file's, with other Euler orders
  if (!recovery.rigJson.empty()) {
    auto rig = io::readRig(recovery.rigJson, "recovered rig");
    if (!rig) return fail(rig.error().toString());
    if (rig.value().paramCount() != document.skeleton->paramCount() || rig.value().jointCount() != document.skeleton->jointCount()) {
      return fail("the recovered rig does not fit " + recovery.rigPath.string());
    }
    changedRig = std::make_shared<const Skeleton>(std::move(rig).value());
  }
  const Skeleton& rig = changedRig ? *changedRig : *document.skeleton;
  auto pose = io::readPose(recovery.poseJson, "recovered pose", rig);
  if (!pose) return fail(pose.error().toString());
  std::optional<Animation> animation;
  if (!recovery.animationJson.empty()) {
    auto read = io::readAnimation(recovery.animationJson, "recovered animation", rig);
    if (!read) return fail(read.error().toString());
    animation = std::move(read).value();
  }

  stop();
  rigImportOptions_ = options;
  editor_.replaceDocument(std::move(document));
  if (changedRig) editor_.restoreRig(changedRig);
  fk_ = FkBuffers(editor_.skeleton());
  builtinSets_ = builtinSelectionSets(editor_.skeleton());
  if (recovery.selectionSets) {  // newer than what settings.ini had for the rig
    currentSets() = *recovery.selectionSets;
    ++selectionSetsRevision_;
  }
  rigOpened_ = true;
  if (!recovery.posePath.empty()) editor_.markSaved(recovery.posePath);  // keeps the file name for Save
  editor_.applyPose(pose.value(), "Recover pose");
  if (animation) {
    editor_.replaceAnimation(std::move(*animation), recovery.animationPath, "Recover animation", false);
    editor_.setFrame(editor_.animation().start());
  }
  setStatus(animation ? "Restored the unsaved pose and animation; save them to keep them"
                      : "Restored the unsaved pose; save it to keep it");
  refresh();
  return true;
}

}  // namespace posekit::editor
