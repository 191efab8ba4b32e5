#include "posekit/io/world_json.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/text/number_text.hpp"
#include "export_frames.hpp"
#include "json_support.hpp"

namespace posekit::io {
namespace {

using detail::forEachExportFrame;

// The joint entries of `posekit fk`, one per line after `indent`.
void appendJoints(std::string& out, const Skeleton& skeleton, std::span<const glm::mat4> world,
                  const std::vector<std::string>& quotedNames, std::string_view indent) {
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    const glm::mat4& m = world[static_cast<std::size_t>(i)];
    out += indent;
    out += "{\"name\": " + quotedNames[static_cast<std::size_t>(i)] + ", \"parent\": ";
    out += joint.parent == kNoParent ? "null" : quotedNames[static_cast<std::size_t>(joint.parent)];
    out += ", \"position\": [" + formatFloat(m[3].x) + ", " + formatFloat(m[3].y) + ", " + formatFloat(m[3].z) + "]";
    out += ", \"world\": [";
    for (int row = 0; row < 4; ++row) {
      out += row ? ", [" : "[";
      for (int col = 0; col < 4; ++col) out += (col ? ", " : "") + formatFloat(m[col][row]);
      out += "]";
    }
    out += i + 1 < skeleton.jointCount() ? "]},\n" : "]}\n";
  }
}

std::vector<std::string> jsonNames(const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const JointDesc& joint : skeleton.joints()) names.push_back(detail::Json(joint.name).dump());
  return names;
}

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string writeWorldTransforms(const Skeleton& skeleton, std::span<const glm::mat4> world) {
  if (static_cast<int>(world.size()) != skeleton.jointCount()) {
    throw std::invalid_argument("writeWorldTransforms: world has " + std::to_string(world.size()) +
                                " entries, skeleton has " + std::to_string(skeleton.jointCount()) + " joints");
  }
  std::string out = "{\"joints\": [\n";
  appendJoints(out, skeleton, world, jsonNames(skeleton), "  ");
  out += "]}\n";
  return out;
}

std::string writeWorldFramesJson(const Skeleton& skeleton, const Pose& pose, const Animation* animation) {
  const std::vector<std::string> names = jsonNames(skeleton);
  std::string out = "{\"frames\": [";
  bool first = true;
  forEachExportFrame(skeleton, pose, animation, [&](long, double frame, const Pose&, const FkBuffers& fk) {
    const double time = animation ? animation->timeAtFrame(frame) : 0.0;
    const std::span<const glm::mat4> world = fk.world;
    out += first ? "\n  {\"frame\": " : ",\n  {\"frame\": ";
    first = false;
    appendDouble(out, frame);
    out += ", \"time\": ";
    appendDouble(out, time);
    out += ", \"joints\": [\n";
    appendJoints(out, skeleton, world, names, "    ");
    out += "  ]}";
  });
  out += "\n]}\n";
  return out;
}

std::string writeWorldFramesCsv(const Skeleton& skeleton, const Pose& pose, const Animation* animation) {
  std::vector<std::string> names;
  for (const JointDesc& joint : skeleton.joints()) names.push_back(csvField(joint.name));
  std::string out = "frame,time,joint,x,y,z,qw,qx,qy,qz\n";
  forEachExportFrame(skeleton, pose, animation, [&](long, double frame, const Pose&, const FkBuffers& fk) {
    const double time = animation ? animation->timeAtFrame(frame) : 0.0;
    const std::span<const glm::mat4> world = fk.world;
    for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
      const glm::mat4& m = world[static_cast<std::size_t>(i)];
      glm::quat q = glm::normalize(glm::quat_cast(glm::mat3(m)));
      if (q.w < 0.0f) q = -q;
      appendDouble(out, frame);
      out += ',';
      appendDouble(out, time);
      out += ',' + names[static_cast<std::size_t>(i)];
      for (float v : {m[3].x, m[3].y, m[3].z, q.w, q.x, q.y, q.z}) out += ',' + formatFloat(v);
      out += '\n';
    }
  });
  return out;
}

}  // namespace posekit::io
