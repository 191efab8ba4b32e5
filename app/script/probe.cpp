#include "probe.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "editor/gizmo.hpp"
#include "posekit/math/transform.hpp"
#include "scene/motion_trail.hpp"

namespace posekit::script {
namespace {

// Enough digits that a float read back is the float written.
void number(std::ostream& out, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  out << text;
}

void vec(std::ostream& out, const float* v, int n) {
  out << '[';
  for (int i = 0; i < n; ++i) {
    if (i) out << ',';
    number(out, v[i]);
  }
  out << ']';
}

void matrix(std::ostream& out, const glm::mat4& m) {
  out << '[';
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (c || r) out << ',';
      number(out, m[c][r]);
    }
  }
  out << ']';
}

// Joint names come from rig files; quotes and backslashes are escaped, control characters dropped.
void string(std::ostream& out, const std::string& text) {
  out << '"';
  for (char c : text) {
    if (c == '"' || c == '\\') out << '\\' << c;
    else if (static_cast<unsigned char>(c) >= 0x20) out << c;
  }
  out << '"';
}

void rect(std::ostream& out, const editor::PanelRect& r) {
  out << "{\"x\": ";
  number(out, r.x);
  out << ", \"y\": ";
  number(out, r.y);
  out << ", \"width\": ";
  number(out, r.width);
  out << ", \"height\": ";
  number(out, r.height);
  out << '}';
}

void axisPart(std::ostream& out, const editor::TimeAxisPart& part) {
  if (!part.shown) {
    out << "null";
    return;
  }
  out << "{\"x0\": ";
  number(out, part.x0);
  out << ", \"x1\": ";
  number(out, part.x1);
  out << ", \"top\": ";
  number(out, part.top);
  out << ", \"bottom\": ";
  number(out, part.bottom);
  out << ", \"keys\": [";
  for (std::size_t k = 0; k < part.keys.size(); ++k) {
    out << (k ? ",[" : "[");
    number(out, part.keys[k].frame);
    out << ',';
    number(out, part.keys[k].x);
    out << ',';
    number(out, part.keys[k].y);
    out << (part.keys[k].selected ? ",1]" : ",0]");
  }
  out << "]}";
}

// The shared time axis and where the timeline's parts drew on it (window pixels, as ImGui and
// xdotool count them).
void timeAxis(std::ostream& out, const editor::View& view, double playhead) {
  const editor::TimeAxis& axis = view.timeAxis;
  const editor::TimelineDrawn& drawn = view.timeline;
  out << "{\"f0\": ";
  number(out, axis.f0());
  out << ", \"f1\": ";
  number(out, axis.f1());
  out << ", \"x0\": ";
  number(out, axis.x0());
  out << ", \"x1\": ";
  number(out, axis.x1());
  out << ", \"tickStep\": ";
  number(out, drawn.tickStep);
  out << ", \"playhead\": ";
  number(out, playhead);
  out << ", \"playheadLine\": ";
  if (drawn.playheadShown) {
    out << "{\"x\": ";
    number(out, drawn.playheadX);
    out << ", \"top\": ";
    number(out, drawn.playheadTop);
    out << ", \"bottom\": ";
    number(out, drawn.playheadBottom);
    out << '}';
  } else {
    out << "null";
  }
  out << ",\n  \"ruler\": ";
  axisPart(out, drawn.ruler);
  out << ",\n  \"dopeSheet\": ";
  axisPart(out, drawn.dopeSheet);
  out << ",\n  \"curves\": ";
  axisPart(out, drawn.curves);
  out << '}';
}

}  // namespace

std::optional<std::string> writeProbe(const std::string& path, const editor::Session& session,
                                      const editor::View& view, const WindowSize& window) {
  const Skeleton& skeleton = session.skeleton();
  const auto& world = session.fk().world;
  const editor::ViewportRect& vp = view.viewport;
  const float ratio = window.pixelRatio > 0.0f ? window.pixelRatio : 1.0f;
  // Viewport pixels (framebuffer, from the viewport's corner) to window pixels.
  const auto toWindow = [&](glm::vec2 p) {
    return glm::vec2((p.x + static_cast<float>(vp.x)) / ratio, (p.y + static_cast<float>(vp.y)) / ratio);
  };

  std::ostringstream out;
  out << "{\n\"window\": {\"width\": " << window.width << ", \"height\": " << window.height << ", \"pixelRatio\": ";
  number(out, ratio);
  out << "},\n\"viewport\": {\"x\": ";
  number(out, vp.x / ratio);
  out << ", \"y\": ";
  number(out, vp.y / ratio);
  out << ", \"width\": ";
  number(out, vp.width / ratio);
  out << ", \"height\": ";
  number(out, vp.height / ratio);
  // The panels and the splitters between them, as the last frame laid them out.
  const editor::PanelRects& panels = view.panelRects;
  out << "},\n\"panels\": {\"hierarchy\": ";
  rect(out, panels.hierarchy);
  out << ", \"joint\": ";
  rect(out, panels.joint);
  out << ", \"viewport\": ";
  rect(out, panels.viewport);
  out << ", \"timeline\": ";
  rect(out, panels.timeline);
  out << ", \"keys\": ";
  rect(out, panels.keys);
  out << ", \"splitters\": {";
  for (editor::Splitter splitter : editor::kAllSplitters) {
    out << (splitter == editor::kAllSplitters.front() ? "\"" : ", \"") << editor::toString(splitter) << "\": ";
    rect(out, panels.splitter(splitter));
  }
  out << '}';
  out << "},\n\"pose_tiles\": {";
  for (std::size_t i = 0; i < view.poseTiles.size(); ++i) {
    out << (i ? ", " : "");
    string(out, view.poseTiles[i].first);
    out << ": ";
    rect(out, view.poseTiles[i].second);
  }  // closed below
  const glm::vec3 eye = view.camera.eye();
  out << "},\n\"camera\": {\"eye\": ";
  vec(out, &eye.x, 3);
  out << ", \"worldFromClip\": ";
  matrix(out, glm::inverse(view.camera.clipFromWorld(vp.aspect())));
  out << "},\n";
  // The joint panel's breakdown and push / relax sliders, null when not drawn.
  out << "\"breakdown\": {\"slider\": ";
  if (view.breakdownSlider.width > 0) rect(out, view.breakdownSlider);
  else out << "null";
  out << ", \"pushRelax\": ";
  if (view.pushRelaxSlider.width > 0) rect(out, view.pushRelaxSlider);
  else out << "null";
  out << "},\n\"selected\": ";
  const auto selected = session.editor().selected();
  if (selected) string(out, skeleton.joint(*selected).name);
  else out << "null";
  out << ",\n\"selection\": [";  // every selected joint, ascending by index
  for (JointIndex joint : session.editor().selection()) {
    if (joint != session.editor().selection().front()) out << ", ";
    string(out, skeleton.joint(joint).name);
  }
  out << ']';
  out << ",\n\"pinned\": [";  // every pinned joint, ascending by index
  bool firstPin = true;
  for (JointIndex joint = 0; joint < skeleton.jointCount(); ++joint) {
    if (!session.editor().pinned(joint)) continue;
    if (!firstPin) out << ", ";
    firstPin = false;
    string(out, skeleton.joint(joint).name);
  }
  out << ']';

  out << ",\n\"joints\": [";
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    const glm::vec3 origin(world[i][3]);
    const glm::vec2 onWindow = toWindow(editor::projectToViewport(view.camera, vp, origin));
    out << (i ? ",\n " : "\n ") << "{\"name\": ";
    string(out, joint.name);
    out << ", \"world\": ";
    vec(out, &origin.x, 3);
    out << ", \"window\": ";
    vec(out, &onWindow.x, 2);
    out << ", \"metresPerPixel\": ";
    number(out, ratio / editor::pixelsPerUnit(view.camera, vp, origin));
    out << ", \"box\": ";
    const ProxyBox& box = joint.proxy;
    if (box.size.x > 0.0f && box.size.y > 0.0f && box.size.z > 0.0f) {
      out << "{\"worldFromBox\": ";
      matrix(out, world[i] * toMat4(box.jointFromBox()));
      out << ", \"size\": ";
      vec(out, &box.size.x, 3);
      out << '}';
    } else {
      out << "null";
    }
    out << '}';
  }
  out << "],\n\"rings\": [";
  if (selected) {
    const auto rings = editor::gizmoRings(session.editor(), world, *selected, view.camera, vp,
                                          editor::kGizmoRadiusPixels * ratio);  // as the viewport draws them
    for (std::size_t r = 0; r < rings.size(); ++r) {
      out << (r ? ",\n " : "\n ") << "{\"dof\": ";
      string(out, editor::paramLabel(skeleton, rings[r].param));
      out << ", \"param\": " << rings[r].param << ", \"axis\": " << rings[r].axis
          << ", \"enabled\": " << (rings[r].enabled ? "true" : "false") << ", \"points\": [";
      const auto points = editor::ringOnScreen(rings[r], view.camera, vp);
      for (std::size_t p = 0; p < points.size(); ++p) {
        if (p) out << ',';
        const glm::vec2 w = toWindow(points[p]);
        vec(out, &w.x, 2);
      }
      out << "]}";
    }
  }
  // View > Motion trails: the frames shown and each key dot's place, as the last frame built them.
  out << "],\n\"trails\": {\"on\": " << (view.motionTrails.on ? "true" : "false");
  out << ", \"first\": " << view.motionTrails.trails.range.first << ", \"last\": " << view.motionTrails.trails.range.last;
  out << ", \"count\": " << view.motionTrails.trails.trails.size() << ", \"keys\": [";
  {
    const auto marks = scene::trailKeyMarks(view.motionTrails.trails, view.camera,
                                            glm::vec2(static_cast<float>(vp.width), static_cast<float>(vp.height)));
    for (std::size_t k = 0; k < marks.size(); ++k) {
      out << (k ? ",\n " : "\n ") << "{\"joint\": ";
      string(out, skeleton.joint(marks[k].joint).name);
      out << ", \"frame\": " << marks[k].frame << ", \"window\": ";
      const glm::vec2 w = toWindow(marks[k].screen);
      vec(out, &w.x, 2);
      out << '}';
    }
  }
  out << "]}";
  out << ",\n\"timeAxis\": ";
  timeAxis(out, view, session.editor().frame());
  out << "\n}\n";

  // Whole or not at all: a test polls for the file and must never read half of it.
  const std::string temporary = path + ".partial";
  {
    std::ofstream file(temporary, std::ios::binary);
    if (!(file << out.str()) || !file.flush()) return "probe: cannot write " + temporary;
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) return "probe: cannot rename " + temporary + " to " + path + ": " + ec.message();
  return std::nullopt;
}

}  // namespace posekit::script
