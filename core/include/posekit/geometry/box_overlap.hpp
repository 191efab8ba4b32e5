#pragma once
// Oriented boxes against each other: the separating-axis test (the 3 + 3 face normals and the 9
// edge-direction cross products), for finding proxy boxes that run into each other.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace posekit {

struct OrientedBox {
  glm::mat4 worldFromBox{1.0f};  // rigid: the box's centre and axes in the world
  glm::vec3 halfSize{0.0f};      // half the edge lengths along the box's own x, y, z
};

// How far the boxes overlap along the axis where they overlap least, over the 15 candidate axes
// (metres; unit axes). Positive when the boxes share interior points, zero when they touch, and
// negative when an axis separates them (then its gap, a lower bound on their distance, though
// not the distance itself).
float boxOverlapDepth(const OrientedBox& a, const OrientedBox& b);

// True when the boxes share a point (touching counts).
inline bool boxesIntersect(const OrientedBox& a, const OrientedBox& b) { return boxOverlapDepth(a, b) >= 0.0f; }

}  // namespace posekit
