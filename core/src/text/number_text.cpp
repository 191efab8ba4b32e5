#include "posekit/text/number_text.hpp"

#include <charconv>
#include <cstdio>

namespace posekit {
namespace {

template <typename T>
void appendShortest(std::string& out, T value) {
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (result.ptr - buffer == 2 && buffer[0] == '-' && buffer[1] == '0') {
    out += '0';
  } else {
    out.append(buffer, result.ptr);
  }
}

}  // namespace

void appendFloat(std::string& out, float value) { appendShortest(out, value); }
void appendDouble(std::string& out, double value) { appendShortest(out, value); }

std::string formatFloat(float value) {
  std::string out;
  appendShortest(out, value);
  return out;
}

std::string formatDouble(double value) {
  std::string out;
  appendShortest(out, value);
  return out;
}

std::string formatForMessage(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace posekit
