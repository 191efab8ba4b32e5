#pragma once
// Guessing the unit of an imported figure (posekit import --scale auto): BVH files come in
// metres, centimetres, millimetres or inches, and say nothing about which.

#include "posekit/skeleton/skeleton.hpp"

namespace posekit::io {

// The figure's size in the rest pose, in the file's units: the largest extent, along x, y or z,
// of the joint origins (lowest to highest joint for a standing figure, whichever axis is up).
double restHeight(const Skeleton& skeleton);

// The scale for a figure of rest height `height`: 1 when it is 0.3 to 3 (metres already), else
// the factor making it about 1.7 m, replaced by 0.01 (cm), 0.0254 (inch) or 0.001 (mm) when one
// is within 15% of it. 1 for a height of 0 (a single point has no size to go by).
double chooseImportScale(double height);

}  // namespace posekit::io
