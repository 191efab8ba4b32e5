#pragma once
// Euler angles in the six Tait-Bryan orders.
//
// An order names the axes in the order they act on a vector: "XYZ" rotates about x first, then y,
// then z, so R = Rz(z) * Ry(y) * Rx(x). Angles are always stored as
// (x, y, z) whatever the order; the order only says how they compose.

#include <array>
#include <limits>
#include <optional>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace posekit {

enum class EulerOrder : unsigned char { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

inline constexpr std::array<EulerOrder, 6> kAllEulerOrders = {
    EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
    EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};

std::string_view toString(EulerOrder order);
std::optional<EulerOrder> parseEulerOrder(std::string_view text);

// The axis index (0 = x, 1 = y, 2 = z) that acts `step`-th (0 = first, 2 = last) in `order`.
int eulerAxis(EulerOrder order, int step);

// Elementary right-handed rotation about axis 0, 1 or 2; about x, the rows are (1, 0, 0),
// (0, cos a, -sin a), (0, sin a, cos a).
glm::mat3 axisRotation(int axis, float angle);

// R(order, angles): the product of the three elementary rotations, first axis rightmost.
glm::mat3 eulerToMatrix(EulerOrder order, const glm::vec3& angles);

// The same rotation as a unit quaternion (the product of the three axis quaternions, first axis
// rightmost), without building the matrix: three half-angle sines and cosines.
glm::quat eulerToQuat(EulerOrder order, const glm::vec3& angles);

// Decomposes a rotation into angles (x, y, z) for `order`, with the middle angle in [-pi/2, pi/2]
// and the others in (-pi, pi]. At gimbal lock (middle angle at +-90 degrees) the first angle is
// set to 0 and the last carries the whole remaining rotation about the shared axis.
glm::vec3 matrixToEuler(EulerOrder order, const glm::mat3& rotation);

// matrixToEuler as its three atan2 calls: angle a is atan2(y[a], x[a]). For callers that evaluate
// many rotations' arc tangents in one batch.
struct EulerArcTangents {
  glm::vec3 y{0.0f}, x{1.0f};
};
EulerArcTangents matrixToEulerArcTangents(EulerOrder order, const glm::mat3& rotation);

// Both angle triples for a rotation: the one from matrixToEuler and its alternate (middle angle
// outside [-pi/2, pi/2]). At gimbal lock there are infinitely many; both entries are then equal.
std::array<glm::vec3, 2> matrixToEulerBoth(EulerOrder order, const glm::mat3& rotation);

// The other triple giving the same rotation: first and last angles + pi, middle pi - middle, all
// wrapped to (-pi, pi].
glm::vec3 alternateEuler(EulerOrder order, const glm::vec3& angles);

// How far the middle angle is from +-90 degrees, in radians: 0 at gimbal lock, pi/2 at its furthest.
float gimbalLockDistance(EulerOrder order, const glm::vec3& angles);

// `angle` wrapped to (-pi, pi].
float wrapAngle(float angle);

// `angle` shifted by whole turns (2 pi) to lie nearest `reference`. Given a range [lo, hi], the
// shift nearest `reference` among those inside it when there is one (else the nearest overall);
// `fits` is then set to whether the result lies inside.
float nearestTurn(float angle, float reference, float lo = -std::numeric_limits<float>::infinity(),
                  float hi = std::numeric_limits<float>::infinity(), bool* fits = nullptr);

// Of the triples giving `rotation` in `order` (both solutions of matrixToEulerBoth, each angle
// shifted by whole turns with nearestTurn), the one nearest `reference` by squared distance; so
// a curve through successive rotations does not jump by a turn or flip solution. Given ranges
// [lo, hi] per angle, a triple with more angles inside beats any with fewer.
glm::vec3 nearestEuler(EulerOrder order, const glm::mat3& rotation, const glm::vec3& reference);
// The same given `solution` = matrixToEuler(order, rotation) instead of the rotation.
glm::vec3 nearestEulerOfSolution(EulerOrder order, const glm::vec3& solution, const glm::vec3& reference);
glm::vec3 nearestEuler(EulerOrder order, const glm::mat3& rotation, const glm::vec3& reference, const glm::vec3& lo,
                       const glm::vec3& hi);

// Of `angles` and its alternate (alternateEuler), each angle shifted by whole turns with
// nearestTurn, the triple nearest `reference` by squared distance; a triple with more angles
// inside [lo, hi] beats any with fewer. Works on the angles, not a matrix, so when `angles` itself
// wins it comes back bit for bit. `alternate`, when given, is set to whether the alternate won.
glm::vec3 nearestEquivalentEuler(EulerOrder order, const glm::vec3& angles, const glm::vec3& reference,
                                 const glm::vec3& lo, const glm::vec3& hi, bool* alternate = nullptr);

}  // namespace posekit
