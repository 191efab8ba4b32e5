#include "scene/limit_overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/transform.hpp"
#include "scene/gizmo.hpp"

namespace posekit::scene {

void drawSwingTwistLimits(const Skeleton& skeleton, std::span<const glm::mat4> world, JointIndex joint,
                          const OrbitCamera& camera, glm::vec2 size, Overlay& out) {
  const JointDesc& desc = skeleton.joint(joint);
  if (!desc.swingTwist) return;
  const SwingTwistLimit& limit = *desc.swingTwist;
  // The frame the joint's rotation acts in: its parent's, then the rest offset.
  const glm::mat4 parent = desc.parent == kNoParent ? glm::mat4(1.0f) : world[static_cast<std::size_t>(desc.parent)];
  const glm::mat3 frame = glm::mat3(parent * toMat4(desc.parentFromRest));
  const glm::vec3 origin(world[static_cast<std::size_t>(joint)][3]);
  const auto kids = skeleton.children(joint);
  float length = kids.empty() ? 0.0f : glm::length(skeleton.joint(kids.front()).offset.translation);
  if (length <= 0.0f) length = 0.15f;
  const auto screen = [&](const glm::vec3& p) { return projectToScreen(camera, size, p); };
  // Where the bone points, in the world, for a swing (a, b) and no twist.
  const auto boneAt = [&](float a, float b) {
    return frame * (composeSwingTwist(limit, {a, b, 0.0f}) * limit.twistAxis);
  };

  // The cone's rim and its four spokes.
  constexpr int kSegments = 64;
  std::vector<glm::vec2> rim;
  rim.reserve(kSegments);
  for (int k = 0; k < kSegments; ++k) {
    const float theta = 2.0f * kPiF * static_cast<float>(k) / kSegments;
    const float c = std::cos(theta), s = std::sin(theta);
    const float a = (c >= 0.0f ? limit.halfAngles[0] : limit.halfAngles[1]) * c;
    const float b = (s >= 0.0f ? limit.halfAngles[2] : limit.halfAngles[3]) * s;
    rim.push_back(screen(origin + length * boneAt(a, b)));
  }
  out.addPolyline(rim, kLimitConeColor, 2.0f, true);
  const std::array<glm::vec2, 4> extremes = {glm::vec2(limit.halfAngles[0], 0.0f), glm::vec2(-limit.halfAngles[1], 0.0f),
                                             glm::vec2(0.0f, limit.halfAngles[2]), glm::vec2(0.0f, -limit.halfAngles[3])};
  for (const glm::vec2& e : extremes) {
    const std::array<glm::vec2, 2> spoke = {screen(origin), screen(origin + length * boneAt(e.x, e.y))};
    out.addPolyline(spoke, glm::vec4(glm::vec3(kLimitConeColor), 0.5f), 1.0f, false);
  }

  // The bone now, and the twist arc round it.
  const glm::mat3 rotation = glm::transpose(frame) * glm::mat3(world[static_cast<std::size_t>(joint)]);
  const SwingTwistAngles now = decomposeSwingTwist(limit, rotation);
  const glm::vec3 bone = boneAt(now.a, now.b);
  const std::array<glm::vec2, 2> current = {screen(origin), screen(origin + length * bone)};
  out.addPolyline(current, kLimitBoneColor, 2.0f, false);
  const glm::mat3 swing = composeSwingTwist(limit, {now.a, now.b, 0.0f});
  const glm::vec3 zeroTwist = swingAxes(limit.twistAxis)[0];
  const glm::vec3 centre = origin + 0.5f * length * bone;
  const float radius = 0.25f * length;
  const auto twistPoint = [&](float twist) {
    return centre + radius * (frame * (swing * (axisAngleRotation(limit.twistAxis, twist) * zeroTwist)));
  };
  std::vector<glm::vec2> arc;
  const float span = limit.twistMax - limit.twistMin;
  const int steps = std::max(2, static_cast<int>(std::ceil(span / (2.0f * kPiF) * kSegments)) + 1);
  arc.reserve(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) arc.push_back(screen(twistPoint(limit.twistMin + span * static_cast<float>(k) / (steps - 1))));
  out.addPolyline(arc, kLimitTwistColor, 2.0f, false);
  const std::array<glm::vec2, 2> tick = {screen(centre), screen(twistPoint(now.twist))};
  out.addPolyline(tick, kLimitTwistColor, 1.5f, false);
}

}  // namespace posekit::scene
