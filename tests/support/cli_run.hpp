#pragma once
// Runs `posekit ARGS...` in-process through cli::run and keeps what it printed.

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/cli.hpp"

namespace test {

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

inline CliRun runCli(const std::vector<std::string>& args) {
  const std::vector<std::string_view> views(args.begin(), args.end());
  std::ostringstream out, err;
  CliRun result;
  result.code = posekit::cli::run(views, out, err);
  result.out = out.str();
  result.err = err.str();
  return result;
}

}  // namespace test
