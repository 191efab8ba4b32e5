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

}  // namespace posekit::io
