#pragma once
// Image comparison for the OpenGL image tests: per-channel differences against a tolerance, a diff
// image that shows where two images differ, and the golden-file check that ties them together
// (read tests/golden/<case>.png, compare, write <case>.actual.png and <case>.diff.png on failure).

#include <filesystem>
#include <optional>
#include <string>

#include "scene/image.hpp"

namespace test {

struct ImageTolerance {
  // A pixel differs when any channel (RGBA) differs by more than this, out of 255. llvmpipe gives
  // byte-identical frames run after run here; 8 leaves room for another Mesa version rounding a
  // lit face or blending an anti-aliased edge a few steps differently on a CI machine.
  int channel = 8;
  // Fail when more than this fraction of pixels differ: 0.5% of 256x256 is 327 pixels, more than
  // a rasterizer's different edge rule can move along the figure's outline (a few hundred edge
  // pixels, of which only some flip), far fewer than a box that moves or disappears.
  double differingFraction = 0.005;
  // Fail when the mean absolute channel difference over every channel of every pixel exceeds
  // this, out of 255: catches a change spread thinly over the whole frame (the background
  // gradient, the lighting) that stays under `channel` in each pixel.
  double meanDifference = 2.0;
};

struct ImageComparison {
  ImageTolerance tolerance;          // what the figures below were judged against
  bool sameSize = false;
  int differingPixels = 0;           // pixels with some channel beyond ImageTolerance::channel
  int totalPixels = 0;
  double differingFraction = 0.0;    // differingPixels / totalPixels
  double meanDifference = 0.0;       // mean |a - b| over all channels, out of 255
  int maxChannelDifference = 0;      // the largest single-channel difference, out of 255
  bool withinTolerance = false;

  // "412 of 65536 pixels differ by more than 8/255 (0.63%, limit 0.50%); mean ..."
  std::string summary() const;
};

// Compares `actual` with `expected` channel by channel. Images of different sizes never match.
ImageComparison compareImages(const posekit::scene::Image& actual, const posekit::scene::Image& expected,
                              const ImageTolerance& tolerance = {});

// `expected` dimmed to a third of its grey level, with every pixel that differs by more than
// `channelTolerance` in pure red. Needs images of the same size.
posekit::scene::Image diffImage(const posekit::scene::Image& actual, const posekit::scene::Image& expected,
                                 int channelTolerance);

// Where goldens live and where failures go: POSEKIT_GOLDEN_DIR and POSEKIT_TEST_OUTPUT_DIR.
std::filesystem::path goldenPath(const std::string& caseName);
std::filesystem::path outputPath(const std::string& fileName);

// True when POSEKIT_UPDATE_GOLDEN is set to something other than "" or "0" (scripts/update-goldens).
bool updatingGoldens();

enum class GoldenMode { FromEnvironment, CompareOnly };

struct GoldenCheck {
  bool passed = false;
  std::string message;  // what happened, with paths to the golden, actual and diff images
  std::optional<ImageComparison> comparison;  // absent when the golden is missing or unreadable
};

// Compares `actual` with tests/golden/<caseName>.png. On a mismatch writes
// <outputName>.actual.png and <outputName>.diff.png (outputName defaults to caseName) into
// POSEKIT_TEST_OUTPUT_DIR. When updating goldens (and mode is FromEnvironment) writes the golden
// instead and passes. `context` (e.g. the GL renderer string) is appended to failure messages.
GoldenCheck checkGolden(const std::string& caseName, const posekit::scene::Image& actual,
                        GoldenMode mode = GoldenMode::FromEnvironment, const std::string& outputName = {},
                        const std::string& context = {}, const ImageTolerance& tolerance = {});

}  // namespace test
