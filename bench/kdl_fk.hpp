#pragma once
// The robotics baseline fk_bench compares posekit against: Orocos KDL's TreeFkSolverPos_recursive
// (Debian's liborocos-kdl-dev), on a KDL::Tree built from our skeleton. Each posekit joint becomes
// one KDL segment per degree of freedom: a fixed joint one fixed segment with the rest offset T0;
// a revolute or prismatic joint one segment whose KDL joint sits at T0's origin with the axis
// turned by T0's rotation (what kdl_parser makes of a URDF joint); a spherical joint three chained
// revolute segments about its Euler axes in the order they compose (the last-acting axis nearest
// the parent); a free joint three prismatic segments along x, y, z, then the three rotations.
// Every joint's world frame is one JntToCart call for its last segment, as robotics code asks
// for the frames it needs; the solver recurses up to the root each time. KDL computes in double;
// fk_bench checks that it gives posekit's world matrices before timing anything.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit::bench {

struct KdlRig {
  KDL::Tree tree;
  std::vector<std::string> lastSegment;  // per posekit joint: the KDL segment ending at its frame
  std::vector<int> kdlJoint;             // per posekit parameter: its index in the KDL joint array
  std::unique_ptr<KDL::TreeFkSolverPos_recursive> solver;
  KDL::JntArray q;
  int paramCount = 0;
};

// Builds the tree and the solver (once, outside any timing).
std::unique_ptr<KdlRig> makeKdlRig(const Skeleton& skeleton);

// world[i] = worldFromJoint i for one pose: copies the parameters into the KDL joint array, then
// one JntToCart per joint, converted to float.
void kdlForwardKinematics(KdlRig& rig, std::span<const float> params, std::span<glm::mat4> world);

// Many poses, pose after pose, into `world` (poses * joints matrices).
void kdlForwardKinematicsBatch(KdlRig& rig, std::span<const float> params, std::span<glm::mat4> world);

}  // namespace posekit::bench
