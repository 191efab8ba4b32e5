#pragma once
// The 3D view's state, with no UI in it: the orbit camera, what is drawn (grid, bones, local
// axes, theme), the viewport's place in the window and the joint under the cursor. The panels,
// the script and the frame loop change it; the renderer reads sceneOptions().

#include <optional>
#include <span>

#include <glm/mat4x4.hpp>

#include "editor/time_axis.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/gizmo.hpp"
#include "scene/scene_style.hpp"

namespace posekit::editor {

class Editor;
class Session;

// The viewport's place in the window's framebuffer, in pixels from the top-left corner.
struct ViewportRect {
  int x = 0, y = 0, width = 1, height = 1;
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
  float aspect() const { return static_cast<float>(width) / static_cast<float>(height > 0 ? height : 1); }
};

struct View {
  scene::OrbitCamera camera;
  scene::SceneOptions scene;  // grid, bones, palette; selection and hover are set by sync()
  bool localAxes = true;      // show the selected joint's axes
  bool lightTheme = false;
  bool showKeys = false;      // the dope sheet and curve view under the timeline
  scene::GizmoMode gizmoMode = scene::GizmoMode::Gimbal;  // the selection's rings: Euler axes or its frame's (L)
  ViewportRect viewport;
  std::optional<JointIndex> hovered;
  TimeAxis timeAxis;       // the frames the timeline's ruler, the dope sheet and the curve view show
  TimelineDrawn timeline;  // where they drew them in the last frame (the probe reads it)

  View() { camera.applyPreset(scene::CameraPreset::ThreeQuarter); }

  // Frames the whole figure, or one joint's box (the whole figure when `joint` is nullopt).
  void frame(const Skeleton& skeleton, std::span<const glm::mat4> world, std::optional<JointIndex> joint = std::nullopt);
  void setTheme(bool light);
  // The renderer's options for this frame: the editor's selection, the hover, the axes joint.
  void sync(const Editor& editor);
};

// The view framed on the session's figure (or its selection) as it stands now (FK brought up to
// date first), and a camera preset framed on it.
void frameAll(View& view, Session& session);
void frameSelected(View& view, Session& session);
void applyPreset(View& view, Session& session, scene::CameraPreset preset);
// Looks at the figure as `camera` says (a preset, or yaw, pitch and distance).
void look(View& view, Session& session, const scene::CameraView& camera);

}  // namespace posekit::editor
