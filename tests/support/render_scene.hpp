#pragma once
// Scenes for the OpenGL image tests: the bundled rigs and poses, posed by FK and framed the way
// `posekit render` frames them (a camera preset, then OrbitCamera::frame on the proxy bounds).

#include <string>

#include <doctest/doctest.h>
#include <glad/gl.h>

#include "offscreen/offscreen_renderer.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/pose/pose.hpp"
#include "scene/camera.hpp"
#include "scene/image.hpp"
#include "scene/scene_style.hpp"

#ifndef POSEKIT_SOURCE_DIR
#error "POSEKIT_SOURCE_DIR must name the source tree"
#endif

namespace test {

// Small enough that goldens stay a few kilobytes, large enough that a 2 cm box spans pixels.
inline constexpr int kImageSize = 256;

inline posekit::Skeleton loadRig(const std::string& name) {
  const std::string path = std::string(POSEKIT_SOURCE_DIR) + "/assets/rigs/" + name + ".json";
  auto rig = posekit::io::loadRigFile(path);
  REQUIRE_MESSAGE(rig.ok(), (rig.ok() ? std::string() : rig.error().toString()));
  return std::move(rig).value();
}

inline posekit::Pose loadPose(const posekit::Skeleton& skeleton, const std::string& name) {
  const std::string path = std::string(POSEKIT_SOURCE_DIR) + "/assets/poses/" + name + ".json";
  auto pose = posekit::io::loadPoseFile(path, skeleton);
  REQUIRE_MESSAGE(pose.ok(), (pose.ok() ? std::string() : pose.error().toString()));
  return std::move(pose).value();
}

// Sets one DOF by joint and DOF name, in radians or metres.
inline void setParam(const posekit::Skeleton& skeleton, posekit::Pose& pose, const std::string& joint,
                     const std::string& dof, float value) {
  const auto index = skeleton.findJoint(joint);
  REQUIRE_MESSAGE(index.has_value(), "no joint " << joint);
  const auto param = skeleton.findParam(*index, dof);
  REQUIRE_MESSAGE(param.has_value(), "joint " << joint << " has no DOF " << dof);
  pose.params[static_cast<std::size_t>(*param)] = value;
}

// The camera `posekit render --camera PRESET` would use for this posed figure.
inline posekit::scene::OrbitCamera framedCamera(posekit::scene::CameraPreset preset, const posekit::Skeleton& skeleton,
                                                 const posekit::FkBuffers& fk, float aspect = 1.0f) {
  posekit::scene::OrbitCamera camera;
  camera.applyPreset(preset);
  camera.frame(posekit::proxyBounds(skeleton, fk.world), aspect);
  return camera;
}

// A posed figure, ready to draw.
struct Scene {
  posekit::Skeleton skeleton;
  posekit::Pose pose;
  posekit::FkBuffers fk;
  posekit::scene::OrbitCamera camera;
  posekit::scene::SceneOptions options;

  Scene(posekit::Skeleton s, posekit::Pose p, posekit::scene::CameraPreset preset)
      : skeleton(std::move(s)), pose(std::move(p)), fk(skeleton) {
    posekit::computeForwardKinematics(skeleton, pose, fk);
    camera = framedCamera(preset, skeleton, fk);
  }

  // Re-runs FK after `pose` changed, keeping the camera where it is.
  void update() { posekit::computeForwardKinematics(skeleton, pose, fk); }

  posekit::scene::Image render(posekit::offscreen::OffscreenRenderer& renderer) const {
    posekit::scene::Image image;
    renderer.render(skeleton, fk.world, camera, options, image);
    return image;
  }
  posekit::scene::Image renderIds(posekit::offscreen::OffscreenRenderer& renderer) const {
    posekit::scene::Image image;
    renderer.renderIds(skeleton, fk.world, camera, image);
    return image;
  }
};

// "GL_RENDERER: llvmpipe (LLVM 15.0.6, 256 bits), GL_VERSION: ...", for failure messages: a golden
// made on one Mesa and compared on another is the first thing to suspect. Needs a current context.
inline std::string glDescription() {
  const auto text = [](GLenum name) {
    const auto* value = reinterpret_cast<const char*>(glGetString(name));
    return std::string(value ? value : "?");
  };
  return "GL_RENDERER: " + text(GL_RENDERER) + ", GL_VERSION: " + text(GL_VERSION);
}

}  // namespace test
