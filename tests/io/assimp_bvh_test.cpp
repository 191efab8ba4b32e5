// BVH export read by an independent reader, Assimp (Debian's libassimp 5.2): every joint's world
// position, computed from Assimp's node tree and animation keys, matches our FK in every frame checked.
//
// What Assimp 5.2's BVH loader (code/AssetLib/BVH/BVHLoader.cpp) makes of a file, and so what this
// test evaluates:
//   - one aiNode per ROOT/JOINT, named as in the file, mTransformation = Translate(OFFSET);
//   - an End Site is a child node "EndSite_<parent>" with its OFFSET, and no animation channel;
//   - one aiNodeAnim per joint, with one key per frame at mTime = frame: the rotation key is the
//     rotation channels multiplied in listing order (R = R1 * R2 * R3); the position key is the
//     position channels' values, replacing OFFSET, but only for a joint with exactly 6 channels;
//     any other joint gets one position key, its OFFSET, so its position channels are ignored;
//   - an animated node's local transform is Translate(position key) * Rotate(rotation key), which
//     replaces mTransformation; nodes without a channel keep mTransformation.
// aiMatrix4x4 is row-major with column vectors (a4, b4, c4 is the translation); aiQuaternion is
// (w, x, y, z); we go through aiQuaternion::GetMatrix to stay clear of component orders.

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <assimp/cimport.h>
#include <assimp/scene.h>
#include <doctest/doctest.h>
#include <glm/mat4x4.hpp>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/bvh.hpp"
#include "posekit/io/rig_json.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

struct SceneDeleter {
  void operator()(const aiScene* scene) const { aiReleaseImport(scene); }
};
using ScenePtr = std::unique_ptr<const aiScene, SceneDeleter>;

ScenePtr importBvh(const std::string& text) {
  ScenePtr scene(aiImportFileFromMemory(text.data(), static_cast<unsigned>(text.size()), 0, "bvh"));
  if (!scene) FAIL("Assimp refused our BVH: " << aiGetErrorString());
  return scene;
}

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  glm::dmat4 out(1.0);
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) out[c][r] = m[r][c];  // aiMatrix4x4[row][column]
  return out;
}

glm::dmat4 toGlm(const aiMatrix3x3& m) {
  glm::dmat4 out(1.0);
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c) out[c][r] = m[r][c];
  return out;
}

// The key for `frame`: the one at that time, or the only key of a constant track.
template <typename Key>
const Key& keyAt(const Key* keys, unsigned count, double frame, const char* node) {
  if (count == 1) return keys[0];
  for (unsigned k = 0; k < count; ++k) {
    if (keys[k].mTime == frame) return keys[k];
  }
  FAIL("node " << node << " has " << count << " keys, none at frame " << frame);
  return keys[0];
}

// World transforms of every Assimp node at `frame`, by node name.
std::map<std::string, glm::dmat4> assimpWorld(const aiScene& scene, double frame) {
  REQUIRE(scene.mNumAnimations == 1);
  const aiAnimation& animation = *scene.mAnimations[0];
  std::map<std::string, const aiNodeAnim*> channelOf;
  for (unsigned c = 0; c < animation.mNumChannels; ++c) channelOf[animation.mChannels[c]->mNodeName.C_Str()] = animation.mChannels[c];

  std::map<std::string, glm::dmat4> world;
  struct Item {
    const aiNode* node;
    glm::dmat4 parentWorld;
  };
  std::vector<Item> todo{{scene.mRootNode, glm::dmat4(1.0)}};
  while (!todo.empty()) {
    const Item item = todo.back();
    todo.pop_back();
    const std::string name = item.node->mName.C_Str();
    glm::dmat4 local = toGlm(item.node->mTransformation);
    if (const auto it = channelOf.find(name); it != channelOf.end()) {
      const aiNodeAnim& track = *it->second;
      const aiVector3D& p = keyAt(track.mPositionKeys, track.mNumPositionKeys, frame, name.c_str()).mValue;
      const aiQuaternion& q = keyAt(track.mRotationKeys, track.mNumRotationKeys, frame, name.c_str()).mValue;
      local = toGlm(q.GetMatrix());
      local[3] = glm::dvec4(p.x, p.y, p.z, 1.0);
    }
    const glm::dmat4 w = item.parentWorld * local;
    REQUIRE_MESSAGE(world.emplace(name, w).second, "two Assimp nodes named " << name);
    for (unsigned c = 0; c < item.node->mNumChildren; ++c) todo.push_back({item.node->mChildren[c], w});
  }
  return world;
}

// The Assimp node for one of our joints: its BVH name, or for a joint the writer turns into an
// End Site (a fixed leaf named "<parent>_end"), "EndSite_<parent>".
std::string assimpName(const Skeleton& skeleton, JointIndex i, const std::string& bvhText) {
  const JointDesc& joint = skeleton.joint(i);
  const bool written = bvhText.find("JOINT " + joint.name + "\n") != std::string::npos ||
                       bvhText.find("ROOT " + joint.name + "\n") != std::string::npos;
  return written ? joint.name : "EndSite_" + skeleton.joint(joint.parent).name;
}

double rigSize(const Skeleton& skeleton) {
  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, defaultPose(skeleton).params, fk);
  double size = 1e-3;
  for (const glm::mat4& m : fk.world) size = std::max({size, std::abs(double(m[3].x)), std::abs(double(m[3].y)), std::abs(double(m[3].z))});
  return size;
}

Animation randomKeys(const Skeleton& skeleton, int frames, double fps, unsigned seed) {
  std::mt19937 rng(seed);
  Animation animation(skeleton, fps, 0.0, frames - 1);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const auto [lo, hi] = test::randomKeyRange(skeleton, p);
    std::uniform_real_distribution<float> value(lo, hi);
    std::vector<Key> keys;
    for (int f = 0; f < frames; f += 4) keys.push_back(Key{static_cast<double>(f), value(rng), Interpolation::Cubic, {}, {}});
    animation.setCurve(p, Curve(std::move(keys)));
  }
  return animation;
}

// Exports `anim`, imports it with Assimp and compares world positions frame by frame; joints in
// `skip` (and their descendants) are left out. Returns how many positions were compared.
int compareWithAssimp(const Skeleton& skeleton, const Animation& animation, const std::vector<std::string>& skip = {}) {
  const std::string text = io::writeBvh(skeleton, animation);
  const ScenePtr scene = importBvh(text);
  const int frames = static_cast<int>(std::floor(animation.end() - animation.start())) + 1;
  REQUIRE(scene->mAnimations[0]->mDuration == doctest::Approx(frames - 1));
  REQUIRE(scene->mAnimations[0]->mTicksPerSecond == doctest::Approx(animation.fps()).epsilon(1e-6));

  std::vector<bool> skipped(static_cast<std::size_t>(skeleton.jointCount()), false);
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    bool out = std::find(skip.begin(), skip.end(), joint.name) != skip.end();
    if (joint.parent != kNoParent && skipped[static_cast<std::size_t>(joint.parent)]) out = true;
    skipped[static_cast<std::size_t>(i)] = out;
  }

  const double tolerance = 1e-4 * rigSize(skeleton);
  FkBuffers fk(skeleton);
  int compared = 0;
  for (int f = 0; f < frames; f += std::max(1, frames / 12)) {
    const Pose pose = samplePose(skeleton, animation, animation.start() + f);
    computeForwardKinematics(skeleton, pose.params, fk);
    const auto world = assimpWorld(*scene, f);
    for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
      if (skipped[static_cast<std::size_t>(i)]) continue;
      const std::string name = assimpName(skeleton, i, text);
      const auto it = world.find(name);
      REQUIRE_MESSAGE(it != world.end(), "Assimp has no node " << name);
      const glm::dvec3 ours(fk.world[static_cast<std::size_t>(i)][3]);
      const glm::dvec3 theirs(it->second[3]);
      const double d = std::max({std::abs(ours.x - theirs.x), std::abs(ours.y - theirs.y), std::abs(ours.z - theirs.z)});
      if (d > tolerance) FAIL_CHECK("frame " << f << " joint " << skeleton.joint(i).name << " off by " << d);
      ++compared;
    }
  }
  return compared;
}

Skeleton loadRig(const char* file) {
  auto rig = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/" + file);
  if (!rig) FAIL(rig.error().toString());
  return std::move(rig).value();
}

}  // namespace

TEST_CASE("assimp bvh: the human rig waving (assets/anims/wave.json) reads back in Assimp at our world positions") {
  const Skeleton skeleton = loadRig("human.json");
  auto animation = io::loadAnimationFile(POSEKIT_SOURCE_DIR "/assets/anims/wave.json", skeleton);
  if (!animation) FAIL(animation.error().toString());
  CHECK(compareWithAssimp(skeleton, animation.value()) > 0);
}

TEST_CASE("assimp bvh: the human rig with every DOF keyed at random reads back in Assimp at our world positions") {
  const Skeleton skeleton = loadRig("human.json");
  for (unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    CHECK(compareWithAssimp(skeleton, randomKeys(skeleton, 30, 24.0, seed)) > 0);
  }
}

TEST_CASE("assimp bvh: the robot arm (rest rotations, off-axis joints) reads back in Assimp at our world positions") {
  const Skeleton skeleton = loadRig("robot_arm.json");
  const Animation animation = randomKeys(skeleton, 30, 30.0, 4u);
  // Assimp takes position channels only from joints with exactly six: the prismatic
  // gripper_slide is written with six (OFFSET 0 0 0, its slide in the positions), so it counts.
  const std::string text = io::writeBvh(skeleton, animation);
  const std::size_t slide = text.find("JOINT gripper_slide\n");
  REQUIRE(slide != std::string::npos);
  CHECK(text.find("CHANNELS 6 Xposition Yposition Zposition", slide) < text.find("JOINT", slide + 1));
  CHECK(compareWithAssimp(skeleton, animation) > 0);
}
