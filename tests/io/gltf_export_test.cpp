// glTF export, read back with tinygltf (Debian's libtinygltf-dev): node world transforms composed
// here from the nodes' TRS agree with posekit's FK for poses and sampled animation frames; the
// skin's inverse bind matrices invert the bind pose; every proxy-box vertex is rigidly bound to
// its joint at the box's bind-pose corner; the GLB container follows the chunk rules.
// Tolerance: 1e-5 of the rig's size (the bind pose's bounding-box diagonal).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

// The only translation unit with tinygltf's implementation. No images are exported, so its stb
// image loader and writer stay out.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/gltf_export.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

namespace {

const std::string kAssets = std::string(POSEKIT_SOURCE_DIR) + "/assets";

Skeleton loadRig(const std::string& name) {
  auto rig = io::loadRigFile(kAssets + "/rigs/" + name + ".json");
  REQUIRE_MESSAGE(rig.ok(), (rig.ok() ? std::string() : rig.error().toString()));
  return std::move(rig).value();
}

Pose loadPose(const Skeleton& skeleton, const std::string& name) {
  auto pose = io::loadPoseFile(kAssets + "/poses/" + name + ".json", skeleton);
  REQUIRE_MESSAGE(pose.ok(), (pose.ok() ? std::string() : pose.error().toString()));
  return std::move(pose).value();
}

Animation loadWave(const Skeleton& skeleton) {
  auto animation = io::loadAnimationFile(kAssets + "/anims/wave.json", skeleton);
  REQUIRE_MESSAGE(animation.ok(), (animation.ok() ? std::string() : animation.error().toString()));
  return std::move(animation).value();
}

// Every DOF keyed every 5 frames with random in-limit values (cubic), `quaternion` joints
// slerped; frames `start` .. `end`.
Animation makeKeyedAnimation(const Skeleton& skeleton, double fps, double start, double end, bool quaternion) {
  std::mt19937 rng(1234);
  Animation animation(skeleton, fps, start, end);
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& joint = skeleton.joint(j);
    for (int p = 0; p < joint.paramCount(); ++p) {
      const ParamLimit& limit = joint.limits[p];
      const float span = joint.paramKind(p) == ParamKind::Angle ? 1.5f : 0.3f;
      const float lo = std::isfinite(limit.min) ? limit.min : -span;
      const float hi = std::isfinite(limit.max) ? limit.max : span;
      std::vector<Key> keys;
      for (double frame = start; frame <= end + 5; frame += 5) {
        keys.push_back(Key{frame, std::uniform_real_distribution<float>(lo, hi)(rng), Interpolation::Cubic, {}, {}});
      }
      animation.setCurve(joint.firstParam + p, Curve(std::move(keys)));
    }
    if (quaternion && traits(joint.type).hasOrder) animation.setRotationInterpolation(j, RotationInterpolation::Quaternion);
  }
  return animation;
}

// The pose the export holds at `frame`: sampled, then clamped to the limits like the editor's.
Pose sampledPose(const Skeleton& skeleton, const Animation& animation, double frame) {
  Pose pose = samplePose(skeleton, animation, frame);
  clampToLimits(skeleton, pose);
  return pose;
}

std::vector<glm::mat4> worldOf(const Skeleton& skeleton, const Pose& pose) {
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, pose, fk);
  return fk.world;
}

// The diagonal of the bind pose's joint positions' bounding box (at least 1 cm).
float rigSize(const Skeleton& skeleton) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::mat4& world : worldOf(skeleton, defaultPose(skeleton))) {
    lo = glm::min(lo, glm::vec3(world[3]));
    hi = glm::max(hi, glm::vec3(world[3]));
  }
  return std::max(glm::length(hi - lo), 0.01f);
}

tinygltf::Model readGlb(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()));
  REQUIRE_MESSAGE(ok, err);
  CHECK_MESSAGE(warn.empty(), warn);
  return model;
}

tinygltf::Model readGltfFile(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = loader.LoadASCIIFromFile(&model, &err, &warn, path);
  REQUIRE_MESSAGE(ok, err);
  CHECK_MESSAGE(warn.empty(), warn);
  return model;
}

// An accessor's elements as floats (float, unsigned byte or unsigned short components),
// `components` per element, honouring byteStride.
std::vector<float> readAccessor(const tinygltf::Model& model, int index) {
  REQUIRE(index >= 0);
  REQUIRE(static_cast<std::size_t>(index) < model.accessors.size());
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : static_cast<std::size_t>(components * componentSize);
  const std::size_t start = view.byteOffset + accessor.byteOffset;
  REQUIRE(start + (accessor.count - 1) * stride + static_cast<std::size_t>(components * componentSize) <=
          view.byteOffset + view.byteLength);
  REQUIRE(view.byteOffset + view.byteLength <= buffer.data.size());
  std::vector<float> out;
  out.reserve(accessor.count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < accessor.count; ++i) {
    const unsigned char* element = buffer.data.data() + start + i * stride;
    for (int c = 0; c < components; ++c) {
      const unsigned char* at = element + c * componentSize;
      switch (accessor.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, at, 4);
          out.push_back(f);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(*at); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t s;
          std::memcpy(&s, at, 2);
          out.push_back(s);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, at, 4);
          out.push_back(static_cast<float>(u));
          break;
        }
        default: FAIL("unexpected component type " << accessor.componentType);
      }
    }
  }
  return out;
}

struct Trs {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1, 0, 0, 0};
  glm::vec3 scale{1.0f};
};

Trs trsOf(const tinygltf::Node& node) {
  REQUIRE(node.matrix.empty());
  Trs trs;
  if (!node.translation.empty()) {
    REQUIRE(node.translation.size() == 3);
    trs.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
  }
  if (!node.rotation.empty()) {
    REQUIRE(node.rotation.size() == 4);
    // glTF writes x, y, z, w; glm::quat's constructor takes w first.
    trs.rotation = glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                             static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
  }
  if (!node.scale.empty()) {
    REQUIRE(node.scale.size() == 3);
    trs.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
  }
  return trs;
}

// T * R * S, from glm's own quaternion maths (not posekit's).
glm::mat4 matrixOf(const Trs& trs) {
  return test::translation(trs.translation) * glm::mat4_cast(trs.rotation) * glm::scale(glm::mat4(1.0f), trs.scale);
}

// Every node's world transform, from the parents implied by the children lists.
std::vector<glm::mat4> nodeWorlds(const tinygltf::Model& model, const std::vector<Trs>& trs) {
  const std::size_t count = model.nodes.size();
  std::vector<int> parent(count, -1);
  for (std::size_t n = 0; n < count; ++n) {
    for (const int child : model.nodes[n].children) {
      REQUIRE(child >= 0);
      REQUIRE(static_cast<std::size_t>(child) < count);
      REQUIRE_MESSAGE(parent[static_cast<std::size_t>(child)] == -1, "node " << child << " has two parents");
      parent[static_cast<std::size_t>(child)] = static_cast<int>(n);
    }
  }
  std::vector<glm::mat4> world(count);
  std::vector<bool> done(count, false);
  const auto resolve = [&](auto&& self, std::size_t n, std::size_t depth) -> glm::mat4 {
    REQUIRE_MESSAGE(depth <= count, "node loop");
    if (!done[n]) {
      const glm::mat4 local = matrixOf(trs[n]);
      world[n] = parent[n] < 0 ? local : self(self, static_cast<std::size_t>(parent[n]), depth + 1) * local;
      done[n] = true;
    }
    return world[n];
  };
  for (std::size_t n = 0; n < count; ++n) resolve(resolve, n, 0);
  return world;
}

std::vector<glm::mat4> nodeWorlds(const tinygltf::Model& model) {
  std::vector<Trs> trs;
  for (const tinygltf::Node& node : model.nodes) trs.push_back(trsOf(node));
  return nodeWorlds(model, trs);
}

// The joint nodes' world transforms agree with FK: nodes 0 .. jointCount-1, named after the joints.
void checkWorlds(const Skeleton& skeleton, const tinygltf::Model& model, const std::vector<glm::mat4>& worlds,
                 const std::vector<glm::mat4>& expected) {
  const float tolerance = 1e-5f * rigSize(skeleton);
  REQUIRE(model.nodes.size() >= static_cast<std::size_t>(skeleton.jointCount()));
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const auto i = static_cast<std::size_t>(j);
    CAPTURE(skeleton.joint(j).name);
    CHECK(model.nodes[i].name == skeleton.joint(j).name);
    CHECK(test::maxDifference(worlds[i], expected[i]) <= tolerance);
  }
}

const tinygltf::Mesh* proxyMesh(const tinygltf::Model& model) {
  return model.meshes.empty() ? nullptr : &model.meshes.front();
}

// Evaluates a LINEAR sampler at `time`: lerp for translations, slerp (shortest path) for rotations.
std::vector<float> evaluateLinear(const std::vector<float>& input, const std::vector<float>& output, int components,
                                  float time) {
  const auto c = static_cast<std::size_t>(components);
  const auto value = [&](std::size_t k) { return std::vector<float>(output.begin() + k * c, output.begin() + (k + 1) * c); };
  if (time <= input.front()) return value(0);
  if (time >= input.back()) return value(input.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(input.begin(), input.end(), time) - input.begin()) - 1;
  const float u = (time - input[k]) / (input[k + 1] - input[k]);
  const std::vector<float> a = value(k), b = value(k + 1);
  if (components == 4) {
    const glm::quat qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
    const glm::quat q = glm::slerp(qa, glm::dot(qa, qb) < 0.0f ? -qb : qb, u);
    return {q.x, q.y, q.z, q.w};
  }
  std::vector<float> out(c);
  for (std::size_t i = 0; i < c; ++i) out[i] = a[i] + u * (b[i] - a[i]);
  return out;
}

// The node TRS at `time`: static TRS, overridden by the animation's channels.
std::vector<Trs> animatedTrs(const tinygltf::Model& model, float time) {
  std::vector<Trs> trs;
  for (const tinygltf::Node& node : model.nodes) trs.push_back(trsOf(node));
  REQUIRE(model.animations.size() == 1);
  const tinygltf::Animation& animation = model.animations.front();
  for (const tinygltf::AnimationChannel& channel : animation.channels) {
    const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(channel.sampler)];
    REQUIRE(sampler.interpolation == "LINEAR");
    const std::vector<float> input = readAccessor(model, sampler.input);
    const std::vector<float> output = readAccessor(model, sampler.output);
    Trs& target = trs[static_cast<std::size_t>(channel.target_node)];
    if (channel.target_path == "rotation") {
      REQUIRE(output.size() == 4 * input.size());
      const std::vector<float> q = evaluateLinear(input, output, 4, time);
      target.rotation = glm::quat(q[3], q[0], q[1], q[2]);
    } else {
      REQUIRE(channel.target_path == "translation");
      REQUIRE(output.size() == 3 * input.size());
      const std::vector<float> t = evaluateLinear(input, output, 3, time);
      target.translation = glm::vec3(t[0], t[1], t[2]);
    }
  }
  return trs;
}

// The animation's frames as the sampler's times, then FK of the sampled pose at several frames
// against the node worlds the glTF animation gives there.
void checkAnimation(const Skeleton& skeleton, const Animation& animation, const tinygltf::Model& model) {
  REQUIRE(model.animations.size() == 1);
  const tinygltf::Animation& gltfAnimation = model.animations.front();
  REQUIRE_FALSE(gltfAnimation.channels.empty());
  const std::size_t frameCount = static_cast<std::size_t>(std::floor(animation.end() - animation.start())) + 1;
  const std::vector<float> input = readAccessor(model, gltfAnimation.samplers.front().input);
  REQUIRE(input.size() == frameCount);
  for (std::size_t k = 0; k < frameCount; ++k) {
    CHECK(input[k] == doctest::Approx(static_cast<double>(k) / animation.fps()).epsilon(1e-6));
  }

  // The static node TRS: the animation's first frame.
  checkWorlds(skeleton, model, nodeWorlds(model), worldOf(skeleton, sampledPose(skeleton, animation, animation.start())));

  std::vector<std::size_t> frames = {0, 1, frameCount / 3, frameCount / 2, frameCount - 2, frameCount - 1};
  for (const std::size_t k : frames) {
    CAPTURE(k);
    const double frame = animation.start() + static_cast<double>(k);
    const std::vector<Trs> trs = animatedTrs(model, input[k]);
    checkWorlds(skeleton, model, nodeWorlds(model, trs), worldOf(skeleton, sampledPose(skeleton, animation, frame)));
  }
}

// Every joint type and motion the export samples: a free root and a free joint mid-chain,
// spherical joints in all six Euler orders, revolute joints about +x, -y, z and an oblique axis,
// a prismatic joint along an oblique axis, a fixed joint, a swing-twist cone and, with `mimic`,
// a revolute and a prismatic joint following others. Most rest rotations are not the identity
// (in several rest orders); one revolute and every other ball joint keep the identity.
Skeleton makeEveryMotionRig(bool mimic) {
  std::vector<JointSpec> specs;
  const auto add = [&](JointSpec s, glm::vec3 restRotation, EulerOrder restOrder = EulerOrder::XYZ) {
    s.offset.rotation = restRotation;
    s.offset.order = restOrder;
    specs.push_back(std::move(s));
    return specs.back().name;
  };
  JointSpec root = test::spec("root", std::nullopt, JointType::Free, {0.1f, 1.0f, -0.2f});
  root.order = EulerOrder::ZXY;
  std::string parent = add(root, {0.3f, -0.2f, 0.5f});
  for (const EulerOrder order : kAllEulerOrders) {
    const int index = static_cast<int>(order);
    JointSpec ball = test::spec("ball_" + std::string(toString(order)), parent, JointType::Spherical, {0.0f, 0.2f, 0.05f});
    ball.order = order;
    const glm::vec3 rest = index % 2 == 1 ? glm::vec3(0.4f, 0.1f, -0.7f) * static_cast<float>(index) : glm::vec3(0.0f);
    parent = add(ball, rest, kAllEulerOrders[static_cast<std::size_t>(5 - index)]);
  }
  JointSpec floating = test::spec("float", parent, JointType::Free, {0.0f, 0.1f, 0.0f});
  floating.order = EulerOrder::YZX;
  parent = add(floating, {-1.2f, 0.4f, 2.0f}, EulerOrder::ZYX);
  const std::string hingeX =
      add(test::withLimit(test::withAxis(test::spec("hinge_x", parent, JointType::Revolute, {0.1f, 0, 0}), {1, 0, 0}), 0,
                          -1.0f, 1.0f),
          {0.0f, 0.6f, 0.0f});
  const std::string hingeY =
      add(test::withAxis(test::spec("hinge_ny", hingeX, JointType::Revolute, {0.1f, 0, 0}), {0, -1, 0}), {0.2f, 0.0f, -0.3f});
  const std::string hingeZ = add(test::spec("hinge_z", hingeY, JointType::Revolute, {0.1f, 0, 0}), {0.0f, 0.0f, 0.0f});
  const std::string oblique = add(
      test::withAxis(test::spec("hinge_oblique", hingeZ, JointType::Revolute, {0.1f, 0, 0}), {1, 2, -0.5f}), {1.0f, -2.0f, 0.5f},
      EulerOrder::YXZ);
  const std::string slide = add(
      test::withAxis(test::spec("slide", oblique, JointType::Prismatic, {0.0f, 0.1f, 0.0f}), {0.3f, -1, 0.2f}), {0.5f, 0.5f, -0.5f});
  add(test::spec("tip", slide, JointType::Fixed, {0.0f, 0.1f, 0.0f}), {0.1f, 0.2f, 0.3f});
  JointSpec cone = test::spec("cone", "float", JointType::Spherical, {0.0f, 0.0f, 0.1f});
  cone.swingTwist = SwingTwistSpec{glm::vec3(0, 0, 1), {0.6f, 0.5f, 0.4f, 0.7f}, -0.5f, 0.4f};
  add(cone, {0.0f, 0.3f, 0.0f});
  if (mimic) {
    JointSpec follower = test::withAxis(test::spec("follower", "float", JointType::Revolute, {0.05f, 0, 0}), {0, 1, 1});
    follower.mimic = MimicSpec{"hinge_oblique", -1.5f, 0.2f};
    add(follower, {0.0f, -0.4f, 0.9f});
    JointSpec slider = test::withAxis(test::spec("slider", "float", JointType::Prismatic, {0, 0, 0.05f}), {1, 0, 0});
    slider.mimic = MimicSpec{"slide", 2.0f, -0.1f};
    add(slider, {0.7f, 0.0f, 0.0f});
  }
  return test::build(specs, mimic ? "every_motion_mimic" : "every_motion");
}

// Frames 2 .. 93.5 at 30 fps: every DOF keyed every 5 frames (cubic) within +-3 rad or +-0.5 m
// (the limited hinge past its limits), hinge_z spinning 0.6 rad a frame through nine turns, the
// ball joints of odd orders and the floating joint slerped.
Animation makeEveryMotionAnimation(const Skeleton& skeleton) {
  std::mt19937 rng(4321);
  Animation animation(skeleton, 30.0, 2.0, 93.5);
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& joint = skeleton.joint(j);
    if (joint.mimic) continue;
    for (int p = 0; p < joint.paramCount(); ++p) {
      const bool angle = joint.paramKind(p) == ParamKind::Angle;
      std::vector<Key> keys;
      if (joint.name == "hinge_z") {
        keys = {Key{2.0, -3.0f, Interpolation::Linear, {}, {}}, Key{97.0, -3.0f + 0.6f * 95.0f, Interpolation::Linear, {}, {}}};
      } else {
        const float range = joint.name == "hinge_x" ? 1.5f : angle ? 3.0f : 0.5f;
        for (double frame = 2.0; frame <= 98.0; frame += 5.0) {
          keys.push_back(Key{frame, std::uniform_real_distribution<float>(-range, range)(rng), Interpolation::Cubic, {}, {}});
        }
      }
      animation.setCurve(joint.firstParam + p, Curve(std::move(keys)));
    }
    const bool slerped = joint.name == "float" || (joint.type == JointType::Spherical && joint.name != "cone" &&
                                                   static_cast<int>(joint.order) % 2 == 1);
    if (slerped) animation.setRotationInterpolation(j, RotationInterpolation::Quaternion);
  }
  return animation;
}

std::uint32_t u32At(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, 4);
  return value;
}

}  // namespace

TEST_CASE("gltf: tinygltf reads the pose back as node world transforms equal to FK (.glb and .gltf)") {
  const struct {
    const char* rig;
    const char* pose;  // nullptr: the default pose
  } kCases[] = {{"human", "walk-contact"}, {"human", "sitting"}, {"human", nullptr}, {"robot_arm", nullptr}};
  for (const auto& row : kCases) {
    CAPTURE(std::string(row.rig));
    CAPTURE(std::string(row.pose ? row.pose : "default"));
    const Skeleton skeleton = loadRig(row.rig);
    const Pose pose = row.pose != nullptr ? loadPose(skeleton, row.pose) : defaultPose(skeleton);
    const std::vector<glm::mat4> expected = worldOf(skeleton, pose);

    const tinygltf::Model glb = readGlb(io::writeGlb(skeleton, pose, nullptr));
    checkWorlds(skeleton, glb, nodeWorlds(glb), expected);

    const test::TempDir dir;
    const auto path = dir / "export.gltf";
    REQUIRE_FALSE(io::saveGltfFile(path, skeleton, pose, nullptr).has_value());
    CHECK(dir.entries() == std::vector<std::string>{"export.bin", "export.gltf"});
    const tinygltf::Model gltf = readGltfFile(path.string());
    checkWorlds(skeleton, gltf, nodeWorlds(gltf), expected);

    // One node per joint plus the mesh node; the scene holds the root joint and the mesh node.
    REQUIRE(glb.nodes.size() == static_cast<std::size_t>(skeleton.jointCount()) + 1);
    REQUIRE(glb.scenes.size() == 1);
    CHECK(glb.defaultScene == 0);
    CHECK(glb.scenes[0].nodes == std::vector<int>{0, skeleton.jointCount()});
    const tinygltf::Node& meshNode = glb.nodes.back();
    CHECK(meshNode.mesh == 0);
    CHECK(meshNode.skin == 0);
    CHECK(meshNode.translation.empty());
    CHECK(meshNode.rotation.empty());
    CHECK(meshNode.matrix.empty());
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      const tinygltf::Node& node = glb.nodes[static_cast<std::size_t>(j)];
      const auto children = skeleton.children(j);
      CHECK(node.children == std::vector<int>(children.begin(), children.end()));
      CHECK(node.scale.empty());
      REQUIRE(node.rotation.size() == 4);
      const double norm = std::sqrt(node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                                    node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3]);
      CHECK(norm == doctest::Approx(1.0).epsilon(1e-6));
    }
  }
}

TEST_CASE("gltf: the skin covers every joint and its inverse bind matrices invert the default pose") {
  for (const char* rig : {"human", "robot_arm"}) {
    CAPTURE(std::string(rig));
    const Skeleton skeleton = loadRig(rig);
    // Exported in another pose: the bind pose must still be the default one.
    Pose pose = defaultPose(skeleton);
    for (float& value : pose.params) value += 0.2f;
    clampToLimits(skeleton, pose);
    const tinygltf::Model model = readGlb(io::writeGlb(skeleton, pose, nullptr));
    REQUIRE(model.skins.size() == 1);
    const tinygltf::Skin& skin = model.skins.front();
    CHECK(skin.skeleton == 0);
    std::vector<int> allJoints(static_cast<std::size_t>(skeleton.jointCount()));
    for (std::size_t j = 0; j < allJoints.size(); ++j) allJoints[j] = static_cast<int>(j);
    CHECK(skin.joints == allJoints);

    const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(skin.inverseBindMatrices)];
    CHECK(accessor.type == TINYGLTF_TYPE_MAT4);
    CHECK(accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
    const std::vector<float> ibm = readAccessor(model, skin.inverseBindMatrices);
    REQUIRE(ibm.size() == 16 * allJoints.size());
    const std::vector<glm::mat4> bind = worldOf(skeleton, defaultPose(skeleton));
    const float tolerance = 1e-5f * std::max(1.0f, rigSize(skeleton));
    for (std::size_t j = 0; j < bind.size(); ++j) {
      CAPTURE(skeleton.joint(static_cast<JointIndex>(j)).name);
      glm::mat4 inverseBind;
      std::memcpy(&inverseBind[0][0], ibm.data() + 16 * j, 16 * sizeof(float));  // column-major both sides
      CHECK(test::maxDifference(inverseBind * bind[j], glm::mat4(1.0f)) <= tolerance);
      // The last row is exactly (0, 0, 0, 1), as the validator wants.
      CHECK(glm::vec4(inverseBind[0][3], inverseBind[1][3], inverseBind[2][3], inverseBind[3][3]) == glm::vec4(0, 0, 0, 1));
    }
  }
}

TEST_CASE("gltf: every proxy box vertex is weighted 1 to its joint and sits on the box's bind-pose corner") {
  for (const char* rig : {"human", "robot_arm"}) {
    CAPTURE(std::string(rig));
    const Skeleton skeleton = loadRig(rig);
    // Exported in a pose: the mesh must still be modelled in the bind (default) pose.
    const Pose pose = std::string(rig) == "human" ? loadPose(skeleton, "walk-contact") : defaultPose(skeleton);
    const tinygltf::Model model = readGlb(io::writeGlb(skeleton, pose, nullptr));
    const tinygltf::Mesh* mesh = proxyMesh(model);
    REQUIRE(mesh != nullptr);
    REQUIRE(mesh->primitives.size() == 1);
    const tinygltf::Primitive& primitive = mesh->primitives.front();
    CHECK(primitive.mode == TINYGLTF_MODE_TRIANGLES);
    CHECK(primitive.material == 0);
    const std::vector<float> positions = readAccessor(model, primitive.attributes.at("POSITION"));
    const std::vector<float> normals = readAccessor(model, primitive.attributes.at("NORMAL"));
    const std::vector<float> joints = readAccessor(model, primitive.attributes.at("JOINTS_0"));
    const std::vector<float> weights = readAccessor(model, primitive.attributes.at("WEIGHTS_0"));
    const std::vector<float> indices = readAccessor(model, primitive.indices);
    CHECK(model.accessors[static_cast<std::size_t>(primitive.attributes.at("JOINTS_0"))].componentType ==
          TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);

    // The joints with a box, in skeleton order, 24 vertices and 36 indices each.
    std::vector<JointIndex> boxed;
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      const glm::vec3 size = skeleton.joint(j).proxy.size;
      if (size.x > 0 && size.y > 0 && size.z > 0) boxed.push_back(j);
    }
    REQUIRE_FALSE(boxed.empty());
    const std::size_t vertexCount = 24 * boxed.size();
    REQUIRE(positions.size() == 3 * vertexCount);
    REQUIRE(normals.size() == 3 * vertexCount);
    REQUIRE(joints.size() == 4 * vertexCount);
    REQUIRE(weights.size() == 4 * vertexCount);
    REQUIRE(indices.size() == 36 * boxed.size());

    const std::vector<glm::mat4> bind = worldOf(skeleton, defaultPose(skeleton));
    const float tolerance = 1e-5f * rigSize(skeleton);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (std::size_t b = 0; b < boxed.size(); ++b) {
      const JointIndex j = boxed[b];
      CAPTURE(skeleton.joint(j).name);
      const ProxyBox& box = skeleton.joint(j).proxy;
      const glm::mat4 worldFromBox = bind[static_cast<std::size_t>(j)] * toMat4(box.jointFromBox());
      const glm::vec3 centre = glm::vec3(worldFromBox[3]);
      std::array<int, 8> cornerHits{};
      for (std::size_t v = 24 * b; v < 24 * (b + 1); ++v) {
        CHECK(joints[4 * v] == static_cast<float>(j));
        CHECK(weights[4 * v] == 1.0f);
        for (int s = 1; s < 4; ++s) {
          CHECK(weights[4 * v + static_cast<std::size_t>(s)] == 0.0f);
          CHECK(joints[4 * v + static_cast<std::size_t>(s)] == 0.0f);
        }
        const glm::vec3 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        // Which corner: the signs of the point in the box's frame; it must be that corner exactly.
        const glm::vec3 inBox = glm::vec3(glm::inverse(worldFromBox) * glm::vec4(p, 1.0f));
        const glm::vec3 signs(inBox.x > 0 ? 1 : -1, inBox.y > 0 ? 1 : -1, inBox.z > 0 ? 1 : -1);
        const glm::vec3 corner = glm::vec3(worldFromBox * glm::vec4(signs * box.size * 0.5f, 1.0f));
        CHECK(test::maxDifference(p, corner) <= tolerance);
        ++cornerHits[static_cast<std::size_t>((signs.x > 0) + 2 * (signs.y > 0) + 4 * (signs.z > 0))];
        // Flat normals: unit, pointing out of the box through the vertex's face.
        const glm::vec3 n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
        CHECK(glm::length(n) == doctest::Approx(1.0f).epsilon(1e-5));
        CHECK(glm::dot(n, p - centre) > 0.0f);
      }
      // Each corner is shared by three faces.
      for (const int hits : cornerHits) CHECK(hits == 3);
      // Triangles wind counter-clockwise seen from outside, and stay within the box's vertices.
      for (std::size_t t = 12 * b; t < 12 * (b + 1); ++t) {
        std::array<glm::vec3, 3> corners;
        for (std::size_t c = 0; c < 3; ++c) {
          const auto v = static_cast<std::size_t>(indices[3 * t + c]);
          REQUIRE(v >= 24 * b);
          REQUIRE(v < 24 * (b + 1));
          corners[c] = glm::vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        }
        const glm::vec3 faceNormal = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
        CHECK(glm::dot(faceNormal, (corners[0] + corners[1] + corners[2]) / 3.0f - centre) > 0.0f);
      }
    }
    // POSITION carries its exact bounds.
    const tinygltf::Accessor& positionAccessor = model.accessors[static_cast<std::size_t>(primitive.attributes.at("POSITION"))];
    REQUIRE(positionAccessor.minValues.size() == 3);
    REQUIRE(positionAccessor.maxValues.size() == 3);
    for (int c = 0; c < 3; ++c) {
      CHECK(positionAccessor.minValues[static_cast<std::size_t>(c)] == static_cast<double>(lo[c]));
      CHECK(positionAccessor.maxValues[static_cast<std::size_t>(c)] == static_cast<double>(hi[c]));
    }
  }
}

TEST_CASE("gltf: the wave animation sampled per frame gives FK's world transforms at each frame time") {
  const Skeleton skeleton = loadRig("human");
  const Animation animation = loadWave(skeleton);
  const tinygltf::Model glb = readGlb(io::writeGlb(skeleton, defaultPose(skeleton), &animation));
  checkAnimation(skeleton, animation, glb);
  // Channels only for the animated joints: one rotation channel each for the wave's joints.
  for (const tinygltf::AnimationChannel& channel : glb.animations.front().channels) {
    const JointIndex joint = channel.target_node;
    bool animated = false;
    for (int p = 0; p < skeleton.joint(joint).paramCount(); ++p)
      animated = animated || animation.channelOf(skeleton.joint(joint).firstParam + p) >= 0;
    CHECK_MESSAGE(animated, skeleton.joint(joint).name);
  }

  const test::TempDir dir;
  REQUIRE_FALSE(io::saveGltfFile(dir / "wave.gltf", skeleton, defaultPose(skeleton), &animation).has_value());
  checkAnimation(skeleton, animation, readGltfFile((dir / "wave.gltf").string()));
}

TEST_CASE("gltf: every DOF keyed, quaternion joints, a start above 0 and a fractional end") {
  for (const bool quaternion : {false, true}) {
    CAPTURE(quaternion);
    for (const char* rig : {"human", "robot_arm"}) {
      CAPTURE(std::string(rig));
      const Skeleton skeleton = loadRig(rig);
      const Animation animation = makeKeyedAnimation(skeleton, 24.0, 7.0, 47.5, quaternion);
      const tinygltf::Model model = readGlb(io::writeGlb(skeleton, defaultPose(skeleton), &animation));
      checkAnimation(skeleton, animation, model);
      // Every moving joint has its channels: rotation for revolute, spherical and free joints,
      // translation for prismatic and free ones.
      std::size_t expected = 0;
      for (const JointDesc& joint : skeleton.joints()) {
        if (joint.type == JointType::Revolute || joint.type == JointType::Spherical) expected += 1;
        if (joint.type == JointType::Prismatic) expected += 1;
        if (joint.type == JointType::Free) expected += 2;
      }
      CHECK(model.animations.front().channels.size() == expected);
    }
  }
}

TEST_CASE("gltf: sampled frames are clamped to the limits, as the editor shows them") {
  const Skeleton skeleton = loadRig("robot_arm");
  const JointIndex elbow = *skeleton.findJoint("elbow_pitch");
  const int param = skeleton.joint(elbow).firstParam;
  const float max = skeleton.joint(elbow).limits[0].max;
  Animation animation(skeleton, 10.0, 0.0, 4.0);
  animation.setCurve(param, Curve({Key{0.0, 0.0f, Interpolation::Linear, {}, {}},
                                   Key{4.0, max + 1.0f, Interpolation::Linear, {}, {}}}));
  const tinygltf::Model model = readGlb(io::writeGlb(skeleton, defaultPose(skeleton), &animation));
  checkAnimation(skeleton, animation, model);
  // The last frame is past the limit: the export holds the limit, not the curve's value.
  const std::vector<Trs> last = animatedTrs(model, 0.4f);
  const glm::quat expected = glm::quat_cast(glm::mat3(worldOf(skeleton, sampledPose(skeleton, animation, 4.0))[elbow]));
  const glm::quat unclamped = glm::quat_cast(glm::mat3(worldOf(skeleton, samplePose(skeleton, animation, 4.0))[elbow]));
  const glm::quat exported =
      glm::quat_cast(glm::mat3(nodeWorlds(model, last)[static_cast<std::size_t>(elbow)]));
  CHECK(std::abs(glm::dot(exported, expected)) == doctest::Approx(1.0f).epsilon(1e-6));
  CHECK(std::abs(glm::dot(exported, unclamped)) < 0.99f);
}

TEST_CASE("gltf: each sampled rotation is FK's local rotation through quat_cast, in one hemisphere; translations exact") {
  // The samples are written from the pose's values without FK's matrices (LocalTracks); here
  // they are compared, frame by frame and component by component, with glm::quat_cast of
  // computeForwardKinematics's local matrix of the same sampled, clamped pose, its sign chosen as
  // glTF players read a LINEAR rotation track: the first sample with w >= 0 (nearest the
  // identity), each next one in the hemisphere of the one before. 1e-6: both are float
  // computations of the same unit quaternion (a few 1e-7 apart); the sign must be the same.
  for (const bool mimic : {false, true}) {
    CAPTURE(mimic);
    const Skeleton skeleton = makeEveryMotionRig(mimic);
    const Animation animation = makeEveryMotionAnimation(skeleton);
    const test::TempDir dir;
    REQUIRE_FALSE(io::saveGltfFile(dir / "clip.gltf", skeleton, defaultPose(skeleton), &animation).has_value());
    for (const bool glb : {true, false}) {
      CAPTURE(glb);
      const tinygltf::Model model =
          glb ? readGlb(io::writeGlb(skeleton, defaultPose(skeleton), &animation)) : readGltfFile((dir / "clip.gltf").string());
      REQUIRE(model.animations.size() == 1);
      const tinygltf::Animation& clip = model.animations.front();
      const std::size_t frameCount = 92;  // frames 2 .. 93
      // channel -> its samples
      std::map<std::pair<int, std::string>, std::vector<float>> outputs;
      for (const tinygltf::AnimationChannel& channel : clip.channels) {
        outputs[{channel.target_node, channel.target_path}] =
            readAccessor(model, clip.samplers[static_cast<std::size_t>(channel.sampler)].output);
      }
      // Every moving joint's channels (mimic joints follow moving leaders), and no others.
      std::size_t expectedChannels = 0;
      for (const JointDesc& joint : skeleton.joints()) {
        const bool turns = joint.type == JointType::Revolute || joint.type == JointType::Spherical || joint.type == JointType::Free;
        const bool slides = joint.type == JointType::Prismatic || joint.type == JointType::Free;
        const int node = *skeleton.findJoint(joint.name);
        CAPTURE(joint.name);
        CHECK(outputs.count({node, "rotation"}) == (turns ? 1u : 0u));
        CHECK(outputs.count({node, "translation"}) == (slides ? 1u : 0u));
        expectedChannels += (turns ? 1 : 0) + (slides ? 1 : 0);
      }
      CHECK(clip.channels.size() == expectedChannels);
      for (const auto& [key, samples] : outputs) {
        CHECK(samples.size() == frameCount * (key.second == "rotation" ? 4u : 3u));
      }

      std::map<int, glm::quat> previous;
      float worst = 0.0f;
      FkBuffers fk(skeleton);
      for (std::size_t k = 0; k < frameCount; ++k) {
        const Pose pose = sampledPose(skeleton, animation, 2.0 + static_cast<double>(k));
        computeForwardKinematics(skeleton, pose, fk);
        for (const auto& [key, samples] : outputs) {
          const auto [node, path] = key;
          const glm::mat4& local = fk.local[static_cast<std::size_t>(node)];
          CAPTURE(skeleton.joint(node).name);
          CAPTURE(k);
          if (path == "translation") {
            const glm::vec3 written(samples[3 * k], samples[3 * k + 1], samples[3 * k + 2]);
            CHECK(written.x == local[3].x);
            CHECK(written.y == local[3].y);
            CHECK(written.z == local[3].z);
            continue;
          }
          glm::quat expected = glm::quat_cast(glm::mat3(local));
          const glm::quat before = previous.count(node) != 0 ? previous[node] : glm::quat(1, 0, 0, 0);
          // The clip never turns a joint by about 180 degrees between frames, where rounding could
          // pick either sign.
          REQUIRE(std::abs(glm::dot(expected, before)) > 1e-3f);
          if (glm::dot(expected, before) < 0.0f) expected = -expected;
          previous[node] = expected;
          const glm::quat written(samples[4 * k + 3], samples[4 * k], samples[4 * k + 1], samples[4 * k + 2]);
          const float difference = std::max({std::abs(written.x - expected.x), std::abs(written.y - expected.y),
                                             std::abs(written.z - expected.z), std::abs(written.w - expected.w)});
          worst = std::max(worst, difference);
          CHECK(difference <= 1e-6f);
        }
      }
      MESSAGE("largest rotation component difference: " << worst);
    }
  }
}

TEST_CASE("gltf: more than 256 joints bind with unsigned short joint indices") {
  Skeleton skeleton = [] {
    std::vector<JointSpec> specs;
    for (int i = 0; i < 300; ++i) {
      JointSpec s = test::spec("j" + std::to_string(i), i > 0 ? std::optional<std::string>("j" + std::to_string(i - 1)) : std::nullopt,
                               JointType::Revolute, i > 0 ? glm::vec3(0.0f, 0.01f, 0.0f) : glm::vec3(0.0f));
      s.proxy = ProxyBox{{0, 0.005f, 0}, {0.004f, 0.01f, 0.004f}, {0, 0, 0}};
      specs.push_back(s);
    }
    return test::build(specs, "long");
  }();
  Pose pose = defaultPose(skeleton);
  for (std::size_t i = 0; i < pose.params.size(); ++i) pose.params[i] = 0.01f * static_cast<float>(i % 7);
  const tinygltf::Model model = readGlb(io::writeGlb(skeleton, pose, nullptr));
  checkWorlds(skeleton, model, nodeWorlds(model), worldOf(skeleton, pose));
  const tinygltf::Primitive& primitive = model.meshes.at(0).primitives.at(0);
  CHECK(model.accessors[static_cast<std::size_t>(primitive.attributes.at("JOINTS_0"))].componentType ==
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const std::vector<float> joints = readAccessor(model, primitive.attributes.at("JOINTS_0"));
  REQUIRE(joints.size() == 4 * 24 * 300);
  CHECK(joints[4 * 24 * 299] == 299.0f);
}

TEST_CASE("gltf: the GLB container has the header, chunk order and padding the spec asks for") {
  const Skeleton skeleton = loadRig("robot_arm");
  const std::string glb = io::writeGlb(skeleton, defaultPose(skeleton), nullptr);
  REQUIRE(glb.size() >= 28);
  CHECK(u32At(glb, 0) == 0x46546C67u);  // "glTF"
  CHECK(u32At(glb, 4) == 2u);
  CHECK(u32At(glb, 8) == glb.size());
  const std::uint32_t jsonLength = u32At(glb, 12);
  CHECK(u32At(glb, 16) == 0x4E4F534Au);  // "JSON"
  CHECK(jsonLength % 4 == 0);
  REQUIRE(20 + jsonLength + 8 <= glb.size());
  const std::string json = glb.substr(20, jsonLength);
  CHECK(json.find_last_not_of(' ') >= json.size() - 4);  // at most 3 spaces of padding
  const std::uint32_t binLength = u32At(glb, 20 + jsonLength);
  CHECK(u32At(glb, 24 + jsonLength) == 0x004E4942u);  // "BIN\0"
  CHECK(binLength % 4 == 0);
  CHECK(28 + jsonLength + binLength == glb.size());

  // The buffer has no URI and a byteLength within 3 bytes of the chunk.
  const tinygltf::Model model = readGlb(glb);
  REQUIRE(model.buffers.size() == 1);
  CHECK(model.buffers[0].uri.empty());
  CHECK(model.buffers[0].data.size() <= binLength);
  CHECK(binLength - model.buffers[0].data.size() < 4);
  // Every accessor starts on a multiple of its component size.
  for (const tinygltf::Accessor& accessor : model.accessors) {
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
    CHECK((view.byteOffset + accessor.byteOffset) %
              static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType))) ==
          0);
  }
}

TEST_CASE("gltf: a .gltf names its buffer <stem>.bin by a relative, percent-encoded URI") {
  const Skeleton skeleton = loadRig("robot_arm");
  const test::TempDir dir;
  const auto path = dir / "arm pose #1.gltf";
  REQUIRE_FALSE(io::saveGltfFile(path, skeleton, defaultPose(skeleton), nullptr).has_value());
  CHECK(dir.entries() == std::vector<std::string>{"arm pose #1.bin", "arm pose #1.gltf"});
  const tinygltf::Model model = readGltfFile(path.string());
  REQUIRE(model.buffers.size() == 1);
  CHECK(model.buffers[0].uri == "arm%20pose%20%231.bin");
  const auto bin = io::readTextFile(dir / "arm pose #1.bin");
  REQUIRE(bin.ok());
  CHECK(model.buffers[0].data.size() == bin.value().size());

  // An upper-case .GLB is one binary file too.
  REQUIRE_FALSE(io::saveGltfFile(dir / "ARM.GLB", skeleton, defaultPose(skeleton), nullptr).has_value());
  const auto glb = io::readTextFile(dir / "ARM.GLB");
  REQUIRE(glb.ok());
  CHECK(glb.value().substr(0, 4) == "glTF");
  CHECK(io::percentEncodeUri("a-b_c.d~e/f") == "a-b_c.d~e%2Ff");
}

TEST_CASE("gltf: saving reports unwritable files by name, and wrong shapes are caller bugs") {
  const Skeleton skeleton = loadRig("robot_arm");
  const test::TempDir dir;
  const std::string missing = (dir.path() / "no" / "such" / "dir" / "out.glb").string();
  const auto glbError = io::saveGltfFile(missing, skeleton, defaultPose(skeleton), nullptr);
  REQUIRE(glbError.has_value());
  CHECK(glbError->starts_with(missing + ": cannot write: "));
  const std::string missingGltf = (dir.path() / "no" / "out.gltf").string();
  const auto gltfError = io::saveGltfFile(missingGltf, skeleton, defaultPose(skeleton), nullptr);
  REQUIRE(gltfError.has_value());
  CHECK(gltfError->starts_with((dir.path() / "no" / "out.bin").string() + ": cannot write: "));
  const auto clash = io::saveGltfFile(dir / "out.bin", skeleton, defaultPose(skeleton), nullptr);
  REQUIRE(clash.has_value());
  CHECK(*clash == (dir / "out.bin").string() + ": cannot write: the glTF JSON and its buffer would both be out.bin");
  CHECK(dir.entries().empty());

  const Skeleton human = loadRig("human");
  CHECK_THROWS_WITH_AS(io::writeGlb(skeleton, defaultPose(human), nullptr),
                       ("writeGlb: pose has " + std::to_string(human.paramCount()) + " values, skeleton has " +
                        std::to_string(skeleton.paramCount()) + " parameters")
                           .c_str(),
                       std::invalid_argument);
  const Animation wave = loadWave(human);
  CHECK_THROWS_AS(io::saveGltfFile(dir / "x.glb", skeleton, defaultPose(skeleton), &wave), std::invalid_argument);
}
