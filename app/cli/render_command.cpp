// posekit render: the posed figure drawn headless through OSMesa into a PNG.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <exception>
#include <ostream>
#include <vector>

#include <glm/common.hpp>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "offscreen/offscreen_renderer.hpp"
#include "posekit/io/import_scale.hpp"
#include "posekit/io/parse_number.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/math/conventions.hpp"
#include "scene/camera.hpp"
#include "scene/gizmo.hpp"
#include "scene/ground_grid.hpp"
#include "scene/image.hpp"
#include "scene/limit_overlay.hpp"
#include "scene/onion_skin.hpp"
#include "scene/motion_trail.hpp"

namespace posekit::cli {
namespace {

constexpr std::string_view kRenderUsage =
    "usage: posekit render RIG [--pose POSE | --anim ANIM (--frame N | --time S | --frames A:B)] [--set JOINT.DOF=VALUE ...]\n"
    "                      --out OUT.png [--size 1280x720]\n"
    "                      [--camera front|side|top|three-quarter|YAW,PITCH,DIST] [--select JOINT]\n"
    "                      [--gizmo gimbal|local|none] [--limits] [--no-grid] [--ids] [--verbose]\n"
    "                      [--ghosts N|BEFORE,AFTER [--ghost-mode frames|keys] [--ghost-step K]]\n"
    "                      [--trails JOINT,...|all [--trail-frames N|all]]\n";
constexpr std::string_view kRenderHelp =
    "\n"
    "Draws the posed figure's proxy boxes headless (EGL, else OSMesa; no display or window system\n"
    "needed) and writes a PNG. POSEKIT_GL=egl|osmesa picks the backend, POSEKIT_GL_DEVICE=software\n"
    "keeps EGL off a GPU.\n"
    "  --out OUT.png      the image to write (required); with --frames a pattern such as\n"
    "                     'frames/%04d.png' that takes the frame number\n"
    "  --anim ANIM        a posekit-anim file, drawn at --frame N, --time SECONDS, or every whole\n"
    "                     frame of --frames A:B (the camera framed on all of them)\n"
    "  --size WxH         image size in pixels (default 1280x720)\n"
    "  --camera VIEW      front, back, left, right (or side), top, three-quarter (default), or\n"
    "                     YAW,PITCH,DIST in degrees and metres; the view is framed on the figure\n"
    "  --select JOINT     highlight a joint and show its local axes (x red, y green, z blue) and its\n"
    "                     gizmo, as the window shows it (80 px across the rings at 720 px high, in\n"
    "                     proportion at other sizes)\n"
    "  --gizmo MODE       the selection's gizmo: gimbal (rings on its Euler axes, default), local\n"
    "                     (rings on its frame's axes) or none\n"
    "  --limits           with --select: draw the selection's swing cone and twist arc (a joint\n"
    "                     with swing-twist limits), as the window's View > Joint limits does\n"
    "  --trails JOINTS    with --anim: motion trails of those joints' origins (comma-separated, or\n"
    "                     all), as the window's View > Motion trails draws them: a dot per frame,\n"
    "                     larger dots at keys, coloured by speed (blue slow, red fast)\n"
    "  --trail-frames N   frames either side of the drawn frame (default the fps: 1 s), or all:\n"
    "                     the whole playback range\n"
    "  --bones            draw bone lines and joint dots\n"
    "  --no-grid          leave out the ground grid\n"
    "  --light            the light theme\n"
    "  --ghosts N         with --anim: the onion skin, N ghosts (1..10) each side of the frame\n"
    "                     (BEFORE,AFTER: 0..10 each), before it warm, after it cool, fading with\n"
    "                     distance, as the window's View > Onion skin draws them (the camera\n"
    "                     stays framed on the figure)\n"
    "  --ghost-mode MODE  frames (default: every --ghost-step frames) or keys (the nearest key\n"
    "                     frames of any DOF)\n"
    "  --ghost-step K     frames between ghosts in frames mode (default 1, up to 100)\n"
    "  --ids              write the ID pass instead: each joint's box in the colour of its index + 1\n"
    "                     (red + 256 green + 65536 blue), the background black\n"
    "  --verbose          print the GL backend, version, renderer and vendor used\n";

// "A:B", whole frames, A <= B.
std::optional<std::pair<int, int>> parseFrameRange(std::string_view text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const auto a = io::parseNumber(text.substr(0, colon));
  const auto b = io::parseNumber(text.substr(colon + 1));
  if (!a || !b || *a != std::floor(*a) || *b != std::floor(*b) || *a > *b || *b - *a > 1e6) return std::nullopt;
  return std::pair(static_cast<int>(*a), static_cast<int>(*b));
}

// True when `pattern` holds exactly one printf integer conversion (%d, %04d, ...) and no other %.
bool isFramePattern(std::string_view pattern) {
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && (std::isdigit(static_cast<unsigned char>(pattern[j])) != 0)) ++j;
    if (j >= pattern.size() || pattern[j] != 'd') return false;
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

// What `posekit render` was asked for.
struct RenderArgs {
  FigureArgs figure;
  std::string outPath;
  std::pair<int, int> size{1280, 720};
  scene::CameraView camera{scene::CameraPreset::ThreeQuarter};
  std::optional<std::string> select;
  std::optional<scene::GizmoMode> gizmo = scene::GizmoMode::Gimbal;  // nullopt: none
  scene::SceneOptions options;
  bool ids = false;
  bool limits = false;
  bool verbose = false;
  std::optional<std::string> trails;     // --trails: joint names, comma-separated, or "all"
  std::optional<int> trailFrames;        // --trail-frames N; nullopt: the fps
  bool trailWhole = false;               // --trail-frames all
  std::vector<JointIndex> trailed;       // the joints --trails names, once the rig is loaded
  std::optional<std::pair<int, int>> frames;
  scene::OnionSkinSettings onionSkin;  // --ghosts, --ghost-mode, --ghost-step
};

// "N" (both sides, 1..10) or "BEFORE,AFTER" (0..10 each, not both 0).
std::optional<std::pair<int, int>> parseGhostCounts(std::string_view text) {
  const auto count = [](std::string_view part, int lo) -> std::optional<int> {
    const auto n = io::parseNumber(part);
    if (!n || *n != std::floor(*n) || *n < lo || *n > scene::kMaxGhosts) return std::nullopt;
    return static_cast<int>(*n);
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) {
    const auto n = count(text, 1);
    if (!n) return std::nullopt;
    return std::pair(*n, *n);
  }
  const auto before = count(text.substr(0, comma), 0);
  const auto after = count(text.substr(comma + 1), 0);
  if (!before || !after || *before + *after == 0) return std::nullopt;
  return std::pair(*before, *after);
}

// The command line, or nullopt after printing the help; throws UsageError.
std::optional<RenderArgs> parseRenderArgs(std::span<const std::string_view> args, std::ostream& out) {
  RenderArgs r;
  std::optional<std::string> outPath;
  bool ghostOption = false;  // --ghost-mode or --ghost-step, which need --ghosts
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kRenderUsage << kRenderHelp;
      return std::nullopt;
    }
    if (r.figure.take(args, i, kRenderUsage)) continue;
    const auto value = [&]() -> std::string_view {
      if (i + 1 == args.size()) throw UsageError{std::string(arg) + " needs a value", kRenderUsage};
      return args[++i];
    };
    if (arg == "--out") {
      outPath = std::string(value());
    } else if (arg == "--size") {
      const std::string_view text = value();
      const auto parsed = parseSize(text);
      if (!parsed) throw UsageError{"--size " + std::string(text) + ": expected WIDTHxHEIGHT, e.g. 1280x720", kRenderUsage};
      r.size = *parsed;
    } else if (arg == "--camera") {
      const std::string_view text = value();
      const auto parsed = scene::parseCameraView(text);
      if (!parsed) throw UsageError{"--camera " + std::string(text) + ": expected " + std::string(scene::kCameraViewHelp), kRenderUsage};
      r.camera = *parsed;
    } else if (arg == "--select") {
      r.select = std::string(value());
    } else if (arg == "--gizmo") {
      const std::string_view text = value();
      if (text == "none") {
        r.gizmo.reset();
      } else {
        r.gizmo = scene::parseGizmoMode(text);
        if (!r.gizmo) throw UsageError{"--gizmo " + std::string(text) + ": expected gimbal, local or none", kRenderUsage};
      }
    } else if (arg == "--no-grid") {
      r.options.grid = false;
    } else if (arg == "--bones") {
      r.options.bones = r.options.jointDots = true;
    } else if (arg == "--frames") {
      const std::string_view text = value();
      r.frames = parseFrameRange(text);
      if (!r.frames) throw UsageError{"--frames " + std::string(text) + ": expected A:B, whole frames with A <= B", kRenderUsage};
    } else if (arg == "--ghosts") {
      const std::string_view text = value();
      const auto counts = parseGhostCounts(text);
      if (!counts) throw UsageError{"--ghosts " + std::string(text) + ": expected N (1..10) or BEFORE,AFTER (0..10 each)", kRenderUsage};
      r.onionSkin.enabled = true;
      std::tie(r.onionSkin.before, r.onionSkin.after) = *counts;
    } else if (arg == "--ghost-mode") {
      const std::string_view text = value();
      const auto spacing = scene::parseGhostSpacing(text);
      if (!spacing) throw UsageError{"--ghost-mode " + std::string(text) + ": expected frames or keys", kRenderUsage};
      r.onionSkin.spacing = *spacing;
      ghostOption = true;
    } else if (arg == "--ghost-step") {
      const std::string_view text = value();
      const auto step = io::parseNumber(text);
      if (!step || *step != std::floor(*step) || *step < 1 || *step > scene::kMaxGhostStep) {
        throw UsageError{"--ghost-step " + std::string(text) + ": expected a whole number of frames, 1..100", kRenderUsage};
      }
      r.onionSkin.step = static_cast<int>(*step);
      ghostOption = true;
    } else if (arg == "--ids") {
      r.ids = true;
    } else if (arg == "--trails") {
      r.trails = std::string(value());
    } else if (arg == "--trail-frames") {
      const std::string_view text = value();
      if (text == "all") {
        r.trailWhole = true;
      } else {
        const auto n = io::parseNumber(text);
        if (!n || *n != std::floor(*n) || *n < 0 || *n > 1e6) {
          throw UsageError{"--trail-frames " + std::string(text) + ": expected a whole number of frames or all", kRenderUsage};
        }
        r.trailFrames = static_cast<int>(*n);
      }
    } else if (arg == "--limits") {
      r.limits = true;
    } else if (arg == "--light") {
      r.options.palette = scene::lightPalette();
    } else if (arg == "--verbose") {
      r.verbose = true;
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kRenderUsage};
    } else if (r.figure.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kRenderUsage};
    } else {
      r.figure.rigPath = std::string(arg);
    }
  }
  if (!outPath) throw UsageError{"missing --out OUT.png", kRenderUsage};
  r.outPath = *outPath;
  if (r.frames && !r.figure.animationPath) throw UsageError{"--frames needs --anim", kRenderUsage};
  if (r.onionSkin.enabled && !r.figure.animationPath) throw UsageError{"--ghosts needs --anim", kRenderUsage};
  if (ghostOption && !r.onionSkin.enabled) throw UsageError{"--ghost-mode and --ghost-step need --ghosts", kRenderUsage};
  if (r.onionSkin.enabled && r.ids) throw UsageError{"--ghosts cannot be combined with --ids (ghosts are never picked)", kRenderUsage};
  if (r.frames && (r.figure.frame || r.figure.time)) throw UsageError{"--frames cannot be combined with --frame or --time", kRenderUsage};
  if (r.frames && !isFramePattern(r.outPath)) {
    throw UsageError{"--out " + r.outPath + ": with --frames, give a pattern with one %d, e.g. 'frames/%04d.png'", kRenderUsage};
  }
  if (r.trails && !r.figure.animationPath) throw UsageError{"--trails needs --anim", kRenderUsage};
  if ((r.trailFrames || r.trailWhole) && !r.trails) throw UsageError{"--trail-frames needs --trails", kRenderUsage};
  return r;
}

// The joints `--trails` names: "all", or names separated by commas. Throws UsageError.
std::vector<JointIndex> trailJoints(const Skeleton& skeleton, std::string_view text) {
  std::vector<JointIndex> joints;
  if (text == "all") {
    for (JointIndex j = 0; j < skeleton.jointCount(); ++j) joints.push_back(j);
    return joints;
  }
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string_view name = text.substr(begin, comma - begin);
    const auto joint = skeleton.findJoint(name);
    if (!joint) throw UsageError{"--trails: unknown joint \"" + std::string(name) + "\"", kRenderUsage};
    joints.push_back(*joint);
    begin = comma + 1;
  }
  return joints;
}

// The figure at each frame to draw: one (the pose), or A..B of the animation; with the onion
// skin on, its ghosts around the frame. `playhead` is the one frame's place in the animation
// (--frame, --time), where its ghosts gather.
class FrameWalk {
 public:
  FrameWalk(Figure& figure, const std::optional<std::pair<int, int>>& frames, double playhead,
            const scene::OnionSkinSettings& onionSkin)
      : figure_(figure), animated_(frames.has_value()), first_(frames ? frames->first : 0),
        last_(frames ? frames->second : 0), playhead_(playhead), onionSkin_(onionSkin), fk_(figure.skeleton) {}
  int first() const { return first_; }
  const Pose& pose() const { return figure_.pose; }
  const Figure& figure() const { return figure_; }
  int last() const { return last_; }
  std::span<const glm::mat4> at(int frame) {
    if (animated_) figure_.sampleAt(frame);
    computeForwardKinematics(figure_.skeleton, figure_.pose, fk_);
    return fk_.world;
  }
  // The ghosts of the frame `at` last gave (none when the onion skin is off), appended to `out`.
  void addGhosts(int frame, const scene::Palette& palette, scene::BoxInstances& out) {
    if (!onionSkin_.enabled || !figure_.animation) return;
    onion_.build(figure_.skeleton, *figure_.animation, animated_ ? frame : playhead_, figure_.pose, onionSkin_, palette, out,
                 true, fk_.world);
  }
  // Every frame's boxes together: one camera framed on them does not jump. (Not the ghosts': the
  // camera is the one the same command without --ghosts uses, as the window's does not move.)
  Bounds bounds() {
    Bounds all;
    for (int frame = first_; frame <= last_; ++frame) {
      const Bounds b = proxyBounds(figure_.skeleton, at(frame));
      all = frame == first_ ? b : Bounds{glm::min(all.min, b.min), glm::max(all.max, b.max)};
    }
    return all;
  }

 private:
  Figure& figure_;
  bool animated_;
  int first_, last_;
  double playhead_;
  scene::OnionSkinSettings onionSkin_;
  scene::OnionSkin onion_;
  FkBuffers fk_;
};

// Draws every frame into its PNG (the pattern's %d is the frame number).
int renderFrames(const RenderArgs& r, FrameWalk& walk, const Skeleton& skeleton, const scene::OrbitCamera& camera,
                 std::ostream& out, std::ostream& err) {
  try {
    offscreen::OffscreenRenderer renderer(r.size.first, r.size.second);
    if (r.verbose) out << "GL " << renderer.description() << '\n';
    scene::Image image;
    scene::Overlay gizmo;
    scene::BoxInstances ghosts;
    const glm::vec2 size(static_cast<float>(r.size.first), static_cast<float>(r.size.second));
    std::vector<char> name(r.outPath.size() + 32);
    scene::SceneOptions options = r.options;
    // Motion trails: every frame sampled as the drawn one is (the animation, then --set, clamped).
    const Figure& figure = walk.figure();
    scene::MotionTrailBuilder trailBuilder;
    scene::MotionTrails trails;
    Pose trailPose = figure.pose;
    const scene::TrailSampler sampleTrail = [&](int at, std::span<float> params) {
      sampleAnimation(skeleton, *figure.animation, at, trailPose.params);
      clampToLimits(skeleton, trailPose);
      for (const auto& [param, value] : figure.overrides) trailPose.params[param] = value;
      clampToLimits(skeleton, trailPose);
      std::copy(trailPose.params.begin(), trailPose.params.end(), params.begin());
    };
    for (int frame = walk.first(); frame <= walk.last(); ++frame) {
      const auto world = walk.at(frame);
      // The grid sized to the figure (as the camera's clipping planes are) and centred under its root.
      options.gridLayout = scene::gridForFigure(camera.sceneSize, world.front()[3].x, world.front()[3].z);
      gizmo.clear();
      if (r.trails && !r.ids) {
        const Animation& animation = *figure.animation;
        const double at = r.frames ? frame : r.figure.frame ? *r.figure.frame : animation.frameAtTime(r.figure.time.value_or(0.0));
        const int either = r.trailFrames.value_or(std::max(1, static_cast<int>(std::lround(animation.fps()))));
        if (const auto range = scene::trailRange(at, either, r.trailWhole, animation.start(), animation.end())) {
          trailBuilder.build(skeleton, animation, *range, r.trailed, sampleTrail, trails);
          scene::drawMotionTrails(trails, camera, size, gizmo);
        }
      }
      if (r.options.selected && r.limits && !r.ids) {
        scene::drawSwingTwistLimits(skeleton, world, *r.options.selected, camera, size, gizmo);
      }
      if (r.options.selected && r.gizmo && !r.ids) {
        // The window's size, in proportion to the image's height (the window's is about 720 px).
        const float radius = scene::kGizmoRadiusPixels * size.y / 720.0f;
        const scene::Gizmo g = scene::buildGizmo(skeleton, walk.pose(), world, *r.options.selected, *r.gizmo, camera, size, radius);
        scene::drawGizmo(g, camera, size, std::nullopt, gizmo);
      }
      ghosts.clear();
      if (!r.ids) walk.addGhosts(frame, options.palette, ghosts);
      if (r.ids) renderer.renderIds(skeleton, world, camera, image);
      else renderer.render(skeleton, world, camera, options, image, gizmo.empty() ? nullptr : &gizmo, &ghosts);
      std::string path = r.outPath;
      if (r.frames) {
        std::snprintf(name.data(), name.size(), r.outPath.c_str(), frame);
        path = name.data();
      }
      if (const auto error = scene::writePng(path, image)) {
        err << *error << '\n';
        return kExitBadFile;
      }
    }
  } catch (const std::exception& e) {
    err << "posekit render: " << e.what() << '\n';
    return kExitBadFile;
  }
  return kExitOk;
}

}  // namespace

int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  auto r = parseRenderArgs(args, out);
  if (!r) return kExitOk;
  auto figure = loadFigure(r->figure, kRenderUsage, err, !r->frames);
  if (!figure) return kExitBadFile;
  const Skeleton& skeleton = figure->skeleton;
  if (r->select) {
    const auto joint = skeleton.findJoint(*r->select);
    if (!joint) throw UsageError{"--select: unknown joint \"" + *r->select + "\"", kRenderUsage};
    r->options.selected = r->options.axesJoint = *joint;
  }
  if (r->trails) r->trailed = trailJoints(skeleton, *r->trails);
  double playhead = 0.0;  // the one frame's, for its ghosts
  if (figure->animation) playhead = r->figure.frame ? *r->figure.frame : r->figure.time ? figure->animation->frameAtTime(*r->figure.time) : 0.0;
  FrameWalk walk(*figure, r->frames, playhead, r->onionSkin);
  scene::OrbitCamera camera;
  camera.sceneSize = static_cast<float>(io::restHeight(skeleton));
  camera.look(r->camera, walk.bounds(), static_cast<float>(r->size.first) / static_cast<float>(r->size.second));
  return renderFrames(*r, walk, skeleton, camera, out, err);
}

}  // namespace posekit::cli
