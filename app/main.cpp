// posekit: `posekit COMMAND ...` runs a headless tool; anything else opens the posing window,
// `posekit [RIG] [--pose POSE] [--script FILE]`, on the bundled human figure by default.

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string_view>
#include <vector>

#include "cli/cli.hpp"
#include "ui/app.hpp"

namespace {

constexpr std::string_view kAppUsage = "usage: posekit [RIG] [--pose POSE] [--script FILE]   (the posing window)\n";

bool isCommand(std::string_view arg) {
  return arg == "fk" || arg == "validate" || arg == "render" || arg == "sample" || arg == "export" || arg == "import" || arg == "ik" || arg == "help" || arg == "--help" || arg == "-h" ||
         arg == "--version";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  if (!args.empty() && isCommand(args[0])) return posekit::cli::run(args, std::cout, std::cerr);

  posekit::ui::AppOptions options;
  options.rigPath = posekit::cli::assetDirectory() / "rigs" / "human.json";
  bool haveRig = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if ((arg == "--pose" || arg == "--script") && i + 1 < args.size()) {
      (arg == "--pose" ? options.posePath : options.scriptPath) = std::string(args[++i]);
    } else if (!arg.starts_with("--") && !haveRig) {
      options.rigPath = std::string(arg);
      haveRig = true;
    } else {
      std::cerr << "posekit: unexpected argument " << arg << '\n' << kAppUsage << "       posekit --help   (the commands)\n";
      return posekit::cli::kExitUsage;
    }
  }
  try {
    return posekit::ui::runApp(options);
  } catch (const std::exception& e) {
    std::cerr << "posekit: " << e.what() << '\n';
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
      std::cerr << "posekit: there is no display; run the window under Xvfb (xvfb-run -a posekit), "
                   "or use the headless commands (posekit --help)\n";
    }
    return posekit::cli::kExitBadFile;
  }
}
