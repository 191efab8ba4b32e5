// Inverse kinematics: damped least squares (solveIk), the analytic two-bone solver, pins, locks,
// mimic couplings and the Auto IK chain helpers. Every expected value comes from the reference FK
// below (glm::rotate / glm::translate from tests/support/fixtures.hpp), never from posekit's FK.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "posekit/ik/ik_solver.hpp"
#include "posekit/ik/two_bone.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/pose/pose.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using test::spec;

// Allocation counting for "a solve allocates nothing": the global operator new of this test
// binary, counting while a test asks it to (this thread only) and otherwise plain malloc.
namespace {
thread_local bool countAllocations = false;
std::atomic<long> allocations{0};
}  // namespace

// GCC pairs the replaced new with malloc when inlining and flags the free below; they do match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  if (countAllocations) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (countAllocations) ++allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return ::operator new(size, tag); }
// Every unaligned form of delete, so none of them meets an allocation of another allocator (ASan
// checks); the aligned forms stay the library's, as do their news.
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

// ---- independent reference ---------------------------------------------------------------------

// World transforms by glm alone: world(parent) * T0 * M(q), mimic followers from their leaders.
std::vector<glm::mat4> referenceWorld(const Skeleton& skeleton, std::vector<float> params) {
  for (const JointDesc& joint : skeleton.joints()) {
    if (joint.mimic) {
      const JointDesc& leader = skeleton.joint(joint.mimic->leader);
      params[joint.firstParam] = joint.mimic->multiplier * params[leader.firstParam] + joint.mimic->offset;
    }
  }
  std::vector<glm::mat4> world(skeleton.jointCount());
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& joint = skeleton.joint(j);
    const glm::mat4 local =
        test::referenceRest(joint.offset) *
        test::referenceMotion(joint.type, joint.axis, joint.order,
                              std::span<const float>(params).subspan(joint.firstParam, joint.paramCount()));
    world[j] = joint.parent == kNoParent ? local : world[joint.parent] * local;
  }
  return world;
}

glm::vec3 position(const glm::mat4& m, const glm::vec3& local = glm::vec3(0.0f)) {
  return glm::vec3(m * glm::vec4(local, 1.0f));
}

// The angle of the rotation taking a to b, through glm's quaternions.
float angleBetween(const glm::mat3& a, const glm::mat3& b) {
  const glm::quat q = glm::quat_cast(b * glm::transpose(a));
  return 2.0f * std::atan2(glm::length(glm::vec3(q.x, q.y, q.z)), std::abs(q.w));
}

// The rotation vector of r (axis * angle), through glm's quaternions.
glm::vec3 rotationVector(const glm::mat3& r) {
  glm::quat q = glm::quat_cast(r);
  if (q.w < 0.0f) q = -q;
  const glm::vec3 v(q.x, q.y, q.z);
  const float s = glm::length(v);
  return s < 1e-12f ? 2.0f * v : v * (2.0f * std::atan2(s, q.w) / s);
}

bool inLimits(const Skeleton& skeleton, const std::vector<float>& params) {
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    if (!(params[p] >= limit.min && params[p] <= limit.max)) return false;
  }
  return withinLimits(skeleton, Pose{params});  // and every swing-twist joint inside its cone
}

bool allFinite(const std::vector<float>& params) {
  return std::all_of(params.begin(), params.end(), [](float v) { return std::isfinite(v); });
}

Skeleton loadHumanRig() {
  auto result = io::loadRigFile(POSEKIT_SOURCE_DIR "/assets/rigs/human.json");
  REQUIRE(result.ok());
  return std::move(result).value();
}

JointIndex jointNamed(const Skeleton& skeleton, const char* name) {
  const auto j = skeleton.findJoint(name);
  REQUIRE(j.has_value());
  return *j;
}

// ---- random rigs -------------------------------------------------------------------------------

float uniform(std::mt19937& rng, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }

glm::vec3 randomUnit(std::mt19937& rng) {
  for (;;) {
    const glm::vec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const float l = glm::length(v);
    if (l > 0.2f && l <= 1.0f) return v / l;
  }
}

// A chain of `types` (cycled over `count` joints) with random rest offsets (0.1 .. 0.4 m, any
// rotation in any order), random axes and Euler orders, and a fixed tip. With `limited`, every
// parameter gets a random range around 0 (angles within +-2.5 rad, lengths within +-0.5 m).
Skeleton randomChain(std::mt19937& rng, const std::vector<JointType>& types, int count, bool limited,
                     std::optional<EulerOrder> order = std::nullopt) {
  std::vector<JointSpec> specs;
  for (int i = 0; i <= count; ++i) {
    const JointType type = i == count ? JointType::Fixed : types[static_cast<std::size_t>(i) % types.size()];
    JointSpec s = spec("j" + std::to_string(i), i == 0 ? std::nullopt : std::optional<std::string>("j" + std::to_string(i - 1)),
                       type, i == 0 ? glm::vec3(0.0f) : randomUnit(rng) * uniform(rng, 0.1f, 0.4f));
    s.offset.rotation = glm::vec3(uniform(rng, -3, 3), uniform(rng, -1.5f, 1.5f), uniform(rng, -3, 3));
    s.offset.order = kAllEulerOrders[rng() % 6];
    s.axis = randomUnit(rng);
    s.order = order ? *order : kAllEulerOrders[rng() % 6];
    if (limited) {
      for (int p = 0; p < paramCount(type); ++p) {
        const bool angle = traits(type).paramKinds[p] == ParamKind::Angle;
        const float reach = angle ? 2.5f : 0.5f;
        s.limits[p] = ParamLimit{-uniform(rng, 0.3f, 1.0f) * reach, uniform(rng, 0.3f, 1.0f) * reach, 0.0f};
      }
    }
    specs.push_back(s);
  }
  return test::build(specs, "random chain");
}

std::vector<float> randomPoseWithin(std::mt19937& rng, const Skeleton& skeleton, float fraction = 1.0f) {
  std::vector<float> params(skeleton.paramCount(), 0.0f);
  for (int p = 0; p < skeleton.paramCount(); ++p) {
    const ParamLimit& limit = skeleton.paramLimit(p);
    const bool angle = skeleton.joint(skeleton.jointOfParam(p)).paramKind(p - skeleton.joint(skeleton.jointOfParam(p)).firstParam) ==
                       ParamKind::Angle;
    const float lo = std::isfinite(limit.min) ? limit.min : (angle ? -3.0f : -0.5f);
    const float hi = std::isfinite(limit.max) ? limit.max : (angle ? 3.0f : 0.5f);
    const float mid = 0.5f * (lo + hi), half = 0.5f * (hi - lo) * fraction;
    params[p] = uniform(rng, mid - half, mid + half);
  }
  for (const JointDesc& joint : skeleton.joints()) {  // a swing-twist joint: inside its cone
    const int e = joint.eulerParam();
    if (!joint.swingTwist || e < 0) continue;
    const glm::vec3 angles = test::randomInsideSwingTwist(joint, rng, 0.95f * fraction);
    for (int k = 0; k < 3; ++k) params[e + k] = angles[k];
  }
  return params;
}

// A position target for `joint`'s origin, moving the joints up to `chainRoot`.
IkEffector reach(JointIndex joint, glm::vec3 target, JointIndex chainRoot = kNoParent) {
  IkEffector e;
  e.joint = joint;
  e.targetPosition = target;
  e.chainRoot = chainRoot;
  return e;
}

IkEffector withRotation(IkEffector e, const glm::mat3& rotation) {
  e.targetRotation = rotation;
  return e;
}

IkEffector effectorAt(const Skeleton& skeleton, const std::vector<glm::mat4>& world, JointIndex joint, bool oriented,
                      glm::vec3 localPoint = glm::vec3(0.0f)) {
  (void)skeleton;
  IkEffector e;
  e.joint = joint;
  e.localPoint = localPoint;
  e.targetPosition = position(world[joint], localPoint);
  if (oriented) e.targetRotation = glm::mat3(world[joint]);
  return e;
}

}  // namespace

// ---- the Jacobian ------------------------------------------------------------------------------

TEST_CASE("ik: the analytic Jacobian matches central differences for every joint type and Euler order") {
  std::mt19937 rng(11);
  const float h = 1e-3f;
  for (JointType type : kAllJointTypes) {
    for (EulerOrder order : kAllEulerOrders) {
      CAPTURE(toString(type));
      CAPTURE(toString(order));
      // Three joints of the type between two revolute ones, so axes stand at arbitrary angles.
      const Skeleton rig = randomChain(rng, {JointType::Revolute, type, type, type, JointType::Prismatic}, 5, false, order);
      const std::vector<float> params = randomPoseWithin(rng, rig);
      IkWorkspace workspace(rig);
      const JointIndex tip = rig.jointCount() - 1;
      const glm::vec3 localPoint(0.05f, -0.1f, 0.2f);
      const IkEffector effector = effectorAt(rig, referenceWorld(rig, params), tip, true, localPoint);
      const int n = rig.paramCount();
      std::vector<double> jacobian(static_cast<std::size_t>(6 * n));
      computeIkJacobian(rig, std::span(&effector, 1), params, workspace, {}, jacobian);
      for (int p = 0; p < n; ++p) {
        CAPTURE(p);
        std::vector<float> plus = params, minus = params;
        plus[p] += h;
        minus[p] -= h;
        const auto wp = referenceWorld(rig, plus), wm = referenceWorld(rig, minus);
        const glm::vec3 dPosition = (position(wp[tip], localPoint) - position(wm[tip], localPoint)) / (2.0f * h);
        const glm::vec3 dRotation = rotationVector(glm::mat3(wp[tip]) * glm::transpose(glm::mat3(wm[tip]))) / (2.0f * h);
        for (int r = 0; r < 3; ++r) {
          CHECK(jacobian[static_cast<std::size_t>(r * n + p)] == doctest::Approx(dPosition[r]).epsilon(2e-3).scale(1.0));
          CHECK(jacobian[static_cast<std::size_t>((r + 3) * n + p)] == doctest::Approx(dRotation[r]).epsilon(2e-3).scale(1.0));
        }
      }
    }
  }
}

TEST_CASE("ik: a leader's Jacobian column includes its follower's motion") {
  // Two revolute joints about z, 1 m apart; the second follows the first with multiplier 2.
  JointSpec follower = test::withAxis(spec("b", "a", JointType::Revolute, {1, 0, 0}), {0, 0, 1});
  follower.mimic = MimicSpec{"a", 2.0f, 0.0f};
  const Skeleton rig = test::build({test::withAxis(spec("a", std::nullopt, JointType::Revolute), {0, 0, 1}), follower,
                                    spec("tip", "b", JointType::Fixed, {1, 0, 0})});
  IkWorkspace workspace(rig);
  const IkEffector effector = reach(2, {2, 0, 0});
  std::vector<double> jacobian(3 * 2);
  computeIkJacobian(rig, std::span(&effector, 1), std::vector<float>{0.0f, 0.0f}, workspace, {}, jacobian);
  // d tip / d a at rest: a turns the tip (2 m out) at 1 m/rad, b (1 m out) at 2 x 1 m/rad: 4 m/rad along y.
  CHECK(jacobian[1 * 2 + 0] == doctest::Approx(4.0));
  CHECK(jacobian[1 * 2 + 1] == doctest::Approx(0.0));  // the follower has no column of its own
}

// ---- reaching ----------------------------------------------------------------------------------

TEST_CASE("ik: reachable 6-D targets are reached on random rigs of every joint type and Euler order") {
  std::mt19937 rng(5);
  struct Row { const char* name; std::vector<JointType> types; int count; };
  const Row rows[] = {
      {"revolute", {JointType::Revolute}, 7},
      {"prismatic and revolute", {JointType::Prismatic, JointType::Revolute}, 8},
      {"spherical", {JointType::Spherical}, 3},
      {"free", {JointType::Free}, 2},
      {"mixed", {JointType::Spherical, JointType::Fixed, JointType::Revolute, JointType::Prismatic, JointType::Free}, 6},
  };
  for (const Row& row : rows) {
    for (EulerOrder order : kAllEulerOrders) {
      for (int trial = 0; trial < 3; ++trial) {
        CAPTURE(row.name);
        CAPTURE(toString(order));
        CAPTURE(trial);
        const Skeleton rig = randomChain(rng, row.types, row.count, true, order);
        const std::vector<float> goal = randomPoseWithin(rng, rig, 0.8f);
        const JointIndex tip = rig.jointCount() - 1;
        const auto goalWorld = referenceWorld(rig, goal);
        const IkEffector effector = effectorAt(rig, goalWorld, tip, true, {0.1f, 0, 0});
        std::vector<float> params(rig.paramCount(), 0.0f);
        IkWorkspace workspace(rig);
        IkSettings settings;
        settings.maxRestarts = 50;
        const IkResult result = solveIk(rig, std::span(&effector, 1), params, workspace, settings);
        CHECK(result.converged);
        CHECK(inLimits(rig, params));
        const auto world = referenceWorld(rig, params);
        CHECK(glm::length(position(world[tip], {0.1f, 0, 0}) - effector.targetPosition) < 1.5e-4f);
        CHECK(angleBetween(glm::mat3(world[tip]), *effector.targetRotation) < 3e-4f);
        REQUIRE(result.residuals.size() == 1);
        CHECK(result.residuals[0].distance <= settings.positionTolerance);
      }
    }
  }
}

TEST_CASE("ik: the human arm reaches random targets from the chest, within limits") {
  const Skeleton human = loadHumanRig();
  const JointIndex tip = jointNamed(human, "hand_tip_l");
  const JointIndex chest = jointNamed(human, "chest");
  std::mt19937 rng(3);
  IkWorkspace workspace(human);
  // From the rest pose alone, goals from poses anywhere within the limits (the hand behind the
  // back) can end in a local minimum at a limit; random restarts within the limits find them.
  for (const int restarts : {0, 20}) {
    CAPTURE(restarts);
    int reached = 0;
    for (int trial = 0; trial < 40; ++trial) {
      // A goal pose moving only the chain, so its hand position is one the chain can reach.
      std::vector<float> goal = defaultPose(human).params;
      const std::vector<float> random = randomPoseWithin(rng, human);
      for (JointIndex j = tip; j != chest; j = human.parents()[j]) {
        const JointDesc& joint = human.joint(j);
        for (int k = 0; k < joint.paramCount(); ++k) goal[joint.firstParam + k] = random[joint.firstParam + k];
      }
      const IkEffector effector = reach(tip, position(referenceWorld(human, goal)[tip]), chest);
      std::vector<float> params = defaultPose(human).params;
      const std::vector<float> before = params;
      IkSettings settings;
      settings.maxRestarts = restarts;
      const IkResult result = solveIk(human, std::span(&effector, 1), params, workspace, settings);
      CHECK(inLimits(human, params));
      reached += result.converged ? 1 : 0;
      if (result.converged) CHECK(glm::length(position(referenceWorld(human, params)[tip]) - effector.targetPosition) < 1.5e-4f);
      // Nothing outside the chain moved: the chest (its fixed base), the head, the other arm.
      for (const char* name : {"hips", "spine", "chest", "neck", "head", "upper_arm_r", "thigh_l"}) {
        const JointDesc& joint = human.joint(jointNamed(human, name));
        for (int k = 0; k < joint.paramCount(); ++k) CHECK(params[joint.firstParam + k] == before[joint.firstParam + k]);
      }
    }
    CHECK(reached >= (restarts == 0 ? 30 : 40));
  }
}

TEST_CASE("ik: several effectors at once, one with an orientation, each with its chain") {
  const Skeleton human = loadHumanRig();
  std::mt19937 rng(8);
  const JointIndex handL = jointNamed(human, "hand_tip_l"), handR = jointNamed(human, "hand_tip_r");
  std::vector<float> goal = defaultPose(human).params;
  for (const char* name : {"upper_arm_l", "elbow_l", "wrist_l", "upper_arm_r", "elbow_r", "forearm_twist_r", "wrist_r"}) {
    const JointDesc& joint = human.joint(jointNamed(human, name));
    if (const int e = joint.eulerParam(); joint.swingTwist && e >= 0) {  // the shoulders: the middle of their cones
      const glm::vec3 angles = test::randomInsideSwingTwist(joint, rng, 0.4f);
      for (int k = 0; k < 3; ++k) goal[e + k] = angles[k];
      continue;
    }
    for (int k = 0; k < joint.paramCount(); ++k) {
      const ParamLimit& l = joint.limits[k];
      goal[joint.firstParam + k] = uniform(rng, 0.7f * l.min + 0.3f * l.max, 0.3f * l.min + 0.7f * l.max);
    }
  }
  const auto goalWorld = referenceWorld(human, goal);
  IkEffector left = effectorAt(human, goalWorld, handL, false);
  left.chainRoot = jointNamed(human, "clavicle_l");
  IkEffector right = effectorAt(human, goalWorld, handR, true);
  right.chainRoot = jointNamed(human, "clavicle_r");
  const IkEffector effectors[] = {left, right};
  std::vector<float> params = defaultPose(human).params;
  IkWorkspace workspace(human);
  IkSettings settings;
  settings.maxIterations = 300;
  const IkResult result = solveIk(human, effectors, params, workspace, settings);
  CHECK(result.converged);
  const auto world = referenceWorld(human, params);
  CHECK(glm::length(position(world[handL]) - left.targetPosition) < 1.5e-4f);
  CHECK(glm::length(position(world[handR]) - right.targetPosition) < 1.5e-4f);
  CHECK(angleBetween(glm::mat3(world[handR]), *right.targetRotation) < 3e-4f);
  for (const char* name : {"chest", "clavicle_l", "clavicle_r"}) {  // the chain roots and above
    const JointDesc& joint = human.joint(jointNamed(human, name));
    for (int k = 0; k < joint.paramCount(); ++k) CHECK(params[joint.firstParam + k] == 0.0f);
  }
}

// ---- limits, locks, mimic ----------------------------------------------------------------------

TEST_CASE("ik: limits are never exceeded, even for targets that need more") {
  const Skeleton arm = test::build({test::withLimit(spec("shoulder", std::nullopt, JointType::Revolute), 0, -0.5f, 0.5f),
                                    test::withLimit(spec("elbow", "shoulder", JointType::Revolute, {1, 0, 0}), 0, 0.0f, 1.0f),
                                    spec("tip", "elbow", JointType::Fixed, {1, 0, 0})});
  IkWorkspace workspace(arm);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const float angle = uniform(rng, -3.1f, 3.1f), radius = uniform(rng, 0.2f, 2.5f);
    const IkEffector effector = reach(2, {radius * std::cos(angle), radius * std::sin(angle), 0});
    std::vector<float> params = {uniform(rng, -0.5f, 0.5f), uniform(rng, 0.0f, 1.0f)};
    solveIk(arm, std::span(&effector, 1), params, workspace);
    CHECK(inLimits(arm, params));
  }
}

TEST_CASE("ik: locked parameters keep their values") {
  const Skeleton human = loadHumanRig();
  const JointIndex tip = jointNamed(human, "hand_tip_l");
  const JointDesc& upperArm = human.joint(jointNamed(human, "upper_arm_l"));
  const JointDesc& elbow = human.joint(jointNamed(human, "elbow_l"));
  std::vector<std::uint8_t> locked(human.paramCount(), 0);
  locked[upperArm.firstParam + 0] = 1;  // no twist
  locked[elbow.firstParam] = 1;
  std::vector<float> params = defaultPose(human).params;
  params[elbow.firstParam] = 0.8f;
  params[upperArm.firstParam] = 0.3f;
  const std::vector<float> before = params;
  const glm::vec3 start = position(referenceWorld(human, params)[tip]);
  const IkEffector effector = reach(tip, start + glm::vec3(-0.1f, 0.15f, 0.1f), jointNamed(human, "clavicle_l"));
  IkWorkspace workspace(human);
  IkSettings settings;
  settings.locked = locked;
  const IkResult result = solveIk(human, std::span(&effector, 1), params, workspace, settings);
  CHECK(params[upperArm.firstParam] == before[upperArm.firstParam]);
  CHECK(params[elbow.firstParam] == before[elbow.firstParam]);
  CHECK(params[upperArm.firstParam + 1] != before[upperArm.firstParam + 1]);  // the others did the work
  CHECK(result.residuals[0].distance < glm::length(glm::vec3(-0.1f, 0.15f, 0.1f)) * 0.5f);
}

TEST_CASE("ik: mimic followers move with their leaders and bound them by their own limits") {
  // A planar arm whose elbow follows the shoulder (x 0.5, +0.2 rad); the elbow's limit [0, 0.6]
  // bounds the shoulder to [-0.4, 0.8].
  JointSpec elbow = test::withLimit(spec("elbow", "shoulder", JointType::Revolute, {1, 0, 0}), 0, 0.0f, 0.6f);
  elbow.mimic = MimicSpec{"shoulder", 0.5f, 0.2f};
  const Skeleton arm = test::build({spec("base", std::nullopt, JointType::Prismatic), spec("shoulder", "base", JointType::Revolute),
                                    elbow, spec("tip", "elbow", JointType::Fixed, {1, 0, 0})});
  const int base = 0, shoulder = 1, follower = 2;
  IkWorkspace workspace(arm);
  SUBCASE("a reachable target: the coupled pose that reaches it") {
    // Prismatic base along z, shoulder 0.5: elbow 0.45.
    const std::vector<float> goal = {0.3f, 0.5f, 0.45f};
    const IkEffector effector = reach(3, position(referenceWorld(arm, goal)[3]));
    std::vector<float> params = {0.0f, 0.0f, 0.2f};
    const IkResult result = solveIk(arm, std::span(&effector, 1), params, workspace);
    CHECK(result.converged);
    CHECK(params[follower] == doctest::Approx(0.5f * params[shoulder] + 0.2f).epsilon(1e-6));
    CHECK(params[shoulder] == doctest::Approx(0.5f).epsilon(1e-3));
    CHECK(params[base] == doctest::Approx(0.3f).epsilon(1e-3));
  }
  SUBCASE("a target past the follower's limit: the leader stops where the follower does") {
    const std::vector<float> goal = {0.0f, 1.4f, 0.9f};  // as if the follower could reach 0.9
    const IkEffector effector = reach(3, position(referenceWorld(arm, goal)[3]));
    std::vector<float> params = {0.0f, 0.0f, 0.2f};
    solveIk(arm, std::span(&effector, 1), params, workspace);
    CHECK(inLimits(arm, params));
    CHECK(params[follower] == doctest::Approx(0.5f * params[shoulder] + 0.2f).epsilon(1e-6));
    CHECK(params[shoulder] <= 0.8f + 1e-6f);
  }
}

// ---- pins --------------------------------------------------------------------------------------

TEST_CASE("ik: pinned feet stay planted to 1e-5 m while the hips are dragged") {
  const Skeleton human = loadHumanRig();
  const JointIndex hips = jointNamed(human, "hips");
  const JointIndex ankleL = jointNamed(human, "ankle_l"), ankleR = jointNamed(human, "ankle_r");
  std::vector<float> params = defaultPose(human).params;
  params[human.joint(jointNamed(human, "knee_l")).firstParam] = 0.3f;  // not straight: room to move
  params[human.joint(jointNamed(human, "knee_r")).firstParam] = 0.3f;
  params[human.joint(jointNamed(human, "thigh_l")).firstParam] = -0.15f;
  params[human.joint(jointNamed(human, "thigh_r")).firstParam] = -0.15f;
  const auto startWorld = referenceWorld(human, params);
  IkWorkspace workspace(human);
  computeForwardKinematics(human, params, workspace.fk);
  const IkEffector effectors[] = {
      reach(hips, position(startWorld[hips]) + glm::vec3(0.03f, -0.06f, 0.04f)),
      pinEffector(workspace.fk.world, ankleL, true),
      pinEffector(workspace.fk.world, ankleR, false),
  };
  IkSettings settings;
  settings.positionTolerance = 2e-6f;
  settings.angleTolerance = 1e-5f;
  settings.maxIterations = 300;
  const IkResult result = solveIk(human, effectors, params, workspace, settings);
  CHECK(result.converged);
  const auto world = referenceWorld(human, params);
  CHECK(glm::length(position(world[hips]) - effectors[0].targetPosition) < 1e-5f);
  CHECK(glm::length(position(world[ankleL]) - position(startWorld[ankleL])) < 1e-5f);
  CHECK(glm::length(position(world[ankleR]) - position(startWorld[ankleR])) < 1e-5f);
  CHECK(angleBetween(glm::mat3(world[ankleL]), glm::mat3(startWorld[ankleL])) < 1e-4f);
  CHECK(inLimits(human, params));
}

TEST_CASE("ik: from straight legs on their knee limits, pinned feet hold while the hips are pulled down") {
  // Knees at 0, their limit: each leg is straight and singular (no joint turn shortens it to
  // first order), and the solve from there stalled with the feet pulled off their pins. solveIk
  // retries from the same start with the joints on a limit nudged inside.
  const Skeleton human = loadHumanRig();
  const JointIndex hips = jointNamed(human, "hips");
  const JointIndex ankleL = jointNamed(human, "ankle_l"), ankleR = jointNamed(human, "ankle_r");
  const JointIndex kneeL = jointNamed(human, "knee_l");
  REQUIRE(human.paramLimit(human.joint(kneeL).firstParam).min == 0.0f);
  for (const float down : {0.02f, 0.05f, 0.1f}) {
    CAPTURE(down);
    std::vector<float> params = defaultPose(human).params;
    REQUIRE(params[human.joint(kneeL).firstParam] == 0.0f);
    const auto startWorld = referenceWorld(human, params);
    IkWorkspace workspace(human);
    computeForwardKinematics(human, params, workspace.fk);
    const IkEffector effectors[] = {
        reach(hips, position(startWorld[hips]) - glm::vec3(0.0f, down, 0.0f)),
        pinEffector(workspace.fk.world, ankleL, true),
        pinEffector(workspace.fk.world, ankleR, true),
    };
    IkSettings settings;
    settings.maxIterations = 300;
    const IkResult result = solveIk(human, effectors, params, workspace, settings);
    CHECK(result.converged);
    const auto world = referenceWorld(human, params);
    CHECK(glm::length(position(world[hips]) - effectors[0].targetPosition) < 1e-3f);
    CHECK(glm::length(position(world[ankleL]) - position(startWorld[ankleL])) < 1e-3f);
    CHECK(glm::length(position(world[ankleR]) - position(startWorld[ankleR])) < 1e-3f);
    CHECK(params[human.joint(kneeL).firstParam] > 0.0f);  // the knees bend
    CHECK(inLimits(human, params));
  }
}

TEST_CASE("ik: a pin whose chain root is itself holds the pinned joint by stopping the others") {
  // Dragging the hand with the chest in its chain while the other hand is pinned with chain root
  // = itself: the chest may turn only in ways that keep the pinned hand where it is.
  const Skeleton human = loadHumanRig();
  const JointIndex handL = jointNamed(human, "hand_tip_l"), handR = jointNamed(human, "hand_tip_r");
  std::vector<float> params = defaultPose(human).params;
  IkWorkspace workspace(human);
  computeForwardKinematics(human, params, workspace.fk);
  const glm::vec3 pinned(workspace.fk.world[handR][3]);
  const IkEffector effectors[] = {
      reach(handL, glm::vec3(workspace.fk.world[handL][3]) + glm::vec3(-0.2f, 0.1f, 0.3f), jointNamed(human, "spine")),
      pinEffector(workspace.fk.world, handR, false, handR),
  };
  IkSettings settings;
  settings.positionTolerance = 2e-6f;
  settings.maxIterations = 300;
  const IkResult result = solveIk(human, effectors, params, workspace, settings);
  CHECK(result.converged);
  const auto world = referenceWorld(human, params);
  CHECK(glm::length(position(world[handR]) - pinned) < 1e-5f);
  const JointDesc& chest = human.joint(jointNamed(human, "chest"));
  CHECK(std::abs(params[chest.firstParam]) + std::abs(params[chest.firstParam + 1]) + std::abs(params[chest.firstParam + 2]) >
        1e-3f);  // the chest did move
}

// ---- unreachable and singular ------------------------------------------------------------------

TEST_CASE("ik: an unreachable target gives the closest point, the chain pointing at it, without NaN") {
  const Skeleton arm = test::makePlanarArm();  // links 1, 0.5, 0.25: reach 1.75
  const JointIndex tip = *arm.findJoint("tip");
  IkWorkspace workspace(arm);
  for (const glm::vec3 target : {glm::vec3(3, 2, 0), glm::vec3(-4, 0.5f, 0), glm::vec3(0, -10, 0), glm::vec3(1e6f, 1e6f, 0)}) {
    CAPTURE(target.x);
    CAPTURE(target.y);
    std::vector<float> params = {0.3f, 0.4f, -0.2f};
    const IkEffector effector = reach(tip, target);
    const IkResult result = solveIk(arm, std::span(&effector, 1), params, workspace);
    CAPTURE(result.iterations);
    REQUIRE(allFinite(params));
    CHECK_FALSE(result.converged);
    const glm::vec3 reached = position(referenceWorld(arm, params)[tip]);
    const glm::vec3 closest = 1.75f * glm::normalize(target);
    // Straightening towards a far target converges slowly (a straight joint's effect on the
    // distance is second order), so the closest point is held to 2 mm on the 1.75 m arm; a target
    // a thousand kilometres off is itself only known to float resolution (6e-8 of its distance).
    CHECK(glm::length(reached - closest) < 2e-3f + 2e-7f * glm::length(target));
    CHECK(std::isfinite(result.residuals[0].distance));
    CHECK(result.residuals[0].distance == doctest::Approx(glm::length(target) - 1.75f).epsilon(1e-3));
  }
  SUBCASE("in 3-D, with an orientation target as well") {
    const Skeleton human = loadHumanRig();
    const JointIndex hand = jointNamed(human, "hand_tip_l");
    IkWorkspace humanWorkspace(human);
    std::vector<float> params = defaultPose(human).params;
    const IkEffector effector = withRotation(reach(hand, {5, 8, -3}, jointNamed(human, "clavicle_l")), glm::mat3(1.0f));
    const IkResult result = solveIk(human, std::span(&effector, 1), params, humanWorkspace);
    CHECK(allFinite(params));
    CHECK(inLimits(human, params));
    CHECK(std::isfinite(result.residuals[0].distance));
    CHECK(std::isfinite(result.residuals[0].angle));
  }
}

TEST_CASE("ik: a fully stretched arm moves toward a target beside it") {
  const Skeleton arm = test::makePlanarArm();  // straight along x at rest: a singular Jacobian
  const JointIndex tip = *arm.findJoint("tip");
  IkWorkspace workspace(arm);
  for (const glm::vec3 target : {glm::vec3(1.6f, 0.3f, 0), glm::vec3(1.2f, -0.5f, 0), glm::vec3(1.74f, 0.05f, 0)}) {
    CAPTURE(target);
    std::vector<float> params = {0.0f, 0.0f, 0.0f};
    const IkEffector effector = reach(tip, target);
    const IkResult result = solveIk(arm, std::span(&effector, 1), params, workspace);
    REQUIRE(allFinite(params));
    CHECK(result.converged);
    CHECK(glm::length(position(referenceWorld(arm, params)[tip]) - target) < 1.5e-4f);
  }
}

// ---- two bones ---------------------------------------------------------------------------------

TEST_CASE("ik: two-bone chains are found past a forearm twist") {
  const Skeleton human = loadHumanRig();
  const auto arm = findTwoBoneChain(human, jointNamed(human, "hand_tip_l"));
  REQUIRE(arm.has_value());
  CHECK(human.joint(arm->upper).name == "upper_arm_l");
  CHECK(human.joint(arm->middle).name == "elbow_l");
  const auto leg = findTwoBoneChain(human, jointNamed(human, "ankle_r"));
  REQUIRE(leg.has_value());
  CHECK(human.joint(leg->upper).name == "thigh_r");
  CHECK(human.joint(leg->middle).name == "knee_r");
  CHECK_FALSE(findTwoBoneChain(human, jointNamed(human, "head")).has_value());
}

TEST_CASE("ik: the two-bone solver reaches targets with the middle joint on the pole's side") {
  const Skeleton human = loadHumanRig();
  const auto leg = findTwoBoneChain(human, jointNamed(human, "ankle_l"));
  REQUIRE(leg.has_value());
  std::mt19937 rng(4);
  const glm::vec3 pole(0, 0, 1);  // knees forward
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<float> params = defaultPose(human).params;
    const glm::vec3 hip = position(referenceWorld(human, params)[leg->upper]);
    // Below the hip, 0.45 .. 0.8 m away, somewhat forward: knees within their limits can do it.
    const glm::vec3 target = hip + glm::normalize(glm::vec3(uniform(rng, -0.3f, 0.3f), -1.0f, uniform(rng, -0.1f, 0.5f))) *
                                       uniform(rng, 0.45f, 0.8f);
    CAPTURE(target);
    const TwoBoneResult result = solveTwoBone(human, *leg, target, pole, params);
    CHECK(result.reached);
    CHECK(inLimits(human, params));
    const auto world = referenceWorld(human, params);
    CHECK(glm::length(position(world[leg->end]) - target) < 1e-4f);
    const glm::vec3 line = glm::normalize(target - hip);
    const glm::vec3 knee = position(world[leg->middle]) - hip;
    CHECK(glm::dot(knee - glm::dot(knee, line) * line, pole) > 0.0f);
  }
}

TEST_CASE("ik: sweeping a two-bone target through the pole axis never flips the middle joint") {
  const Skeleton human = test::makeHuman();  // LeftArm spherical without limits, LeftForeArm [0, 2.6]
  const TwoBoneChain arm{*human.findJoint("LeftArm"), *human.findJoint("LeftForeArm"), *human.findJoint("LeftHand"), {}};
  std::vector<float> params(human.paramCount(), 0.0f);
  const glm::vec3 shoulder(0.17f, 1.45f, 0.0f);
  for (const glm::vec3 pole : {glm::vec3(0, -1, 0), glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, -1, 1))}) {
    CAPTURE(pole);
    // The target runs along a line crossing the pole axis (shoulder + s * pole) at 0.4 m.
    const glm::vec3 across = glm::normalize(glm::cross(pole, glm::vec3(0.3f, 0.5f, 0.7f)));
    glm::vec3 previousElbow(0.0f);
    float previousAngle = 0.0f;
    for (int step = 0; step <= 200; ++step) {
      const float t = -0.2f + 0.4f * static_cast<float>(step) / 200.0f;
      const glm::vec3 target = shoulder + 0.4f * pole + t * across;
      const TwoBoneResult result = solveTwoBone(human, arm, target, pole, params);
      CHECK(result.reached);
      const auto world = referenceWorld(human, params);
      const glm::vec3 elbow = position(world[arm.middle]) - shoulder;
      const float angle = params[human.joint(arm.middle).firstParam];
      if (step > 0) {
        CAPTURE(t);
        CHECK(std::acos(std::clamp(glm::dot(glm::normalize(elbow), glm::normalize(previousElbow)), -1.0f, 1.0f)) <=
              test::kPiF / 6.0f);
        CHECK(std::abs(angle - previousAngle) <= test::kPiF / 6.0f);
      }
      previousElbow = elbow;
      previousAngle = angle;
    }
    // Past the axis the chain has turned over to the pole's side again.
    const glm::vec3 line = glm::normalize(0.4f * pole + 0.2f * across);
    CHECK(glm::dot(previousElbow - glm::dot(previousElbow, line) * line, pole) > 0.0f);
  }
}

TEST_CASE("ik: the two-bone solver points an out-of-reach chain at the target") {
  const Skeleton human = test::makeHuman();
  const TwoBoneChain arm{*human.findJoint("LeftArm"), *human.findJoint("LeftForeArm"), *human.findJoint("LeftHand"), {}};
  std::vector<float> params(human.paramCount(), 0.0f);
  params[human.joint(arm.middle).firstParam] = 1.0f;
  const glm::vec3 shoulder(0.17f, 1.45f, 0.0f);
  const glm::vec3 target = shoulder + glm::vec3(0.2f, 0.5f, 0.6f);  // 0.81 m away; the arm is 0.53 m
  const TwoBoneResult result = solveTwoBone(human, arm, target, {0, -1, 0}, params);
  CHECK_FALSE(result.reached);
  const glm::vec3 hand = position(referenceWorld(human, params)[arm.end]);
  CHECK(glm::length(hand - (shoulder + 0.53f * glm::normalize(target - shoulder))) < 1e-4f);
  CHECK(result.distance == doctest::Approx(glm::length(target - shoulder) - 0.53f).epsilon(1e-4));
}

TEST_CASE("ik: the two-bone solver composes a posed path with every joint type and rotated rest offsets") {
  // Moved ancestors of every type (free, spherical, prismatic, revolute), a spherical or free upper
  // joint, a twist and a bent wrist between the middle joint and the end, an end point off the
  // tip's origin; all rest offsets rotated. The target is where another pose of the upper and
  // middle joints puts the end point, so it can be reached; the pole is that pose's elbow.
  std::mt19937 rng(11);
  int swivelChecks = 0;
  for (int trial = 0; trial < 40; ++trial) {
    CAPTURE(trial);
    const JointType upperType = trial % 2 == 0 ? JointType::Spherical : JointType::Free;
    const Skeleton chain = randomChain(rng,
                                       {JointType::Free, JointType::Spherical, JointType::Prismatic, JointType::Revolute,
                                        upperType, JointType::Revolute, JointType::Revolute, JointType::Spherical},
                                       8, false);
    const TwoBoneChain arm{4, 5, 8, randomUnit(rng) * 0.1f};
    const std::vector<float> goal = randomPoseWithin(rng, chain);
    const auto goalWorld = referenceWorld(chain, goal);
    const glm::vec3 target = position(goalWorld[arm.end], arm.endPoint);
    const glm::vec3 pole = position(goalWorld[arm.middle]) - position(goalWorld[arm.upper]);
    // The start: the goal with the upper joint's angles (not a free one's translation) and the
    // middle angle elsewhere.
    std::vector<float> params = goal;
    const std::vector<float> other = randomPoseWithin(rng, chain);
    const JointDesc& upper = chain.joint(arm.upper);
    const int firstAngle = upper.firstParam + (upperType == JointType::Free ? 3 : 0);
    for (int p = firstAngle; p < firstAngle + 3; ++p) params[p] = other[p];
    params[chain.joint(arm.middle).firstParam] = other[chain.joint(arm.middle).firstParam];
    const std::vector<float> before = params;

    const TwoBoneResult result = solveTwoBone(chain, arm, target, pole, params);
    const auto world = referenceWorld(chain, params);
    const float distance = glm::length(position(world[arm.end], arm.endPoint) - target);
    CHECK(result.reached);
    CHECK(distance < 1.5e-4f);
    CHECK(std::abs(result.distance - distance) < 1e-5f);  // the solver's own check agrees with FK
    for (int p = 0; p < chain.paramCount(); ++p) {
      const bool solved = (p >= upper.firstParam && p < upper.firstParam + upper.paramCount()) ||
                          p == chain.joint(arm.middle).firstParam;
      // A free upper joint's translation is not the solver's to change.
      const bool translation = upperType == JointType::Free && p >= upper.firstParam && p < upper.firstParam + 3;
      if (!solved || translation) CHECK(params[p] == before[p]);
    }
    // Away from the pole axis the middle joint turns all the way to the pole's side.
    const glm::vec3 shoulder = position(world[arm.upper]);
    const glm::vec3 line = glm::normalize(target - shoulder);
    const glm::vec3 polePerp = pole - glm::dot(pole, line) * line;
    const glm::vec3 elbow = position(world[arm.middle]) - shoulder;
    const glm::vec3 elbowPerp = elbow - glm::dot(elbow, line) * line;
    if (glm::length(polePerp) > 0.6f * glm::length(pole) && glm::length(elbowPerp) > 1e-3f) {
      ++swivelChecks;
      CHECK(glm::dot(glm::normalize(elbowPerp), glm::normalize(polePerp)) > 0.999f);
    }
  }
  CHECK(swivelChecks >= 20);
}

// ---- Auto IK chains ----------------------------------------------------------------------------

TEST_CASE("ik: the Auto IK chain root is the nearest ancestor with more than one child") {
  const Skeleton human = loadHumanRig();
  const auto j = [&](const char* name) { return jointNamed(human, name); };
  CHECK(autoChainRoot(human, j("hand_tip_l")) == j("chest"));
  CHECK(autoChainRoot(human, j("toe_r")) == j("hips"));
  CHECK(autoChainRoot(human, j("head_end")) == j("head"));  // head holds head_end and jaw
  CHECK(autoChainRoot(human, j("hips")) == kNoParent);  // the world: the whole figure moves
  CHECK(lengthenChain(human, j("chest")) == j("spine"));
  CHECK(lengthenChain(human, j("hips")) == kNoParent);
  CHECK(lengthenChain(human, kNoParent) == kNoParent);
  CHECK(shortenChain(human, j("chest"), j("hand_tip_l")) == j("clavicle_l"));
  CHECK(shortenChain(human, kNoParent, j("hand_tip_l")) == j("hips"));
  CHECK(shortenChain(human, j("wrist_l"), j("hand_tip_l")) == j("wrist_l"));  // only the tip moves already
}

// ---- allocation ---------------------------------------------------------------------------------

TEST_CASE("ik: solves allocate nothing once the workspace is sized") {
  const Skeleton human = loadHumanRig();
  IkWorkspace workspace(human);
  std::vector<float> params = defaultPose(human).params;
  params[human.joint(jointNamed(human, "knee_l")).firstParam] = 0.3f;
  computeForwardKinematics(human, params, workspace.fk);
  const IkEffector effectors[] = {
      withRotation(reach(jointNamed(human, "hand_tip_l"), {3.0f, 1.2f, 0.4f}, jointNamed(human, "chest")), glm::mat3(1.0f)),
      reach(jointNamed(human, "hips"), {0.0f, 0.9f, 0.05f}),
      pinEffector(workspace.fk.world, jointNamed(human, "ankle_l"), true),
  };
  IkSettings settings;
  settings.maxRestarts = 3;  // the hand target is out of reach: every restart runs
  const auto chain = findTwoBoneChain(human, jointNamed(human, "ankle_r"));
  REQUIRE(chain.has_value());
  // The counter sees allocations at all:
  allocations = 0;
  countAllocations = true;
  { const std::vector<int> probe(10, 1); CHECK(probe.size() == 10); }
  countAllocations = false;
  CHECK(allocations.load() == 1);
  allocations = 0;
  countAllocations = true;
  const IkResult result = solveIk(human, effectors, params, workspace, settings);
  const TwoBoneResult twoBone = solveTwoBone(human, *chain, {-0.1f, 0.2f, 0.2f}, {0, 0, 1}, params);
  countAllocations = false;
  CHECK(allocations.load() == 0);
  CHECK(result.restarts == 3);
  CHECK(std::isfinite(twoBone.distance));
}

// ---- caller bugs -------------------------------------------------------------------------------

TEST_CASE("ik: caller bugs throw std::invalid_argument naming the function") {
  const Skeleton arm = test::makePlanarArm();
  IkWorkspace workspace(arm, 1);
  std::vector<float> params(3, 0.0f);
  const IkEffector good = reach(3, glm::vec3(0.0f));
  const IkEffector two[] = {good, good};
  std::vector<float> wrongSize(2, 0.0f);
  CHECK_THROWS_WITH_AS(solveIk(arm, std::span(&good, 1), wrongSize, workspace),
                       "solveIk: params has 2 values, skeleton has 3 parameters", std::invalid_argument);
  CHECK_THROWS_WITH_AS(solveIk(arm, two, params, workspace), "solveIk: 2 effectors, workspace holds 1",
                       std::invalid_argument);
  const IkEffector badRoot = reach(1, glm::vec3(0.0f), 2);
  CHECK_THROWS_WITH_AS(solveIk(arm, std::span(&badRoot, 1), params, workspace),
                       "solveIk: effector 0: chain root 2 is not joint 1 or one of its ancestors", std::invalid_argument);
}
