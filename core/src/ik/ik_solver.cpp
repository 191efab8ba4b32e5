#include "posekit/ik/ik_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "posekit/math/conventions.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/pose/pose.hpp"

namespace posekit {
namespace {

// A mimic follower in parameter terms: param = multiplier * leaderParam + offset.
struct Coupling {
  int param;
  int leaderParam;
  float multiplier;
  float offset;
};

Coupling couplingOf(const Skeleton& skeleton, JointIndex follower) {
  const JointDesc& desc = skeleton.joint(follower);
  return {desc.firstParam, skeleton.joint(desc.mimic->leader).firstParam, desc.mimic->multiplier, desc.mimic->offset};
}

constexpr double kMaxDamping = 1e12;   // beyond this no step lowers the cost: a local minimum
constexpr double kMinDamping = 1e-12;
constexpr double kStall = 1e-2;       // a step gaining less than this fraction of the cost...
constexpr double kStallStep = 1e-5;   // ...moving no parameter more than this (rad, m) stalls
constexpr float kLimitNudge = 0.1f;    // rad or m: a start off a limit, at most a quarter of the range

// The rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix, through its
// quaternion, which stays accurate near 0 and near pi where acos of the trace does not.
glm::vec3 rotationVector(const glm::mat3& r) {
  glm::quat q = glm::quat_cast(r);
  if (q.w < 0.0f) q = -q;
  const glm::vec3 v(q.x, q.y, q.z);
  const float s = glm::length(v);
  if (!(s > 1e-20f)) return 2.0f * v;
  return v * (2.0f * std::atan2(s, q.w) / s);
}

// splitmix64: a few bytes of state, so restarts need no std::mt19937 (5 KB to seed every solve).
struct Random {
  std::uint64_t state;
  double uniform() {  // [0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
};

struct Evaluation {
  double cost = 0.0;     // the weighted squared error
  bool reached = false;  // every effector within tolerance
};

std::string str(std::size_t n) { return std::to_string(n); }

}  // namespace

// The solver's body, with access to the workspace's buffers.
struct IkSolveAccess {
  const Skeleton& skeleton;
  std::span<const IkEffector> effectors;
  IkWorkspace& ws;
  const IkSettings& settings;
  int rows = 0;
  int columns = 0;

  // Strings only on the way to a throw: a solve allocates nothing.
  void check(const char* function, std::size_t paramsSize) const {
    if (ws.jointCount_ != skeleton.jointCount() || ws.paramCount_ != skeleton.paramCount()) {
      throw std::invalid_argument(std::string(function) + ": workspace is sized for " + std::to_string(ws.jointCount_) + " joints and " +
                                  std::to_string(ws.paramCount_) + " parameters, skeleton has " +
                                  std::to_string(skeleton.jointCount()) + " and " +
                                  std::to_string(skeleton.paramCount()));
    }
    if (paramsSize != static_cast<std::size_t>(skeleton.paramCount())) {
      throw std::invalid_argument(std::string(function) + ": params has " + str(paramsSize) + " values, skeleton has " +
                                  std::to_string(skeleton.paramCount()) + " parameters");
    }
    if (effectors.size() > static_cast<std::size_t>(ws.maxEffectors_)) {
      throw std::invalid_argument(std::string(function) + ": " + str(effectors.size()) + " effectors, workspace holds " +
                                  std::to_string(ws.maxEffectors_));
    }
    if (!settings.locked.empty() && settings.locked.size() != paramsSize) {
      throw std::invalid_argument(std::string(function) + ": locked has " + str(settings.locked.size()) + " entries, skeleton has " +
                                  std::to_string(skeleton.paramCount()) + " parameters");
    }
    for (std::size_t e = 0; e < effectors.size(); ++e) {
      const IkEffector& effector = effectors[e];
      if (effector.joint < 0 || effector.joint >= skeleton.jointCount()) {
        throw std::invalid_argument(std::string(function) + ": effector " + str(e) + " has joint " + std::to_string(effector.joint) +
                                    ", skeleton has " + std::to_string(skeleton.jointCount()) + " joints");
      }
      if (effector.chainRoot == kNoParent) continue;
      JointIndex j = effector.joint;
      while (j != kNoParent && j != effector.chainRoot) j = skeleton.parents()[j];
      if (j == kNoParent) {
        throw std::invalid_argument(std::string(function) + ": effector " + str(e) + ": chain root " +
                                    std::to_string(effector.chainRoot) + " is not joint " +
                                    std::to_string(effector.joint) + " or one of its ancestors");
      }
    }
  }

  // Which parameters move (the columns), their limits, and how followers follow them.
  void setup() {
    const std::span<const JointIndex> parents = skeleton.parents();
    std::fill(ws.movable_.begin(), ws.movable_.end(), std::uint8_t{0});
    rows = 0;
    for (const IkEffector& effector : effectors) {
      for (JointIndex j = effector.joint; j != kNoParent && j != effector.chainRoot; j = parents[j]) ws.movable_[j] = 1;
      rows += effector.targetRotation ? 6 : 3;
    }
    std::fill(ws.columnOfParam_.begin(), ws.columnOfParam_.end(), -1);
    std::fill(ws.scaleOfParam_.begin(), ws.scaleOfParam_.end(), 0.0f);
    std::fill(ws.offsetOfParam_.begin(), ws.offsetOfParam_.end(), 0.0f);
    // Followers never move on their own: mark them with scale 1 for now, to skip them below.
    for (JointIndex follower : skeleton.mimicOrder()) ws.scaleOfParam_[couplingOf(skeleton, follower).param] = 1.0f;
    columns = 0;
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      if (ws.movable_[j] == 0) continue;
      const JointDesc& desc = skeleton.joint(j);
      for (int k = 0; k < desc.paramCount(); ++k) {
        const int p = desc.firstParam + k;
        if (ws.scaleOfParam_[p] != 0.0f) continue;  // a follower
        if (!settings.locked.empty() && settings.locked[p] != 0) continue;
        ws.columnOfParam_[p] = columns;
        ws.paramOfColumn_[columns] = p;
        ws.lower_[columns] = desc.limits[k].min;
        ws.upper_[columns] = desc.limits[k].max;
        ++columns;
      }
    }
    for (JointIndex follower : skeleton.mimicOrder()) ws.scaleOfParam_[couplingOf(skeleton, follower).param] = 0.0f;
    for (int v = 0; v < columns; ++v) ws.scaleOfParam_[ws.paramOfColumn_[v]] = 1.0f;
    // Leaders come before followers, so a follower of a follower finds its leader's column set.
    for (JointIndex follower : skeleton.mimicOrder()) {
      const Coupling c = couplingOf(skeleton, follower);
      const int column = ws.columnOfParam_[c.leaderParam];
      if (column < 0) continue;
      const float scale = c.multiplier * ws.scaleOfParam_[c.leaderParam];
      const float offset = c.multiplier * ws.offsetOfParam_[c.leaderParam] + c.offset;
      ws.columnOfParam_[c.param] = column;
      ws.scaleOfParam_[c.param] = scale;
      ws.offsetOfParam_[c.param] = offset;
      // The follower's limits bound its leader: min <= scale * q + offset <= max.
      const ParamLimit& limit = skeleton.paramLimit(c.param);
      if (scale > 0.0f) {
        ws.lower_[column] = std::max(ws.lower_[column], (limit.min - offset) / scale);
        ws.upper_[column] = std::min(ws.upper_[column], (limit.max - offset) / scale);
      } else if (scale < 0.0f) {
        ws.lower_[column] = std::max(ws.lower_[column], (limit.max - offset) / scale);
        ws.upper_[column] = std::min(ws.upper_[column], (limit.min - offset) / scale);
      }
    }
  }

  // Clamps the moving parameters of `pose` into their limits, projects the moving swing-twist
  // joints onto theirs (clampSwingTwist, as clampToLimits does; Euler values nearest those in
  // `reference` when given: the pose before the step, so a joint held at its cone does not drift
  // by whole turns) and applies mimic.
  void project(std::span<float> pose, std::span<const float> reference = {}) const {
    for (int v = 0; v < columns; ++v) {
      float& value = pose[ws.paramOfColumn_[v]];
      if (!(ws.lower_[v] <= ws.upper_[v])) {
        // Followers' limits leave the leader no room; keep it within its own and let it be.
        const ParamLimit& own = skeleton.paramLimit(ws.paramOfColumn_[v]);
        value = std::isnan(value) ? own.defaultValue : std::clamp(value, own.min, own.max);
        continue;
      }
      value = std::isnan(value) ? std::clamp(0.0f, ws.lower_[v], ws.upper_[v])
                                : std::clamp(value, ws.lower_[v], ws.upper_[v]);
    }
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      if (ws.movable_[j] != 0) clampSwingTwist(skeleton.joint(j), pose, reference);
    }
    applyMimic(skeleton, pose);
  }

  // FK of `pose` into ws.fk, the weighted error into ws.error_, residuals if asked.
  Evaluation evaluate(std::span<const float> pose, bool writeResiduals) {
    computeForwardKinematics(skeleton, pose, ws.fk);
    Evaluation result{0.0, true};
    int row = 0;
    for (std::size_t e = 0; e < effectors.size(); ++e) {
      const IkEffector& effector = effectors[e];
      const glm::mat4& world = ws.fk.world[effector.joint];
      const glm::vec3 point = glm::vec3(world * glm::vec4(effector.localPoint, 1.0f));
      const glm::vec3 delta = effector.targetPosition - point;
      const float distance = glm::length(delta);
      float angle = 0.0f;
      for (int k = 0; k < 3; ++k) ws.error_[row + k] = static_cast<double>(effector.weight) * delta[k];
      row += 3;
      if (effector.targetRotation) {
        const glm::vec3 omega = rotationVector(*effector.targetRotation * glm::transpose(glm::mat3(world)));
        angle = glm::length(omega);
        for (int k = 0; k < 3; ++k) ws.error_[row + k] = static_cast<double>(effector.rotationWeight) * omega[k];
        row += 3;
        if (!(angle <= settings.angleTolerance)) result.reached = false;
      }
      if (!(distance <= settings.positionTolerance)) result.reached = false;
      if (writeResiduals) ws.residuals_[e] = IkResidual{distance, angle};
    }
    for (int r = 0; r < rows; ++r) result.cost += ws.error_[r] * ws.error_[r];
    if (!std::isfinite(result.cost)) {
      result.cost = std::numeric_limits<double>::infinity();
      result.reached = false;
    }
    return result;
  }

  // Each moving parameter's world axis (and a point on it for rotations), from ws.fk.
  void computeAxes() {
    const std::span<const JointIndex> parents = skeleton.parents();
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
      const JointDesc& desc = skeleton.joint(j);
      const int count = desc.paramCount();
      bool moves = false;
      for (int k = 0; k < count; ++k) moves = moves || ws.columnOfParam_[desc.firstParam + k] >= 0;
      if (!moves) continue;
      // The frame the joint's motion acts in: world(parent) * T0.
      const glm::mat4& world = ws.fk.world[j];
      glm::mat3 frame = desc.parentFromRest.rotation;
      if (parents[j] != kNoParent) frame = glm::mat3(ws.fk.world[parents[j]]) * frame;
      const glm::vec3 origin(world[3]);
      const int p = desc.firstParam;
      switch (desc.type) {
        case JointType::Fixed:
          break;
        case JointType::Revolute:
        case JointType::Prismatic:
          ws.axis_[p] = frame * desc.axis;
          ws.origin_[p] = origin;
          break;
        case JointType::Spherical:
        case JointType::Free: {
          const int r = desc.type == JointType::Free ? p + 3 : p;
          if (desc.type == JointType::Free) {
            for (int c = 0; c < 3; ++c) ws.axis_[p + c] = frame[c];
          }
          // M = R_last R_middle R_first: the last axis stands in `frame`, the middle one turned by
          // the last rotation, the first one is the joint frame's own.
          const int first = eulerAxis(desc.order, 0), middle = eulerAxis(desc.order, 1), last = eulerAxis(desc.order, 2);
          const float s = ws.fk.sines[r + last], c = ws.fk.cosines[r + last];
          // R_last e_middle: middle and last are different axes; (last + 1) % 3 turns to (last + 2) % 3.
          glm::vec3 turned(0.0f);
          if (middle == (last + 1) % 3) {
            turned[middle] = c;
            turned[(last + 2) % 3] = s;
          } else {
            turned[middle] = c;
            turned[(last + 1) % 3] = -s;
          }
          ws.axis_[r + last] = frame[last];
          ws.axis_[r + middle] = frame * turned;
          ws.axis_[r + first] = glm::vec3(world[first]);
          for (int k = 0; k < 3; ++k) ws.origin_[r + k] = origin;
          break;
        }
      }
    }
  }

  // The Jacobian of the effector points (and orientations) by the columns, weighted or not, into
  // `out` (rows x stride, row-major; column v at out[row * stride + v]).
  void computeJacobian(double* out, int stride, bool weighted) {
    computeAxes();
    std::fill(out, out + static_cast<std::ptrdiff_t>(rows) * stride, 0.0);
    const std::span<const JointIndex> parents = skeleton.parents();
    int row = 0;
    for (const IkEffector& effector : effectors) {
      const glm::mat4& world = ws.fk.world[effector.joint];
      const glm::vec3 point = glm::vec3(world * glm::vec4(effector.localPoint, 1.0f));
      const double wp = weighted ? effector.weight : 1.0;
      const double wr = weighted ? effector.rotationWeight : 1.0;
      const bool oriented = effector.targetRotation.has_value();
      double* posRows = out + static_cast<std::ptrdiff_t>(row) * stride;
      double* rotRows = posRows + 3 * static_cast<std::ptrdiff_t>(stride);
      // Every ancestor, not only those up to the chain root: a follower above the chain root
      // moves with a leader inside it.
      for (JointIndex j = effector.joint; j != kNoParent; j = parents[j]) {
        const JointDesc& desc = skeleton.joint(j);
        for (int k = 0; k < desc.paramCount(); ++k) {
          const int p = desc.firstParam + k;
          const int column = ws.columnOfParam_[p];
          if (column < 0) continue;
          const double scale = ws.scaleOfParam_[p];
          const glm::vec3& axis = ws.axis_[p];
          const bool rotates = desc.paramKind(k) == ParamKind::Angle;
          const glm::vec3 dp = rotates ? glm::cross(axis, point - ws.origin_[p]) : axis;
          for (int c = 0; c < 3; ++c) posRows[c * stride + column] += wp * scale * dp[c];
          if (oriented && rotates) {
            for (int c = 0; c < 3; ++c) rotRows[c * stride + column] += wr * scale * axis[c];
          }
        }
      }
      row += oriented ? 6 : 3;
    }
  }

  // Solves (N + mu D) x = g by Cholesky into ws.step_, with N = J^T J (rebuilt into ws.normal_ each
  // call) and D its diagonal (floored, so a column that barely moves anything still gets damped);
  // frozen columns are held at zero. False when the matrix is not positive definite.
  bool solveStep(double mu) { return rows < columns ? solveStepByRows(mu) : solveStepByColumns(mu); }

  // The same step through the rows when there are fewer of them: with J' = J D^-1/2,
  // (J^T J + mu D) x = J^T e  <=>  x = D^-1/2 J'^T (J' J'^T + mu I)^-1 e, a rows x rows system.
  bool solveStepByRows(double mu) {
    const int n = columns, m = rows;
    const double* jac = ws.jacobian_.data();
    double maxDiagonal = 0.0;
    for (int v = 0; v < n; ++v) maxDiagonal = std::max(maxDiagonal, ws.diagonal_[v]);
    const double floor = std::max(maxDiagonal * 1e-6, 1e-30);
    double* inverseD = ws.step_.data();  // D^-1 per column for now (0 when frozen); x at the end
    for (int v = 0; v < n; ++v) inverseD[v] = ws.frozen_[v] != 0 ? 0.0 : 1.0 / std::max(ws.diagonal_[v], floor);
    double* a = ws.normal_.data();
    for (int i = 0; i < m; ++i) {
      for (int k = 0; k <= i; ++k) {
        double sum = 0.0;
        for (int v = 0; v < n; ++v) sum += jac[i * n + v] * jac[k * n + v] * inverseD[v];
        a[i * m + k] = sum;
      }
      a[i * m + i] += mu;
    }
    double* y = ws.normal_.data() + static_cast<std::ptrdiff_t>(m) * m;
    if (!choleskySolve(a, m, ws.stepError_.data(), y)) return false;
    for (int v = 0; v < n; ++v) {
      double sum = 0.0;
      for (int r = 0; r < m; ++r) sum += jac[r * n + v] * y[r];
      inverseD[v] *= sum;
      if (!std::isfinite(inverseD[v])) return false;
    }
    return true;
  }

  // a (m x m, lower triangle used) = L L^T in place, then L L^T x = b. False unless positive definite.
  static bool choleskySolve(double* a, int m, const double* b, double* x) {
    for (int i = 0; i < m; ++i) {
      for (int k = 0; k <= i; ++k) {
        double sum = a[i * m + k];
        for (int j = 0; j < k; ++j) sum -= a[i * m + j] * a[k * m + j];
        if (i == k) {
          if (!(sum > 0.0)) return false;
          a[i * m + i] = std::sqrt(sum);
        } else {
          a[i * m + k] = sum / a[k * m + k];
        }
      }
    }
    for (int i = 0; i < m; ++i) {
      double sum = b[i];
      for (int j = 0; j < i; ++j) sum -= a[i * m + j] * x[j];
      x[i] = sum / a[i * m + i];
    }
    for (int i = m - 1; i >= 0; --i) {
      double sum = x[i];
      for (int j = i + 1; j < m; ++j) sum -= a[j * m + i] * x[j];
      x[i] = sum / a[i * m + i];
    }
    return true;
  }

  bool solveStepByColumns(double mu) {
    const int n = columns;
    double* a = ws.normal_.data();
    const double* jac = ws.jacobian_.data();
    double maxDiagonal = 0.0;
    for (int v = 0; v < n; ++v) maxDiagonal = std::max(maxDiagonal, ws.diagonal_[v]);
    const double floor = std::max(maxDiagonal * 1e-6, 1e-30);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k <= i; ++k) {
        double sum = 0.0;
        if (ws.frozen_[i] == 0 && ws.frozen_[k] == 0) {
          for (int r = 0; r < rows; ++r) sum += jac[r * n + i] * jac[r * n + k];
        }
        a[i * n + k] = sum;
      }
      a[i * n + i] = ws.frozen_[i] != 0 ? 1.0 : ws.diagonal_[i] + mu * std::max(ws.diagonal_[i], floor);
    }
    // In-place Cholesky, lower triangle: a = L L^T.
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k <= i; ++k) {
        double sum = a[i * n + k];
        for (int m = 0; m < k; ++m) sum -= a[i * n + m] * a[k * n + m];
        if (i == k) {
          if (!(sum > 0.0)) return false;
          a[i * n + i] = std::sqrt(sum);
        } else {
          a[i * n + k] = sum / a[k * n + k];
        }
      }
    }
    double* x = ws.step_.data();
    for (int i = 0; i < n; ++i) {  // L y = g
      double sum = ws.frozen_[i] != 0 ? 0.0 : ws.gradient_[i];
      for (int m = 0; m < i; ++m) sum -= a[i * n + m] * x[m];
      x[i] = sum / a[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) {  // L^T x = y
      double sum = x[i];
      for (int m = i + 1; m < n; ++m) sum -= a[m * n + i] * x[m];
      x[i] = sum / a[i * n + i];
    }
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(x[i])) return false;
    }
    return true;
  }

  // J^T J's diagonal and J^T e from ws.jacobian_ and ws.error_; columns at a limit that the
  // gradient pushes outwards are frozen for this step (the projected gradient's active set).
  void prepareStep(std::span<const float> pose) {
    const int n = columns;
    const double* jac = ws.jacobian_.data();
    std::copy(ws.error_.begin(), ws.error_.begin() + rows, ws.stepError_.begin());
    for (int v = 0; v < n; ++v) {
      double diagonal = 0.0, gradient = 0.0;
      for (int r = 0; r < rows; ++r) {
        diagonal += jac[r * n + v] * jac[r * n + v];
        gradient += jac[r * n + v] * ws.error_[r];
      }
      ws.diagonal_[v] = diagonal;
      ws.gradient_[v] = gradient;
      const float value = pose[ws.paramOfColumn_[v]];
      const bool atLower = value <= ws.lower_[v] && gradient < 0.0;
      const bool atUpper = value >= ws.upper_[v] && gradient > 0.0;
      ws.frozen_[v] = atLower || atUpper || diagonal == 0.0 ? 1 : 0;
    }
  }

  // One Levenberg-Marquardt run from ws.current_ (`restartsLeft`: another attempt may follow). Returns the evaluation of ws.current_ at the end
  // (ws.fk then holds FK of it) and adds the linear solves made to `iterations`.
  Evaluation attempt(int& iterations, bool restartsLeft) {
    std::span<float> current(ws.current_);
    std::span<float> trial(ws.trial_);
    Evaluation now = evaluate(current, false);
    double mu = settings.initialDamping;
    bool needJacobian = true;
    bool fkIsCurrent = true;
    int stalls = 0;
    int solves = 0;
    while (!now.reached && solves < settings.maxIterations) {
      if (needJacobian) {
        if (!fkIsCurrent) evaluate(current, false);
        computeJacobian(ws.jacobian_.data(), columns, true);
        prepareStep(current);
        needJacobian = false;
      }
      ++solves;
      if (!solveStep(mu)) {
        mu *= 10.0;
        if (mu > kMaxDamping) break;
        continue;
      }
      std::copy(current.begin(), current.end(), trial.begin());
      for (int v = 0; v < columns; ++v) {
        const int p = ws.paramOfColumn_[v];
        trial[p] = static_cast<float>(static_cast<double>(current[p]) + ws.step_[v]);
      }
      project(trial, current);
      if (std::equal(trial.begin(), trial.end(), current.begin())) break;  // below float resolution
      const Evaluation next = evaluate(trial, false);
      fkIsCurrent = false;
      if (next.cost < now.cost) {
        // Small gains: creeping along a limit or into a local minimum. With a restart to come, a
        // fresh start does better; on the last attempt, keep going while the steps are not tiny,
        // to get the closest reach of an unreachable target.
        double largestStep = 0.0;
        for (int v = 0; v < columns; ++v) largestStep = std::max(largestStep, std::abs(ws.step_[v]));
        const bool small = now.cost - next.cost < kStall * now.cost && (restartsLeft || largestStep < kStallStep);
        stalls = small ? stalls + 1 : 0;
        std::swap(ws.current_, ws.trial_);
        current = std::span<float>(ws.current_);
        trial = std::span<float>(ws.trial_);
        now = next;
        fkIsCurrent = true;
        needJacobian = true;
        mu = std::max(mu * 0.1, kMinDamping);
        if (stalls >= 3) break;
      } else {
        mu *= 10.0;
        if (mu > kMaxDamping) break;
      }
    }
    iterations += solves;
    if (!fkIsCurrent) now = evaluate(current, false);
    return now;
  }

  // A random start for the moving parameters, from `start` where a range is unbounded.
  void randomStart(Random& random, std::span<const float> start) {
    std::copy(start.begin(), start.end(), ws.current_.begin());
    for (int v = 0; v < columns; ++v) {
      const int p = ws.paramOfColumn_[v];
      const JointDesc& desc = skeleton.joint(skeleton.jointOfParam(p));
      float lo = ws.lower_[v], hi = ws.upper_[v];
      if (desc.paramKind(p - desc.firstParam) == ParamKind::Angle) {
        lo = std::max(lo, -kPiF);
        hi = std::min(hi, kPiF);
      }
      if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) continue;
      ws.current_[p] = static_cast<float>(lo + (static_cast<double>(hi) - lo) * random.uniform());
    }
    project(ws.current_);
  }

  // ws.current_ = `start` clamped, with every moving parameter that sits on a limit moved
  // kLimitNudge inside it. False when none does.
  bool nudgedStart(std::span<const float> start) {
    std::copy(start.begin(), start.end(), ws.current_.begin());
    project(ws.current_);
    bool nudged = false;
    for (int v = 0; v < columns; ++v) {
      const float lo = ws.lower_[v], hi = ws.upper_[v];
      if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) continue;
      const float step = std::min(kLimitNudge, 0.25f * (hi - lo));
      float& value = ws.current_[ws.paramOfColumn_[v]];
      if (value <= lo) value = lo + step, nudged = true;
      else if (value >= hi) value = hi - step, nudged = true;
    }
    if (nudged) project(ws.current_);
    return nudged;
  }

  IkResult solve(std::span<float> params) {
    setup();
    const auto startTime = std::chrono::steady_clock::now();
    // The start, clamped, is the first attempt's.
    std::copy(params.begin(), params.end(), ws.best_.begin());
    project(ws.best_);
    std::copy(ws.best_.begin(), ws.best_.end(), ws.current_.begin());

    IkResult result;
    Random random{0x5eed0000ull ^ settings.seed};
    double bestCost = std::numeric_limits<double>::infinity();
    for (int attempt = 0;; ++attempt) {
      if (attempt > 0) randomStart(random, params);  // params still holds the start
      Evaluation outcome = this->attempt(result.iterations, attempt < settings.maxRestarts);
      if (outcome.cost < bestCost || attempt == 0) {
        bestCost = outcome.cost;
        std::copy(ws.current_.begin(), ws.current_.end(), ws.best_.begin());
      }
      // A limb held straight by its limit (a knee at 0) is singular: no joint turns it shorter
      // to first order, and from such a start the solver can stall with the target short of the
      // reach (a pinned foot pulled off its pin). Once more from the same start with the moving
      // joints that sit on a limit nudged inside it; the closer answer wins, so a target out of
      // reach keeps its straight-limbed one. Not a restart: it runs whatever maxRestarts says.
      if (attempt == 0 && !outcome.reached && nudgedStart(params)) {
        outcome = this->attempt(result.iterations, settings.maxRestarts > 0);
        if (outcome.cost < bestCost) {
          bestCost = outcome.cost;
          std::copy(ws.current_.begin(), ws.current_.end(), ws.best_.begin());
        }
      }
      if (outcome.reached) break;
      if (attempt >= settings.maxRestarts) break;
      if (settings.timeLimit.count() > 0 && std::chrono::steady_clock::now() - startTime >= settings.timeLimit) break;
      ++result.restarts;
    }
    std::copy(ws.best_.begin(), ws.best_.end(), params.begin());
    result.converged = evaluate(params, true).reached;
    result.residuals = std::span<const IkResidual>(ws.residuals_).first(effectors.size());
    return result;
  }

  void jacobianByParam(std::span<const float> params, std::span<double> jacobian) {
    setup();
    const std::size_t n = static_cast<std::size_t>(skeleton.paramCount());
    const std::size_t expected = static_cast<std::size_t>(rows) * n;
    if (jacobian.size() != expected) {
      throw std::invalid_argument("computeIkJacobian: jacobian has " + str(jacobian.size()) + " entries, expected " +
                                  str(expected));
    }
    evaluate(params, false);
    // Into the workspace's matrix by column, then spread out to one column per parameter.
    computeJacobian(ws.jacobian_.data(), columns, false);
    std::fill(jacobian.begin(), jacobian.end(), 0.0);
    for (int r = 0; r < rows; ++r) {
      for (int v = 0; v < columns; ++v) {
        jacobian[static_cast<std::size_t>(r) * n + static_cast<std::size_t>(ws.paramOfColumn_[v])] =
            ws.jacobian_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(v)];
      }
    }
  }
};

IkWorkspace::IkWorkspace(const Skeleton& skeleton, int maxEffectors)
    : fk(skeleton),
      maxEffectors_(std::max(maxEffectors, 0)),
      jointCount_(skeleton.jointCount()),
      paramCount_(skeleton.paramCount()) {
  const auto params = static_cast<std::size_t>(paramCount_);
  const auto rows = static_cast<std::size_t>(6 * maxEffectors_);
  columnOfParam_.assign(params, -1);
  scaleOfParam_.assign(params, 0.0f);
  offsetOfParam_.assign(params, 0.0f);
  paramOfColumn_.assign(params, 0);
  lower_.assign(params, 0.0f);
  upper_.assign(params, 0.0f);
  frozen_.assign(params, 0);
  movable_.assign(static_cast<std::size_t>(jointCount_), 0);
  axis_.assign(params, glm::vec3(0.0f));
  origin_.assign(params, glm::vec3(0.0f));
  jacobian_.assign(rows * params, 0.0);
  error_.assign(rows, 0.0);
  stepError_.assign(rows, 0.0);
  normal_.assign(std::max(params * params, rows * rows + rows), 0.0);
  gradient_.assign(params, 0.0);
  diagonal_.assign(params, 0.0);
  step_.assign(params, 0.0);
  current_.assign(params, 0.0f);
  trial_.assign(params, 0.0f);
  best_.assign(params, 0.0f);
  residuals_.assign(static_cast<std::size_t>(maxEffectors_), IkResidual{});
}

IkEffector pinEffector(std::span<const glm::mat4> world, JointIndex joint, bool keepOrientation,
                       JointIndex chainRoot) {
  if (joint < 0 || static_cast<std::size_t>(joint) >= world.size()) {
    throw std::invalid_argument("pinEffector: joint " + std::to_string(joint) + ", world has " +
                                str(world.size()) + " entries");
  }
  IkEffector pin;
  pin.joint = joint;
  pin.targetPosition = glm::vec3(world[joint][3]);
  if (keepOrientation) pin.targetRotation = glm::mat3(world[joint]);
  pin.chainRoot = chainRoot;
  return pin;
}

IkResult solveIk(const Skeleton& skeleton, std::span<const IkEffector> effectors, std::span<float> params,
                 IkWorkspace& workspace, const IkSettings& settings) {
  IkSolveAccess solver{skeleton, effectors, workspace, settings};
  solver.check("solveIk", params.size());
  return solver.solve(params);
}

void computeIkJacobian(const Skeleton& skeleton, std::span<const IkEffector> effectors,
                       std::span<const float> params, IkWorkspace& workspace, const IkSettings& settings,
                       std::span<double> jacobian) {
  IkSolveAccess solver{skeleton, effectors, workspace, settings};
  solver.check("computeIkJacobian", params.size());
  solver.jacobianByParam(params, jacobian);
}

JointIndex autoChainRoot(const Skeleton& skeleton, JointIndex joint) {
  for (JointIndex j = skeleton.parents()[joint]; j != kNoParent; j = skeleton.parents()[j]) {
    if (skeleton.children(j).size() > 1) return j;
  }
  return kNoParent;
}

JointIndex lengthenChain(const Skeleton& skeleton, JointIndex chainRoot) {
  return chainRoot == kNoParent ? kNoParent : skeleton.parents()[chainRoot];
}

JointIndex shortenChain(const Skeleton& skeleton, JointIndex chainRoot, JointIndex joint) {
  if (chainRoot == joint || skeleton.parents()[joint] == chainRoot) return chainRoot;
  JointIndex j = joint;
  while (skeleton.parents()[j] != chainRoot && skeleton.parents()[j] != kNoParent) j = skeleton.parents()[j];
  return skeleton.parents()[j] == chainRoot ? j : chainRoot;
}

}  // namespace posekit
