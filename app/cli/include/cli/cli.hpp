#pragma once
// The headless `posekit` subcommands. Exit codes: 0 success, 1 a bad file, 2 a bad command line.

#include <filesystem>
#include <iosfwd>
#include <span>
#include <string_view>

namespace posekit::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadFile = 1;
inline constexpr int kExitUsage = 2;

// Runs `posekit ARGS...` (args excludes the program name), writing to `out` and `err`.
int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

// True when `arg` names a subcommand (or asks for help or the version): main runs the command
// line then, and opens the window otherwise.
bool isCommand(std::string_view arg);

// Where the bundled assets live: $POSEKIT_ASSETS, else the folder the build was configured with.
std::filesystem::path assetDirectory();

}  // namespace posekit::cli
