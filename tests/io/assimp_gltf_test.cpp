// glTF export through an independent reader, Debian's Assimp (libassimp-dev): the .glb and .gltf
// load, their node trees give FK's world transforms for the pose, the proxy mesh's bones bind
// with the inverse bind pose and weight 1, and the animation's keys give FK's world transforms at
// each frame. Tolerance: 1e-5 of the rig's size, as in gltf_export_test.cpp.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <assimp/cimport.h>
#include <assimp/scene.h>
#include <doctest/doctest.h>
#include <glm/mat4x4.hpp>

#include "posekit/animation/animation.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/anim_json.hpp"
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

float rigSize(const Skeleton& skeleton) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::mat4& world : worldOf(skeleton, defaultPose(skeleton))) {
    lo = glm::min(lo, glm::vec3(world[3]));
    hi = glm::max(hi, glm::vec3(world[3]));
  }
  return std::max(glm::length(hi - lo), 0.01f);
}

// aiMatrix4x4 stores rows (a1 a2 a3 a4 is the first row, translation in a4 b4 c4) and, like glm
// and posekit, multiplies column vectors; glm stores columns. So glm[column][row] = ai[row][column].
glm::mat4 toGlm(const aiMatrix4x4& m) {
  glm::mat4 out;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) out[static_cast<int>(c)][static_cast<int>(r)] = m[r][c];
  return out;
}

// Owns an imported scene.
struct Imported {
  const aiScene* scene = nullptr;
  ~Imported() { aiReleaseImport(scene); }
};

// Every named node's world transform, `localOf` giving each node's local transform.
template <class LocalOf>
void collectWorlds(const aiNode* node, const glm::mat4& parentWorld, LocalOf&& localOf,
                   std::map<std::string, glm::mat4>& out) {
  const glm::mat4 world = parentWorld * localOf(node);
  out[node->mName.C_Str()] = world;
  for (unsigned i = 0; i < node->mNumChildren; ++i) collectWorlds(node->mChildren[i], world, localOf, out);
}

std::map<std::string, glm::mat4> nodeWorlds(const aiScene* scene) {
  std::map<std::string, glm::mat4> worlds;
  collectWorlds(scene->mRootNode, glm::mat4(1.0f), [](const aiNode* n) { return toGlm(n->mTransformation); }, worlds);
  return worlds;
}

void checkJointWorlds(const Skeleton& skeleton, const std::map<std::string, glm::mat4>& worlds,
                      const std::vector<glm::mat4>& expected) {
  const float tolerance = 1e-5f * rigSize(skeleton);
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const std::string& name = skeleton.joint(j).name;
    CAPTURE(name);
    const auto found = worlds.find(name);
    REQUIRE(found != worlds.end());
    CHECK(test::maxDifference(found->second, expected[static_cast<std::size_t>(j)]) <= tolerance);
  }
}

// The one mesh's bones: named after joints, offset = inverse bind (default pose) world, each
// vertex weighted 1 by exactly one bone.
void checkBones(const Skeleton& skeleton, const aiScene* scene) {
  REQUIRE(scene->mNumMeshes == 1);
  const aiMesh* mesh = scene->mMeshes[0];
  REQUIRE(mesh->HasBones());
  const std::vector<glm::mat4> bind = worldOf(skeleton, defaultPose(skeleton));
  const float tolerance = 1e-5f * std::max(1.0f, rigSize(skeleton));
  std::vector<float> weightSum(mesh->mNumVertices, 0.0f);
  std::vector<int> weightCount(mesh->mNumVertices, 0);
  for (unsigned b = 0; b < mesh->mNumBones; ++b) {
    const aiBone* bone = mesh->mBones[b];
    CAPTURE(bone->mName.C_Str());
    const auto joint = skeleton.findJoint(bone->mName.C_Str());
    REQUIRE(joint.has_value());
    CHECK(test::maxDifference(toGlm(bone->mOffsetMatrix) * bind[static_cast<std::size_t>(*joint)], glm::mat4(1.0f)) <=
          tolerance);
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const aiVertexWeight& weight = bone->mWeights[w];
      REQUIRE(weight.mVertexId < mesh->mNumVertices);
      if (weight.mWeight == 0.0f) continue;
      CHECK(weight.mWeight == 1.0f);
      weightSum[weight.mVertexId] += weight.mWeight;
      ++weightCount[weight.mVertexId];
    }
  }
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    CAPTURE(v);
    CHECK(weightCount[v] == 1);
    CHECK(weightSum[v] == 1.0f);
  }
}

std::string exportGlb(const Skeleton& skeleton, const Pose& pose, const Animation* animation) {
  return io::writeGlb(skeleton, pose, animation);
}

}  // namespace

TEST_CASE("gltf (assimp): the .glb and .gltf load and their node trees give FK's world transforms") {
  const struct {
    const char* rig;
    const char* pose;
  } kCases[] = {{"human", "walk-contact"}, {"human", "reaching"}, {"robot_arm", nullptr}};
  for (const auto& row : kCases) {
    CAPTURE(std::string(row.rig));
    const Skeleton skeleton = loadRig(row.rig);
    Pose pose = defaultPose(skeleton);
    if (row.pose != nullptr) {
      auto loaded = io::loadPoseFile(kAssets + "/poses/" + row.pose + ".json", skeleton);
      REQUIRE(loaded.ok());
      pose = loaded.value();
    } else {
      for (std::size_t i = 0; i < pose.params.size(); ++i) pose.params[i] = 0.3f - 0.1f * static_cast<float>(i % 5);
      clampToLimits(skeleton, pose);
    }
    const std::vector<glm::mat4> expected = worldOf(skeleton, pose);

    const std::string glb = exportGlb(skeleton, pose, nullptr);
    Imported fromGlb{aiImportFileFromMemory(glb.data(), static_cast<unsigned>(glb.size()), 0, "glb")};
    REQUIRE_MESSAGE(fromGlb.scene != nullptr, aiGetErrorString());
    checkJointWorlds(skeleton, nodeWorlds(fromGlb.scene), expected);
    checkBones(skeleton, fromGlb.scene);

    const test::TempDir dir;
    const auto path = dir / "export.gltf";
    REQUIRE_FALSE(io::saveGltfFile(path, skeleton, pose, nullptr).has_value());
    Imported fromGltf{aiImportFile(path.string().c_str(), 0)};
    REQUIRE_MESSAGE(fromGltf.scene != nullptr, aiGetErrorString());
    checkJointWorlds(skeleton, nodeWorlds(fromGltf.scene), expected);
    checkBones(skeleton, fromGltf.scene);
  }
}

TEST_CASE("gltf (assimp): the wave animation's keys give FK's world transforms at every frame") {
  const Skeleton skeleton = loadRig("human");
  auto loaded = io::loadAnimationFile(kAssets + "/anims/wave.json", skeleton);
  REQUIRE(loaded.ok());
  const Animation& animation = loaded.value();
  const std::string glb = exportGlb(skeleton, defaultPose(skeleton), &animation);
  Imported imported{aiImportFileFromMemory(glb.data(), static_cast<unsigned>(glb.size()), 0, "glb")};
  REQUIRE_MESSAGE(imported.scene != nullptr, aiGetErrorString());
  const aiScene* scene = imported.scene;
  REQUIRE(scene->mNumAnimations == 1);
  const aiAnimation* track = scene->mAnimations[0];
  REQUIRE(track->mNumChannels > 0);
  REQUIRE(track->mTicksPerSecond > 0);

  std::map<std::string, const aiNodeAnim*> channelOf;
  const auto frameCount = static_cast<unsigned>(std::floor(animation.end() - animation.start())) + 1;
  for (unsigned c = 0; c < track->mNumChannels; ++c) {
    const aiNodeAnim* channel = track->mChannels[c];
    CAPTURE(channel->mNodeName.C_Str());
    REQUIRE(skeleton.findJoint(channel->mNodeName.C_Str()).has_value());
    REQUIRE(channel->mNumRotationKeys == frameCount);
    for (unsigned k = 0; k < frameCount; ++k) {
      CHECK(channel->mRotationKeys[k].mTime / track->mTicksPerSecond ==
            doctest::Approx(static_cast<double>(k) / animation.fps()).epsilon(1e-5));
    }
    channelOf[channel->mNodeName.C_Str()] = channel;
  }

  for (const unsigned k : {0u, 5u, 12u, 20u, frameCount - 1}) {
    CAPTURE(k);
    // A node's local transform at key k: its keyed rotation (and translation, when keyed), the
    // rest of its static transform otherwise.
    const auto localAt = [&](const aiNode* node) {
      const auto found = channelOf.find(node->mName.C_Str());
      if (found == channelOf.end()) return toGlm(node->mTransformation);
      const aiNodeAnim* channel = found->second;
      aiVector3D scaling, position;
      aiQuaternion rotation;
      node->mTransformation.Decompose(scaling, rotation, position);
      if (channel->mNumRotationKeys == frameCount) rotation = channel->mRotationKeys[k].mValue;
      if (channel->mNumPositionKeys == frameCount) position = channel->mPositionKeys[k].mValue;
      return toGlm(aiMatrix4x4(aiVector3D(1, 1, 1), rotation, position));
    };
    std::map<std::string, glm::mat4> worlds;
    collectWorlds(scene->mRootNode, glm::mat4(1.0f), localAt, worlds);
    checkJointWorlds(skeleton, worlds, worldOf(skeleton, sampledPose(skeleton, animation, animation.start() + k)));
  }
}
