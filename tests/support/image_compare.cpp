#include "support/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>

#ifndef POSEKIT_GOLDEN_DIR
#error "POSEKIT_GOLDEN_DIR must name tests/golden"
#endif
#ifndef POSEKIT_TEST_OUTPUT_DIR
#error "POSEKIT_TEST_OUTPUT_DIR must name a folder in the build tree"
#endif

namespace test {

using posekit::scene::Image;

std::string ImageComparison::summary() const {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(2);
  if (!sameSize) {
    text << "the images differ in size";
    return text.str();
  }
  text << differingPixels << " of " << totalPixels << " pixels differ by more than " << tolerance.channel
       << "/255 (" << 100.0 * differingFraction << "%, limit " << 100.0 * tolerance.differingFraction
       << "%); mean channel difference " << meanDifference << "/255 (limit " << tolerance.meanDifference
       << "); largest " << maxChannelDifference << "/255";
  return text.str();
}

ImageComparison compareImages(const Image& actual, const Image& expected, const ImageTolerance& tolerance) {
  ImageComparison result;
  result.tolerance = tolerance;
  result.sameSize = actual.width == expected.width && actual.height == expected.height &&
                    actual.rgba.size() == expected.rgba.size() &&
                    actual.rgba.size() == static_cast<std::size_t>(actual.width) * actual.height * 4;
  if (!result.sameSize) return result;
  result.totalPixels = actual.width * actual.height;
  std::uint64_t sum = 0;
  for (std::size_t p = 0; p < actual.rgba.size(); p += 4) {
    int worst = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      const int d = std::abs(int(actual.rgba[p + c]) - int(expected.rgba[p + c]));
      sum += static_cast<std::uint64_t>(d);
      worst = std::max(worst, d);
    }
    result.maxChannelDifference = std::max(result.maxChannelDifference, worst);
    if (worst > tolerance.channel) ++result.differingPixels;
  }
  if (result.totalPixels > 0) {
    result.differingFraction = double(result.differingPixels) / result.totalPixels;
    result.meanDifference = double(sum) / (4.0 * result.totalPixels);
  }
  result.withinTolerance = result.differingFraction <= tolerance.differingFraction &&
                           result.meanDifference <= tolerance.meanDifference;
  return result;
}

Image diffImage(const Image& actual, const Image& expected, int channelTolerance) {
  Image diff{expected.width, expected.height, std::vector<std::uint8_t>(expected.rgba.size())};
  for (std::size_t p = 0; p + 3 < expected.rgba.size() && p + 3 < actual.rgba.size(); p += 4) {
    int worst = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(int(actual.rgba[p + c]) - int(expected.rgba[p + c])));
    }
    if (worst > channelTolerance) {
      diff.rgba[p] = 255;
      diff.rgba[p + 1] = 0;
      diff.rgba[p + 2] = 0;
    } else {
      // A dimmed grey copy keeps the figure recognisable without competing with the red.
      const int grey = (int(expected.rgba[p]) * 3 + int(expected.rgba[p + 1]) * 6 + int(expected.rgba[p + 2])) / 10;
      const auto dim = static_cast<std::uint8_t>(grey / 3);
      diff.rgba[p] = diff.rgba[p + 1] = diff.rgba[p + 2] = dim;
    }
    diff.rgba[p + 3] = 255;
  }
  return diff;
}

std::filesystem::path goldenPath(const std::string& caseName) {
  return std::filesystem::path(POSEKIT_GOLDEN_DIR) / (caseName + ".png");
}

std::filesystem::path outputPath(const std::string& fileName) {
  return std::filesystem::path(POSEKIT_TEST_OUTPUT_DIR) / fileName;
}

bool updatingGoldens() {
  const char* value = std::getenv("POSEKIT_UPDATE_GOLDEN");
  return value != nullptr && std::strcmp(value, "") != 0 && std::strcmp(value, "0") != 0;
}

namespace {

// Writes `image` into the output folder, returning its path, or a note saying why it could not.
std::string writeOutput(const std::string& fileName, const Image& image) {
  const std::filesystem::path path = outputPath(fileName);
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (const auto error = posekit::scene::writePng(path, image)) return "(could not write: " + *error + ")";
  return path.string();
}

}  // namespace

GoldenCheck checkGolden(const std::string& caseName, const Image& actual, GoldenMode mode,
                        const std::string& outputName, const std::string& context, const ImageTolerance& tolerance) {
  const std::filesystem::path golden = goldenPath(caseName);
  const std::string stem = outputName.empty() ? caseName : outputName;
  const std::string suffix = context.empty() ? std::string() : "\n  " + context;
  GoldenCheck check;

  if (mode == GoldenMode::FromEnvironment && updatingGoldens()) {
    std::error_code ec;
    std::filesystem::create_directories(golden.parent_path(), ec);
    if (const auto error = posekit::scene::writePng(golden, actual)) {
      check.message = "could not update the golden: " + *error;
      return check;
    }
    check.passed = true;
    check.message = "updated " + golden.string() + " (review it before committing)";
    return check;
  }

  std::error_code ec;
  if (!std::filesystem::exists(golden, ec)) {
    check.message = "no golden " + golden.string() + "; the rendered image is " + writeOutput(stem + ".actual.png", actual) +
                    "\n  to create it on purpose, run scripts/update-goldens and look at the result before committing" +
                    suffix;
    return check;
  }
  std::string readError;
  const auto expected = posekit::scene::readPng(golden, &readError);
  if (!expected) {
    check.message = "cannot read the golden: " + readError + suffix;
    return check;
  }

  check.comparison = compareImages(actual, *expected, tolerance);
  if (check.comparison->withinTolerance) {
    check.passed = true;
    check.message = caseName + " matches its golden: " + check.comparison->summary();
    return check;
  }
  std::ostringstream message;
  message << caseName << " does not match " << golden.string() << ": ";
  if (!check.comparison->sameSize) {
    message << "the golden is " << expected->width << "x" << expected->height << ", the render " << actual.width
            << "x" << actual.height;
  } else {
    message << check.comparison->summary();
  }
  message << "\n  actual: " << writeOutput(stem + ".actual.png", actual);
  if (check.comparison->sameSize) {
    message << "\n  diff:   " << writeOutput(stem + ".diff.png", diffImage(actual, *expected, tolerance.channel))
            << " (red: differing pixels)";
  }
  message << "\n  if the change is intended, run scripts/update-goldens and review the new golden" << suffix;
  check.message = message.str();
  return check;
}

}  // namespace test
