#include "posekit/io/gltf_export.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "export_frames.hpp"
#include "json_support.hpp"
#include "local_tracks.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/file.hpp"

namespace posekit::io {
namespace {

using detail::OrderedJson;

// glTF buffers are little-endian; the floats and integers below are copied as they lie in memory.
static_assert(std::endian::native == std::endian::little, "the glTF writer assumes a little-endian host");

constexpr int kUnsignedByte = 5121;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbBinChunk = 0x004E4942;   // "BIN\0"
// Bytes the animation buffer reserves beyond its data for writeGlb's header and JSON chunk.
constexpr std::size_t kGlbHeadroom = 64 * 1024;

// Numbers people read (node TRS): the shortest decimal that reads back as the float.
double readable(float value) { return detail::shortestForFloat(value); }
// Accessor bounds: the float's exact value, since the validator compares them with the data.
double exact(float value) { return static_cast<double>(value); }

OrderedJson vec3Json(const glm::vec3& v) { return OrderedJson::array({readable(v.x), readable(v.y), readable(v.z)}); }

// The rotation of a rigid 4x4 as a unit quaternion (the nodes' static TRS): Shepperd's method
// (glm's quat_cast, from the largest of w, x, y, z) on FK's orthonormal rotation, in float, unit
// within a few ulp. The animation's samples come from LocalTracks (local_tracks.hpp) instead.
glm::quat rotationOf(const glm::mat4& m) { return glm::quat_cast(glm::mat3(m)); }

OrderedJson quatJson(const glm::quat& q) {
  return OrderedJson::array({readable(q.x), readable(q.y), readable(q.z), readable(q.w)});
}

bool hasRotationMotion(JointType type) {
  switch (type) {
    case JointType::Revolute:
    case JointType::Spherical:
    case JointType::Free: return true;
    case JointType::Fixed:
    case JointType::Prismatic: return false;
  }
  return false;
}

bool hasTranslationMotion(JointType type) {
  switch (type) {
    case JointType::Prismatic:
    case JointType::Free: return true;
    case JointType::Fixed:
    case JointType::Revolute:
    case JointType::Spherical: return false;
  }
  return false;
}

// The binary buffer and the bufferViews and accessors that describe it.
class Buffer {
 public:
  // `length` zeroed bytes at the next 4-byte boundary (every component here is at most 4 bytes
  // and vertex attributes must start on 4), returning their offset.
  std::size_t reserve(std::size_t length) {
    const std::size_t offset = (bytes_.size() + 3) & ~std::size_t{3};
    bytes_.resize(offset + length, '\0');
    return offset;
  }
  template <class T>
  void put(std::size_t offset, const T* values, std::size_t count) {
    std::memcpy(bytes_.data() + offset, values, count * sizeof(T));
  }
  template <class T>
  std::size_t append(const std::vector<T>& values) {
    const std::size_t offset = reserve(values.size() * sizeof(T));
    put(offset, values.data(), values.size());
    return offset;
  }

  // A bufferView over [offset, offset + length); `target` 0 leaves it unset (animation, skin data).
  int addView(std::size_t offset, std::size_t length, int target) {
    OrderedJson view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (target != 0) view["target"] = target;
    views_.push_back(std::move(view));
    return static_cast<int>(views_.size()) - 1;
  }

  // An accessor over a whole view of its own.
  int addAccessor(int view, int componentType, std::size_t count, const char* type, OrderedJson min = nullptr,
                  OrderedJson max = nullptr) {
    OrderedJson accessor = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (!min.is_null()) accessor["min"] = std::move(min);
    if (!max.is_null()) accessor["max"] = std::move(max);
    accessors_.push_back(std::move(accessor));
    return static_cast<int>(accessors_.size()) - 1;
  }

  // reserve + addView + addAccessor for data written later with put().
  std::pair<int, std::size_t> reserveAccessor(int componentType, int componentSize, int components, std::size_t count,
                                              const char* type, int target, OrderedJson min = nullptr,
                                              OrderedJson max = nullptr) {
    const std::size_t length = count * static_cast<std::size_t>(componentSize * components);
    const std::size_t offset = reserve(length);
    const int view = addView(offset, length, target);
    return {addAccessor(view, componentType, count, type, std::move(min), std::move(max)), offset};
  }

  // Room for `more` bytes beyond what is there, so the big animation outputs grow the buffer once.
  void reserveCapacity(std::size_t more) { bytes_.reserve(bytes_.size() + more); }

  std::string& bytes() { return bytes_; }
  OrderedJson views() const { return views_.empty() ? OrderedJson::array() : OrderedJson(views_); }
  OrderedJson accessors() const { return accessors_.empty() ? OrderedJson::array() : OrderedJson(accessors_); }

 private:
  std::string bytes_;
  std::vector<OrderedJson> views_;
  std::vector<OrderedJson> accessors_;
};

// The proxy boxes as one mesh in bind-pose world space, each vertex bound to its joint alone.
// Returns the mesh's JSON, or null when no joint has a box.
OrderedJson addProxyMesh(const Skeleton& skeleton, std::span<const glm::mat4> bindWorld, Buffer& buffer) {
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<JointIndex> vertexJoint;
  std::vector<std::uint32_t> indices;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const ProxyBox& box = skeleton.joint(j).proxy;
    // As the renderer: a box with any edge of zero length draws nothing.
    if (box.size.x <= 0.0f || box.size.y <= 0.0f || box.size.z <= 0.0f) continue;
    const glm::mat4 worldFromBox = bindWorld[static_cast<std::size_t>(j)] * toMat4(box.jointFromBox());
    const glm::vec3 half = box.size * 0.5f;
    for (int axis = 0; axis < 3; ++axis) {
      for (const float sign : {1.0f, -1.0f}) {
        // u x v points out of the face, so (0, 1, 2) and (0, 2, 3) wind counter-clockwise seen
        // from outside.
        int u = (axis + 1) % 3;
        int v = (axis + 2) % 3;
        if (sign < 0.0f) std::swap(u, v);
        glm::vec3 normal(0.0f);
        normal[axis] = sign;
        const glm::vec3 worldNormal = glm::normalize(glm::mat3(worldFromBox) * normal);
        const auto first = static_cast<std::uint32_t>(vertexJoint.size());
        constexpr std::array<std::array<float, 2>, 4> kCorners = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
        for (const auto& corner : kCorners) {
          glm::vec3 local(0.0f);
          local[axis] = sign * half[axis];
          local[u] = corner[0] * half[u];
          local[v] = corner[1] * half[v];
          const glm::vec3 p = glm::vec3(worldFromBox * glm::vec4(local, 1.0f));
          positions.insert(positions.end(), {p.x, p.y, p.z});
          normals.insert(normals.end(), {worldNormal.x, worldNormal.y, worldNormal.z});
          vertexJoint.push_back(j);
        }
        indices.insert(indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
      }
    }
  }
  if (vertexJoint.empty()) return nullptr;
  const std::size_t vertexCount = vertexJoint.size();

  glm::vec3 lo(std::numeric_limits<float>::infinity());
  glm::vec3 hi(-std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < vertexCount; ++i) {
    const glm::vec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  OrderedJson attributes;
  attributes["POSITION"] = buffer.addAccessor(
      buffer.addView(buffer.append(positions), positions.size() * sizeof(float), kArrayBuffer), kFloat, vertexCount,
      "VEC3", OrderedJson::array({exact(lo.x), exact(lo.y), exact(lo.z)}),
      OrderedJson::array({exact(hi.x), exact(hi.y), exact(hi.z)}));
  attributes["NORMAL"] = buffer.addAccessor(
      buffer.addView(buffer.append(normals), normals.size() * sizeof(float), kArrayBuffer), kFloat, vertexCount, "VEC3");

  // Joint slots 1-3 carry weight 0 and so must hold joint 0 (the validator warns otherwise).
  if (skeleton.jointCount() <= 256) {
    std::vector<std::uint8_t> joints(4 * vertexCount, 0);
    for (std::size_t i = 0; i < vertexCount; ++i) joints[4 * i] = static_cast<std::uint8_t>(vertexJoint[i]);
    attributes["JOINTS_0"] = buffer.addAccessor(buffer.addView(buffer.append(joints), joints.size(), kArrayBuffer),
                                                kUnsignedByte, vertexCount, "VEC4");
  } else {
    std::vector<std::uint16_t> joints(4 * vertexCount, 0);
    for (std::size_t i = 0; i < vertexCount; ++i) joints[4 * i] = static_cast<std::uint16_t>(vertexJoint[i]);
    attributes["JOINTS_0"] = buffer.addAccessor(
        buffer.addView(buffer.append(joints), joints.size() * sizeof(std::uint16_t), kArrayBuffer), kUnsignedShort,
        vertexCount, "VEC4");
  }
  std::vector<float> weights(4 * vertexCount, 0.0f);
  for (std::size_t i = 0; i < vertexCount; ++i) weights[4 * i] = 1.0f;
  attributes["WEIGHTS_0"] = buffer.addAccessor(
      buffer.addView(buffer.append(weights), weights.size() * sizeof(float), kArrayBuffer), kFloat, vertexCount, "VEC4");

  int indexAccessor = 0;
  // 65535 is the primitive restart value of unsigned short indices, so it may not be a vertex.
  if (vertexCount <= 65535) {
    const std::vector<std::uint16_t> shortIndices(indices.begin(), indices.end());
    indexAccessor = buffer.addAccessor(
        buffer.addView(buffer.append(shortIndices), shortIndices.size() * sizeof(std::uint16_t), kElementArrayBuffer),
        kUnsignedShort, indices.size(), "SCALAR");
  } else {
    indexAccessor = buffer.addAccessor(
        buffer.addView(buffer.append(indices), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer),
        kUnsignedInt, indices.size(), "SCALAR");
  }
  OrderedJson primitive = {{"attributes", std::move(attributes)}, {"indices", indexAccessor}, {"material", 0},
                           {"mode", kTriangles}};
  return {{"name", "proxy_boxes"}, {"primitives", OrderedJson::array({std::move(primitive)})}};
}

// Samples every frame of `animation` into LINEAR channels. Returns the animation's JSON, or null
// when no joint is animated.
OrderedJson addAnimation(const Skeleton& skeleton, const Animation& animation, Buffer& buffer) {
  struct Track {
    JointIndex joint;
    std::size_t rotationOffset;     // in the buffer; unused without a rotation channel
    std::size_t translationOffset;  // likewise
    bool rotation;
    bool translation;
    glm::quat previous;  // the last rotation written, to keep consecutive samples in one hemisphere
  };
  const std::size_t frameCount = static_cast<std::size_t>(detail::exportFrameCount(&animation));

  // Times: frame k at k / fps, nudged up where float rounding would repeat a time (inputs must
  // strictly increase).
  std::vector<float> times(frameCount);
  for (std::size_t k = 0; k < frameCount; ++k) {
    times[k] = static_cast<float>(static_cast<double>(k) / animation.fps());
    if (k > 0 && times[k] <= times[k - 1]) times[k] = std::nextafter(times[k - 1], std::numeric_limits<float>::infinity());
  }

  // The DOFs that move: animated ones, and mimic joints following one that moves.
  std::vector<bool> moves(static_cast<std::size_t>(skeleton.paramCount()));
  for (int p = 0; p < skeleton.paramCount(); ++p) moves[static_cast<std::size_t>(p)] = animation.channelOf(p) >= 0;
  for (const JointIndex follower : skeleton.mimicOrder()) {  // leaders first
    const JointDesc& joint = skeleton.joint(follower);
    if (moves[static_cast<std::size_t>(skeleton.joint(joint.mimic->leader).firstParam)]) {
      moves[static_cast<std::size_t>(joint.firstParam)] = true;
    }
  }
  std::vector<Track> tracks;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& joint = skeleton.joint(j);
    bool animated = false;
    for (int p = 0; p < joint.paramCount(); ++p) animated = animated || moves[static_cast<std::size_t>(joint.firstParam + p)];
    if (!animated) continue;
    tracks.push_back({j, 0, 0, hasRotationMotion(joint.type), hasTranslationMotion(joint.type), glm::quat(1, 0, 0, 0)});
  }
  if (tracks.empty()) return nullptr;
  std::size_t bytesPerFrame = sizeof(float);  // the time
  for (const Track& track : tracks) bytesPerFrame += (track.rotation ? 16 : 0) + (track.translation ? 12 : 0);
  // + alignment, + room for a GLB container's header and JSON, which writeGlb puts in front of the
  // bytes by moving them within this allocation.
  buffer.reserveCapacity(bytesPerFrame * frameCount + 4 * (2 * tracks.size() + 1) + kGlbHeadroom);

  const int timeAccessor = buffer.addAccessor(
      buffer.addView(buffer.append(times), times.size() * sizeof(float), 0), kFloat, frameCount, "SCALAR",
      OrderedJson::array({exact(times.front())}), OrderedJson::array({exact(times.back())}));
  OrderedJson samplers = OrderedJson::array();
  OrderedJson channels = OrderedJson::array();
  const auto addChannel = [&](JointIndex joint, const char* path, int output) {
    channels.push_back({{"sampler", samplers.size()}, {"target", {{"node", joint}, {"path", path}}}});
    samplers.push_back({{"input", timeAccessor}, {"interpolation", "LINEAR"}, {"output", output}});
  };
  for (Track& track : tracks) {
    if (track.rotation) {
      const auto [accessor, offset] = buffer.reserveAccessor(kFloat, 4, 4, frameCount, "VEC4", 0);
      track.rotationOffset = offset;
      addChannel(track.joint, "rotation", accessor);
    }
    if (track.translation) {
      const auto [accessor, offset] = buffer.reserveAccessor(kFloat, 4, 3, frameCount, "VEC3", 0);
      track.translationOffset = offset;
      addChannel(track.joint, "translation", accessor);
    }
  }

  // Each track's local rotation and translation straight from the sampled pose: the tracks read
  // nothing else of FK (no world transforms, no matrices).
  std::vector<JointIndex> trackJoints;
  for (const Track& track : tracks) trackJoints.push_back(track.joint);
  detail::LocalTracks local(skeleton, trackJoints);
  detail::forEachExportPose(skeleton, animation, [&](long frameIndex, double, const Pose& pose) {
    const std::size_t k = static_cast<std::size_t>(frameIndex);
    local.compute(pose.params);
    const glm::quat* const rotations = local.rotations().data();
    const glm::vec3* const translations = local.translations().data();
    // The buffer does not grow here (every output was reserved above): its bytes' address once
    // per frame, not reloaded around every store.
    char* const bytes = buffer.bytes().data();
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      Track& track = tracks[t];
      if (track.rotation) {
        glm::quat q = rotations[t];
        if (glm::dot(q, track.previous) < 0.0f) q = -q;
        track.previous = q;
        const std::array<float, 4> xyzw = {q.x, q.y, q.z, q.w};
        std::memcpy(bytes + track.rotationOffset + k * sizeof xyzw, xyzw.data(), sizeof xyzw);
      }
      if (track.translation) {
        const glm::vec3& translation = translations[t];
        const std::array<float, 3> xyz = {translation.x, translation.y, translation.z};
        std::memcpy(bytes + track.translationOffset + k * sizeof xyz, xyz.data(), sizeof xyz);
      }
    }
  });
  return {{"name", "animation"}, {"channels", std::move(channels)}, {"samplers", std::move(samplers)}};
}

void checkShapes(const Skeleton& skeleton, const Pose& pose, const Animation* animation, const char* function) {
  if (pose.params.size() != static_cast<std::size_t>(skeleton.paramCount())) {
    throw std::invalid_argument(std::string(function) + ": pose has " + std::to_string(pose.params.size()) +
                                " values, skeleton has " + std::to_string(skeleton.paramCount()) + " parameters");
  }
  if (animation != nullptr &&
      (animation->paramCount() != skeleton.paramCount() || animation->jointCount() != skeleton.jointCount())) {
    throw std::invalid_argument(std::string(function) + ": animation is for " + std::to_string(animation->jointCount()) +
                                " joints and " + std::to_string(animation->paramCount()) + " parameters, skeleton has " +
                                std::to_string(skeleton.jointCount()) + " and " +
                                std::to_string(skeleton.paramCount()));
  }
}

// The whole document; the buffer gets `binUri`, or no URI (the GLB's BIN chunk) when null.
GltfDocument buildDocument(const Skeleton& skeleton, const Pose& pose, const Animation* animation,
                           const std::string_view* binUri) {
  const auto jointCount = static_cast<std::size_t>(skeleton.jointCount());
  Buffer buffer;

  // Nodes: one per joint, same indices, holding the pose (or the animation's first frame).
  FkBuffers fk(skeleton);
  if (animation != nullptr) {
    Pose first = samplePose(skeleton, *animation, animation->start());
    clampToLimits(skeleton, first);
    computeForwardKinematics(skeleton, first, fk);
  } else {
    computeForwardKinematics(skeleton, pose, fk);
  }
  OrderedJson nodes = OrderedJson::array();
  std::vector<int> roots;
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const glm::mat4& local = fk.local[static_cast<std::size_t>(j)];
    OrderedJson node = {{"name", skeleton.joint(j).name},
                        {"translation", vec3Json(glm::vec3(local[3]))},
                        {"rotation", quatJson(rotationOf(local))}};
    const auto children = skeleton.children(j);
    if (!children.empty()) node["children"] = OrderedJson(std::vector<int>(children.begin(), children.end()));
    nodes.push_back(std::move(node));
    if (skeleton.joint(j).parent == kNoParent) roots.push_back(j);
  }

  // Skin: inverse bind matrices from the default pose, which the mesh is modelled in.
  computeForwardKinematics(skeleton, defaultPose(skeleton), fk);
  const std::vector<glm::mat4> bindWorld = fk.world;
  std::vector<float> inverseBind;
  inverseBind.reserve(16 * jointCount);
  for (const glm::mat4& world : bindWorld) {
    const glm::mat4 ibm = toMat4(inverse(fromMat4(world)));
    const float* values = &ibm[0][0];  // column-major, as glTF wants
    inverseBind.insert(inverseBind.end(), values, values + 16);
  }
  const int ibmAccessor = buffer.addAccessor(
      buffer.addView(buffer.append(inverseBind), inverseBind.size() * sizeof(float), 0), kFloat, jointCount, "MAT4");
  std::vector<int> jointNodes(jointCount);
  for (std::size_t j = 0; j < jointCount; ++j) jointNodes[j] = static_cast<int>(j);
  OrderedJson skin = {{"name", skeleton.name()}, {"inverseBindMatrices", ibmAccessor}};
  if (roots.size() == 1) skin["skeleton"] = roots.front();
  skin["joints"] = std::move(jointNodes);

  OrderedJson sceneNodes = OrderedJson(roots);
  OrderedJson mesh = addProxyMesh(skeleton, bindWorld, buffer);
  if (!mesh.is_null()) {
    // At the scene root and untransformed: a skinned mesh ignores its node's transform.
    nodes.push_back({{"name", skeleton.name() + "_proxies"}, {"mesh", 0}, {"skin", 0}});
    sceneNodes.push_back(nodes.size() - 1);
  }
  const OrderedJson animationJson = animation != nullptr ? addAnimation(skeleton, *animation, buffer) : nullptr;

  // Built in the order written, so the file reads asset first.
  OrderedJson root;
  root["asset"] = {{"version", "2.0"}, {"generator", "posekit"}};
  root["scene"] = 0;
  root["scenes"] = OrderedJson::array({{{"name", skeleton.name()}, {"nodes", std::move(sceneNodes)}}});
  root["nodes"] = std::move(nodes);
  root["skins"] = OrderedJson::array({std::move(skin)});
  if (!mesh.is_null()) {
    root["meshes"] = OrderedJson::array({std::move(mesh)});
    root["materials"] = OrderedJson::array(
        {{{"name", "proxy"},
          {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}}});
  }
  if (!animationJson.is_null()) root["animations"] = OrderedJson::array({animationJson});
  root["accessors"] = buffer.accessors();
  root["bufferViews"] = buffer.views();
  OrderedJson bufferJson = {{"byteLength", buffer.bytes().size()}};
  if (binUri != nullptr) bufferJson["uri"] = std::string(*binUri);
  root["buffers"] = OrderedJson::array({std::move(bufferJson)});

  return {detail::formatJson(root), std::move(buffer.bytes())};
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); });
  return text;
}

}  // namespace

GltfDocument writeGltf(const Skeleton& skeleton, const Pose& pose, const Animation* animation,
                       std::string_view binUri) {
  checkShapes(skeleton, pose, animation, "writeGltf");
  return buildDocument(skeleton, pose, animation, &binUri);
}

std::string writeGlb(const Skeleton& skeleton, const Pose& pose, const Animation* animation) {
  checkShapes(skeleton, pose, animation, "writeGlb");
  GltfDocument document = buildDocument(skeleton, pose, animation, nullptr);
  // Chunks are 4-byte aligned: the JSON padded with spaces, the BIN with zeros.
  document.json.append((4 - document.json.size() % 4) % 4, ' ');
  const std::size_t binLength = (document.bin.size() + 3) & ~std::size_t{3};
  const std::size_t head = 12 + 8 + document.json.size() + 8;
  const std::size_t total = head + binLength;
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("the GLB would be " + std::to_string(total) + " bytes, above the 4 GiB limit");
  }
  // The container is the buffer itself, its bytes moved up to make room for the header and the
  // JSON chunk (within its allocation, which has room for them: no second copy of a long clip).
  std::string out = std::move(document.bin);
  out.resize(binLength, '\0');
  out.insert(0, head, '\0');
  char* at = out.data();
  const auto put = [&](std::uint32_t value) {
    std::memcpy(at, &value, 4);
    at += 4;
  };
  put(kGlbMagic);
  put(kGlbVersion);
  put(static_cast<std::uint32_t>(total));
  put(static_cast<std::uint32_t>(document.json.size()));
  put(kGlbJsonChunk);
  std::memcpy(at, document.json.data(), document.json.size());
  at += document.json.size();
  put(static_cast<std::uint32_t>(binLength));
  put(kGlbBinChunk);
  return out;
}

std::optional<std::string> saveGltfFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose, const Animation* animation) {
  checkShapes(skeleton, pose, animation, "saveGltfFile");
  if (lowercase(path.extension().string()) == ".glb") {
    std::string bytes;
    try {
      bytes = writeGlb(skeleton, pose, animation);
    } catch (const std::length_error& e) {
      return path.string() + ": cannot write: " + e.what();
    }
    return writeTextFileAtomic(path, bytes);
  }
  const std::string binName = path.stem().string() + ".bin";
  const std::filesystem::path binPath = path.parent_path() / binName;
  if (binPath == path) return path.string() + ": cannot write: the glTF JSON and its buffer would both be " + binName;
  const GltfDocument document = writeGltf(skeleton, pose, animation, percentEncodeUri(binName));
  // The buffer first, so the JSON never refers to a buffer that is not there yet.
  if (auto error = writeTextFileAtomic(binPath, document.bin)) return error;
  return writeTextFileAtomic(path, document.json);
}

std::string percentEncodeUri(std::string_view text) {
  constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                            c == '.' || c == '_' || c == '~';
    if (unreserved) {
      out += ch;
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

}  // namespace posekit::io
