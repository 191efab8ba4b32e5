#pragma once
// Pieces the subcommands share: usage errors, and loading a rig with a pose and --set overrides.

#include <iosfwd>
#include <span>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/animation/animation.hpp"
#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::cli {

// A command line that is wrong: the message, and the usage text to print after it (exit 2).
struct UsageError {
  std::string message;
  std::string_view usage;
};

bool isHelp(std::string_view arg);

// The figure a command works on: RIG, then --pose POSE or --anim ANIM with --frame N or
// --time SECONDS, then --set JOINT.DOF=VALUE overrides.
struct FigureArgs {
  std::optional<std::string> rigPath;
  std::optional<std::string> posePath;
  std::optional<std::string> animationPath;
  std::optional<double> frame;
  std::optional<double> time;
  std::vector<std::string_view> sets;

  // Takes args[i] (and its value) if it is --pose, --anim, --frame, --time or --set, advancing i.
  // Throws UsageError on a missing or malformed value.
  bool take(std::span<const std::string_view> args, std::size_t& i, std::string_view usage);
};

struct Figure {
  Skeleton skeleton;
  Pose pose;                              // the pose file, or the animation at --frame/--time
  std::optional<Animation> animation;     // with --anim
  std::vector<std::pair<int, float>> overrides;  // --set: parameter, clamped value

  // Writes the animation at `frame` into `pose`, then the --set overrides.
  void sampleAt(double frame);
};

// Loads the rig, the pose or animation, and the --set values (clamped, with warnings on `err`).
// With --anim, `needFrame` asks for --frame or --time (commands that sample one frame).
// Bad files: prints the error and returns nullopt (exit 1). Bad arguments: throws UsageError.
std::optional<Figure> loadFigure(const FigureArgs& args, std::string_view usage, std::ostream& err,
                                 bool needFrame = true);

void printWarnings(const std::vector<std::string>& warnings, std::ostream& err);

// Parses "WIDTHxHEIGHT" (both 1..16384).
std::optional<std::pair<int, int>> parseSize(std::string_view text);

}  // namespace posekit::cli

namespace posekit::cli {

// `posekit render ...` (render_command.cpp).
int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// `posekit export ...` and `posekit import ...` (interchange_commands.cpp).
int runExport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int runImport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// `posekit ik ...` (ik_command.cpp); exit 3 when a target is not reached.
int runIk(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// `posekit reorder ...` and `posekit filter-euler ...` (euler_commands.cpp).
int runReorder(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int runFilterEuler(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// `posekit thumbnails ...` (thumbnails_command.cpp).
int runThumbnails(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace posekit::cli
