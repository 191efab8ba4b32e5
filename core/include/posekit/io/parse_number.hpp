#pragma once
// Numbers typed by people: command-line values, script arguments.

#include <optional>
#include <string_view>

namespace posekit::io {

// The whole of `text` as a finite number within float range ("+2.5", "-1e3"), or nullopt ("",
// "1x", "nan", "inf", "1e39").
std::optional<double> parseNumber(std::string_view text);

}  // namespace posekit::io
