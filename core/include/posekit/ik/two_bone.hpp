#pragma once
// The analytic two-bone solver: an upper joint that rotates freely (spherical or free: shoulder,
// hip), a revolute middle joint (elbow, knee) and an end point (wrist, ankle). The middle angle
// comes from the distance to the target, the upper joint's rotation aims the end at the target and
// turns the chain about the upper-joint-to-target line so the middle joint lies on the pole
// direction's side. Joints between the three keep their values (a forearm twist, for instance).
// Where the pole direction runs along the upper-joint-to-target line the plane it gives is
// undefined, so the chain's current swivel is blended in: sweeping a target through the pole axis
// turns the chain over gradually instead of flipping it.

#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

struct TwoBoneChain {
  JointIndex upper = kNoParent;   // spherical or free; its Euler angles are written
  JointIndex middle = kNoParent;  // revolute, a descendant of upper; its angle is written
  JointIndex end = kNoParent;     // a descendant of middle
  glm::vec3 endPoint{0.0f};       // the point in end's frame that goes to the target
};

// The chain ending at `end`: its nearest revolute ancestor as the middle joint and that one's
// nearest spherical or free ancestor as the upper joint; nullopt when there is none.
std::optional<TwoBoneChain> findTwoBoneChain(const Skeleton& skeleton, JointIndex end);

struct TwoBoneResult {
  float distance = 0.0f;  // metres from the end point to the target after the solve
  bool reached = false;   // distance within the tolerance given
};

// Writes the upper joint's three angles and the middle joint's angle into `params` (a whole pose)
// so chain.endPoint reaches `target` (world, metres), the middle joint bending towards `pole` (a
// world direction from the upper joint). Out of reach, the chain points at the target, stretched
// or folded as far as the middle joint's limits allow. Both joints stay within their limits (the
// upper joint's limits can keep it from reaching). Composes only the joints from the root to
// `end` (no whole-skeleton FK); never allocates. Throws std::invalid_argument for a chain of the wrong joint types or shape.
TwoBoneResult solveTwoBone(const Skeleton& skeleton, const TwoBoneChain& chain, const glm::vec3& target,
                           const glm::vec3& pole, std::span<float> params, float tolerance = 1e-4f);

}  // namespace posekit
