#include "posekit/joint/joint_type.hpp"

namespace posekit {

std::string_view toString(JointType type) { return traits(type).name; }

std::optional<JointType> parseJointType(std::string_view text) {
  for (JointType type : kAllJointTypes) {
    if (traits(type).name == text) return type;
  }
  return std::nullopt;
}

}  // namespace posekit
