#include "posekit/io/world_json.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>

#include "json_support.hpp"

namespace posekit::io {

std::string formatFloat(float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  if (text == "-0") text = "0";
  return text;
}

std::string writeWorldTransforms(const Skeleton& skeleton, std::span<const glm::mat4> world) {
  if (static_cast<int>(world.size()) != skeleton.jointCount()) {
    throw std::invalid_argument("writeWorldTransforms: world has " + std::to_string(world.size()) +
                                " entries, skeleton has " + std::to_string(skeleton.jointCount()) + " joints");
  }
  std::string out = "{\"joints\": [\n";
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    const glm::mat4& m = world[i];
    out += "  {\"name\": " + detail::Json(joint.name).dump() + ", \"parent\": ";
    out += joint.parent == kNoParent ? "null" : detail::Json(skeleton.joint(joint.parent).name).dump();
    out += ", \"position\": [" + formatFloat(m[3].x) + ", " + formatFloat(m[3].y) + ", " + formatFloat(m[3].z) + "]";
    out += ", \"world\": [";
    for (int row = 0; row < 4; ++row) {
      out += row ? ", [" : "[";
      for (int col = 0; col < 4; ++col) out += (col ? ", " : "") + formatFloat(m[col][row]);
      out += "]";
    }
    out += i + 1 < skeleton.jointCount() ? "]},\n" : "]}\n";
  }
  out += "]}\n";
  return out;
}

}  // namespace posekit::io
