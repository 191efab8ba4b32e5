#pragma once
// The `probe` script line: where the window shows things, as JSON, so a test driving the real
// mouse (xdotool) knows where to press. Private to posekit_script.

#include <optional>
#include <string>

#include "editor/session.hpp"
#include "editor/view.hpp"
#include "script/script.hpp"

namespace posekit::script {

// Writes `path` (whole or not at all: a temporary file renamed into place) with
//   window {width, height, pixelRatio}: window pixels, and framebuffer pixels per window pixel
//   viewport {x, y, width, height}: the 3D view's rectangle in window pixels
//   camera {eye, worldFromClip}: metres; column-major, so a test can cast a ray through a pixel
//   selected: the selected joint's name or null
//   joints [{name, world, window, metresPerPixel, box}]: origin in metres and in window pixels
//     (x right, y down from the window's top-left corner, as xdotool counts), metres one
//     window pixel spans at the origin's depth, and the proxy box {worldFromBox, size} or null
//   rings [{dof, param, axis, enabled, points}]: the selected joint's gizmo rings, each a closed
//     polyline in window pixels, `dof` as "joint.dof"
//   timeAxis {f0, f1, x0, x1, tickStep, playhead, playheadLine, ruler, dopeSheet, curves}: the
//     frames [f0, f1] the timeline shows over window x [x0, x1], the ruler's frames per label, the
//     playhead's frame and the line drawn for it ({x, top, bottom} or null when out of view), and
//     each part as last drawn ({x0, x1, top, bottom, keys: [[frame, x, y, selected], ...]} or
//     null when not shown), the keys being the marks' centres (selected 1 or 0): the ruler's key
//     ticks, the dope sheet's summary-row diamonds, the curve view's keys
// Returns an error message, or nullopt.
std::optional<std::string> writeProbe(const std::string& path, const editor::Session& session,
                                      const editor::View& view, const WindowSize& window);

}  // namespace posekit::script
