// gltf_export_tool RIG [--pose POSE.json] [--anim ANIM.json] --out FILE.gltf|FILE.glb
// Test-only: writes a glTF export through io::saveGltfFile so CTest can hand it to Khronos's
// validator (tests/tools/gltf-validator). Exit 0 on success, 1 with the message on stderr.
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/animation/clip.hpp"
#include "posekit/io/anim_json.hpp"
#include "posekit/io/gltf_export.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "gltf_export_tool: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace posekit;
  std::string rigPath, posePath, animPath, outPath;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--pose" && hasValue) {
      posePath = argv[++i];
    } else if (arg == "--anim" && hasValue) {
      animPath = argv[++i];
    } else if (arg == "--out" && hasValue) {
      outPath = argv[++i];
    } else if (rigPath.empty() && !arg.starts_with("--")) {
      rigPath = arg;
    } else {
      return fail("usage: gltf_export_tool RIG [--pose POSE] [--anim ANIM] --out FILE.gltf|FILE.glb");
    }
  }
  if (rigPath.empty() || outPath.empty()) return fail("a rig and --out are required");

  auto rig = io::loadRigFile(rigPath);
  if (!rig) return fail(rig.error().toString());
  const Skeleton& skeleton = rig.value();
  Pose pose = defaultPose(skeleton);
  if (!posePath.empty()) {
    auto loaded = io::loadPoseFile(posePath, skeleton);
    if (!loaded) return fail(loaded.error().toString());
    pose = loaded.value();
  }
  std::optional<Animation> animation;
  if (!animPath.empty()) {
    auto loaded = io::loadAnimationFile(animPath, skeleton);
    if (!loaded) return fail(loaded.error().toString());
    animation = loaded.value();
  }
  if (auto error = io::saveGltfFile(outPath, skeleton, pose, animation ? &*animation : nullptr)) return fail(*error);
  std::printf("wrote %s\n", outPath.c_str());
  return 0;
}
