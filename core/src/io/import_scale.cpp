#include "posekit/io/import_scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit::io {

double restHeight(const Skeleton& skeleton) {
  if (skeleton.jointCount() == 0) return 0.0;
  FkBuffers buffers(skeleton);
  computeForwardKinematics(skeleton, defaultPose(skeleton), buffers);
  glm::dvec3 low(std::numeric_limits<double>::infinity());
  glm::dvec3 high(-std::numeric_limits<double>::infinity());
  for (const glm::mat4& m : buffers.world) {
    const glm::dvec3 p(m[3]);
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const glm::dvec3 extent = high - low;
  return std::max({extent.x, extent.y, extent.z});
}

double chooseImportScale(double height) {
  constexpr double kTarget = 1.7;
  if (!(height > 0.0) || !std::isfinite(height)) return 1.0;
  if (height >= 0.3 && height <= 3.0) return 1.0;
  const double exact = kTarget / height;
  double best = exact;
  double bestRatio = 1.15;
  for (const double unit : {0.01, 0.0254, 0.001}) {
    const double ratio = std::max(unit / exact, exact / unit);
    if (ratio <= bestRatio) {
      best = unit;
      bestRatio = ratio;
    }
  }
  return best;
}

}  // namespace posekit::io
