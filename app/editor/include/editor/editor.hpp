#pragma once
// The posing editor's state, with no UI in it: the open document (rig, pose, file paths, dirty
// flag), the selection, locks, a clipboard and the undo history. The ImGui layer and the script
// runner only read this state and call its commands, so everything a user can do is testable here.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "posekit/animation/animation.hpp"
#include "posekit/pose/mirror.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::editor {

struct Document {
  std::shared_ptr<const Skeleton> skeleton;
  std::filesystem::path rigPath;
  Pose pose;
  std::filesystem::path posePath;  // empty until the pose is saved or opened
  std::optional<Animation> animation;  // nullopt: the editor starts an empty one (24 fps, 0..48)
  std::filesystem::path animationPath;      // empty until the animation is saved or opened
};

// One undoable step: the pose (and, for key edits, the animation) before and after, and a label
// for the Edit menu ("Set elbow_l.angle", "Key elbow_l at 12"). Animations are immutable snapshots
// shared between neighbouring steps (one step's after is the next one's before), so a step costs
// one copy of the animation, and `bytes` says how large that copy is.
struct UndoStep {
  std::string label;
  Pose before;
  Pose after;
  std::shared_ptr<const Animation> animationBefore;  // set only by steps that change the animation
  std::shared_ptr<const Animation> animationAfter;
  std::size_t bytes = 0;
  std::shared_ptr<const Skeleton> skeletonBefore;  // set only by steps that change the rig (Euler orders)
  std::shared_ptr<const Skeleton> skeletonAfter;
};

// One key of one curve, named by its DOF and frame (the curve view's selection: frames, not
// indices, so it survives edits that reorder a curve's keys).
struct KeyRef {
  int param = 0;
  double frame = 0.0;
  bool operator==(const KeyRef&) const = default;
};

class Editor {
 public:
  static constexpr std::size_t kUndoLimit = 500;
  // The animation copies undo keeps, at most (older steps are dropped first; the newest step
  // always stays): an imported clip of 100,000 frames is hundreds of MB a copy.
  static constexpr std::size_t kUndoMemoryLimit = std::size_t{512} << 20;

  explicit Editor(Document document);

  const Document& document() const { return document_; }
  const Skeleton& skeleton() const { return *document_.skeleton; }
  const Pose& pose() const { return document_.pose; }

  // Replaces the document (after File > Open): clears the history, the selection and the dirty flag.
  void replaceDocument(Document document);

  // Unsaved changes: the pose differs from the one last opened or saved.
  bool dirty() const { return document_.pose != savedPose_; }
  // Unsaved changes to the animation.
  bool animationDirty() const { return *document_.animation != *savedAnimation_; }
  // Unsaved changes to the rig (an Euler order changed since it was opened or saved).
  bool rigDirty() const { return document_.skeleton != savedSkeleton_; }
  // Call after saving the rig (to any file: the document keeps the path it was opened from).
  void markRigSaved() { savedSkeleton_ = document_.skeleton; }
  // The rig differs from the one rigPath holds (saved elsewhere or not): the recovery file keeps it.
  bool rigChanged() const { return document_.skeleton != openedSkeleton_; }
  // Puts in a rig of the same shape (a recovered one with other Euler orders), right after
  // replaceDocument: not an undo step, and it counts as unsaved. Throws std::invalid_argument
  // when its joints or parameters do not match.
  void restoreRig(std::shared_ptr<const Skeleton> skeleton);
  // Call after saving the pose to `path`.
  void markSaved(const std::filesystem::path& path);
  void markAnimationSaved(const std::filesystem::path& path);

  // --- animation: the playhead, keys and the animation itself ---
  const Animation& animation() const { return *document_.animation; }
  double frame() const { return frame_; }
  // Moves the playhead; animated DOFs take their curves' values there (clamped to limits unless
  // they are ignored), others keep theirs. Not an undo step: time is not an edit.
  void setFrame(double frame);
  // How labels and messages name a scope of joints: "elbow_l", "3 joints", or "all joints" when
  // `joints` is empty (the commands that take a span read empty as every joint).
  std::string jointsLabel(std::span<const JointIndex> joints) const;
  // The pose setFrame(frame) would make, without moving the playhead.
  Pose poseAt(double frame) const;
  // The same into `params` (size skeleton().paramCount(); throws std::invalid_argument otherwise),
  // allocating nothing: motion trails sample every frame of their range through it.
  void poseAt(double frame, std::span<float> params) const;
  // With auto-key on, every edit of a DOF also keys it at the current frame, in the same step.
  bool autoKey() const { return autoKey_; }
  void setAutoKey(bool on) { autoKey_ = on; }
  // Keys the joint's DOFs (locked ones too: a lock stops edits, not keys) at the current frame
  // with their current values: one undo step. Fixed joints have nothing to key.
  void keyJoint(JointIndex joint);
  void keyAll();
  // Removes the key of `param` at `frame` (within kFrameTolerance); false when there is none.
  bool deleteKey(int param, double frame);
  // Key edits on a column of the dope sheet: the keys at `frame` of `joint`'s DOFs (only DOF
  // `onlyParam` when given: a DOF row), or of every DOF when `joint` is nullopt. Each is one undo
  // step and returns false when it changes nothing. Moving refuses when a moved key would land
  // on another key of its curve.
  bool moveKeys(std::optional<JointIndex> joint, double from, double to, std::optional<int> onlyParam = std::nullopt);
  bool deleteKeys(std::optional<JointIndex> joint, double frame, std::optional<int> onlyParam = std::nullopt);
  bool setKeyInterpolation(std::optional<JointIndex> joint, double frame, Interpolation interp,
                           std::optional<int> onlyParam = std::nullopt);
  // Replaces key `index` of `param`'s curve (the curve view's edits: value, frame, interpolation,
  // handles) as one undo step. Refuses a frame that another key of the curve holds.
  bool setKey(int param, std::size_t index, const Key& key);
  // Moves each of `keys` by `dframe` frames and its value by `dvalues[i]` (radians or metres; one
  // entry per key, as the curves' units differ) as one undo step: the curve view's drag of keys
  // selected across curves. A key named twice moves once. Refuses (false, nothing changed) when
  // a key is not there (within kFrameTolerance), a number is not finite, or a moved key would
  // land on another key of its curve; false too when nothing would change. Throws
  // std::invalid_argument when `dvalues` and `keys` differ in size.
  bool moveCurveKeys(std::span<const KeyRef> keys, double dframe, std::span<const float> dvalues);
  // Removes each of `keys` (within kFrameTolerance; ones not there are skipped) as one undo step:
  // Delete on the curve view's selection. False when none was there.
  bool deleteCurveKeys(std::span<const KeyRef> keys);
  // Copies those keys; pasting puts them at `frame` on the same DOFs (keys there are replaced).
  bool copyKeys(std::optional<JointIndex> joint, double frame, std::optional<int> onlyParam = std::nullopt);
  bool pasteKeys(double frame);

  // The frames holding a key of any of `joint`'s DOFs (or only of `onlyParam`), or of any DOF,
  // ascending and unique. A sampled curve (curve.hpp) gives only its first and last frames, so a
  // long imported clip does not list every frame; its span is sampledRange's.
  std::vector<double> keyFrames(std::optional<JointIndex> joint = std::nullopt,
                                std::optional<int> onlyParam = std::nullopt) const;
  // The first and last frames of the sampled curves in that scope, or nullopt when it has none:
  // the dope sheet's band.
  std::optional<std::pair<double, double>> sampledRange(std::optional<JointIndex> joint = std::nullopt,
                                                        std::optional<int> onlyParam = std::nullopt) const;
  // Turns the sampled curves of `joints` (every joint when empty) into keyed curves as one undo
  // step: a Linear key per sample, or with `tolerance` only as many as keep every sample within
  // it (Curve::reduced; angles within tolerance->angle radians, translations within ->length
  // metres). Returns the number of curves changed (0, no step, when none was sampled).
  struct KeyTolerance {
    float angle = 0.0f;
    float length = 0.0f;
  };
  int convertSampledCurves(std::span<const JointIndex> joints, std::optional<KeyTolerance> tolerance = std::nullopt);
  // Replaces the animation (File > Open animation, or a new one) as one undo step. `saved` says
  // the animation is what `path` holds (false for one restored from a recovery file).
  void replaceAnimation(Animation animation, std::filesystem::path path, std::string label, bool saved = true);
  // Frame rate and playback range, each one undo step.
  void setFps(double fps);
  void setRange(double start, double end);

  // --- selection: a set of joints with one active joint (the last clicked). The active joint is
  // what the joint panel's title, the gizmo, R / G, the breadcrumb and the curve view use; the
  // set is what keying, the joint panel's shared-DOF edits and the viewport's highlight use.
  // Selection changes are not undo steps. ---
  // The active joint (nullopt when nothing is selected).
  std::optional<JointIndex> selected() const { return selected_; }
  // Every selected joint, ascending by index (the active one included); empty when none.
  std::span<const JointIndex> selection() const { return selection_; }
  // The same joints in the order they were selected, oldest first, the active one last.
  std::span<const JointIndex> clickOrder() const { return clickOrder_; }
  bool isSelected(JointIndex joint) const;
  // Replaces the selection by `joint` alone (it becomes active), or clears it with nullopt.
  void select(std::optional<JointIndex> joint);
  // Ctrl+click: a joint not selected is added and becomes active; a selected one is taken out
  // (when it was active, the joint selected before it in click order becomes active).
  void toggleSelect(JointIndex joint);
  // Adds `joint` (it becomes active); selected already: it only becomes active.
  void addToSelection(JointIndex joint);
  // Replaces the selection by `joints` (out-of-range ones and repeats dropped); `active` becomes
  // the active joint when it is among them, else the last of `joints`.
  void setSelection(std::span<const JointIndex> joints, std::optional<JointIndex> active = std::nullopt);

  // --- shared-DOF edits of the selection: the DOF `param` of the active joint and the same DOF
  // (by position) of every other selected joint of the active joint's type. A change applies as
  // a delta: each joint's DOF moves by what the active one moves, then is clamped to its own
  // limits (and locks hold). With one joint selected, or `param` not the active joint's, these
  // are setParam / dragParam. ---
  // The parameters that move together with `param`: `param` first, then the others ascending.
  std::vector<int> sharedParams(int param) const;
  // "Set knee_l.angle" or "Set angle on 3 joints": the undo label of a shared edit.
  std::string sharedParamLabel(int param) const;
  void setSharedParam(int param, float value);   // one undo step
  // During a drag (beginDrag .. endDrag: one undo step); the delta is taken from the drag's start.
  void dragSharedParam(int param, float value);
  // Keys every selected joint's DOFs at the current frame: one undo step ("Key 3 joints at 12").
  void keySelection();
  void keyJoints(std::span<const JointIndex> joints);

  // --- edits: each is one undo step; values are radians and metres, clamped to limits (unless
  // limits are ignored), and a locked parameter keeps its value. A no-op edit records nothing.
  // Only the DOFs an edit changes are clamped: a value left outside its limits while they were
  // ignored stays until it is edited (and is shown, see outOfLimits). ---
  void setParam(int param, float value);
  void resetParam(int param);
  void resetJoint(JointIndex joint);
  void resetAll();
  void mirror(MirrorMode mode);
  void applyPose(const Pose& pose, std::string label);  // presets, opened pose files, paste
  // A pose library entry as one undo step: `pose`, whose file lists the joints `listed` (a partial
  // pose lists some; empty: all), applied to those of them in `only` (empty: every listed joint;
  // the selection for shift-click), each a fraction `amount` of the way from its current values
  // (blendPose: rotations by slerp, re-solved nearest the current angles; 1 is the pose itself).
  // With `mirrored` the pose is first seen in a mirror (mirrorPose Flip: the left side's values
  // go to the right and back), so `listed` maps to the counterparts. Limits and locks apply as
  // for every edit. False when nothing changed (no step).
  bool applyPoseBlend(const Pose& pose, std::span<const JointIndex> listed, std::span<const JointIndex> only, float amount,
                      bool mirrored, std::string label);
  // Random values within limits from `seed` (posekit/pose/randomize.hpp) for `joint`'s DOFs
  // (with `subtree`, also every joint below it), or the whole figure when `joint` is nullopt:
  // one undo step ("Randomize knee_l (seed 42)"). Locked DOFs keep their values and still take
  // their draws, so a seed gives the same values with or without locks. False when nothing changed.
  bool randomize(std::uint32_t seed, std::optional<JointIndex> joint, bool subtree);

  // --- breakdowns and push / relax to rest. `joints` empty: every joint (the UI passes the
  // selection). A breakdown blends each joint between its own previous and next key around the
  // playhead (posekit/animation/breakdown.hpp: per joint, a key at the playhead counts as
  // neither) by t (0: the previous key, 1: the next, beyond extrapolates; the slider gives
  // -0.5 .. 1.5); push / relax moves each joint from the rest pose toward its values by a factor
  // (1: unchanged, 0: rest). Locks and limits (unless ignored) apply as for every edit; each is
  // one undo step. With auto-key a breakdown keys every DOF of each joint it blends at the
  // playhead (even one the blend left where it was), push / relax the DOFs it changed. ---
  // True when a breakdown at the playhead has something to blend: one of `joints` has a key
  // before and after it. Else false, with the reason in `*why` for the UI.
  bool canBreakdown(std::span<const JointIndex> joints, std::string* why = nullptr) const;
  // The breakdown as one step ("Breakdown 50 % elbow_l"); false when no joint is between keys or nothing changed.
  bool breakdown(float t, std::span<const JointIndex> joints);
  // Inside a drag (the breakdown slider; starts one when none is under way): the pose becomes the
  // breakdown by t of the values the drag started from, so moving the slider back and forth is
  // live; endDrag() commits one step (keying as breakdown() does), cancelDrag() puts the values back.
  void dragBreakdown(float t, std::span<const JointIndex> joints);
  bool pushRelax(float factor, std::span<const JointIndex> joints);
  void dragPushRelax(float factor, std::span<const JointIndex> joints);

  // Ignore limits: while on, edits (sliders, gizmo and IK drags, typed values) keep values outside
  // the DOFs' limits (a NaN still becomes the default; mimic joints still follow, unclamped).
  // Editor state like locks, not an undo step; off after a new document opens. Saving keeps the
  // values; opening a pose file clamps them again, and lint reports them.
  bool ignoreLimits() const { return ignoreLimits_; }
  void setIgnoreLimits(bool on) { ignoreLimits_ = on; }
  // True when the DOF's current value lies outside its limits (or is not a number).
  bool outOfLimits(int param) const;
  // True when any of the joint's DOFs is outOfLimits.
  bool jointOutOfLimits(JointIndex joint) const;

  // Switches a spherical or free joint to the other Euler triple with the same orientation.
  // Returns false (and changes nothing) when the alternate lies outside the joint's limits.
  bool useAlternateEuler(JointIndex joint);
  // Changes the Euler order of a spherical or free joint and keeps its orientation, as one undo
  // step: the rig gets the new order (withEulerOrder: its default angles re-solved), the pose's
  // angles are re-solved nearest their values (reorderPose; locks do not stop this, the joint does
  // not move), and with `resolveKeys` every key of the joint's rotation curves is re-solved, each
  // nearest the previous key (reorderAnimation), and the pose follows the new curves at the
  // playhead. Without it the keys keep their values, which now compose in the new order.
  // Returns false and changes nothing for another joint type or the order it has; or with the
  // reason in `*why` when the re-solved default angles, pose angles or (with `resolveKeys`) keys
  // do not fit the joint's limits (played, they would be clamped and the joint would move).
  bool setEulerOrder(JointIndex joint, EulerOrder order, bool resolveKeys = true, std::string* why = nullptr);
  // The Euler continuity filter (filterEuler) on the rotation curves of `joint` (every joint when
  // nullopt) as one undo step: no whole-turn jumps or flips left, the orientation at every key
  // unchanged. Returns the keys changed (0: nothing changed, no step).
  int filterEulerCurves(std::optional<JointIndex> joint);

  // A continuous edit (a slider drag): everything between begin and end is one undo step.
  // dragParam() starts a drag when none is under way, and beginDrag() during one does nothing,
  // so the UI may call them in either order on a drag's first frame.
  void beginDrag(std::string label);
  void dragParam(int param, float value);
  // Replaces the whole pose inside the current drag (a multi-DOF drag: the gizmo's local, view
  // and trackball turns, IK), starting one labelled "Edit pose" when none is under way: limits and
  // locks apply as for every edit. `pose` must fit the skeleton (throws std::invalid_argument
  // otherwise). Allocates nothing.
  void dragPose(const Pose& pose);
  void endDrag();
  // Ends the drag by putting back the values it started from (Esc during a drag): no undo step.
  void cancelDrag();
  bool dragging() const { return dragBefore_.has_value(); }

  // --- locks ---
  bool locked(int param) const { return locked_[param]; }
  void setLocked(int param, bool locked) { locked_[param] = locked ? 1 : 0; }
  // One entry per parameter, non-zero when locked (IkSettings::locked takes it as it is).
  std::span<const std::uint8_t> lockedParams() const { return locked_; }

  // --- pins: joints an IK drag keeps in place. Editor state like locks: not undo steps, and
  // cleared when a new document opens. ---
  bool pinned(JointIndex joint) const { return pinned_.at(static_cast<std::size_t>(joint)) != 0; }
  void setPinned(JointIndex joint, bool pinned) { pinned_.at(static_cast<std::size_t>(joint)) = pinned ? 1 : 0; }
  bool anyPinned() const;

  // --- clipboard ---
  void copyJoint(JointIndex joint);
  bool pasteJoint(JointIndex joint);  // false when the clipboard holds no values of the same type
  void copyPose();
  bool pastePose();                   // false when the clipboard holds no whole pose of this rig

  // --- history ---
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  const std::string& undoLabel() const;  // empty when there is nothing to undo
  const std::string& redoLabel() const;
  void undo();
  void redo();
  std::size_t undoDepth() const { return undo_.size(); }
  std::size_t undoBytes() const { return undoBytes_; }
  void setUndoMemoryLimit(std::size_t bytes) { undoMemoryLimit_ = bytes; }

  // Changes since the last call; the UI re-runs FK only when this is true.
  bool consumeChanged();

 private:
  // Applies `next` as one step named `label`, honouring locks and limits (and auto-key).
  void commit(Pose next, std::string label);
  // Applies a new animation (and the pose it implies at the playhead) as one step.
  void commitAnimation(Animation next, std::string label);
  void pushStep(UndoStep step);
  // The current animation as a snapshot, made once and shared until the animation changes.
  std::shared_ptr<const Animation> animationSnapshot();
  // `animation` with `params` keyed at the current frame to their values in `pose`.
  Animation withKeys(const Animation& animation, const Pose& pose, const std::vector<int>& params) const;
  // `edit(keys)` applied to the key list of every curve of `joint` (or all) that has a key at
  // `frame`, as one step; `edit` returns false to refuse. False when no curve matched or one refused.
  template <typename Edit>
  bool editKeysAt(std::optional<JointIndex> joint, std::optional<int> onlyParam, double frame, const std::string& label,
                  Edit edit);
  // True when `param` is in the column scope of `joint` / `onlyParam` (see moveKeys).
  bool inScope(int param, std::optional<JointIndex> joint, std::optional<int> onlyParam) const;
  std::vector<int> changedParams(const Pose& before, const Pose& after) const;
  void enforce(Pose& next) const;  // limits and locks, relative to the current pose
  // Clamps the values of `next` that differ from `before` (all of them but NaNs kept when limits
  // are ignored) and sets the mimic joints whose leader or own value changed. Allocates nothing.
  void limitEdited(std::span<const float> before, std::span<float> next) const;

  Document document_;
  Pose savedPose_;
  std::optional<JointIndex> selected_;
  std::vector<JointIndex> selection_;   // ascending
  std::vector<JointIndex> clickOrder_;  // the same joints, oldest click first (the active one last)
  std::vector<std::uint8_t> locked_;  // per parameter
  std::vector<std::uint8_t> pinned_;  // per joint
  std::deque<UndoStep> undo_;
  std::vector<UndoStep> redo_;
  std::size_t undoBytes_ = 0;  // the sum of undo_'s bytes
  std::size_t undoMemoryLimit_ = kUndoMemoryLimit;
  std::shared_ptr<const Animation> snapshot_;  // null, or equal to *document_.animation
  std::optional<Pose> dragBefore_;
  std::optional<Animation> savedAnimation_;  // always set after construction
  std::shared_ptr<const Skeleton> savedSkeleton_;   // the rig as opened or last saved
  std::shared_ptr<const Skeleton> openedSkeleton_;  // the rig as read from rigPath
  double frame_ = 0.0;
  bool autoKey_ = false;
  bool ignoreLimits_ = false;
  std::vector<float> dragScratch_;  // dragPose's copy of the pose before each call
  std::string dragLabel_;
  std::vector<int> dragKeyParams_;  // a breakdown drag's DOFs, keyed with auto-key even when unchanged
  struct Clipboard {
    JointType type = JointType::Fixed;
    std::vector<float> jointValues;  // one joint's parameters
    std::string rigName;
    std::vector<float> poseValues;   // a whole pose
    std::vector<std::pair<int, Key>> keys;  // copied keys: parameter and key
  } clipboard_;
  bool changed_ = true;
};

// "elbow_l.angle" for a parameter, as labels and the script language name it.
std::string paramLabel(const Skeleton& skeleton, int param);

}  // namespace posekit::editor
