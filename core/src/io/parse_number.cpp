#include "posekit/io/parse_number.hpp"

#include <charconv>
#include <cmath>

namespace posekit::io {

std::optional<double> parseNumber(std::string_view text) {
  if (text.starts_with('+')) text.remove_prefix(1);  // from_chars takes no '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  if (!std::isfinite(value) || std::abs(value) > 3.0e38) return std::nullopt;  // nan, inf, beyond float
  return value;
}

bool parseNumbers(std::string_view text, std::span<double> out) {
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::size_t comma = text.find(',');
    const bool last = k + 1 == out.size();
    if (last != (comma == std::string_view::npos)) return false;  // exactly out.size() - 1 commas
    const auto value = parseNumber(text.substr(0, comma));
    if (!value) return false;
    out[k] = *value;
    text = last ? std::string_view() : text.substr(comma + 1);
  }
  return true;
}

}  // namespace posekit::io
