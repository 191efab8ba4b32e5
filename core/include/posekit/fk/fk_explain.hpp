#pragma once
// FK written out for one joint: its rest offset T0, its motion M(q), its local matrix
// L = T0 * M(q), its world matrix, and the product along its path from the root,
// world = L(root) * ... * L(parent) * T0 * M's factors (Rz * Ry * Rx with the joint's angles for
// XYZ; a rotation about the axis; a translation), each factor with its matrix. The FK inspector
// panel and `posekit fk --explain` print the same text, from formatFkExplanation.

#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// One factor of the chain: its name as printed ("L(hips)", "T0(elbow_l)", "Rz(30 deg)",
// "Rot((1, 0, 0), 45 deg)", "Translate(0, 0.1, 0)") and its 4x4 matrix.
struct FkFactor {
  std::string label;
  glm::mat4 matrix{1.0f};
};

struct FkExplanation {
  JointIndex joint = kNoParent;
  glm::mat4 restOffset{1.0f};  // T0
  glm::mat4 motion{1.0f};      // M(q)
  glm::mat4 local{1.0f};       // L = T0 * M(q)
  glm::mat4 world{1.0f};       // worldFromJoint as computeForwardKinematics computes it
  std::vector<FkFactor> chain;  // root first; the product of the matrices in this order is the world matrix
  glm::mat4 chainProduct{1.0f};  // the chain's matrices multiplied left to right
  float maxDifference = 0.0f;    // the largest |chainProduct - world| over the 16 entries
};

// Writes out FK for `joint` at `params` (size skeleton.paramCount(), radians and metres). The
// factors come from the joint's description (Euler angles one axis at a time), not from the FK
// kernel, whose world matrix they are checked against. Throws std::invalid_argument on a size
// mismatch or a joint out of range.
FkExplanation explainFk(const Skeleton& skeleton, std::span<const float> params, JointIndex joint);

// The explanation as copyable text: the joint and its values, T0, M(q), L and world, the chain
// as one product, each factor's matrix, the product and its difference from world. Matrices are
// one line each, rows of the 4x4 as `posekit fk` prints them ([[r00, r01, r02, tx], ...]), every
// number in its shortest exact form.
std::string formatFkExplanation(const Skeleton& skeleton, std::span<const float> params, const FkExplanation& explanation);

// "[[r00, r01, r02, r03], [r10, ...], ..., [0, 0, 0, 1]]": a matrix's rows, shortest exact floats.
std::string formatMatrixRows(const glm::mat4& m);

}  // namespace posekit
