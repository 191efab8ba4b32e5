// posekit: with a command, the headless tools; the posing window arrives with the app issue.

#include <iostream>
#include <string_view>
#include <vector>

#include "cli/cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty()) {
    // Until the GUI exists, show the default figure through the CLI and say so.
    const std::string rig = (posekit::cli::assetDirectory() / "rigs" / "human.json").string();
    std::cerr << "posekit: the posing window is not built yet; running 'posekit fk " << rig
              << "' on the default figure instead.\n";
    const std::vector<std::string_view> fk = {"fk", rig};
    return posekit::cli::run(fk, std::cout, std::cerr);
  }
  return posekit::cli::run(args, std::cout, std::cerr);
}
