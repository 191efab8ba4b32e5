#include "editor/motion_trails.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "editor/editor.hpp"

namespace posekit::editor {

int MotionTrailView::framesEitherSide(double fps) const {
  if (halfWidth) return std::max(0, *halfWidth);
  return std::max(1, static_cast<int>(std::lround(fps)));
}

void updateMotionTrails(MotionTrailView& view, const Editor& editor, std::span<const JointIndex> selection) {
  const Skeleton& skeleton = editor.skeleton();
  const Animation& animation = editor.animation();
  const auto clear = [&] { view.builder.build(skeleton, animation, {0, -1}, {}, {}, view.trails); };
  if (!view.on || animation.channels().empty()) return clear();
  const auto range = scene::trailRange(editor.frame(), view.framesEitherSide(animation.fps()), view.wholeRange,
                                       animation.start(), animation.end());
  if (!range) return clear();
  std::vector<JointIndex> all;
  std::span<const JointIndex> joints = selection;
  if (view.allJoints) {
    all.resize(static_cast<std::size_t>(skeleton.jointCount()));
    std::iota(all.begin(), all.end(), JointIndex{0});
    joints = all;
  }
  if (joints.empty()) return clear();
  const double playhead = editor.frame();
  const scene::TrailSampler sample = [&](int frame, std::span<float> params) {
    if (std::abs(static_cast<double>(frame) - playhead) <= kFrameTolerance) {
      std::copy(editor.pose().params.begin(), editor.pose().params.end(), params.begin());
    } else {
      editor.poseAt(frame, params);
    }
  };
  view.builder.build(skeleton, animation, *range, joints, sample, view.trails);
}

}  // namespace posekit::editor
