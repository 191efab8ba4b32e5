#pragma once
// The small rig the editor's animation tests key: root (fixed); elbow (revolute about z, limits
// [0, 2.5] rad, default `elbowDefault`) 0.3 m along x; ball (spherical, unlimited) 0.2 m up.

#include <memory>

#include "editor/editor.hpp"
#include "support/fixtures.hpp"

namespace test {

inline constexpr posekit::JointIndex kAnimElbowJoint = 1, kAnimBallJoint = 2;
inline constexpr int kAnimElbow = 0;  // the elbow's only parameter comes first: root is fixed
inline constexpr int kAnimBallX = 1;  // then the ball's x, y, z

inline posekit::editor::Editor makeAnimRigEditor(float elbowDefault = 0.0f) {
  using namespace posekit;
  auto skeleton = std::make_shared<const Skeleton>(
      build({spec("root", std::nullopt, JointType::Fixed),
             withLimit(spec("elbow", "root", JointType::Revolute, {0.3f, 0, 0}), 0, 0.0f, 2.5f, elbowDefault),
             spec("ball", "root", JointType::Spherical, {0, 0.2f, 0})},
            "anim-rig"));
  Pose pose = defaultPose(*skeleton);
  return editor::Editor(editor::Document{skeleton, "rig.json", std::move(pose), {}, std::nullopt, {}});
}

}  // namespace test
