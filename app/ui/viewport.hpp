#pragma once
// Mouse input over the 3D viewport: orbit (left drag), pan (middle drag or shift+left), zoom
// (wheel), hover and click-to-select through the core's ray test against the proxy boxes.

#include "ui/app_state.hpp"

namespace posekit::ui {

struct ViewportDrag {
  bool active = false;  // a button went down over the viewport and is still held
  int button = 0;
  bool moved = false;   // it travelled far enough to be a drag, not a click
};

// `pixelRatio` converts ImGui's window coordinates to framebuffer pixels.
void handleViewportInput(AppState& state, ViewportDrag& drag, float pixelRatio);

}  // namespace posekit::ui
