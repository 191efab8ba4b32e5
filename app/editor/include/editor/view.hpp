#pragma once
// The 3D view's state, with no UI in it: the orbit camera, what is drawn (grid, bones, local
// axes, theme), the panels' sizes, the viewport's place in the window and the joint under the cursor. The panels,
// the script and the frame loop change it; the renderer reads sceneOptions().

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>

#include "editor/motion_trails.hpp"
#include "editor/panel_layout.hpp"
#include "editor/time_axis.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/skeleton/skeleton.hpp"
#include "scene/camera.hpp"
#include "scene/gizmo.hpp"
#include "scene/onion_skin.hpp"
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
  bool jointLimits = false;   // show the selected joint's swing cone and twist arc (scene/limit_overlay.hpp)
  bool lightTheme = false;
  bool showKeys = false;      // the dope sheet and curve view under the timeline
  scene::GizmoMode gizmoMode = scene::GizmoMode::Gimbal;  // the selection's rings: Euler axes or its frame's (L)
  ViewportRect viewport;
  PanelLayout panels;      // the panels' sizes, dragged by their splitters
  PanelRects panelRects;   // where they are this frame (window coordinates), set by the UI
  // The Poses panel's thumbnails as last drawn (window coordinates; empty while it is closed),
  // by pose name, for probe.
  std::vector<std::pair<std::string, PanelRect>> poseTiles;
  std::optional<JointIndex> hovered;
  // Follow (View menu): the camera's target moves with the figure's root as the playhead moves
  // (playback, scrubbing), so a walking clip stays in view; orbit, pan and zoom still work around
  // it. Edits at one frame (dragging the hips) leave the camera where it is.
  bool follow = false;
  std::optional<glm::vec3> followedRoot;  // the root's place at the last trackFigure
  double followedFrame = 0.0;             // and the playhead's
  TimeAxis timeAxis;       // the frames the timeline's ruler, the dope sheet and the curve view show
  TimelineDrawn timeline;  // where they drew them in the last frame (the probe reads it)
  // View > Onion skin (O): ghosts of the figure before and after the playhead (scene/onion_skin.hpp).
  scene::OnionSkinSettings onionSkin;
  // Where the joint panel's breakdown and push / relax sliders drew in the last frame (window
  // coordinates; width 0 when not shown), for the probe.
  PanelRect breakdownSlider;
  PanelRect pushRelaxSlider;
  MotionTrailView motionTrails;  // View > Motion trails (editor/motion_trails.hpp)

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

// The world position of the figure's root (joint 0) as of the session's last refresh.
glm::vec3 rootPosition(const Session& session);
// The proxy bounds of every whole frame of the animation from its start to its end, FK run at
// each (the pose as the playhead would make it there); the current pose's when nothing is keyed.
Bounds animationBounds(const Session& session);
// View > Frame whole animation: the camera framed on animationBounds, keeping yaw and pitch;
// follow turns off (the whole path stays in view only while the camera stays put).
void frameAnimation(View& view, Session& session);
// A figure just opened: the grid and the clipping planes sized to its rest height, the follow
// restarted, the camera framed on it.
void showNewFigure(View& view, Session& session);
// Once a frame, after the session's refresh: the ground grid centred under the root and, with
// follow on and the playhead moved, the camera target moved by as much as the root moved since
// the last frame.
void trackFigure(View& view, const Session& session);
void setFollow(View& view, const Session& session, bool on);

}  // namespace posekit::editor
