#pragma once
// The conventions every part of posekit shares, stated once.
//
// - Right-handed coordinates, Y up, metres. Figures face +Z; a figure's left side is +X.
// - Column vectors: a transform M maps a point p as M * p. Transforms are named <to>From<from>,
//   so worldFromJoint * jointFromBox reads right to left.
// - Inside core, angles are radians and lengths metres. Degrees appear only at the edges
//   (files and the UI), converted with the helpers below.
// - glm matrices are column-major: m[c][r] is column c, row r.

#include <numbers>

namespace posekit {

inline constexpr double kPi = std::numbers::pi;
inline constexpr float kPiF = std::numbers::pi_v<float>;
// The size of a file's angle unit in radians, for code that scales by a unit (degrees here; a
// rig file may choose radians, whose unit is 1).
inline constexpr double kRadiansPerDegree = kPi / 180.0;

constexpr float degreesToRadians(float degrees) { return degrees * static_cast<float>(kRadiansPerDegree); }
constexpr float radiansToDegrees(float radians) { return radians * static_cast<float>(180.0 / kPi); }
constexpr double degreesToRadians(double degrees) { return degrees * kRadiansPerDegree; }
constexpr double radiansToDegrees(double radians) { return radians * (180.0 / kPi); }

}  // namespace posekit
