// posekit render: the posed figure drawn headless through OSMesa into a PNG.

#include <charconv>
#include <exception>
#include <ostream>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "platform/offscreen_renderer.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/geometry/bounds.hpp"
#include "posekit/math/conventions.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"

namespace posekit::cli {
namespace {

constexpr std::string_view kRenderUsage =
    "usage: posekit render RIG [--pose POSE] [--set JOINT.DOF=VALUE ...] --out OUT.png [--size 1280x720]\n"
    "                      [--camera front|side|top|three-quarter|YAW,PITCH,DIST] [--select JOINT] [--no-grid] [--ids]\n";
constexpr std::string_view kRenderHelp =
    "\n"
    "Draws the posed figure's proxy boxes through OSMesa (no display or window system needed)\n"
    "and writes a PNG.\n"
    "  --out OUT.png      the image to write (required)\n"
    "  --size WxH         image size in pixels (default 1280x720)\n"
    "  --camera VIEW      front, back, left, right (or side), top, three-quarter (default), or\n"
    "                     YAW,PITCH,DIST in degrees and metres; the view is framed on the figure\n"
    "  --select JOINT     highlight a joint and show its local axes (x red, y green, z blue)\n"
    "  --bones            draw bone lines and joint dots\n"
    "  --no-grid          leave out the ground grid\n"
    "  --light            the light theme\n"
    "  --ids              write the ID pass instead: each joint's box in the colour of its index + 1\n"
    "                     (red + 256 green + 65536 blue), the background black\n";

struct CameraArg {
  std::optional<render::CameraPreset> preset;
  float yawDegrees = 0, pitchDegrees = 0, distance = 0;
};

std::optional<CameraArg> parseCamera(std::string_view text) {
  if (const auto preset = render::parseCameraPreset(text)) return CameraArg{preset};
  CameraArg arg;
  float* parts[] = {&arg.yawDegrees, &arg.pitchDegrees, &arg.distance};
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = k < 2 ? text.find(',', start) : text.size();
    if (comma == std::string_view::npos) return std::nullopt;
    const std::string_view part = text.substr(start, comma - start);
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), *parts[k]);
    if (ec != std::errc() || end != part.data() + part.size() || part.empty()) return std::nullopt;
    start = comma + 1;
  }
  if (!(arg.distance > 0)) return std::nullopt;
  return arg;
}

}  // namespace

int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  FigureArgs figureArgs;
  std::optional<std::string> outPath;
  std::pair<int, int> size{1280, 720};
  CameraArg camera{render::CameraPreset::ThreeQuarter};
  std::optional<std::string> select;
  render::SceneOptions options;
  bool ids = false;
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
      const auto parsed = parseCamera(text);
      if (!parsed) {
        throw UsageError{"--camera " + std::string(text) +
                             ": expected front, back, left, right, side, top, three-quarter or YAW,PITCH,DIST",
                         kRenderUsage};
      }
      camera = *parsed;
    } else if (arg == "--select") {
      select = std::string(value());
    } else if (arg == "--no-grid") {
      options.grid = false;
    } else if (arg == "--bones") {
      options.bones = options.jointDots = true;
    } else if (arg == "--ids") {
      ids = true;
    } else if (arg == "--light") {
      options.palette = render::lightPalette();
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kRenderUsage};
    } else if (figureArgs.rigPath) {
      throw UsageError{"unexpected argument " + std::string(arg), kRenderUsage};
    } else {
      figureArgs.rigPath = std::string(arg);
    }
  }
  if (!outPath) throw UsageError{"missing --out OUT.png", kRenderUsage};

  const auto figure = loadFigure(figureArgs, kRenderUsage, err);
  if (!figure) return kExitBadFile;
  const Skeleton& skeleton = figure->skeleton;
  if (select) {
    const auto joint = skeleton.findJoint(*select);
    if (!joint) throw UsageError{"--select: unknown joint \"" + *select + "\"", kRenderUsage};
    options.selected = options.axesJoint = *joint;
  }

  FkBuffers fk(skeleton);
  computeForwardKinematics(skeleton, figure->pose, fk);
  render::OrbitCamera view;
  const float aspect = static_cast<float>(size.first) / static_cast<float>(size.second);
  if (camera.preset) {
    view.applyPreset(*camera.preset);
    view.frame(proxyBounds(skeleton, fk.world), aspect);
  } else {
    view.yaw = degreesToRadians(camera.yawDegrees);
    view.pitch = degreesToRadians(camera.pitchDegrees);
    view.frame(proxyBounds(skeleton, fk.world), aspect);
    view.distance = camera.distance;
  }

  render::Image image;
  try {
    platform::OffscreenRenderer renderer(size.first, size.second);
    if (ids) renderer.renderIds(skeleton, fk.world, view, image);
    else renderer.render(skeleton, fk.world, view, options, image);
  } catch (const std::exception& e) {
    err << "posekit render: " << e.what() << '\n';
    return kExitBadFile;
  }
  if (const auto error = render::writePng(*outPath, image)) {
    err << *error << '\n';
    return kExitBadFile;
  }
  return kExitOk;
}

}  // namespace posekit::cli
