#pragma once
// Rigid transforms: a rotation (orthonormal, det +1) followed by a translation.
// A Transform T maps a point p to T.rotation * p + T.translation (column vectors).

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace posekit {

struct Transform {
  glm::mat3 rotation{1.0f};
  glm::vec3 translation{0.0f};

  static Transform identity() { return {}; }
  static Transform fromTranslation(const glm::vec3& t) { return {glm::mat3(1.0f), t}; }
  static Transform fromRotation(const glm::mat3& r) { return {r, glm::vec3(0.0f)}; }
};

// a * b: apply b first, then a (aFromC = aFromB * bFromC).
Transform operator*(const Transform& a, const Transform& b);

// The inverse of a rigid transform: (R, t)^-1 = (R^T, -R^T t). Assumes `t` is rigid.
Transform inverse(const Transform& t);

// Maps a point (rotated and translated) and a vector (rotated only).
glm::vec3 transformPoint(const Transform& t, const glm::vec3& point);
glm::vec3 transformVector(const Transform& t, const glm::vec3& vector);

// To and from the 4x4 homogeneous form M = [R t; 0 0 0 1], so M * (p, 1) = (R p + t, 1); fromMat4
// ignores the last row.
glm::mat4 toMat4(const Transform& t);
Transform fromMat4(const glm::mat4& m);

// True when R^T R = I within `tolerance` (per entry) and det R = +1 within `tolerance`.
bool isRotation(const glm::mat3& r, float tolerance = 1e-5f);
// True when the upper 3x3 is a rotation and the last row is (0, 0, 0, 1), all within `tolerance`.
bool isRigid(const glm::mat4& m, float tolerance = 1e-5f);

// A rotation close to a nearly orthonormal `r`, by Gram-Schmidt on the columns: x keeps its
// direction, y loses its x part, z completes the frame (not the polar-decomposition nearest, but
// as good for repairing accumulated rounding, and it keeps the x axis where it was). A reflection stays a reflection:
// callers check det first when that matters.
glm::mat3 orthonormalize(const glm::mat3& r);

// Rotation by `angle` radians about the unit vector `axis` (right-handed), Rodrigues' formula.
glm::mat3 axisAngleRotation(const glm::vec3& axis, float angle);
// The same from the angle's cosine and sine (c^2 + s^2 = 1), for callers that have them from
// vectors (a dot and a cross product) and need no angle.
glm::mat3 axisAngleRotation(const glm::vec3& axis, float cosAngle, float sinAngle);

}  // namespace posekit
