#pragma once
// The window's motion trails (View > Motion trails, M): what they show, and the trails built from
// the editor's document for this frame (scene/motion_trail.hpp draws and picks them).
//   Frames: the playhead's whole frame +-halfWidth (default: the animation's fps, +-1 s), or the
//     whole playback range; clipped to the playback range.
//   Poses: each frame as scrubbing there would show it (Editor::poseAt); the playhead's own frame
//     shows the pose as it stands, unkeyed edits and drags included, so the trail runs through the
//     figure while it is edited.
//   Joints: the selection's (every selected joint), or every joint with allJoints.
// Nothing is built while the animation has no curves.

#include <optional>
#include <span>

#include "posekit/skeleton/skeleton.hpp"
#include "scene/motion_trail.hpp"

namespace posekit::editor {

class Editor;

struct MotionTrailView {
  bool on = false;
  bool allJoints = false;          // every joint's origin instead of the selection's
  bool wholeRange = false;         // the whole playback range instead of around the playhead
  std::optional<int> halfWidth;    // frames either side of the playhead; nullopt: the fps (+-1 s)
  scene::MotionTrails trails;      // as of the last updateMotionTrails
  scene::MotionTrailBuilder builder;

  // The frames either side of the playhead for an animation at `fps`.
  int framesEitherSide(double fps) const;
};

// Rebuilds view.trails for `selection` (ignored with allJoints) from the editor's document, or
// clears them when trails are off, nothing is trailed or the animation has no curves. Runs FK
// of every frame of the range: call it once a frame, after the frame's edits.
void updateMotionTrails(MotionTrailView& view, const Editor& editor, std::span<const JointIndex> selection);

}  // namespace posekit::editor
