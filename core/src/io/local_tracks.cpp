#include "local_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <stdexcept>
#include <string>

#include <glm/mat3x3.hpp>

#include "math/batch_trig.hpp"
#include "posekit/math/conventions.hpp"

namespace posekit::io::detail {
namespace {

// Half angles beyond this (a joint turned a thousand times, or NaN) take std::sin and std::cos
// instead of the batch.
constexpr float kBatchRange = 8192.0f;
// Half angles up to this (joint angles up to 12 rad) go to the batch as they are.
constexpr float kDirect = 6.0f;

// A rest rotation (an orthonormal float matrix) as a unit quaternion, worked in double.
glm::quat restQuaternion(const float (&columns)[4][3]) {
  glm::dmat3 m;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = columns[c][r];
  return glm::quat(glm::normalize(glm::quat_cast(m)));
}

bool isIdentity(const float (&columns)[4][3]) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (columns[c][r] != (c == r ? 1.0f : 0.0f)) return false;
  return true;
}

}  // namespace

LocalTracks::LocalTracks(const Skeleton& skeleton, std::span<const JointIndex> joints) {
  entries_.reserve(joints.size());
  for (const JointIndex j : joints) {
    if (j < 0 || j >= skeleton.jointCount()) {
      throw std::invalid_argument("LocalTracks: joint " + std::to_string(j) + " out of range, skeleton has " +
                                  std::to_string(skeleton.jointCount()) + " joints");
    }
    const JointDesc& joint = skeleton.joint(j);
    const FkJoint& fk = skeleton.fkJoints()[static_cast<std::size_t>(j)];
    Entry e{};
    e.type = joint.type;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) e.restColumns[c][r] = fk.rest[4 * c + r];
    e.restRotated = !isIdentity(e.restColumns);
    e.rest = e.restRotated ? restQuaternion(e.restColumns) : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    e.order = joint.order;
    e.firstParam = joint.firstParam;
    e.axis = joint.axis;
    for (int r = 0; r < 3; ++r) e.slide[r] = fk.axis[r];
    e.firstAngle = static_cast<int>(angleParams_.size());
    switch (joint.type) {
      case JointType::Revolute: angleParams_.push_back(joint.firstParam); break;
      case JointType::Spherical:
      case JointType::Free:
        for (int a = 0; a < 3; ++a) angleParams_.push_back(joint.eulerParam() + a);
        break;
      case JointType::Fixed:
      case JointType::Prismatic: break;
    }
    entries_.push_back(e);
    rotations_.push_back(e.rest);
    translations_.emplace_back(e.restColumns[3][0], e.restColumns[3][1], e.restColumns[3][2]);
  }
  halfAngles_.resize(paddedForBatch(2 * angleParams_.size()));
  for (std::size_t n = 0; n < angleParams_.size(); ++n) {
    const int p = angleParams_[n];
    if (!angleRuns_.empty() && angleRuns_.back().firstParam + angleRuns_.back().count == p &&
        angleRuns_.back().firstAngle + angleRuns_.back().count == static_cast<int>(n)) {
      ++angleRuns_.back().count;
    } else {
      angleRuns_.push_back({p, static_cast<int>(n), 1});
    }
  }
}

void LocalTracks::compute(std::span<const float> params) {
  const std::size_t angles = angleParams_.size();
  float* const half = halfAngles_.data();
  // sin(h) and sin(h + pi/2) = cos(h) of every half angle in one batch, in place. Rounding h +
  // pi/2 to float moves the cosine by at most |sin h| * ulp(h + pi/2) / 2: 2.4e-7 for |h| <=
  // kDirect (|h + pi/2| < 8). Larger half angles are first reduced to [-pi, pi] in double (exactly
  // but for 2 pi's rounding, 1e-13 at 8192), the cosine's argument too, and beyond kBatchRange (or
  // NaN) they take std::sin and std::cos of the half angle itself.
  // The runs are contiguous in the pose and in half[], so this loop vectorizes (the test an OR of
  // comparisons, true for NaN too).
  std::uint32_t large = 0;
  for (const AngleRun& run : angleRuns_) {
    const float* const from = params.data() + run.firstParam;
    float* const sine = half + run.firstAngle;
    float* const cosine = half + angles + run.firstAngle;
    for (int a = 0; a < run.count; ++a) {
      const float h = 0.5f * from[a];
      sine[a] = h;
      cosine[a] = h + 0.5f * kPiF;
      large |= static_cast<std::uint32_t>(!(std::abs(h) <= kDirect));
    }
  }
  bool outOfRange = false;
  if (large != 0) {
    for (std::size_t n = 0; n < angles; ++n) {
      const float h = half[n];
      if (std::abs(h) <= kDirect) continue;
      if (!(std::abs(h) <= kBatchRange)) {
        outOfRange = true;
        continue;
      }
      const double turn = 2.0 * kPi;
      half[n] = static_cast<float>(std::remainder(static_cast<double>(h), turn));
      half[angles + n] = static_cast<float>(std::remainder(static_cast<double>(h) + 0.5 * kPi, turn));
    }
  }
  trig::sinBatch(half, half, static_cast<int>(halfAngles_.size()));  // the padding too: no tail
  if (outOfRange) {
    for (std::size_t n = 0; n < angles; ++n) {
      const float h = 0.5f * params[static_cast<std::size_t>(angleParams_[n])];
      if (std::abs(h) <= kBatchRange) continue;
      half[n] = std::sin(h);
      half[angles + n] = std::cos(h);
    }
  }
  const float* const sines = half;
  const float* const cosines = half + angles;

  for (std::size_t t = 0; t < entries_.size(); ++t) {
    const Entry& e = entries_[t];
    const float* q = params.data() + e.firstParam;
    const float* s = sines + e.firstAngle;
    const float* c = cosines + e.firstAngle;
    glm::quat motion;
    switch (e.type) {
      case JointType::Fixed: continue;
      case JointType::Prismatic: {
        // FK: column 3 + (column 0 * ax + column 1 * ay + column 2 * az) * q
        glm::vec3& out = translations_[t];
        for (int r = 0; r < 3; ++r) {
          out[r] = e.restColumns[3][r] +
                   (e.restColumns[0][r] * e.slide[0] + e.restColumns[1][r] * e.slide[1] +
                    e.restColumns[2][r] * e.slide[2]) * q[0];
        }
        continue;
      }
      case JointType::Revolute:
        motion = glm::quat(c[0], s[0] * e.axis.x, s[0] * e.axis.y, s[0] * e.axis.z);
        break;
      case JointType::Spherical:
        motion = halfAngleEulerQuat(e.order, s, c);
        break;
      case JointType::Free: {
        // FK: column 3 + (column 0 * tx + column 1 * ty + column 2 * tz), before the turns
        glm::vec3& out = translations_[t];
        for (int r = 0; r < 3; ++r) {
          out[r] = e.restColumns[3][r] +
                   (e.restColumns[0][r] * q[0] + e.restColumns[1][r] * q[1] + e.restColumns[2][r] * q[2]);
        }
        motion = halfAngleEulerQuat(e.order, s, c);
        break;
      }
    }
    rotations_[t] = e.restRotated ? e.rest * motion : motion;
  }
}

}  // namespace posekit::io::detail
