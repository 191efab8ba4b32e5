#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "posekit/fk/fk_targets.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/math/transform.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

namespace {

glm::vec3 position(const glm::mat4& m) { return glm::vec3(m[3]); }

// A random tree of `count` joints described independently of posekit: every joint's type, axis,
// orders, rest offset and parameters, plus the parent as an index into this list. The specs are
// handed to the builder in shuffled order, so skeleton indices differ from these.
struct RandomTree {
  std::vector<JointSpec> specs;
  std::vector<int> parent;  // into specs; -1 for the root
  Skeleton skeleton;
  std::vector<int> jointOf;  // skeleton index of specs[k]
};

RandomTree makeRandomTree(int count, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> typeIndex(0, static_cast<int>(kAllJointTypes.size()) - 1);
  std::uniform_int_distribution<int> orderIndex(0, static_cast<int>(kAllEulerOrders.size()) - 1);
  std::vector<JointSpec> specs;
  std::vector<int> parents;
  for (int k = 0; k < count; ++k) {
    const int parentIndex = k == 0 ? -1 : std::uniform_int_distribution<int>(std::max(0, k - 4), k - 1)(rng);
    JointSpec s = spec("joint" + std::to_string(k),
                       parentIndex < 0 ? std::nullopt : std::optional<std::string>("joint" + std::to_string(parentIndex)),
                       kAllJointTypes[typeIndex(rng)],
                       {0.5f * unit(rng), 0.5f * unit(rng), 0.5f * unit(rng)});
    s.offset.rotation = {3.0f * unit(rng), 1.5f * unit(rng), 3.0f * unit(rng)};
    s.offset.order = kAllEulerOrders[orderIndex(rng)];
    s.axis = {unit(rng), unit(rng), unit(rng) + 0.05f};
    s.order = kAllEulerOrders[orderIndex(rng)];
    specs.push_back(s);
    parents.push_back(parentIndex);
  }
  std::vector<int> addOrder(count);
  for (int k = 0; k < count; ++k) addOrder[k] = k;
  std::shuffle(addOrder.begin(), addOrder.end(), rng);
  SkeletonBuilder builder("random");
  for (int k : addOrder) builder.addJoint(specs[k]);
  RandomTree tree{std::move(specs), std::move(parents), builder.build(), {}};
  for (int k = 0; k < count; ++k) tree.jointOf.push_back(*tree.skeleton.findJoint(tree.specs[k].name));
  return tree;
}

// Random parameters per spec: angles in [-angleRange, angleRange], lengths in [-0.5, 0.5].
std::vector<std::vector<float>> randomParams(const RandomTree& tree, float angleRange, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<std::vector<float>> q;
  for (const JointSpec& s : tree.specs) {
    std::vector<float> values;
    for (int p = 0; p < paramCount(s.type); ++p) {
      values.push_back(traits(s.type).paramKinds[p] == ParamKind::Angle ? angleRange * unit(rng) : 0.5f * unit(rng));
    }
    q.push_back(values);
  }
  return q;
}

// The per-spec values laid out as the skeleton's parameter vector.
std::vector<float> layout(const RandomTree& tree, const std::vector<std::vector<float>>& q) {
  std::vector<float> params(tree.skeleton.paramCount(), 0.0f);
  for (std::size_t k = 0; k < tree.specs.size(); ++k) {
    std::copy(q[k].begin(), q[k].end(), params.begin() + tree.skeleton.joint(tree.jointOf[k]).firstParam);
  }
  return params;
}

glm::mat4 referenceLocal(const JointSpec& s, const std::vector<float>& q) {
  return test::referenceRest(s.offset) * test::referenceMotion(s.type, s.axis, s.order, q);
}

// world(k) = world(parent(k)) * T0(k) * M(k), by recursion up the spec tree.
glm::mat4 referenceWorld(const RandomTree& tree, const std::vector<std::vector<float>>& q, int k) {
  const glm::mat4 local = referenceLocal(tree.specs[k], q[k]);
  return tree.parent[k] < 0 ? local : referenceWorld(tree, q, tree.parent[k]) * local;
}

// A fixed root with one revolute child per angle, all at the origin about `axis`, so each child's
// world matrix is its rotation alone.
Skeleton makeStar(std::size_t count, glm::vec3 axis) {
  std::vector<JointSpec> specs = {spec("hub", std::nullopt)};
  for (std::size_t i = 0; i < count; ++i) {
    specs.push_back(test::withAxis(spec("spoke" + std::to_string(i), "hub", JointType::Revolute), axis));
  }
  return test::build(specs, "star");
}

// Random values for every parameter of `poses` poses, pose after pose: angles in [-3.2, 3.2],
// lengths in [-0.5, 0.5]; every 50th pose has one angle far beyond 8192 rad (the slow path).
std::vector<float> randomPoses(const Skeleton& skeleton, std::size_t poses, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<float> params;
  for (std::size_t k = 0; k < poses; ++k) {
    for (const JointDesc& joint : skeleton.joints()) {
      for (int p = 0; p < joint.paramCount(); ++p) {
        params.push_back(joint.paramKind(p) == ParamKind::Angle ? 3.2f * unit(rng) : 0.5f * unit(rng));
      }
    }
    if (k % 50 == 49) {
      for (int i = 0; i < skeleton.paramCount(); ++i) {
        const int at = static_cast<int>(k) * skeleton.paramCount() + i;
        const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(i));
        if (joint.paramKind(i - joint.firstParam) == ParamKind::Angle) {
          params[at] = 12345.678f;
          break;
        }
      }
    }
  }
  return params;
}

float maxDifference(std::span<const glm::mat4> a, std::span<const glm::mat4> b) {
  REQUIRE(a.size() == b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, test::maxDifference(a[i], b[i]));
  return worst;
}

// Forces each FK target in turn for the body, and dispatch again afterwards (also on a REQUIRE).
struct TargetReset {
  ~TargetReset() { resetFkTarget(); }
};

}  // namespace

TEST_CASE("fk targets: dispatch runs the widest target this CPU has, and each one can be forced") {
  const std::vector<FkTarget> targets = supportedFkTargets();
  REQUIRE_FALSE(targets.empty());
  std::string names;
  for (const FkTarget& target : targets) names += std::string(target.name) + " ";
  MESSAGE("FK targets on this machine, widest first: " << names);
  // Highway's portable fallback, last: EMU128, or SCALAR where the compiler has EMU128 disabled.
  CHECK((std::string(targets.back().name) == "SCALAR" || std::string(targets.back().name) == "EMU128"));
  CHECK(activeFkTarget().bits == targets.front().bits);
  {
    TargetReset reset;
    for (const FkTarget& target : targets) {
      CAPTURE(std::string(target.name));
      forceFkTarget(target);
      CHECK(activeFkTarget().bits == target.bits);
      CHECK(supportedFkTargets().size() == targets.size());  // asking does not lift the forced target
      CHECK(activeFkTarget().bits == target.bits);
    }
  }
  CHECK(activeFkTarget().bits == targets.front().bits);
}

TEST_CASE("fk targets: every target matches the portable scalar path to 1e-6, one pose and batches of 1, 7, 17 and 1000") {
  std::vector<std::pair<std::string, Skeleton>> rigs;
  rigs.emplace_back("human fixture", test::makeHuman());
  for (const char* file : {"human.json", "robot_arm.json"}) {
    auto loaded = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/" + file);
    REQUIRE(loaded.ok());
    rigs.emplace_back(file, std::move(loaded).value());
  }
  std::mt19937 rng(1313);
  // Random trees of every joint type and Euler order (40 joints each, so all appear).
  for (int trial = 0; trial < 4; ++trial) rigs.emplace_back("random tree " + std::to_string(trial), makeRandomTree(40, rng).skeleton);
  bool seen[kAllJointTypes.size()][kAllEulerOrders.size()] = {};
  for (int r = 3; r < static_cast<int>(rigs.size()); ++r) {
    for (const JointDesc& joint : rigs[r].second.joints()) seen[static_cast<int>(joint.type)][static_cast<int>(joint.order)] = true;
  }
  for (JointType type : kAllJointTypes) {
    for (EulerOrder order : kAllEulerOrders) {
      CAPTURE(toString(type)); CAPTURE(toString(order));
      CHECK(seen[static_cast<int>(type)][static_cast<int>(order)]);
    }
  }

  const std::vector<FkTarget> targets = supportedFkTargets();
  const FkTarget scalar = targets.back();
  TargetReset reset;
  for (const auto& [name, skeleton] : rigs) {
    CAPTURE(name);
    const std::size_t joints = static_cast<std::size_t>(skeleton.jointCount());
    for (std::size_t poses : {std::size_t{1}, std::size_t{7}, std::size_t{17}, std::size_t{1000}}) {
      CAPTURE(poses);
      const std::vector<float> params = randomPoses(skeleton, poses, rng);
      FkBuffers buffers(skeleton);
      // The scalar path's results: one pose (local and world), and the whole batch.
      forceFkTarget(scalar);
      const std::span<const float> first(params.data(), static_cast<std::size_t>(skeleton.paramCount()));
      computeForwardKinematics(skeleton, first, buffers);
      const std::vector<glm::mat4> expectedLocal = buffers.local, expectedWorld = buffers.world;
      std::vector<glm::mat4> expectedBatch(poses * joints);
      computeWorldTransformsBatch(skeleton, params, expectedBatch, buffers);
      for (const FkTarget& target : targets) {
        CAPTURE(std::string(target.name));
        forceFkTarget(target);
        REQUIRE(activeFkTarget().bits == target.bits);
        FkBuffers fresh(skeleton);
        computeForwardKinematics(skeleton, first, fresh);
        CHECK(maxDifference(fresh.local, expectedLocal) <= 1e-6f);
        CHECK(maxDifference(fresh.world, expectedWorld) <= 1e-6f);
        std::vector<glm::mat4> batch(poses * joints, glm::mat4(0.0f));
        computeWorldTransformsBatch(skeleton, params, batch, fresh);
        CHECK(maxDifference(batch, expectedBatch) <= 1e-6f);
      }
    }
  }
}

// The batch path and the one-pose path are separate code (the batch skips the range check of
// each angle when a group of poses is in range; AVX-512 holds a one-pose world matrix by rows),
// so the two are compared on every target, on rest rotations that are the identity (every joint
// of human.json) and turned ones, with groups both in range and not (every 50th pose).
TEST_CASE("fk targets: on every target the batch equals one call per pose, for identity and turned rest rotations") {
  std::vector<std::pair<std::string, Skeleton>> rigs;
  for (const char* file : {"human.json", "robot_arm.json"}) {
    auto loaded = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/" + file);
    REQUIRE(loaded.ok());
    rigs.emplace_back(file, std::move(loaded).value());
  }
  std::mt19937 rng(4242);
  rigs.emplace_back("random tree", makeRandomTree(40, rng).skeleton);
  int identityRests = 0, turnedRests = 0;
  for (const auto& rig : rigs) {
    for (const FkJoint& joint : rig.second.fkJoints()) {
      const bool identity = joint.rest[0] == 1 && joint.rest[5] == 1 && joint.rest[10] == 1 && joint.rest[1] == 0 &&
                            joint.rest[2] == 0 && joint.rest[4] == 0 && joint.rest[6] == 0 && joint.rest[8] == 0 &&
                            joint.rest[9] == 0;
      ++(identity ? identityRests : turnedRests);
    }
  }
  CHECK(identityRests > 20);
  CHECK(turnedRests > 20);
  TargetReset reset;
  for (const FkTarget& target : supportedFkTargets()) {
    CAPTURE(std::string(target.name));
    forceFkTarget(target);
    for (const auto& [name, skeleton] : rigs) {
      CAPTURE(name);
      const std::size_t joints = static_cast<std::size_t>(skeleton.jointCount());
      const std::size_t count = static_cast<std::size_t>(skeleton.paramCount());
      constexpr std::size_t kPoses = 100;
      const std::vector<float> params = randomPoses(skeleton, kPoses, rng);
      FkBuffers buffers(skeleton);
      std::vector<glm::mat4> batch(kPoses * joints, glm::mat4(0.0f));
      computeWorldTransformsBatch(skeleton, params, batch, buffers);
      float worst = 0.0f;
      for (std::size_t k = 0; k < kPoses; ++k) {
        computeForwardKinematics(skeleton, std::span<const float>(params).subspan(k * count, count), buffers);
        worst = std::max(worst, maxDifference(std::span<const glm::mat4>(batch).subspan(k * joints, joints), buffers.world));
      }
      CHECK(worst <= 1e-6f);
    }
  }
}

namespace {

// A random tree of `count` joints as bench/fk_bench builds its 1,000-joint one: each joint's
// parent is the previous joint half the time (long chains) and any earlier joint otherwise;
// every joint type and Euler order, rest offsets turned by up to pi about each axis.
Skeleton makeDeepTree(int count, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> typeIndex(0, static_cast<int>(kAllJointTypes.size()) - 1);
  std::uniform_int_distribution<int> orderIndex(0, static_cast<int>(kAllEulerOrders.size()) - 1);
  SkeletonBuilder builder("deep");
  for (int i = 0; i < count; ++i) {
    std::optional<std::string> parent;
    if (i > 0) {
      const int p = std::bernoulli_distribution(0.5)(rng) ? i - 1 : std::uniform_int_distribution<int>(0, i - 1)(rng);
      parent = "j" + std::to_string(p);
    }
    JointSpec s = spec("j" + std::to_string(i), parent, kAllJointTypes[typeIndex(rng)],
                       {0.3f * unit(rng), 0.3f * unit(rng), 0.3f * unit(rng)});
    s.offset.rotation = {3.14159f * unit(rng), 3.14159f * unit(rng), 3.14159f * unit(rng)};
    s.offset.order = kAllEulerOrders[orderIndex(rng)];
    s.axis = {unit(rng), unit(rng), unit(rng) + 0.05f};
    s.order = kAllEulerOrders[orderIndex(rng)];
    builder.addJoint(s);
  }
  return builder.build();
}

}  // namespace

// The batch and the one-pose path are separate code (the batch leaves out the products with
// an identity rest rotation's zeros and ones, keeps sines and cosines per group, transposes by
// other shuffles); on a deep tree any difference in rounding would add up along the chains. The
// requirement is 1e-6 for every path on every target, batch or not, against the scalar one-pose
// path.
TEST_CASE("fk targets: on a deep random 1,000-joint tree every target's batch and one-pose results match the scalar path to 1e-6") {
  std::mt19937 rng(20261221);
  const Skeleton skeleton = makeDeepTree(1000, rng);
  int depth = 0;
  std::vector<int> depthOf(static_cast<std::size_t>(skeleton.jointCount()), 0);
  for (int i = 0; i < skeleton.jointCount(); ++i) {
    const JointIndex parent = skeleton.parents()[static_cast<std::size_t>(i)];
    depthOf[static_cast<std::size_t>(i)] = parent == kNoParent ? 0 : depthOf[static_cast<std::size_t>(parent)] + 1;
    depth = std::max(depth, depthOf[static_cast<std::size_t>(i)]);
  }
  MESSAGE("deep tree: " << skeleton.jointCount() << " joints, deepest chain " << depth);
  CHECK(depth >= 20);
  const std::size_t joints = static_cast<std::size_t>(skeleton.jointCount());
  const std::size_t count = static_cast<std::size_t>(skeleton.paramCount());
  constexpr std::size_t kPoses = 40;  // two full groups of 16 and a partial one
  const std::vector<float> params = randomPoses(skeleton, kPoses, rng);
  const std::vector<FkTarget> targets = supportedFkTargets();
  TargetReset reset;
  forceFkTarget(targets.back());
  FkBuffers buffers(skeleton);
  std::vector<glm::mat4> expected(kPoses * joints);
  for (std::size_t k = 0; k < kPoses; ++k) {
    computeForwardKinematics(skeleton, std::span<const float>(params).subspan(k * count, count), buffers);
    std::copy(buffers.world.begin(), buffers.world.end(), expected.begin() + static_cast<std::ptrdiff_t>(k * joints));
  }
  for (const FkTarget& target : targets) {
    CAPTURE(std::string(target.name));
    forceFkTarget(target);
    std::vector<glm::mat4> batch(kPoses * joints, glm::mat4(0.0f));
    computeWorldTransformsBatch(skeleton, params, batch, buffers);
    const float batchWorst = maxDifference(batch, expected);
    float singleWorst = 0.0f;
    for (std::size_t k = 0; k < kPoses; ++k) {
      computeForwardKinematics(skeleton, std::span<const float>(params).subspan(k * count, count), buffers);
      singleWorst = std::max(singleWorst, maxDifference(buffers.world, std::span<const glm::mat4>(expected).subspan(k * joints, joints)));
    }
    MESSAGE(std::string(target.name) << ": batch differs from the scalar one-pose path by at most " << batchWorst
                        << ", one pose by " << singleWorst);
    CHECK(batchWorst <= 1e-6f);
    CHECK(singleWorst <= 1e-6f);
  }
}

// Outputs larger than the L2 cache (1 MB) that are aligned for the target's vectors (64 bytes on
// AVX-512, 32 on AVX2, 16 on the 128-bit targets) are written with non-temporal stores, the
// others with ordinary ones: every target, at every 16-byte offset from a cache line, gives the
// scalar path's values and writes nothing outside the caller's span.
TEST_CASE("fk targets: large batches at every 16-byte offset from a cache line match the scalar path and stay inside the span") {
  std::mt19937 rng(20261222);
  auto human = io::loadRigFile(std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/human.json");
  REQUIRE(human.ok());
  const Skeleton humanRig = std::move(human).value();
  const Skeleton deepTree = makeDeepTree(1000, rng);
  const struct { const char* name; const Skeleton& skeleton; std::size_t poses; } kRigs[] = {
      {"human.json, 1,000 poses (1.7 MB of output)", humanRig, 1000},
      {"deep 1,000-joint tree, 40 poses (2.6 MB)", deepTree, 40},
      {"human.json, 33 poses (57 KB, below the streaming size)", humanRig, 33},
  };
  const std::vector<FkTarget> targets = supportedFkTargets();
  TargetReset reset;
  for (const auto& rig : kRigs) {
    CAPTURE(std::string(rig.name));
    const std::size_t total = rig.poses * static_cast<std::size_t>(rig.skeleton.jointCount());
    const std::vector<float> params = randomPoses(rig.skeleton, rig.poses, rng);
    FkBuffers buffers(rig.skeleton);
    forceFkTarget(targets.back());
    std::vector<glm::mat4> expected(total);
    computeWorldTransformsBatch(rig.skeleton, params, expected, buffers);
    // A cache-line-aligned block with room for one sentinel matrix before and after the span.
    const glm::mat4 sentinel(-7.0f);
    struct alignas(64) Line { float f[16]; };
    std::vector<Line> block(total + 3);
    for (const FkTarget& target : targets) {
      CAPTURE(std::string(target.name));
      forceFkTarget(target);
      for (std::size_t offset : {std::size_t{0}, std::size_t{16}, std::size_t{32}, std::size_t{48}}) {
        CAPTURE(offset);
        auto* bytes = reinterpret_cast<unsigned char*>(block.data()) + offset;
        glm::mat4* all = std::uninitialized_fill_n(reinterpret_cast<glm::mat4*>(bytes), total + 2, sentinel) - (total + 2);
        REQUIRE(reinterpret_cast<std::uintptr_t>(all + 1) % 64 == offset);
        const std::span<glm::mat4> world(all + 1, total);
        computeWorldTransformsBatch(rig.skeleton, params, world, buffers);
        CHECK(maxDifference(world, expected) <= 1e-6f);
        CHECK(all[0] == sentinel);
        CHECK(all[total + 1] == sentinel);
      }
    }
  }
}

TEST_CASE("fk: a planar 3-link arm matches the closed-form positions") {
  const Skeleton arm = test::makePlanarArm();
  REQUIRE(arm.paramCount() == 3);
  const double l1 = 1.0, l2 = 0.5, l3 = 0.25;
  const struct { double a, b, c; } kAngles[] = {
      {0, 0, 0}, {test::kPiD / 2, 0, 0}, {0.3, -0.7, 1.2}, {-1.0, 2.0, -0.5},
      {test::kPiD, test::kPiD / 2, -test::kPiD / 2}, {2.5, 2.5, 2.5}, {-3.0, 0.1, 3.1},
  };
  FkBuffers buffers(arm);
  for (const auto& row : kAngles) {
    CAPTURE(row.a); CAPTURE(row.b); CAPTURE(row.c);
    const std::vector<float> q = {static_cast<float>(row.a), static_cast<float>(row.b), static_cast<float>(row.c)};
    computeForwardKinematics(arm, q, buffers);
    const double ab = row.a + row.b, abc = ab + row.c;
    const glm::vec3 elbow(static_cast<float>(l1 * std::cos(row.a)), static_cast<float>(l1 * std::sin(row.a)), 0);
    const glm::vec3 wrist(static_cast<float>(l1 * std::cos(row.a) + l2 * std::cos(ab)),
                          static_cast<float>(l1 * std::sin(row.a) + l2 * std::sin(ab)), 0);
    const glm::vec3 tip(static_cast<float>(l1 * std::cos(row.a) + l2 * std::cos(ab) + l3 * std::cos(abc)),
                        static_cast<float>(l1 * std::sin(row.a) + l2 * std::sin(ab) + l3 * std::sin(abc)), 0);
    CHECK(test::maxDifference(position(buffers.world[0]), {0, 0, 0}) == 0.0f);
    CHECK(test::maxDifference(position(buffers.world[1]), elbow) < 1e-6f);
    CHECK(test::maxDifference(position(buffers.world[2]), wrist) < 1e-6f);
    CHECK(test::maxDifference(position(buffers.world[3]), tip) < 1e-6f);
    // The tip's x axis points along the last link, at the summed angle.
    const glm::vec3 tipX(static_cast<float>(std::cos(abc)), static_cast<float>(std::sin(abc)), 0);
    CHECK(test::maxDifference(glm::vec3(buffers.world[3][0]), tipX) < 1e-6f);
  }
}

TEST_CASE("fk: child inherits parent rotation") {
  // Root turns a quarter about z; a fixed child one unit along the root's x ends up on world +y,
  // with its axes turned the same way.
  const Skeleton skeleton = test::build({spec("root", std::nullopt, JointType::Revolute),
                                         spec("child", "root", JointType::Fixed, {1, 0, 0}),
                                         spec("grandchild", "child", JointType::Fixed, {0, 2, 0})});
  FkBuffers buffers(skeleton);
  const std::vector<float> q = {test::kPiF / 2};
  computeForwardKinematics(skeleton, q, buffers);
  const glm::mat4 quarter = test::rotation(test::kPiF / 2, {0, 0, 1});
  CHECK(test::maxDifference(position(buffers.world[1]), {0, 1, 0}) < 1e-6f);
  CHECK(test::maxDifference(glm::mat3(buffers.world[1]), glm::mat3(quarter)) < 1e-6f);
  CHECK(test::maxDifference(glm::vec3(buffers.world[1][0]), {0, 1, 0}) < 1e-6f);   // child's x is world +y
  CHECK(test::maxDifference(glm::vec3(buffers.world[1][1]), {-1, 0, 0}) < 1e-6f);  // child's y is world -x
  // The grandchild, two along the child's y, is two along world -x from the child.
  CHECK(test::maxDifference(position(buffers.world[2]), {-2, 1, 0}) < 1e-6f);
  // Its local matrix is just its offset: the rotation came from the parent.
  CHECK(buffers.local[2] == test::translation({0, 2, 0}));
}

TEST_CASE("fk: local = T0 * M and world = world(parent) * local for every joint of random trees, against a recursive reference") {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const RandomTree tree = makeRandomTree(30, rng);
    FkBuffers buffers(tree.skeleton);
    for (int poseIndex = 0; poseIndex < 5; ++poseIndex) {
      CAPTURE(poseIndex);
      const auto q = randomParams(tree, 3.2f, rng);
      computeForwardKinematics(tree.skeleton, layout(tree, q), buffers);
      for (std::size_t k = 0; k < tree.specs.size(); ++k) {
        CAPTURE(tree.specs[k].name);
        const int i = tree.jointOf[k];
        CHECK(test::maxDifference(buffers.local[i], referenceLocal(tree.specs[k], q[k])) < 2e-6f);
        CHECK(test::maxDifference(buffers.world[i], referenceWorld(tree, q, static_cast<int>(k))) < 2e-5f);
        const int parent = tree.skeleton.parents()[i];
        const glm::mat4 expected = parent == kNoParent ? buffers.local[i] : buffers.world[parent] * buffers.local[i];
        CHECK(test::maxDifference(buffers.world[i], expected) < 1e-5f);
      }
    }
  }
}

TEST_CASE("fk: every world matrix is rigid for random poses") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const RandomTree tree = makeRandomTree(40, rng);
    FkBuffers buffers(tree.skeleton);
    for (float range : {1.0f, 10.0f, 100.0f}) {
      computeForwardKinematics(tree.skeleton, layout(tree, randomParams(tree, range, rng)), buffers);
      for (int i = 0; i < tree.skeleton.jointCount(); ++i) {
        CAPTURE(trial); CAPTURE(range); CAPTURE(i);
        CHECK(isRigid(buffers.world[i]));
        CHECK(isRigid(buffers.local[i]));
      }
    }
  }
}

TEST_CASE("fk: angles at 0, +-pi/2, +-pi and far beyond +-8192 rad stay accurate") {
  const float pi = test::kPiF;
  const std::vector<float> angles = {0.0f,    pi / 2,    -pi / 2,  pi,       -pi,      1.0f,     -2.5f,
                                     100.0f,  -777.7f,   8191.9f,  8192.0f,  -8192.0f, 8192.01f, -8192.5f,
                                     8193.0f, 1e4f,      -1e4f,    12345.678f, 1e5f,   -3e5f,    1e6f,
                                     -4.5e6f, 1e7f};
  for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, -2, 0.5f)}) {
    CAPTURE(axis.x); CAPTURE(axis.y); CAPTURE(axis.z);
    // All angles in one pose, so the slow path redoes the big ones among small ones.
    const Skeleton star = makeStar(angles.size(), axis);
    FkBuffers buffers(star);
    computeForwardKinematics(star, angles, buffers);
    for (std::size_t i = 0; i < angles.size(); ++i) {
      CAPTURE(angles[i]);
      const int joint = *star.findJoint("spoke" + std::to_string(i));
      CHECK(test::maxDifference(buffers.world[joint], test::rotation(angles[i], axis)) < 1e-6f);
    }
    // And each alone, so a pose with only small angles takes the fast path throughout.
    const Skeleton one = test::makeChain(1, JointType::Revolute, axis);
    FkBuffers single(one);
    for (float angle : angles) {
      CAPTURE(angle);
      const std::vector<float> q = {angle};
      computeForwardKinematics(one, q, single);
      CHECK(test::maxDifference(single.world[0], test::rotation(angle, axis)) < 1e-6f);
    }
  }
  // Spherical and free joints use the same sines and cosines.
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(toString(order));
    JointSpec ball = spec("ball", std::nullopt, JointType::Free);
    ball.order = order;
    const Skeleton skeleton = test::build({ball});
    FkBuffers buffers(skeleton);
    const std::vector<float> q = {1e4f, -2e4f, 0.5f, 9000.0f, -pi / 2, 123456.0f};
    computeForwardKinematics(skeleton, q, buffers);
    const glm::mat4 expected = test::translation({1e4f, -2e4f, 0.5f}) * test::referenceEuler(order, {9000.0f, -pi / 2, 123456.0f});
    CHECK(test::maxDifference(glm::mat3(buffers.world[0]), glm::mat3(expected)) < 1e-6f);
    CHECK(position(buffers.world[0]) == glm::vec3(1e4f, -2e4f, 0.5f));
  }
}

TEST_CASE("fk: the batch call equals one single call per pose") {
  std::mt19937 rng(99);
  const RandomTree tree = makeRandomTree(25, rng);
  const Skeleton& skeleton = tree.skeleton;
  const std::size_t joints = static_cast<std::size_t>(skeleton.jointCount());
  const std::size_t params = static_cast<std::size_t>(skeleton.paramCount());
  constexpr std::size_t kPoses = 6;
  std::vector<float> all;
  for (std::size_t k = 0; k < kPoses; ++k) {
    const auto q = layout(tree, randomParams(tree, k == 3 ? 2e4f : 3.0f, rng));  // pose 3 takes the slow path
    all.insert(all.end(), q.begin(), q.end());
  }
  std::vector<glm::mat4> world(kPoses * joints, glm::mat4(0.0f));
  FkBuffers scratch(skeleton);
  computeWorldTransformsBatch(skeleton, all, world, scratch);
  FkBuffers single(skeleton);
  for (std::size_t k = 0; k < kPoses; ++k) {
    CAPTURE(k);
    computeForwardKinematics(skeleton, std::span<const float>(all).subspan(k * params, params), single);
    for (std::size_t i = 0; i < joints; ++i) {
      CAPTURE(i);
      CHECK(test::maxDifference(world[k * joints + i], single.world[i]) < 1e-6f);
    }
  }
  // No poses is no work and no error.
  CHECK_NOTHROW(computeWorldTransformsBatch(skeleton, {}, {}, scratch));
  // A skeleton without parameters: the pose count comes from the world span.
  const Skeleton rigid = test::makeChain(3, JointType::Fixed);
  FkBuffers rigidScratch(rigid);
  std::vector<glm::mat4> rigidWorld(6, glm::mat4(0.0f));
  computeWorldTransformsBatch(rigid, {}, rigidWorld, rigidScratch);
  for (std::size_t i = 0; i < 6; ++i) {
    CAPTURE(i);
    CHECK(rigidWorld[i] == test::translation({static_cast<float>(i % 3), 0, 0}));
  }
}

TEST_CASE("fk: wrong buffer and parameter sizes throw std::invalid_argument naming the function") {
  const Skeleton arm = test::makePlanarArm();                          // 4 joints, 3 parameters
  const Skeleton other = test::makeChain(2, JointType::Spherical);    // 2 joints, 6 parameters
  FkBuffers good(arm);
  FkBuffers wrong(other);
  const std::vector<float> three(3, 0.1f), two(2, 0.1f), four(4, 0.1f);
  CHECK_THROWS_WITH_AS(computeForwardKinematics(arm, three, wrong),
                       "computeForwardKinematics: buffers hold 2 local and 2 world transforms and 6 sines and 6 cosines; the skeleton has 4 joints and 3 parameters",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(computeForwardKinematics(arm, two, good),
                       "computeForwardKinematics: params has 2 values, skeleton has 3 parameters",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(computeForwardKinematics(arm, four, good),
                       "computeForwardKinematics: params has 4 values, skeleton has 3 parameters",
                       std::invalid_argument);
  Pose pose;
  pose.params = two;
  CHECK_THROWS_WITH_AS(computeForwardKinematics(arm, pose, good),
                       "computeForwardKinematics: params has 2 values, skeleton has 3 parameters",
                       std::invalid_argument);
  FkBuffers shrunk(arm);
  shrunk.world.resize(3);
  CHECK_THROWS_WITH_AS(computeForwardKinematics(arm, three, shrunk),
                       "computeForwardKinematics: buffers hold 4 local and 3 world transforms and 3 sines and 3 cosines; the skeleton has 4 joints and 3 parameters",
                       std::invalid_argument);
  FkBuffers fewSines(arm);
  fewSines.sines.resize(1);
  CHECK_THROWS_WITH_AS(computeForwardKinematics(arm, three, fewSines),
                       "computeForwardKinematics: buffers hold 4 local and 4 world transforms and 1 sines and 3 cosines; the skeleton has 4 joints and 3 parameters",
                       std::invalid_argument);

  const struct { const char* name; std::size_t params; std::size_t world; const char* message; } kBadBatch[] = {
      {"params not a whole number of poses", 7, 8,
       "computeWorldTransformsBatch: params has 7 values and world 8 entries; with 3 parameters and 4 joints per "
       "pose they must describe the same number of poses"},
      {"two poses of params, three of world", 6, 12,
       "computeWorldTransformsBatch: params has 6 values and world 12 entries; with 3 parameters and 4 joints per "
       "pose they must describe the same number of poses"},
      {"world one short", 6, 7,
       "computeWorldTransformsBatch: params has 6 values and world 7 entries; with 3 parameters and 4 joints per "
       "pose they must describe the same number of poses"},
      {"params but no world", 3, 0,
       "computeWorldTransformsBatch: params has 3 values and world 0 entries; with 3 parameters and 4 joints per "
       "pose they must describe the same number of poses"},
  };
  for (const auto& row : kBadBatch) {
    CAPTURE(row.name);
    const std::vector<float> params(row.params, 0.0f);
    std::vector<glm::mat4> world(row.world);
    CHECK_THROWS_WITH_AS(computeWorldTransformsBatch(arm, params, world, good), row.message, std::invalid_argument);
  }
  std::vector<glm::mat4> world(4);
  CHECK_THROWS_WITH_AS(computeWorldTransformsBatch(arm, three, world, wrong),
                       "computeWorldTransformsBatch: buffers hold 2 local and 2 world transforms and 6 sines and 6 cosines; the skeleton has 4 joints and 3 parameters",
                       std::invalid_argument);
  FkBuffers noLanes(arm);
  noLanes.lanes.clear();
  CHECK_THROWS_WITH_AS(computeWorldTransformsBatch(arm, three, world, noLanes),
                       "computeWorldTransformsBatch: buffers hold 0 batch lane floats; the skeleton needs 932",
                       std::invalid_argument);
  CHECK_NOTHROW(computeForwardKinematics(arm, three, noLanes));  // one pose does not use them
  // Parameters on a skeleton that has none.
  const Skeleton rigid = test::makeChain(3, JointType::Fixed);
  FkBuffers rigidScratch(rigid);
  std::vector<glm::mat4> rigidWorld(6);
  const std::vector<float> one(1, 0.0f);
  CHECK_THROWS_WITH_AS(computeWorldTransformsBatch(rigid, one, rigidWorld, rigidScratch),
                       "computeWorldTransformsBatch: params has 1 values and world 6 entries; with 0 parameters and 3 "
                       "joints per pose they must describe the same number of poses",
                       std::invalid_argument);
}

TEST_CASE("fk: the human fixture puts hands and feet where they belong, in T-pose and bent") {
  const Skeleton human = test::makeHuman();
  FkBuffers buffers(human);
  const auto at = [&](const char* name) { return position(buffers.world[*human.findJoint(name)]); };
  const auto param = [&](const char* joint, const char* name) { return *human.findParam(*human.findJoint(joint), name); };

  Pose pose = defaultPose(human);
  computeForwardKinematics(human, pose, buffers);
  const struct { const char* joint; glm::vec3 expected; } kTPose[] = {
      {"Hips", {0, 0.95f, 0}},          {"Chest", {0, 1.30f, 0}},           {"Head", {0, 1.60f, 0}},
      {"LeftShoulder", {0.05f, 1.45f, 0}}, {"RightShoulder", {-0.05f, 1.45f, 0}},
      {"LeftForeArm", {0.45f, 1.45f, 0}},  {"RightForeArm", {-0.45f, 1.45f, 0}},
      {"LeftHand", {0.70f, 1.45f, 0}},     {"RightHand", {-0.70f, 1.45f, 0}},
      {"LeftLeg", {0.09f, 0.48f, 0}},      {"RightLeg", {-0.09f, 0.48f, 0}},
      {"LeftFoot", {0.09f, 0.08f, 0}},     {"RightFoot", {-0.09f, 0.08f, 0}},
      {"LeftToeBase", {0.09f, 0.03f, 0.12f}}, {"RightToeBase", {-0.09f, 0.03f, 0.12f}},
  };
  for (const auto& row : kTPose) {
    CAPTURE(row.joint);
    CHECK(test::maxDifference(at(row.joint), row.expected) < 1e-6f);
  }

  // Left elbow bent 90 degrees: the hand swings forward (+z) by the forearm length, 0.25.
  pose.params[param("LeftForeArm", "angle")] = test::kPiF / 2;
  computeForwardKinematics(human, pose, buffers);
  CHECK(test::maxDifference(at("LeftForeArm"), {0.45f, 1.45f, 0}) < 1e-6f);
  CHECK(test::maxDifference(at("LeftHand"), {0.45f, 1.45f, 0.25f}) < 1e-6f);
  CHECK(test::maxDifference(at("RightHand"), {-0.70f, 1.45f, 0}) < 1e-6f);
  // The right elbow's axis is mirrored, so the same angle also bends it forward.
  pose.params[param("RightForeArm", "angle")] = test::kPiF / 2;
  computeForwardKinematics(human, pose, buffers);
  CHECK(test::maxDifference(at("RightHand"), {-0.45f, 1.45f, 0.25f}) < 1e-6f);

  // Left knee bent 90 degrees: the foot swings backwards (-z) by the shin length, 0.40, and the
  // toe offset (0, -0.05, 0.12) turns with it to (0, -0.12, -0.05).
  pose.params[param("LeftLeg", "angle")] = test::kPiF / 2;
  computeForwardKinematics(human, pose, buffers);
  CHECK(test::maxDifference(at("LeftFoot"), {0.09f, 0.48f, -0.40f}) < 1e-6f);
  CHECK(test::maxDifference(at("LeftToeBase"), {0.09f, 0.36f, -0.45f}) < 1e-6f);
  CHECK(test::maxDifference(at("RightFoot"), {-0.09f, 0.08f, 0}) < 1e-6f);

  // Moving and turning the root carries everything: tx = 0.5, ry = 90 degrees, back in T-pose.
  // Ry(90) takes (x, y, z) to (z, y, -x); the root's translation is not rotated.
  pose = defaultPose(human);
  pose.params[param("Hips", "tx")] = 0.5f;
  pose.params[param("Hips", "ry")] = test::kPiF / 2;
  computeForwardKinematics(human, pose, buffers);
  CHECK(test::maxDifference(at("Hips"), {0.5f, 0.95f, 0}) < 1e-6f);
  CHECK(test::maxDifference(at("LeftHand"), {0.5f, 1.45f, -0.70f}) < 1e-6f);
  CHECK(test::maxDifference(at("RightToeBase"), {0.62f, 0.03f, 0.09f}) < 1e-6f);
}
