// LocalTracks (io/local_tracks.hpp), the glTF export's per-frame local rotations and
// translations straight from a pose's values: against glm::quat_cast of computeForwardKinematics's
// local matrix for every joint type, Euler order, axis and rest rotation, at angles from 0 to
// beyond the batched sine's range; translations bit for bit.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include "io/local_tracks.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/math/euler.hpp"
#include "support/fixtures.hpp"

using namespace posekit;

namespace {

// The largest component difference between `q` and whichever of `reference`, -`reference` is
// nearer: a rotation's quaternion has two signs, and LocalTracks leaves the choice to its caller.
float differenceUpToSign(const glm::quat& q, const glm::quat& reference) {
  const glm::quat r = glm::dot(q, reference) < 0.0f ? -reference : reference;
  return std::max({std::abs(q.x - r.x), std::abs(q.y - r.y), std::abs(q.z - r.z), std::abs(q.w - r.w)});
}

// Angles from 0 through several turns to the batch's limit and past it: |angle| / 2 up to 6 goes
// to the batched sine as it is, up to 8192 reduced by whole turns first, beyond that takes
// std::sin and std::cos. The same values serve as a free joint's translations.
constexpr std::array<float, 17> kValues = {0.0f,   1e-4f,  0.3f,   -1.2f,   3.14159265f, -3.14159265f,
                                           4.0f,   -6.0f,  11.99f, -11.9f,  12.5f,       25.0f,
                                           -100.0f, 8000.0f, 9000.0f, 17000.0f, -30000.0f};

}  // namespace

TEST_CASE("local tracks: every joint type, Euler order, axis and rest rotation against quat_cast of FK's local matrix") {
  const std::array<glm::vec3, 3> rests = {glm::vec3(0.0f), glm::vec3(0.7f, -1.1f, 2.5f), glm::vec3(3.0f, 0.2f, -0.4f)};
  const std::array<glm::vec3, 5> axes = {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
                                         glm::vec3(1, 2, -0.5f), glm::vec3(-0.2f, 0.1f, 3.0f)};
  float worst = 0.0f;
  for (const JointType type : kAllJointTypes) {
    for (const EulerOrder order : kAllEulerOrders) {
      for (const glm::vec3& axis : axes) {
        for (std::size_t r = 0; r < rests.size(); ++r) {
          CAPTURE(toString(type));
          CAPTURE(toString(order));
          CAPTURE(axis.x);
          CAPTURE(axis.y);
          CAPTURE(axis.z);
          CAPTURE(r);
          JointSpec spec = test::withAxis(test::spec("j", "base", type, {0.3f, -0.2f, 0.1f}), axis);
          spec.order = order;
          spec.offset.rotation = rests[r];
          spec.offset.order = kAllEulerOrders[(static_cast<std::size_t>(order) + r) % 6];
          const Skeleton skeleton = test::build({test::spec("base", std::nullopt), spec});
          const std::array<JointIndex, 2> joints = {1, 0};  // any order, the results keep it
          io::detail::LocalTracks tracks(skeleton, joints);
          FkBuffers fk(skeleton);
          const int count = skeleton.paramCount();
          for (std::size_t v = 0; v < kValues.size(); ++v) {
            // Each DOF its own value from the table, shifted per DOF so the three angles differ.
            Pose pose = defaultPose(skeleton);
            for (int p = 0; p < count; ++p) {
              pose.params[static_cast<std::size_t>(p)] =
                  kValues[(v + 5 * static_cast<std::size_t>(p)) % kValues.size()] * (p % 2 == 0 ? 1.0f : -0.5f);
            }
            CAPTURE(v);
            tracks.compute(pose.params);
            computeForwardKinematics(skeleton, pose, fk);
            for (std::size_t t = 0; t < joints.size(); ++t) {
              const glm::mat4& local = fk.local[static_cast<std::size_t>(joints[t])];
              const float difference = differenceUpToSign(tracks.rotations()[t], glm::quat_cast(glm::mat3(local)));
              worst = std::max(worst, difference);
              CHECK(difference <= 1e-6f);
              CHECK(tracks.translations()[t].x == local[3].x);
              CHECK(tracks.translations()[t].y == local[3].y);
              CHECK(tracks.translations()[t].z == local[3].z);
            }
          }
        }
      }
    }
  }
  MESSAGE("largest component difference: " << worst);
}

TEST_CASE("local tracks: before any pose, the rest transforms; a joint out of range is a caller bug") {
  JointSpec spec = test::spec("j", "base", JointType::Spherical, {1.0f, 2.0f, 3.0f});
  spec.offset.rotation = {0.0f, 0.0f, 1.0f};
  const Skeleton skeleton = test::build({test::spec("base", std::nullopt), spec});
  const std::array<JointIndex, 1> joints = {1};
  const io::detail::LocalTracks tracks(skeleton, joints);
  // Rz(1 rad): (cos 0.5, 0, 0, sin 0.5), written out by hand.
  CHECK(differenceUpToSign(tracks.rotations()[0], glm::quat(0.87758256f, 0.0f, 0.0f, 0.47942554f)) <= 1e-7f);
  CHECK(tracks.translations()[0] == glm::vec3(1.0f, 2.0f, 3.0f));
  const std::array<JointIndex, 1> bad = {2};
  CHECK_THROWS_WITH_AS(io::detail::LocalTracks(skeleton, bad), "LocalTracks: joint 2 out of range, skeleton has 2 joints",
                       std::invalid_argument);
}
