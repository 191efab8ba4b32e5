// posekit thumbnails: every pose file of a folder drawn headless into its cached thumbnail, as
// the window's Poses panel shows them (scene/thumbnail.hpp).

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "offscreen/offscreen_renderer.hpp"
#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/interchange.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "posekit/text/number_text.hpp"
#include "scene/image.hpp"
#include "scene/thumbnail.hpp"

namespace posekit::cli {
namespace {

constexpr std::string_view kThumbnailsUsage = "usage: posekit thumbnails DIR --rig RIG [--size 256x256] [--out CACHE]\n";
constexpr std::string_view kThumbnailsHelp =
    "\n"
    "Draws every pose file (*.json) in DIR on the rig headless (EGL, else OSMesa), framed as the\n"
    "window's Poses panel shows them, and writes each as CACHE/STEM.KEY.png: KEY is a hash of the\n"
    "pose file, the rig and the size, so a changed pose or rig gets a new picture (the pose's\n"
    "older thumbnails are removed). A pose file that does not load gets its FILE:LINE:COL error\n"
    "on stderr and the others are still drawn; the exit code is then 1.\n"
    "  --rig RIG      the rig the poses are for (a posekit rig, BVH or URDF)\n"
    "  --size WxH     thumbnail size in pixels (default 256x256)\n"
    "  --out CACHE    where the thumbnails go (default DIR/.thumbnails)\n";

struct ThumbnailArgs {
  std::filesystem::path folder;
  std::filesystem::path rigPath;
  std::filesystem::path cache;
  std::pair<int, int> size{scene::kThumbnailSize, scene::kThumbnailSize};
};

std::optional<ThumbnailArgs> parseThumbnailArgs(std::span<const std::string_view> args, std::ostream& out) {
  ThumbnailArgs t;
  std::optional<std::string> folder, rig, cache;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (isHelp(arg)) {
      out << kThumbnailsUsage << kThumbnailsHelp;
      return std::nullopt;
    }
    const auto value = [&]() -> std::string_view {
      if (i + 1 == args.size()) throw UsageError{std::string(arg) + " needs a value", kThumbnailsUsage};
      return args[++i];
    };
    if (arg == "--rig") {
      rig = std::string(value());
    } else if (arg == "--out") {
      cache = std::string(value());
    } else if (arg == "--size") {
      const std::string_view text = value();
      const auto parsed = parseSize(text);
      if (!parsed) throw UsageError{"--size " + std::string(text) + ": expected WIDTHxHEIGHT, e.g. 256x256", kThumbnailsUsage};
      t.size = *parsed;
    } else if (arg.starts_with("--")) {
      throw UsageError{"unknown option " + std::string(arg), kThumbnailsUsage};
    } else if (folder) {
      throw UsageError{"unexpected argument " + std::string(arg), kThumbnailsUsage};
    } else {
      folder = std::string(arg);
    }
  }
  if (!folder) throw UsageError{"missing DIR", kThumbnailsUsage};
  if (!rig) throw UsageError{"missing --rig RIG", kThumbnailsUsage};
  t.folder = *folder;
  t.rigPath = *rig;
  t.cache = cache ? std::filesystem::path(*cache) : t.folder / ".thumbnails";
  return t;
}

std::vector<std::filesystem::path> poseFiles(const std::filesystem::path& folder, std::error_code& ec) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (entry.path().extension() == ".json" && entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int runThumbnails(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  const auto t = parseThumbnailArgs(args, out);
  if (!t) return kExitOk;
  auto figure = io::openFigureFile(t->rigPath);
  if (!figure) {
    err << figure.error().toString() << '\n';
    return kExitBadFile;
  }
  printWarnings(figure.warnings(), err);
  const Skeleton& skeleton = figure.value().skeleton;
  std::error_code ec;
  const auto files = poseFiles(t->folder, ec);
  if (ec) {
    err << t->folder.string() << ": " << ec.message() << '\n';
    return kExitBadFile;
  }
  std::filesystem::create_directories(t->cache, ec);
  if (ec) {
    err << t->cache.string() << ": " << ec.message() << '\n';
    return kExitBadFile;
  }
  const std::string rigText = io::writeRig(skeleton);
  int exitCode = kExitOk;
  int written = 0;
  double renderSeconds = 0.0;
  try {
    const auto width = t->size.first, height = t->size.second;
    offscreen::OffscreenRenderer renderer(width, height);
    FkBuffers fk(skeleton);
    scene::Image image;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& path : files) {
      const auto text = io::readTextFile(path);
      auto pose = text ? io::readPose(text.value(), path.string(), skeleton) : io::LoadResult<Pose>(text.error());
      if (!pose) {
        err << pose.error().toString() << '\n';
        exitCode = kExitBadFile;
        continue;
      }
      printWarnings(pose.warnings(), err);
      computeForwardKinematics(skeleton, pose.value(), fk);
      const scene::OrbitCamera camera = scene::thumbnailCamera(skeleton, fk.world, width, height);
      renderer.render(skeleton, fk.world, camera, scene::thumbnailOptions(), image);
      const std::uint64_t key = scene::thumbnailKey(text.value(), rigText, width, height);
      const auto png = scene::thumbnailPath(t->cache, path, key);
      if (const auto error = scene::writeThumbnail(png, image)) {
        err << *error << '\n';
        exitCode = kExitBadFile;
        continue;
      }
      scene::removeStaleThumbnails(t->cache, path, key);
      out << png.string() << '\n';
      ++written;
    }
    renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } catch (const std::exception& e) {
    err << "posekit thumbnails: " << e.what() << '\n';
    return kExitBadFile;
  }
  err << written << " of " << files.size() << " thumbnails in " << formatForMessage(renderSeconds * 1e3) << " ms";
  if (written > 0) err << " (" << formatForMessage(renderSeconds * 1e3 / written) << " ms each: load, FK, draw, PNG)";
  err << '\n';
  return exitCode;
}

}  // namespace posekit::cli
