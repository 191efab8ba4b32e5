#pragma once
// An orbit camera: it looks at `target` from `distance` away, turned by `yaw` about +Y and
// tilted up by `pitch`. yaw 0, pitch 0 looks from +Z towards -Z, at the front of a figure.
// Presets follow Blender's names: "right" looks from +X (the scene's right as seen from the front,
// which is a figure's left side), "top" looks down with the figure's front at the bottom.

#include <optional>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "posekit/geometry/bounds.hpp"
#include "posekit/geometry/ray_box.hpp"

namespace posekit::scene {

enum class CameraPreset { Front, Back, Left, Right, Top, ThreeQuarter };

// "front", "back", "left", "right" (also "side"), "top", "three-quarter".
std::optional<CameraPreset> parseCameraPreset(std::string_view name);

// A camera as the command line and scripts name it: a preset, or "YAW,PITCH,DIST" in degrees
// and metres (DIST > 0) looking at the figure's centre.
struct CameraView {
  std::optional<CameraPreset> preset;
  float yawDegrees = 0, pitchDegrees = 0, distance = 0;
};
std::optional<CameraView> parseCameraView(std::string_view text);
inline constexpr std::string_view kCameraViewHelp =
    "front, back, left, right, side, top, three-quarter or YAW,PITCH,DIST";

// The near and far clipping planes for a camera `distance` from its target, looking at a figure
// `sceneSize` tall (and the ground grid around it, out to about 10 times that). A 1.7 m figure
// seen from up to 80 m gets 0.01 and 200 m, as always; otherwise both scale with the figure, the
// far plane stays beyond the grid's far edge, and the near plane stays within a tenth of the
// distance, so a 2 cm figure seen from 5 cm and a 200 m one from 600 m both draw unclipped.
struct ClipPlanes {
  float near, far;
};
ClipPlanes clipPlanes(float distance, float sceneSize);

struct OrbitCamera {
  float yaw = 0.0f;    // radians; +90 degrees looks from +X (the figure's left side)
  float pitch = 0.0f;  // radians; +90 degrees looks straight down
  float distance = 4.0f;
  glm::vec3 target{0.0f, 0.9f, 0.0f};
  float fovY = 0.6981317f;  // 40 degrees
  bool orthographic = false;
  // The height of the figure it looks at: the clipping planes and the zoom range scale with it.
  float sceneSize = 1.7f;

  glm::vec3 eye() const;
  glm::vec3 up() const;  // the camera's up vector, well defined at pitch +-90 degrees too
  glm::mat4 viewFromWorld() const;
  glm::mat4 clipFromView(float aspect) const;
  glm::mat4 clipFromWorld(float aspect) const { return clipFromView(aspect) * viewFromWorld(); }

  // The ray through pixel (x, y) of a width x height viewport, y down from the top-left corner.
  Ray rayThroughPixel(float x, float y, float width, float height) const;

  void orbit(float deltaYaw, float deltaPitch);        // radians; pitch stays within +-90 degrees
  void pan(float dx, float dy, float viewportHeight);  // by pixels, keeping the point under the cursor
  void zoom(float factor);  // distance *= factor, within 0.05 m to 150 m for a 1.7 m figure (scaled with sceneSize)

  // Looks at `bounds` so all of it fits in view with a small margin, keeping yaw and pitch.
  void frame(const Bounds& bounds, float aspect);
  void applyPreset(CameraPreset preset);
  // Looks at `bounds` as `view` says: a preset framed on them, or yaw and pitch framed on them
  // from the view's distance.
  void look(const CameraView& view, const Bounds& bounds, float aspect);
};

}  // namespace posekit::scene
