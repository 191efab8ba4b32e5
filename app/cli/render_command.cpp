// posekit render: the posed figure drawn headless through OSMesa into a PNG.

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <ostream>
#include <vector>

#include <glm/common.hpp>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "offscreen/offscreen_renderer.hpp"
#include "posekit/io/parse_number.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/math/conventions.hpp"
#include "scene/camera.hpp"
#include "scene/image.hpp"

namespace posekit::cli {
namespace {

constexpr std::string_view kRenderUsage =
    "usage: posekit render RIG [--pose POSE | --anim ANIM (--frame N | --time S | --frames A:B)] [--set JOINT.DOF=VALUE ...]\n"
    "                      --out OUT.png [--size 1280x720]\n"
    "                      [--camera front|side|top|three-quarter|YAW,PITCH,DIST] [--select JOINT] [--no-grid] [--ids]\n";
constexpr std::string_view kRenderHelp =
    "\n"
    "Draws the posed figure's proxy boxes through OSMesa (no display or window system needed)\n"
    "and writes a PNG.\n"
    "  --out OUT.png      the image to write (required); with --frames a pattern such as\n"
    "                     'frames/%04d.png' that takes the frame number\n"
    "  --anim ANIM        a posekit-anim file, drawn at --frame N, --time SECONDS, or every whole\n"
    "                     frame of --frames A:B (the camera framed on all of them)\n"
    "  --size WxH         image size in pixels (default 1280x720)\n"
    "  --camera VIEW      front, back, left, right (or side), top, three-quarter (default), or\n"
    "                     YAW,PITCH,DIST in degrees and metres; the view is framed on the figure\n"
    "  --select JOINT     highlight a joint and show its local axes (x red, y green, z blue)\n"
    "  --bones            draw bone lines and joint dots\n"
    "  --no-grid          leave out the ground grid\n"
    "  --light            the light theme\n"
    "  --ids              write the ID pass instead: each joint's box in the colour of its index + 1\n"
    "                     (red + 256 green + 65536 blue), the background black\n";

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

}  // namespace

int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::string> outPath;
  std::pair<int, int> size{1280, 720};
  scene::CameraView camera{scene::CameraPreset::ThreeQuarter};
  std::optional<std::string> select;
  scene::SceneOptions options;
  bool ids = false;
  std::optional<std::pair<int, int>> frames;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kRenderUsage << kRenderHelp;
      return kExitOk;
    }
    if (figureArgs.take(args, i, kRenderUsage)) continue;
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
      size = *parsed;
    } else if (arg == "--camera") {
      const std::string_view text = value();
      const auto parsed = scene::parseCameraView(text);
      if (!parsed) throw UsageError{"--camera " + std::string(text) + ": expected " + std::string(scene::kCameraViewHelp), kRenderUsage};
      camera = *parsed;
    } else if (arg == "--select") {
      select = std::string(value());
    } else if (arg == "--no-grid") {
      options.grid = false;
    } else if (arg == "--bones") {
      options.bones = options.jointDots = true;
    } else if (arg == "--frames") {
      const std::string_view text = value();
      frames = parseFrameRange(text);
      if (!frames) throw UsageError{"--frames " + std::string(text) + ": expected A:B, whole frames with A <= B", kRenderUsage};
    } else if (arg == "--ids") {
      ids = true;
    } else if (arg == "--light") {
      options.palette = scene::lightPalette();
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kRenderUsage};
    } else if (figureArgs.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kRenderUsage};
    } else {
      figureArgs.rigPath = std::string(arg);
    }
  }
  if (!outPath) throw UsageError{"missing --out OUT.png", kRenderUsage};
  if (frames && !figureArgs.animPath) throw UsageError{"--frames needs --anim", kRenderUsage};
  if (frames && (figureArgs.frame || figureArgs.time)) throw UsageError{"--frames cannot be combined with --frame or --time", kRenderUsage};
  if (frames && !isFramePattern(*outPath)) {
    throw UsageError{"--out " + *outPath + ": with --frames, give a pattern with one %d, e.g. 'frames/%04d.png'", kRenderUsage};
  }

  auto figure = loadFigure(figureArgs, kRenderUsage, err, !frames);
  if (!figure) return kExitBadFile;
  const Skeleton& skeleton = figure->skeleton;
  if (select) {
    const auto joint = skeleton.findJoint(*select);
    if (!joint) throw UsageError{"--select: unknown joint \"" + *select + "\"", kRenderUsage};
    options.selected = options.axesJoint = *joint;
  }

  // The frames to draw: one (the pose), or A..B of the animation.
  const int first = frames ? frames->first : 0;
  const int last = frames ? frames->second : 0;
  FkBuffers fk(skeleton);
  const auto poseAt = [&](int frame) {
    if (frames) figure->sampleAt(frame);
    computeForwardKinematics(skeleton, figure->pose, fk);
  };

  // One camera for the whole sequence, framed on every frame's figure, so it does not jump.
  Bounds bounds;
  for (int frame = first; frame <= last; ++frame) {
    poseAt(frame);
    const Bounds b = proxyBounds(skeleton, fk.world);
    bounds = frame == first ? b : Bounds{glm::min(bounds.min, b.min), glm::max(bounds.max, b.max)};
  }
  scene::OrbitCamera view;
  const float aspect = static_cast<float>(size.first) / static_cast<float>(size.second);
  if (camera.preset) {
    view.applyPreset(*camera.preset);
  } else {
    view.yaw = degreesToRadians(camera.yawDegrees);
    view.pitch = degreesToRadians(camera.pitchDegrees);
  }
  view.frame(bounds, aspect);
  if (!camera.preset) view.distance = camera.distance;

  try {
    offscreen::OffscreenRenderer renderer(size.first, size.second);
    scene::Image image;
    std::vector<char> name(outPath->size() + 32);
    for (int frame = first; frame <= last; ++frame) {
      poseAt(frame);
      if (ids) renderer.renderIds(skeleton, fk.world, view, image);
      else renderer.render(skeleton, fk.world, view, options, image);
      std::string path = *outPath;
      if (frames) {
        std::snprintf(name.data(), name.size(), outPath->c_str(), frame);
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

}  // namespace posekit::cli
