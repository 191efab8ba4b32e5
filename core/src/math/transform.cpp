#include "posekit/math/transform.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace posekit {

Transform operator*(const Transform& a, const Transform& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

Transform inverse(const Transform& t) {
  const glm::mat3 rt = glm::transpose(t.rotation);
  return {rt, -(rt * t.translation)};
}

glm::vec3 transformPoint(const Transform& t, const glm::vec3& point) {
  return t.rotation * point + t.translation;
}

glm::vec3 transformVector(const Transform& t, const glm::vec3& vector) {
  return t.rotation * vector;
}

glm::mat4 toMat4(const Transform& t) {
  glm::mat4 m(t.rotation);
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}

Transform fromMat4(const glm::mat4& m) { return {glm::mat3(m), glm::vec3(m[3])}; }

bool isRotation(const glm::mat3& r, float tolerance) {
  const glm::mat3 rtr = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) {
      const float expected = c == row ? 1.0f : 0.0f;
      if (!(std::abs(rtr[c][row] - expected) <= tolerance)) return false;
    }
  }
  return std::abs(glm::determinant(r) - 1.0f) <= tolerance;
}

bool isRigid(const glm::mat4& m, float tolerance) {
  for (int c = 0; c < 3; ++c) {
    if (!(std::abs(m[c][3]) <= tolerance)) return false;
  }
  if (!(std::abs(m[3][3] - 1.0f) <= tolerance)) return false;
  for (int c = 0; c < 4; ++c) {
    for (int row = 0; row < 3; ++row) {
      if (!std::isfinite(m[c][row])) return false;
    }
  }
  return isRotation(glm::mat3(m), tolerance);
}

glm::mat3 orthonormalize(const glm::mat3& r) {
  const glm::vec3 x = glm::normalize(r[0]);
  const glm::vec3 y = glm::normalize(r[1] - glm::dot(r[1], x) * x);
  // z keeps the handedness of the input: a reflection stays a reflection.
  const glm::vec3 z = glm::dot(glm::cross(x, y), r[2]) >= 0.0f ? glm::cross(x, y) : -glm::cross(x, y);
  return glm::mat3(x, y, z);
}

glm::mat3 axisAngleRotation(const glm::vec3& axis, float angle) {
  return axisAngleRotation(axis, std::cos(angle), std::sin(angle));
}

glm::mat3 axisAngleRotation(const glm::vec3& axis, float c, float s) {
  const float k = 1.0f - c;
  const float x = axis.x, y = axis.y, z = axis.z;
  // Columns of R = c I + s [axis]x + (1 - c) axis axis^T.
  return glm::mat3(glm::vec3(c + k * x * x, k * x * y + s * z, k * x * z - s * y),
                   glm::vec3(k * x * y - s * z, c + k * y * y, k * y * z + s * x),
                   glm::vec3(k * x * z + s * y, k * y * z - s * x, c + k * z * z));
}

}  // namespace posekit
