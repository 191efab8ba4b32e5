// libFuzzer target for the BVH reader (built with POSEKIT_FUZZ=ON and clang; run scripts/fuzz-bvh).
//
// Any input: readBvh must return, never crash, hang or allocate far beyond the input's size, and an
// error must name a line of the input and a column of that line. An accepted input must survive writeBvh and readBvh again
// with the joint count the writer's rules give (it adds an End Site to every leaf that is not one).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "posekit/io/bvh.hpp"

namespace {

using namespace posekit;

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "bvh_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

// Joints after writeBvh and readBvh: each leaf gains an End Site `<leaf>_end`, except a fixed leaf
// without rest rotation named `<parent>_end`, which the writer turns back into the End Site it was.
int jointsAfterRoundTrip(const Skeleton& skeleton) {
  int count = skeleton.jointCount();
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    if (!skeleton.children(i).empty()) continue;
    const bool endSiteForm = joint.parent != kNoParent && joint.type == JointType::Fixed &&
                             joint.offset.rotation == glm::vec3(0.0f) &&
                             joint.name == skeleton.joint(joint.parent).name + "_end";
    if (!endSiteForm) ++count;
  }
  return count;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto first = io::readBvh(text, "fuzz.bvh");
  if (!first) {
    // Lines run from 1 to one past the last newline (the end of the file).
    std::size_t lines = 1;
    for (char c : text) lines += c == '\n';
    const int line = first.error().line;
    if (line < 1 || static_cast<std::size_t>(line) > lines) fail("error without a line of the input", first.error().toString());
    // Columns run from 1 to one past the line's last byte.
    std::size_t start = 0;
    for (int l = 1; l < line; ++l) start = text.find('\n', start) + 1;
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const int column = first.error().column;
    if (column < 1 || static_cast<std::size_t>(column) > end - start + 1) {
      fail("error without a column of its line", first.error().toString());
    }
    return 0;
  }
  const io::BvhFigure& animation = first.value();
  const std::string written = io::writeBvh(animation.skeleton, animation.animation);
  const auto second = io::readBvh(written, "rewritten.bvh");
  if (!second) fail("writeBvh's text does not read back", second.error().toString() + "\n" + written);
  const int expected = jointsAfterRoundTrip(animation.skeleton);
  if (second.value().skeleton.jointCount() != expected) {
    fail("joint count changed", std::to_string(animation.skeleton.jointCount()) + " joints read, " +
                                    std::to_string(second.value().skeleton.jointCount()) + " after writing and reading, expected " +
                                    std::to_string(expected));
  }
  return 0;
}
