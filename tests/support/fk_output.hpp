#pragma once
// Reading what `posekit fk` prints, for CLI tests that compare two runs.

#include <algorithm>
#include <cmath>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

namespace test {

// The largest difference between the world matrices of two `posekit fk` outputs (same joints).
inline double worstWorldDifference(const std::string& a, const std::string& b) {
  const nlohmann::json ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  REQUIRE(ja["joints"].size() == jb["joints"].size());
  double worst = 0.0;
  for (std::size_t j = 0; j < ja["joints"].size(); ++j) {
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::abs(ja["joints"][j]["world"][r][c].get<double>() -
                                         jb["joints"][j]["world"][r][c].get<double>()));
      }
    }
  }
  return worst;
}

}  // namespace test
