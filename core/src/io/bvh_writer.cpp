// The BVH writer. Each frame's local transforms come from the FK kernel (buffers.local = T0·M(q)),
// so what the file says is what we draw; the header comment in bvh.hpp gives the channel rules.

#include <array>
#include <bit>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/trigonometric.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/file.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/text/number_text.hpp"
#include "export_frames.hpp"

namespace posekit::io {
namespace {

// What one joint writes.
struct JointPlan {
  bool endSiteOnly = false;  // written as its parent's End Site
  bool positions = false;    // three position channels (and OFFSET 0 0 0)
  bool rotations = false;    // three rotation channels
  EulerOrder order = EulerOrder::XYZ;
  // The rotation channels are the pose's own angles (no rest rotation to bake in): the first
  // angle parameter for spherical and free joints, or a revolute joint's angle times its axis.
  bool directAngles = false;
  int angleParam = -1;
  glm::vec3 revoluteAxis{0.0f};
};

bool hasRestRotation(const JointDesc& joint) { return joint.offset.rotation != glm::vec3(0.0f); }

bool onCoordinateAxis(const glm::vec3& axis) {
  int nonZero = 0;
  for (int k = 0; k < 3; ++k) {
    if (axis[k] != 0.0f) {
      if (std::abs(axis[k]) != 1.0f) return false;
      ++nonZero;
    }
  }
  return nonZero == 1;
}

std::vector<JointPlan> planJoints(const Skeleton& skeleton) {
  std::vector<JointPlan> plans(static_cast<std::size_t>(skeleton.jointCount()));
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    JointPlan& plan = plans[static_cast<std::size_t>(i)];
    const bool root = joint.parent == kNoParent;
    if (!root && joint.type == JointType::Fixed && !hasRestRotation(joint) && skeleton.children(i).empty() &&
        joint.name == skeleton.joint(joint.parent).name + "_end") {
      plan.endSiteOnly = true;
      continue;
    }
    plan.positions = root || joint.type == JointType::Free || joint.type == JointType::Prismatic;
    // Joints with positions get rotations too: six channels, the only shape Assimp reads position
    // channels from.
    plan.rotations = plan.positions || joint.type == JointType::Revolute || joint.type == JointType::Spherical ||
                     hasRestRotation(joint);
    if (traits(joint.type).hasOrder) plan.order = joint.order;
    if (!hasRestRotation(joint)) {
      if (traits(joint.type).hasOrder) {
        plan.directAngles = true;
        plan.angleParam = joint.eulerParam();
      } else if (joint.type == JointType::Revolute && onCoordinateAxis(joint.axis)) {
        plan.directAngles = true;
        plan.angleParam = joint.firstParam;
        plan.revoluteAxis = joint.axis;
      }
    }
  }
  return plans;
}

std::string bvhName(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') c = '_';
  }
  return out.empty() ? "_" : out;
}

void appendVec(std::string& out, const glm::vec3& v) {
  for (int k = 0; k < 3; ++k) {
    if (k) out += ' ';
    appendFloat(out, v[k]);
  }
}

// Where a leaf's End Site goes: on along the bone that reaches it, by a quarter of its length, in
// the leaf's frame. A leaf at its parent's origin points up by 5 cm.
glm::vec3 endSiteOffset(const JointDesc& joint) {
  const glm::vec3 bone = joint.offset.translation;
  const float length = std::sqrt(bone.x * bone.x + bone.y * bone.y + bone.z * bone.z);
  if (length == 0.0f) return {0.0f, 0.05f, 0.0f};
  return glm::transpose(joint.parentFromRest.rotation) * (bone * 0.25f);
}

void writeHierarchy(std::string& out, const Skeleton& skeleton, const std::vector<JointPlan>& plans) {
  out += "HIERARCHY\n";
  // Depth-first by hand: a stack of (joint, closing) entries.
  struct Entry {
    JointIndex joint;
    bool close;
  };
  std::vector<Entry> stack{{0, false}};
  std::vector<int> depth(static_cast<std::size_t>(skeleton.jointCount()), 0);
  while (!stack.empty()) {
    const Entry entry = stack.back();
    stack.pop_back();
    const JointIndex i = entry.joint;
    const JointDesc& joint = skeleton.joint(i);
    const JointPlan& plan = plans[static_cast<std::size_t>(i)];
    const std::string indent(static_cast<std::size_t>(depth[static_cast<std::size_t>(i)]), '\t');
    if (entry.close) {
      if (skeleton.children(i).empty()) {
        out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET ";
        appendVec(out, endSiteOffset(joint));
        out += "\n" + indent + "\t}\n";
      }
      out += indent + "}\n";
      continue;
    }
    if (plan.endSiteOnly) {
      out += indent + "End Site\n" + indent + "{\n" + indent + "\tOFFSET ";
      appendVec(out, joint.offset.translation);
      out += "\n" + indent + "}\n";
      continue;
    }
    out += indent + (joint.parent == kNoParent ? "ROOT " : "JOINT ") + bvhName(joint.name) + "\n" + indent + "{\n";
    out += indent + "\tOFFSET ";
    appendVec(out, plan.positions ? glm::vec3(0.0f) : joint.offset.translation);
    const int count = (plan.positions ? 3 : 0) + (plan.rotations ? 3 : 0);
    out += "\n" + indent + "\tCHANNELS " + std::to_string(count);
    if (plan.positions) out += " Xposition Yposition Zposition";
    if (plan.rotations) {
      // BVH lists rotations in the order they multiply, left to right: our order reversed.
      for (int step = 2; step >= 0; --step) out += std::string(" ") + "XYZ"[eulerAxis(plan.order, step)] + "rotation";
    }
    out += "\n";
    stack.push_back({i, true});
    const auto kids = skeleton.children(i);
    // Pushed in reverse so they come out in skeleton order.
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
      depth[static_cast<std::size_t>(*it)] = depth[static_cast<std::size_t>(i)] + 1;
      stack.push_back({*it, false});
    }
  }
}

// std::nextafter(x, +inf) for a float, inline (every written angle steps through five
// candidates, and the library call was a tenth of the writer's time). Infinity stays infinity.
float nextUp(float x) {
  if (x == 0.0f) return std::numeric_limits<float>::denorm_min();
  if (std::isinf(x) && x > 0.0f) return x;
  const auto bits = std::bit_cast<std::uint32_t>(x);
  return std::bit_cast<float>(x > 0.0f ? bits + 1 : bits - 1);
}
float nextDown(float x) { return -nextUp(-x); }

// The degrees to write for an angle in radians: of the floats near its value in degrees, one that
// the reader turns back into exactly `radians` (it reads a float and multiplies by pi / 180 in
// double), the one with the shortest text; so an imported file exports with its own numbers.
float degreesFor(float radians) {
  const float nearest = static_cast<float>(radiansToDegrees(static_cast<double>(radians)));
  if (!std::isfinite(nearest)) return nearest;
  const auto readsBack = [&](float degrees) {
    return static_cast<float>(degreesToRadians(static_cast<double>(degrees))) == radians;
  };
  // The read-back is monotone in the candidate (a product with a positive constant, then
  // rounding), so the candidates that read back form one run: when the nearest does and neither
  // neighbour does, it is the only one (the usual case: three round trips instead of five).
  if (readsBack(nearest) && !readsBack(nextUp(nearest)) && !readsBack(nextDown(nearest))) return nearest;
  // Usually exactly one candidate reads back right; only a tie needs the texts compared.
  std::array<float, 5> passing{};
  std::size_t count = 0;
  float candidate = nearest;
  for (int i = 0; i < 2; ++i) candidate = nextDown(candidate);
  for (int i = 0; i < 5; ++i, candidate = nextUp(candidate)) {
    if (readsBack(candidate)) passing[count++] = candidate;
  }
  if (count == 0) return nearest;
  float best = passing[0];
  std::ptrdiff_t bestLength = 100;
  for (std::size_t i = 0; i < count && count > 1; ++i) {
    const auto length = static_cast<std::ptrdiff_t>(formatFloat(passing[i]).size());
    if (length < bestLength) {
      best = passing[i];
      bestLength = length;
    }
  }
  return best;
}

// Writes the MOTION rows: the animation's frames when there is one, else the pose at `fps`.
void writeMotion(std::string& out, const Skeleton& skeleton, const std::vector<JointPlan>& plans, const Pose& pose,
                 const Animation* animation, double fps) {
  if (animation) fps = animation->fps();
  out += "MOTION\nFrames: " + std::to_string(detail::exportFrameCount(animation)) + "\nFrame Time: ";
  appendDouble(out, 1.0 / fps);
  out += '\n';

  const long frameCount = detail::exportFrameCount(animation);
  const std::size_t firstRow = out.size();
  std::vector<glm::vec3> previous(static_cast<std::size_t>(skeleton.jointCount()), glm::vec3(0.0f));
  detail::forEachExportFrame(skeleton, pose, animation, [&](long f, double, const Pose& frame, const FkBuffers& fk) {
    const std::vector<float>& params = frame.params;
    bool first = true;
    const auto put = [&](float value) {
      if (!first) out += ' ';
      first = false;
      appendFloat(out, value);
    };
    for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
      const JointPlan& plan = plans[static_cast<std::size_t>(i)];
      if (plan.endSiteOnly) continue;
      const glm::mat4& local = fk.local[static_cast<std::size_t>(i)];
      if (plan.positions) {
        for (int k = 0; k < 3; ++k) put(local[3][k]);
      }
      if (!plan.rotations) continue;
      glm::vec3 angles;
      if (plan.directAngles && plan.revoluteAxis != glm::vec3(0.0f)) {
        angles = plan.revoluteAxis * params[static_cast<std::size_t>(plan.angleParam)];
      } else if (plan.directAngles) {
        for (int k = 0; k < 3; ++k) angles[k] = params[static_cast<std::size_t>(plan.angleParam + k)];
      } else {
        // The decomposition nearest the last frame's angles, so curves do not jump by a turn.
        glm::vec3& last = previous[static_cast<std::size_t>(i)];
        angles = f > 0 ? nearestEuler(plan.order, glm::mat3(local), last) : matrixToEuler(plan.order, glm::mat3(local));
        last = angles;
      }
      for (int step = 2; step >= 0; --step) {
        put(degreesFor(angles[eulerAxis(plan.order, step)]));
      }
    }
    out += '\n';
    // Room for every row at once, from the first row's length and 1/8 more for longer ones: the
    // string then grows in place instead of doubling (each doubling copied the text so far and
    // faulted in fresh pages for it).
    if (f == 0) {
      const std::size_t rowLength = out.size() - firstRow;
      out.reserve(out.size() + (rowLength + rowLength / 8) * static_cast<std::size_t>(frameCount - 1));
    }
  });
}

}  // namespace

std::string writeBvh(const Skeleton& skeleton, const Animation& animation) {
  const auto plans = planJoints(skeleton);
  std::string out;
  writeHierarchy(out, skeleton, plans);
  writeMotion(out, skeleton, plans, defaultPose(skeleton), &animation, animation.fps());
  return out;
}

std::string writeBvh(const Skeleton& skeleton, const Pose& pose, double fps) {
  const auto plans = planJoints(skeleton);
  std::string out;
  writeHierarchy(out, skeleton, plans);
  writeMotion(out, skeleton, plans, pose, nullptr, fps);
  return out;
}

std::optional<std::string> saveBvhFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                       const Pose& pose, const Animation* animation) {
  return writeTextFileAtomic(path, animation ? writeBvh(skeleton, *animation) : writeBvh(skeleton, pose));
}

}  // namespace posekit::io
