#pragma once
// Inverse kinematics on the joint parameters themselves: damped least squares (Levenberg-Marquardt
// with adaptive damping) on the analytic Jacobian, for several effectors at once, each with a
// position target, an optional orientation target and weights. Joint limits, per-parameter locks
// and mimic couplings are respected; each effector's chain root says which joints may move for it.
// Pins are effectors whose targets are their current transforms (pinEffector). The result is
// always a pose within the limits of every parameter the solver moved, never NaN; an unreachable
// target gives the closest reach the solver found and its residual. A solve that falls short
// runs once more from the same start with the moving parameters that sit on a limit nudged
// inside it (a limb held straight by its limit is singular, and the first run can stall there).
//
// Which parameters move: the union over effectors of the joints from the effector's joint up to,
// not including, its chain root (the chain's fixed base), minus locked parameters and mimic
// followers (a follower moves with its leader, whose Jacobian column includes the follower's
// motion, and whose range the follower's limits narrow). Rotations of
// spherical and free joints are differentiated about their three Euler axes as they stand in world
// space, so the solve stays in the pose's own parameters (no quaternion round trip).

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit {

// One point of the skeleton to bring to a target. Positions in metres, world space.
struct IkEffector {
  JointIndex joint = kNoParent;
  glm::vec3 localPoint{0.0f};             // the effector point in the joint's frame
  glm::vec3 targetPosition{0.0f};         // where that point should go (world)
  std::optional<glm::mat3> targetRotation;  // the joint frame's world orientation, if constrained
  float weight = 1.0f;                    // on the position error (per metre)
  float rotationWeight = 1.0f;            // on the orientation error (per radian)
  // The chain's fixed base: the joints strictly below it on the way to `joint` move for this
  // effector. kNoParent: the world (the root moves too); `joint` itself: nothing moves for it, it
  // only constrains. Must be kNoParent, `joint` or one of its ancestors.
  JointIndex chainRoot = kNoParent;
};

// An effector holding `joint`'s origin where `world` (FK of the current pose) has it, and with
// `keepOrientation` its orientation too, with chain root `chainRoot` (kNoParent: everything above
// it may move to keep it; the joint itself: it holds the others back without moving anything).
IkEffector pinEffector(std::span<const glm::mat4> world, JointIndex joint, bool keepOrientation,
                       JointIndex chainRoot = kNoParent);

struct IkSettings {
  int maxIterations = 100;          // linear solves per attempt (accepted or rejected steps)
  float positionTolerance = 1e-4f;  // metres: an effector within this is reached
  float angleTolerance = 1e-4f;     // radians, for effectors with an orientation target
  // Per parameter, non-zero = locked (not moved). Empty: nothing locked. Else size paramCount().
  std::span<const std::uint8_t> locked;
  // Random restarts when an attempt does not converge: each draws the moving parameters uniformly
  // within their limits (unlimited angles within +-pi; unlimited lengths keep the start value). The
  // closest attempt wins. 0: one attempt from the given pose.
  int maxRestarts = 0;
  std::chrono::nanoseconds timeLimit{0};  // with restarts: none starts after this; 0: no limit
  std::uint32_t seed = 1;                 // for the restarts; the same seed gives the same result
  float initialDamping = 0.1f;            // mu, relative to the diagonal of J^T J
};

struct IkResidual {
  float distance = 0.0f;  // metres from the effector point to its target
  float angle = 0.0f;     // radians from the joint frame to its target orientation (0 if none)
};

struct IkResult {
  std::span<const IkResidual> residuals;  // one per effector, in order; points into the workspace
  int iterations = 0;                     // linear solves, over every attempt
  int restarts = 0;                       // attempts after the first
  bool converged = false;                 // every effector within tolerance
};

// Everything a solve needs, sized once for one skeleton and at most `maxEffectors` effectors; a
// solve then never allocates. After a solve, fk.world holds FK of the solved pose.
class IkWorkspace {
 public:
  explicit IkWorkspace(const Skeleton& skeleton, int maxEffectors = 16);
  int maxEffectors() const { return maxEffectors_; }

  FkBuffers fk;

 private:
  friend struct IkSolveAccess;  // the solver, in ik_solver.cpp
  int maxEffectors_;
  int jointCount_;
  int paramCount_;
  std::vector<int> columnOfParam_;     // variable column moving a parameter, or -1
  std::vector<float> scaleOfParam_;    // d param / d variable (1, or a follower's multiplier)
  std::vector<float> offsetOfParam_;   // param = scale * variable + offset
  std::vector<int> paramOfColumn_;     // the variables' own parameters
  std::vector<float> lower_, upper_;   // the variables' limits, followers' limits included
  std::vector<std::uint8_t> frozen_;   // per column: at a limit and pushed outwards this step
  std::vector<std::uint8_t> movable_;  // per joint
  std::vector<glm::vec3> axis_;        // per parameter: its world axis this iteration
  std::vector<glm::vec3> origin_;      // per parameter: a point on a rotation axis
  std::vector<double> jacobian_;       // rows x columns, row-major, weighted
  std::vector<double> error_;          // rows, weighted, of the last pose evaluated
  std::vector<double> stepError_;      // rows: the error the step is solved for (the current pose's)
  std::vector<double> normal_;         // the damped normal matrix and its Cholesky factor, by columns or rows
  std::vector<double> gradient_;       // J^T e
  std::vector<double> diagonal_;       // J^T J's diagonal
  std::vector<double> step_;
  std::vector<float> current_, trial_, best_;  // whole poses
  std::vector<IkResidual> residuals_;
};

// Moves `params` (a whole pose, size skeleton.paramCount(), radians and metres) so the effectors
// reach their targets, as far as limits, locks and chain roots allow. Starts from `params` (its
// moving parameters clamped into their limits and mimic applied). Never allocates. Throws
// std::invalid_argument on a size mismatch, a bad joint index, a chain root that is not an
// ancestor, or more effectors than the workspace holds.
IkResult solveIk(const Skeleton& skeleton, std::span<const IkEffector> effectors, std::span<float> params,
                 IkWorkspace& workspace, const IkSettings& settings = {});

// The analytic Jacobian at `params` (as given, not clamped), unweighted, for tests and tools:
// rows 3 per effector (position) plus 3 more for each orientation target (world rotation vector),
// one column per parameter (zero for parameters that do not move, a leader's column including its
// followers). `jacobian` has rows x paramCount entries, row-major.
void computeIkJacobian(const Skeleton& skeleton, std::span<const IkEffector> effectors,
                       std::span<const float> params, IkWorkspace& workspace, const IkSettings& settings,
                       std::span<double> jacobian);

// Blender's Auto IK chain root for dragging `joint`: its nearest proper ancestor with more than one
// child (the hand drags the arm from the shoulder, the chest staying put), or kNoParent (the
// world: the whole figure moves) when there is none.
JointIndex autoChainRoot(const Skeleton& skeleton, JointIndex joint);
// The chain one joint longer: the chain root's parent (kNoParent, the world, stays the world).
JointIndex lengthenChain(const Skeleton& skeleton, JointIndex chainRoot);
// The chain one joint shorter: the child of `chainRoot` on the way to `joint`, down to joint's
// parent (only `joint` moving). Expects chainRoot to be kNoParent or an ancestor of `joint`.
JointIndex shortenChain(const Skeleton& skeleton, JointIndex chainRoot, JointIndex joint);

}  // namespace posekit
