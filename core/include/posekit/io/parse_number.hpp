#pragma once
// Numbers typed by people: command-line values, script arguments.

#include <optional>
#include <span>
#include <string_view>

namespace posekit::io {

// The whole of `text` as a finite number within float range ("+2.5", "-1e3"), or nullopt ("",
// "1x", "nan", "inf", "1e39").
std::optional<double> parseNumber(std::string_view text);

// The whole of `text` as exactly out.size() numbers separated by commas ("1,2.5,-3"), each read
// as parseNumber does; false (and `out` unspecified) otherwise.
bool parseNumbers(std::string_view text, std::span<double> out);

}  // namespace posekit::io
