// ik_bench: posekit's inverse kinematics, and Orocos KDL's ChainIkSolverPos_LMA on the same
// targets in the same process.
//
//   TwoBone/HumanArm     solveTwoBone on the human rig's left arm (upper_arm_l, elbow_l, hand tip),
//                        from the rest pose, 1,000 targets of random upper arm and elbow poses in
//                        turn, each with its pose's elbow direction as the pole
//   Dls/HumanArm         solveIk, hand_tip_l position target, chain root chest (the 11 DOFs from
//                        the clavicle to the wrist move), 1,000 targets of random poses of those
//                        joints, tolerance 1e-4 m, from the rest pose, up to 20 random restarts
//   Panda/posekit        the TRAC-IK protocol: Panda (tests/data/real/urdf/panda.urdf, 7 axes),
//   Panda/kdl_lma        10,000 random configurations within the limits -> FK -> 6-D target of
//   Panda/kdl_lma_restarts  the hand; start from the rig's default configuration; tolerance 1e-5
//                        (m and rad); 5 ms per solve. posekit: DLS with random restarts within
//                        the limits until the 5 ms are used up (what TRAC-IK does). kdl_lma: one
//                        LMA run (its defaults: 500 iterations) with equal weights on position and
//                        rotation, so its 1e-5 means the same as ours; kdl_lma_restarts: the same
//                        with random restarts within the limits inside the 5 ms.
// The Panda benchmarks run the whole protocol once and report counters: success_pct (reached
// 1e-5 within 5 ms), mean_us and p99_us (wall time per solve, successful or not), mean_cpu_us
// (this thread's CPU time per solve, which other load on the machine inflates less) and, for KDL,
// limits_ok_pct (solutions within the joint limits: LMA does not enforce them); for posekit,
// late_pct (converged, but after the 5 ms), iterations and restarts per solve.
// Before timing, the KDL chain built from our skeleton is checked against our FK (1e-5) and the
// program aborts on a mismatch.
//
// Typical run (Release build):
//   ik_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "bench_animations.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/ik/ik_solver.hpp"
#include "posekit/ik/two_bone.hpp"
#include "posekit/io/urdf_import.hpp"
#include "posekit/pose/pose.hpp"

namespace {

using namespace posekit;
using Clock = std::chrono::steady_clock;

// This thread's CPU time in microseconds: beside wall time, since other processes share the machine.
double threadCpuMicros() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

constexpr unsigned kSeed = 20261216u;
constexpr int kHumanTargets = 1000;
constexpr int kPandaTargets = 10000;
constexpr double kPandaTolerance = 1e-5;
constexpr auto kPandaTimeLimit = std::chrono::milliseconds(5);

[[noreturn]] void fail(const std::string& message) { bench::fail("ik_bench", message); }

JointIndex jointNamed(const Skeleton& skeleton, const char* name) {
  const auto j = skeleton.findJoint(name);
  if (!j) fail(std::string("no joint '") + name + "'");
  return *j;
}

float angleBetween(const glm::mat3& a, const glm::mat3& b) {
  const glm::quat q = glm::quat_cast(b * glm::transpose(a));
  return 2.0f * std::atan2(glm::length(glm::vec3(q.x, q.y, q.z)), std::abs(q.w));
}

// ---- the human rig -----------------------------------------------------------------------------

struct HumanArm {
  Skeleton skeleton = bench::loadHuman("ik_bench");
  JointIndex tip = jointNamed(skeleton, "hand_tip_l");
  JointIndex chest = jointNamed(skeleton, "chest");
  std::vector<float> rest = defaultPose(skeleton).params;
  std::vector<glm::vec3> targets;  // hand tips of random arm poses within the limits
  std::vector<glm::vec3> poles;    // the same poses' elbows, from the shoulder

  // The joints `moving` take random values; everything else stays at rest.
  explicit HumanArm(std::initializer_list<const char*> moving) {
    std::mt19937 rng(kSeed);
    FkBuffers buffers(skeleton);
    for (int i = 0; i < kHumanTargets; ++i) {
      std::vector<float> pose = rest;
      for (const char* name : moving) {
        const JointDesc& joint = skeleton.joint(jointNamed(skeleton, name));
        if (joint.swingTwist) {  // the shoulder: its angles take no min or max, its cone limits them
          const glm::vec3 angles = bench::randomInsideSwingTwist(joint, rng);
          for (int k = 0; k < 3; ++k) pose[joint.firstParam + k] = angles[k];
          continue;
        }
        for (int k = 0; k < joint.paramCount(); ++k) {
          pose[joint.firstParam + k] = bench::randomParam(rng, joint.limits[k], joint.paramKind(k));
        }
      }
      computeForwardKinematics(skeleton, pose, buffers);
      targets.emplace_back(buffers.world[tip][3]);
      const JointIndex elbow = jointNamed(skeleton, "elbow_l"), shoulder = jointNamed(skeleton, "upper_arm_l");
      poles.push_back(glm::vec3(buffers.world[elbow][3]) - glm::vec3(buffers.world[shoulder][3]));
    }
  }
};

void twoBoneHumanArm(benchmark::State& state) {
  static const HumanArm human({"upper_arm_l", "elbow_l"});
  const auto chain = findTwoBoneChain(human.skeleton, human.tip);
  if (!chain) fail("no two-bone chain ends at hand_tip_l");
  std::vector<float> params = human.rest;
  std::size_t next = 0;
  int reached = 0, solves = 0;
  for (auto _ : state) {
    std::copy(human.rest.begin(), human.rest.end(), params.begin());
    const TwoBoneResult result = solveTwoBone(human.skeleton, *chain, human.targets[next], human.poles[next], params);
    benchmark::DoNotOptimize(result);
    reached += result.reached ? 1 : 0;
    ++solves;
    next = (next + 1) % human.targets.size();
  }
  state.counters["reached_pct"] = 100.0 * reached / std::max(solves, 1);
}
BENCHMARK(twoBoneHumanArm)->Name("TwoBone/HumanArm");

void dlsHumanArm(benchmark::State& state) {
  static const HumanArm human({"clavicle_l", "upper_arm_l", "elbow_l", "forearm_twist_l", "wrist_l"});
  IkWorkspace workspace(human.skeleton, 1);
  std::vector<float> params = human.rest;
  IkSettings settings;
  settings.positionTolerance = 1e-4f;
  settings.maxRestarts = 20;
  IkEffector effector;
  effector.joint = human.tip;
  effector.chainRoot = human.chest;
  std::size_t next = 0;
  int reached = 0, solves = 0;
  long iterations = 0;
  for (auto _ : state) {
    std::copy(human.rest.begin(), human.rest.end(), params.begin());
    effector.targetPosition = human.targets[next];
    const IkResult result = solveIk(human.skeleton, std::span(&effector, 1), params, workspace, settings);
    benchmark::DoNotOptimize(params.data());
    reached += result.converged ? 1 : 0;
    iterations += result.iterations;
    ++solves;
    next = (next + 1) % human.targets.size();
  }
  state.counters["reached_pct"] = 100.0 * reached / std::max(solves, 1);
  state.counters["iterations"] = static_cast<double>(iterations) / std::max(solves, 1);
}
BENCHMARK(dlsHumanArm)->Name("Dls/HumanArm");

// ---- Panda: the TRAC-IK protocol ---------------------------------------------------------------

Skeleton loadPanda() {
  auto result = io::loadUrdfFile(POSEKIT_PANDA_URDF_PATH);
  if (!result) fail("cannot load the Panda: " + result.error().toString());
  return std::move(result).value();
}

struct Panda {
  Skeleton skeleton = loadPanda();
  JointIndex hand = kNoParent;
  JointIndex base = kNoParent;       // panda_joint1's parent, the chain root: the 7 axes move
  std::vector<JointIndex> axes;      // the 7 revolute joints, base first
  std::vector<float> start;          // the rig's default configuration
  std::vector<glm::mat4> targets;    // world transforms of the hand
  KDL::Chain chain;
  KDL::Frame kdlFromWorld;           // the KDL chain's base is our root joint's frame

  Panda() {
    hand = jointNamed(skeleton, "panda_hand_joint");
    base = skeleton.parents()[jointNamed(skeleton, "panda_joint1")];
    start = defaultPose(skeleton).params;
    for (JointIndex j = hand; j != kNoParent; j = skeleton.parents()[j]) {
      if (skeleton.joint(j).type == JointType::Revolute) axes.insert(axes.begin(), j);
      if (skeleton.joint(j).type != JointType::Revolute && skeleton.joint(j).type != JointType::Fixed) {
        fail("the Panda's arm has a joint that is neither revolute nor fixed");
      }
    }
    if (axes.size() != 7) fail("the Panda has " + std::to_string(axes.size()) + " axes to its hand, not 7");
    buildKdlChain();
    std::mt19937 rng(kSeed);
    FkBuffers buffers(skeleton);
    for (int i = 0; i < kPandaTargets; ++i) {
      std::vector<float> q = randomConfiguration(rng);
      computeForwardKinematics(skeleton, q, buffers);
      targets.push_back(buffers.world[hand]);
      if (i < 100) checkKdlMatches(q, buffers.world[hand]);
    }
  }

  std::vector<float> randomConfiguration(std::mt19937& rng) const {
    std::vector<float> q = start;
    for (JointIndex j : axes) {
      const JointDesc& joint = skeleton.joint(j);
      q[joint.firstParam] = std::uniform_real_distribution<float>(joint.limits[0].min, joint.limits[0].max)(rng);
    }
    return q;
  }

  static KDL::Frame toKdl(const Transform& t) {
    const glm::mat3& r = t.rotation;  // glm: r[column][row]
    return KDL::Frame(KDL::Rotation(r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]),
                      KDL::Vector(t.translation.x, t.translation.y, t.translation.z));
  }
  static KDL::Frame toKdl(const glm::mat4& m) { return toKdl(fromMat4(m)); }

  // Each joint's rest offset as a fixed segment, each axis as a KDL::Joint about it: the same
  // T0 * R(axis, q) products our FK makes, from the root joint's frame (its parent is the world).
  void buildKdlChain() {
    std::vector<JointIndex> path;
    for (JointIndex j = hand; j != kNoParent; j = skeleton.parents()[j]) path.insert(path.begin(), j);
    kdlFromWorld = toKdl(inverse(skeleton.joint(path.front()).parentFromRest));
    Transform fixed;  // rest offsets since the last axis
    for (std::size_t i = 1; i < path.size(); ++i) {
      const JointDesc& joint = skeleton.joint(path[i]);
      fixed = fixed * joint.parentFromRest;
      if (joint.type != JointType::Revolute) continue;
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), toKdl(fixed)));
      chain.addSegment(KDL::Segment(KDL::Joint(joint.name, KDL::Vector(0, 0, 0),
                                               KDL::Vector(joint.axis.x, joint.axis.y, joint.axis.z), KDL::Joint::RotAxis),
                                    KDL::Frame::Identity()));
      fixed = Transform::identity();
    }
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), toKdl(fixed)));
  }

  KDL::JntArray toKdlJoints(const std::vector<float>& q) const {
    KDL::JntArray a(static_cast<unsigned>(axes.size()));
    for (std::size_t i = 0; i < axes.size(); ++i) a(static_cast<unsigned>(i)) = q[skeleton.joint(axes[i]).firstParam];
    return a;
  }

  void checkKdlMatches(const std::vector<float>& q, const glm::mat4& ours) const {
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::Frame frame;
    fk.JntToCart(toKdlJoints(q), frame);
    const KDL::Frame expected = kdlFromWorld * toKdl(ours);
    const KDL::Twist difference = KDL::diff(frame, expected);
    if (difference.vel.Norm() > 1e-5 || difference.rot.Norm() > 1e-5) {
      fail("the KDL chain disagrees with posekit's FK by " + std::to_string(difference.vel.Norm()) + " m, " +
           std::to_string(difference.rot.Norm()) + " rad");
    }
  }

  bool withinLimits(const KDL::JntArray& q) const {
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const ParamLimit& limit = skeleton.joint(axes[i]).limits[0];
      const double v = q(static_cast<unsigned>(i));
      if (!(v >= limit.min - 1e-9 && v <= limit.max + 1e-9)) return false;
    }
    return true;
  }
};

const Panda& panda() {
  static const Panda instance;
  return instance;
}

struct Tally {
  std::vector<double> micros;
  double cpuMicros = 0.0;
  int successes = 0;
  int withinLimits = 0;
  long iterations = 0;  // posekit only
  int late = 0;          // converged, but after the time limit
  long restarts = 0;

  void report(benchmark::State& state, bool limits) {
    std::sort(micros.begin(), micros.end());
    double sum = 0.0;
    for (double m : micros) sum += m;
    const double n = static_cast<double>(micros.size());
    state.counters["success_pct"] = 100.0 * successes / n;
    state.counters["mean_us"] = sum / n;
    state.counters["p99_us"] = micros[static_cast<std::size_t>(0.99 * (n - 1))];
    state.counters["mean_cpu_us"] = cpuMicros / n;
    if (limits) {
      state.counters["limits_ok_pct"] = 100.0 * withinLimits / n;
    } else {
      state.counters["iterations"] = static_cast<double>(iterations) / n;
      state.counters["restarts"] = static_cast<double>(restarts) / n;
      state.counters["late_pct"] = 100.0 * late / n;
    }
  }
};

void pandaPosekit(benchmark::State& state) {
  const Panda& robot = panda();
  IkWorkspace workspace(robot.skeleton, 1);
  IkSettings settings;
  settings.positionTolerance = static_cast<float>(kPandaTolerance);
  settings.angleTolerance = static_cast<float>(kPandaTolerance);
  settings.maxIterations = 50;  // per attempt; an attempt that has not converged by then restarts
  settings.maxRestarts = 1 << 20;
  settings.timeLimit = kPandaTimeLimit;
  std::vector<float> params = robot.start;
  for (auto _ : state) {
    Tally tally;
    for (const glm::mat4& target : robot.targets) {
      IkEffector effector;
      effector.joint = robot.hand;
      effector.targetPosition = glm::vec3(target[3]);
      effector.targetRotation = glm::mat3(target);
      effector.chainRoot = robot.base;
      std::copy(robot.start.begin(), robot.start.end(), params.begin());
      const double cpuBegin = threadCpuMicros();
      const auto begin = Clock::now();
      const IkResult result = solveIk(robot.skeleton, std::span(&effector, 1), params, workspace, settings);
      const auto elapsed = Clock::now() - begin;
      tally.cpuMicros += threadCpuMicros() - cpuBegin;
      tally.micros.push_back(std::chrono::duration<double, std::micro>(elapsed).count());
      // Checked again here, not taken from the solver: FK of the result against the target.
      computeForwardKinematics(robot.skeleton, params, workspace.fk);
      const glm::mat4& reached = workspace.fk.world[robot.hand];
      const bool ok = glm::length(glm::vec3(reached[3]) - effector.targetPosition) <= kPandaTolerance * 1.01 &&
                      angleBetween(glm::mat3(reached), *effector.targetRotation) <= kPandaTolerance * 1.5 &&
                      elapsed <= kPandaTimeLimit && withinLimits(robot.skeleton, Pose{params});
      tally.successes += ok ? 1 : 0;
      tally.withinLimits += withinLimits(robot.skeleton, Pose{params}) ? 1 : 0;
      tally.iterations += result.iterations;
      tally.late += result.converged && elapsed > kPandaTimeLimit ? 1 : 0;
      tally.restarts += result.restarts;
      benchmark::DoNotOptimize(result);
    }
    tally.report(state, false);
  }
}
BENCHMARK(pandaPosekit)->Name("Panda/posekit")->Iterations(1)->Unit(benchmark::kMillisecond);

void pandaKdl(benchmark::State& state, bool restarts) {
  const Panda& robot = panda();
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 1, 1, 1, 1;
  KDL::ChainIkSolverPos_LMA solver(robot.chain, weights, kPandaTolerance);
  KDL::ChainFkSolverPos_recursive fk(robot.chain);
  const KDL::JntArray start = robot.toKdlJoints(robot.start);
  KDL::JntArray q(start.rows()), init(start.rows());
  std::mt19937 rng(kSeed + 1);
  for (auto _ : state) {
    Tally tally;
    for (const glm::mat4& target : robot.targets) {
      const KDL::Frame goal = robot.kdlFromWorld * Panda::toKdl(target);
      init = start;
      const double cpuBegin = threadCpuMicros();
      const auto begin = Clock::now();
      bool ok = false;
      for (;;) {
        solver.CartToJnt(init, goal, q);
        KDL::Frame reached;
        fk.JntToCart(q, reached);
        const KDL::Twist error = KDL::diff(reached, goal);
        ok = error.vel.Norm() <= kPandaTolerance * 1.01 && error.rot.Norm() <= kPandaTolerance * 1.5;
        if (ok || !restarts || Clock::now() - begin >= kPandaTimeLimit) break;
        for (unsigned i = 0; i < init.rows(); ++i) {
          const ParamLimit& limit = robot.skeleton.joint(robot.axes[i]).limits[0];
          init(i) = std::uniform_real_distribution<double>(limit.min, limit.max)(rng);
        }
      }
      const auto elapsed = Clock::now() - begin;
      tally.cpuMicros += threadCpuMicros() - cpuBegin;
      tally.micros.push_back(std::chrono::duration<double, std::micro>(elapsed).count());
      tally.successes += ok && elapsed <= kPandaTimeLimit ? 1 : 0;
      tally.withinLimits += robot.withinLimits(q) ? 1 : 0;
    }
    tally.report(state, true);
  }
}
BENCHMARK_CAPTURE(pandaKdl, once, false)->Name("Panda/kdl_lma")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pandaKdl, restarts, true)->Name("Panda/kdl_lma_restarts")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
