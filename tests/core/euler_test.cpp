#include <random>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/math/transform.hpp"

using namespace posekit;

namespace {

float maxDifference(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

}  // namespace

TEST_CASE("euler: order XYZ is the chapter's equation 5, R = Rz Ry Rx") {
  const glm::vec3 angles(0.3f, -0.7f, 1.1f);
  const glm::mat3 expected = glm::mat3(glm::rotate(glm::mat4(1), angles.z, glm::vec3(0, 0, 1))) *
                             glm::mat3(glm::rotate(glm::mat4(1), angles.y, glm::vec3(0, 1, 0))) *
                             glm::mat3(glm::rotate(glm::mat4(1), angles.x, glm::vec3(1, 0, 0)));
  CHECK(maxDifference(eulerToMatrix(EulerOrder::XYZ, angles), expected) < 1e-6f);
}

TEST_CASE("euler: the first letter of the order acts on the vector first") {
  const float quarter = static_cast<float>(kPi / 2);
  // XYZ with x = z = 90 deg: Rx takes +y to +z, then Rz leaves +z alone.
  const glm::vec3 xyz = eulerToMatrix(EulerOrder::XYZ, {quarter, 0, quarter}) * glm::vec3(0, 1, 0);
  CHECK(glm::length(xyz - glm::vec3(0, 0, 1)) < 1e-6f);
  // ZYX with the same angles: Rz takes +y to -x, then Rx leaves -x alone.
  const glm::vec3 zyx = eulerToMatrix(EulerOrder::ZYX, {quarter, 0, quarter}) * glm::vec3(0, 1, 0);
  CHECK(glm::length(zyx - glm::vec3(-1, 0, 0)) < 1e-6f);
}

TEST_CASE("euler: matrix to angles round-trips in all six orders, near gimbal lock too") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> any(-3.1f, 3.1f);
  std::uniform_real_distribution<float> middle(-1.5f, 1.5f);
  std::uniform_real_distribution<float> nearLock(-0.01f, 0.01f);
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(toString(order));
    const int mid = eulerAxis(order, 1);
    for (int trial = 0; trial < 500; ++trial) {
      glm::vec3 angles(any(rng), any(rng), any(rng));
      angles[mid] = trial % 5 == 0 ? static_cast<float>(kPi / 2) * (trial % 2 ? 1.0f : -1.0f) + nearLock(rng)
                                   : middle(rng);
      const glm::mat3 r = eulerToMatrix(order, angles);
      const auto both = matrixToEulerBoth(order, r);
      CAPTURE(angles.x); CAPTURE(angles.y); CAPTURE(angles.z);
      CHECK(maxDifference(eulerToMatrix(order, both[0]), r) < 2e-5f);
      CHECK(maxDifference(eulerToMatrix(order, both[1]), r) < 2e-5f);
      CHECK(std::abs(both[0][mid]) <= static_cast<float>(kPi / 2) + 1e-6f);
    }
  }
}
