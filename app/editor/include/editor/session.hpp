#pragma once
// The session: what the posing window works on, with no UI in it. It owns the editor (document,
// selection, undo history), the world transforms of the current pose, the files the document came
// from and goes to, the "unsaved changes" flow before quit or open, the playback clock and the
// recovery file. The ImGui panels and the script runner call these commands and read this state,
// so every flow a user can start is testable here without a window.
//
// Commands that can fail report it in status() and return false, leaving the document as it was.

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "editor/app_files.hpp"
#include "editor/editor.hpp"
#include "editor/ik_drag.hpp"
#include "editor/selection_sets.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/interchange.hpp"

namespace posekit::editor {

using Clock = std::chrono::steady_clock;

// The document for a figure opened from `path`: at rest, or at an imported animation's first
// frame. The animation counts as saved: its file still holds it.
Document makeDocument(io::ImportedFigure figure, const std::filesystem::path& path);

// "warning: FIRST (and N more)" for a file's warnings (at least one).
std::string warningSummary(const std::vector<std::string>& warnings);

// A file action that waits for the user to answer "unsaved changes: save / discard / cancel".
enum class PendingAction { None, Quit, OpenRig, OpenPose, OpenAnimation };

// Where a "save, then go on" stands: every file is written and the action ran (Done), a save
// failed or was cancelled (Stopped: the action did not run), or the pose or animation has no file
// name yet and the UI must ask for one (NeedPosePath, NeedAnimationPath), then call saveAs().
// A changed rig (an Euler order) is always asked a name for (NeedRigPath): it may have come from
// an imported file, and its own file is the user's to replace.
enum class SaveStep { Done, Stopped, NeedPosePath, NeedAnimationPath, NeedRigPath };

struct Status {
  std::string message;
  bool error = false;
};

class Session {
 public:
  // `recoveryPath` empty: no recovery file (scripts, tests that do not want one).
  Session(Document document, std::filesystem::path recoveryPath = {});

  Editor& editor() { return editor_; }
  const Editor& editor() const { return editor_; }
  const Skeleton& skeleton() const { return editor_.skeleton(); }
  const Document& document() const { return editor_.document(); }
  // World transforms of the current pose, as of the last refresh().
  const FkBuffers& fk() const { return fk_; }
  // Runs FK when the pose changed since the last call; true when it did.
  bool refresh();

  // --- files; each reports in status() ---
  // A posekit rig, or a file to import with importOptions() (BVH: the rig and its motion; URDF:
  // a robot). Replaces the whole document.
  bool openRig(const std::filesystem::path& path);
  bool openPose(const std::filesystem::path& path);       // one undo step
  bool savePose(const std::filesystem::path& path);       // atomic; marks saved
  bool openAnimation(const std::filesystem::path& path);  // one undo step
  bool saveAnimation(const std::filesystem::path& path);
  // As a posekit rig file (an imported one, say, or one whose Euler orders changed); marks it saved.
  bool saveRig(const std::filesystem::path& path);
  // The animation (when it has keys; else the pose) in the format the extension names
  // (io::exportFigure). PNG is the window's business.
  bool exportFile(const std::filesystem::path& path);
  // What File > Import applies to BVH files next; and what the open rig was imported with (its
  // bvh.scale is the factor used, also when it was chosen automatically).
  io::ImportOptions& importOptions() { return importOptions_; }
  // On (the default): a BVH clip is measured at scale 1 and read at io::chooseImportScale of its
  // rest height, ignoring importOptions().bvh.scale; off: read at importOptions().bvh.scale.
  bool autoImportScale() const { return autoImportScale_; }
  void setAutoImportScale(bool on) { autoImportScale_ = on; }
  const io::ImportOptions& rigImportOptions() const { return rigImportOptions_; }
  // True once after a rig opened (the view frames the new figure).
  bool consumeRigOpened();
  const std::vector<std::string>& recentFiles() const { return recentFiles_; }
  void setRecentFiles(std::vector<std::string> files) { recentFiles_ = std::move(files); }

  // --- edits by name, as the script and the command line say them ---
  bool selectJoint(std::string_view name);  // false (and a message) when there is no such joint
  // Sets JOINT.DOF (split at the last dot) to `value` in degrees or metres, as one undo step.
  bool setDof(std::string_view jointDotDof, double value);
  // Pins or unpins the joint named `joint` (not an undo step); false when there is no such joint.
  bool setPinned(std::string_view joint, bool pinned);
  // Brings the origin of the joint named `joint` to `target` (world, metres) the way an IK drag
  // of it would (its auto chain root, pins held, locks kept) as one undo step. False, with the
  // reason in status(), for an unknown joint, or when the target is out of reach within
  // kIkDragTolerance: the closest pose found is then applied all the same (as `posekit ik`
  // writes it), so undo takes it back.
  bool ikTo(std::string_view joint, const glm::vec3& target);

  // --- named selection sets of the open rig (the Selection sets panel). The session keeps every
  // rig's sets by its file's absolute path, so opening a rig brings back its own; settings.ini
  // stores them all and the recovery file the open rig's. Not undo steps. ---
  const std::vector<SelectionSet>& selectionSets() const;
  // The built-in sets of the open rig (builtinSelectionSets), made when it opened.
  const std::vector<SelectionSet>& builtinSets() const { return builtinSets_; }
  // Saves the current selection (click order) as `name` (cleanSetName); a set of that name is
  // replaced. False, with the reason in status(), for an empty name or selection.
  bool saveSelectionSet(std::string_view name);
  // False (and a message) for an index out of range, an empty name or one another set has.
  bool renameSelectionSet(std::size_t index, std::string_view name);
  bool deleteSelectionSet(std::size_t index);
  // Selects the joints of `set` the rig has (the last one with DOFs active, else the last); false
  // when it has none.
  bool selectSet(const SelectionSet& set);
  // By name: the user's sets first, then the built-in ones (the script's `select-set`).
  bool selectSet(std::string_view name);
  // Every rig's sets, by rig path (settings.ini's [selection_sets]).
  const std::map<std::string, std::vector<SelectionSet>>& allSelectionSets() const { return selectionSets_; }
  void setAllSelectionSets(std::map<std::string, std::vector<SelectionSet>> sets) { selectionSets_ = std::move(sets); }
  // Counts every change to the sets (the window saves settings.ini when it moves).
  int selectionSetsRevision() const { return selectionSetsRevision_; }

  // The IK drag of the viewport; it keeps one solver workspace for the open rig.
  IkDrag& ikDrag() { return ikDrag_; }
  const IkDrag& ikDrag() const { return ikDrag_; }

  // --- unsaved changes before quit or open ---
  bool unsaved() const { return editor_.dirty() || editor_.animationDirty() || editor_.rigDirty(); }
  // Quits now, or asks first (pending() becomes Quit) when something is unsaved.
  void requestQuit();
  void quitNow() { quit_ = true; }
  bool quitting() const { return quit_; }
  // Opens `path` now, or asks first when what it replaces has unsaved changes: a rig replaces the
  // pose and the animation, a pose the pose, an animation the animation.
  void requestOpen(PendingAction action, const std::filesystem::path& path);
  // A recent file may be a rig, a pose or an animation: its format field says which.
  void requestOpenRecent(const std::filesystem::path& path);
  PendingAction pending() const { return pending_; }
  const std::filesystem::path& pendingPath() const { return pendingPath_; }
  void discardAndContinue();  // runs the pending action, dropping the unsaved changes
  void cancelPending();
  // Saves the pose, then the animation, where they have unsaved changes and a file name; then
  // runs the pending action. Asks for a name through the returned step where one is missing.
  SaveStep saveThenContinue();
  // The name the UI asked for (after NeedPosePath / NeedAnimationPath); goes on saving.
  SaveStep saveAs(const std::filesystem::path& path);

  // --- playback: whole frames at the animation's rate, taken from the clock, so a slow frame
  // skips frames instead of slowing down; with loop on it wraps to the start ---
  bool playing() const { return playing_; }
  bool loop() const { return loop_; }
  void setLoop(bool loop) { loop_ = loop; }
  void play(Clock::time_point now);  // from the playhead (from the start when at the end)
  void stop();                       // rests on a whole frame
  void togglePlay(Clock::time_point now) { playing_ ? stop() : play(now); }
  // Moves the playhead to where the clock says; true while playing.
  bool advancePlayback(Clock::time_point now);
  void goToFrame(double frame);  // stops playback, then moves the playhead

  // --- crash recovery ---
  // Writes the recovery file when there are edits it lacks and `interval` has passed since the
  // last write (or since the session began).
  void maybeWriteRecovery(Clock::time_point now, std::chrono::duration<double> interval);
  void removeRecovery();  // after a save or a clean exit
  // Restores rig, pose and animation from a recovery file together, or changes nothing and says
  // why in status().
  bool restoreRecovery(const Recovery& recovery);

  const Status& status() const { return status_; }
  void setStatus(std::string message, bool error = false) { status_ = {std::move(message), error}; }

 private:
  void runPending();
  std::vector<SelectionSet>& currentSets();
  void noteOpened(const std::filesystem::path& path);

  Editor editor_;
  FkBuffers fk_;
  IkDrag ikDrag_;
  std::filesystem::path recoveryPath_;
  Clock::time_point lastRecoveryWrite_ = Clock::now();
  bool recoveryStale_ = false;  // edits since the recovery file was last written
  io::ImportOptions importOptions_;
  io::ImportOptions rigImportOptions_;
  bool autoImportScale_ = true;
  std::vector<std::string> recentFiles_;
  bool rigOpened_ = true;
  PendingAction pending_ = PendingAction::None;
  std::filesystem::path pendingPath_;
  PendingAction saving_ = PendingAction::None;  // the action a save-then-continue will run
  std::filesystem::path savingPath_;
  bool quit_ = false;
  bool playing_ = false;
  bool loop_ = true;
  Clock::time_point playStartTime_;
  double playStartFrame_ = 0.0;
  Status status_;
  std::map<std::string, std::vector<SelectionSet>> selectionSets_;  // by absolute rig path
  std::vector<SelectionSet> builtinSets_;
  int selectionSetsRevision_ = 0;
};

// The key a rig's selection sets are stored under: its path made absolute and normal.
std::string selectionSetKey(const std::filesystem::path& rigPath);

}  // namespace posekit::editor
