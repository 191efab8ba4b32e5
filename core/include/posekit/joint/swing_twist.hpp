#pragma once
// Swing-twist limits of a spherical joint (the anatomical kind: hips, shoulders). A rotation R of
// the joint's frame is split as R = swing * twist: `twist` turns about the twist axis t (the bone
// at rest, in the joint's frame), `swing` turns about an axis across it and so is what moves the
// bone. The swing is written as its rotation vector (angle times unit axis, the axis
// perpendicular to t) with components (a, b) along two axes A and B across the bone:
//   A = the first of the joint's x, y, z axes at least 25 degrees off t (|e . t| < 0.9), made
//       perpendicular to t;  B = t x A.
// The allowed swings are an elliptical cone centred on the rest direction (the identity swing):
// (a / Ra)^2 + (b / Rb)^2 <= 1, where each quadrant has its own half-angles, Ra = halfAngles[0]
// for a >= 0 and halfAngles[1] for a < 0, Rb = halfAngles[2] for b >= 0 and halfAngles[3] for
// b < 0 (so flexion and extension may differ). The twist angle lies in [twistMin, twistMax].
// Angles in radians; half-angles in [0, pi], twist limits in [-pi, pi].

#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace posekit {

struct SwingTwistLimit {
  glm::vec3 twistAxis{0.0f, 1.0f, 0.0f};  // t: unit, in the joint's frame
  std::array<float, 4> halfAngles{};       // +a, -a, +b, -b
  float twistMin = 0.0f;
  float twistMax = 0.0f;
  bool operator==(const SwingTwistLimit&) const = default;
};

// A rotation's swing (a, b: the swing's rotation vector along A and B) and twist (about t, in (-pi, pi]).
struct SwingTwistAngles {
  float a = 0.0f, b = 0.0f, twist = 0.0f;
};

// The two axes across the bone, A and B, for a unit twist axis (see the top of this file).
std::array<glm::vec3, 2> swingAxes(const glm::vec3& twistAxis);

// R = swing * twist, split. At a swing of half a turn the twist is ambiguous; it is then 0.
SwingTwistAngles decomposeSwingTwist(const SwingTwistLimit& limit, const glm::mat3& rotation);
// The same from a unit quaternion (either sign).
SwingTwistAngles decomposeSwingTwist(const SwingTwistLimit& limit, glm::quat rotation);
glm::mat3 composeSwingTwist(const SwingTwistLimit& limit, const SwingTwistAngles& angles);

// Whether `angles` lie in the allowed set, with `slack` radians to spare on every bound (so a
// rotation clamped onto the boundary and rounded through Euler angles still counts as inside).
bool insideSwingTwist(const SwingTwistLimit& limit, const SwingTwistAngles& angles, float slack = 1e-5f);

// How far out the swing lies in its cone: sqrt((a / Ra)^2 + (b / Rb)^2) with the quadrant's
// half-angles, so 0 at rest, 1 on the boundary, above 1 outside, and along any one direction
// linear in the swing angle (the joint panel's readout). A zero half-angle counts a swing that
// way as infinitely far out.
float swingConeFraction(const SwingTwistLimit& limit, const SwingTwistAngles& angles);

// The nearest allowed angles: the swing (a, b) to the nearest point of the elliptical cone in the
// (a, b) plane, the twist to the nearer end of [twistMin, twistMax] (measured round the circle).
// Angles already inside come back unchanged.
SwingTwistAngles clampSwingTwistAngles(const SwingTwistLimit& limit, const SwingTwistAngles& angles);

}  // namespace posekit
