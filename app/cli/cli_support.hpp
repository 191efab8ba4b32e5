#pragma once
// Pieces the subcommands share: usage errors, and loading a rig with a pose and --set overrides.

#include <iosfwd>
#include <span>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/pose/pose.hpp"
#include "posekit/skeleton/skeleton.hpp"

namespace posekit::cli {

// A command line that is wrong: the message, and the usage text to print after it (exit 2).
struct UsageError {
  std::string message;
  std::string_view usage;
};

bool isHelp(std::string_view arg);

// The figure a command works on: RIG, --pose POSE and --set JOINT.DOF=VALUE arguments.
struct FigureArgs {
  std::optional<std::string> rigPath;
  std::optional<std::string> posePath;
  std::vector<std::string_view> sets;

  // Takes args[i] (and its value) if it is --pose or --set, advancing i. Throws UsageError on a
  // missing value.
  bool take(std::span<const std::string_view> args, std::size_t& i, std::string_view usage);
};

struct Figure {
  Skeleton skeleton;
  Pose pose;
};

// Loads the rig and pose and applies the --set values (clamped, with warnings on `err`).
// Bad files: prints the error and returns nullopt (exit 1). Bad --set: throws UsageError.
std::optional<Figure> loadFigure(const FigureArgs& args, std::string_view usage, std::ostream& err);

void printWarnings(const std::vector<std::string>& warnings, std::ostream& err);

// Parses "WIDTHxHEIGHT" (both 1..16384).
std::optional<std::pair<int, int>> parseSize(std::string_view text);

}  // namespace posekit::cli

namespace posekit::cli {

// `posekit render ...` (render_command.cpp).
int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace posekit::cli
