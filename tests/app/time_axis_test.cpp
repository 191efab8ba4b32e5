// The frame axis the ruler, the dope sheet and the curve view share: mapping, zoom about the
// cursor, pan, framing the range, following the playhead, the label step, and bad spans.

#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "editor/time_axis.hpp"

using posekit::editor::TimeAxis;
using posekit::editor::tickStep;

namespace {

// Frames 0..100 over pixels 200..1200: 10 pixels a frame.
TimeAxis tenPixelsAFrame() {
  TimeAxis axis;
  axis.setPixels(200.0f, 1200.0f);
  axis.setFrames(0.0, 100.0);
  return axis;
}

}  // namespace

TEST_CASE("time axis: frames map linearly onto the pixel span and back") {
  const TimeAxis axis = tenPixelsAFrame();
  CHECK(axis.frameToX(0.0) == doctest::Approx(200.0));
  CHECK(axis.frameToX(100.0) == doctest::Approx(1200.0));
  CHECK(axis.frameToX(37.0) == doctest::Approx(570.0));
  CHECK(axis.frameToX(-5.0) == doctest::Approx(150.0));  // left of the view: left of x0
  CHECK(axis.xToFrame(570.0f) == doctest::Approx(37.0));
  CHECK(axis.pixelsPerFrame() == doctest::Approx(10.0));
  for (double frame : {-12.5, 0.0, 3.25, 48.0, 99.0, 250.0}) {
    CHECK(axis.xToFrame(axis.frameToX(frame)) == doctest::Approx(frame).epsilon(1e-6));
  }
}

TEST_CASE("time axis: a wider panel shows the same frames wider") {
  TimeAxis axis = tenPixelsAFrame();
  axis.setPixels(100.0f, 2100.0f);
  CHECK(axis.f0() == 0.0);
  CHECK(axis.f1() == 100.0);
  CHECK(axis.frameToX(50.0) == doctest::Approx(1100.0));
}

TEST_CASE("time axis: zooming keeps the frame under the cursor where it is") {
  TimeAxis axis = tenPixelsAFrame();
  const float cursor = 450.0f;  // frame 25
  axis.zoomAbout(cursor, 2.0);
  CHECK(axis.span() == doctest::Approx(50.0));
  CHECK(axis.xToFrame(cursor) == doctest::Approx(25.0));
  CHECK(axis.frameToX(25.0) == doctest::Approx(cursor));
  CHECK(axis.pixelsPerFrame() == doctest::Approx(20.0));
  axis.zoomAbout(1100.0f, 0.25);  // out again, about another point
  CHECK(axis.span() == doctest::Approx(200.0));
  CHECK(axis.xToFrame(1100.0f) == doctest::Approx(57.5));  // 12.5 + 0.9 * 50 before the zoom
}

TEST_CASE("time axis: zoom stops at kMinSpan and kMaxSpan, still about the cursor") {
  TimeAxis axis = tenPixelsAFrame();
  axis.zoomAbout(700.0f, 1e9);  // frame 50
  CHECK(axis.span() == doctest::Approx(TimeAxis::kMinSpan));
  CHECK(axis.xToFrame(700.0f) == doctest::Approx(50.0));
  axis.zoomAbout(700.0f, 1e-12);
  CHECK(axis.span() == doctest::Approx(TimeAxis::kMaxSpan));
  CHECK(axis.xToFrame(700.0f) == doctest::Approx(50.0).epsilon(1e-6));
}

TEST_CASE("time axis: a zero, negative or non-finite zoom factor does nothing") {
  TimeAxis axis = tenPixelsAFrame();
  for (double factor : {0.0, -2.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    axis.zoomAbout(500.0f, factor);
    CHECK(axis.f0() == 0.0);
    CHECK(axis.f1() == 100.0);
  }
}

TEST_CASE("time axis: panning drags the frames with the cursor") {
  TimeAxis axis = tenPixelsAFrame();
  const double under = axis.xToFrame(600.0f);  // frame 40
  axis.pan(50.0f);                             // the mouse moved 50 px right
  CHECK(axis.xToFrame(650.0f) == doctest::Approx(under));
  CHECK(axis.f0() == doctest::Approx(-5.0));
  CHECK(axis.span() == doctest::Approx(100.0));
  axis.pan(-150.0f);
  CHECK(axis.f0() == doctest::Approx(10.0));
}

TEST_CASE("time axis: Home frames the playback range with a small margin") {
  TimeAxis axis = tenPixelsAFrame();
  axis.zoomAbout(300.0f, 8.0);
  axis.pan(-3000.0f);
  axis.frameRange(10.0, 60.0);
  // 2% of 50 frames is one frame either side.
  CHECK(axis.f0() == doctest::Approx(9.0));
  CHECK(axis.f1() == doctest::Approx(61.0));
  CHECK(axis.frameToX(10.0) > axis.x0());
  CHECK(axis.frameToX(60.0) < axis.x1());
  // A one-frame range gets half a frame either side, then grows to the closest zoom.
  axis.frameRange(5.0, 5.0);
  CHECK(axis.span() == doctest::Approx(TimeAxis::kMinSpan));
  CHECK(axis.xToFrame(0.5f * (axis.x0() + axis.x1())) == doctest::Approx(5.0));
}

TEST_CASE("time axis: follow pages when the playhead leaves the view, and only then") {
  TimeAxis axis;
  axis.setPixels(0.0f, 400.0f);
  axis.setFrames(0.0, 20.0);
  CHECK_FALSE(axis.follow(0.0));
  CHECK_FALSE(axis.follow(20.0));
  CHECK_FALSE(axis.follow(13.5));
  CHECK(axis.f0() == 0.0);
  CHECK(axis.follow(21.0));
  CHECK(axis.span() == doctest::Approx(20.0));        // the zoom stays
  CHECK(axis.f0() == doctest::Approx(21.0 - 1.0));    // the playhead at 5% of 20 frames from the left
  CHECK(axis.frameToX(21.0) == doctest::Approx(20.0));
  CHECK_FALSE(axis.follow(30.0));
  // A loop back to the start pages back.
  CHECK(axis.follow(0.0));
  CHECK(axis.f0() == doctest::Approx(-1.0));
  CHECK_FALSE(axis.follow(std::numeric_limits<double>::quiet_NaN()));
}

TEST_CASE("time axis: the label step keeps labels at least the minimum spacing apart") {
  // 40 px a label.
  CHECK(tickStep(100.0, 40.0f) == 1.0);   // every frame
  CHECK(tickStep(40.0, 40.0f) == 1.0);    // exactly fits
  CHECK(tickStep(39.0, 40.0f) == 2.0);
  CHECK(tickStep(10.0, 40.0f) == 5.0);
  CHECK(tickStep(5.0, 40.0f) == 10.0);
  CHECK(tickStep(2.0, 40.0f) == 20.0);
  CHECK(tickStep(1.0, 40.0f) == 50.0);
  CHECK(tickStep(0.5, 40.0f) == 100.0);
  CHECK(tickStep(0.01, 40.0f) == 5000.0);
  // Bad input falls back to every frame.
  CHECK(tickStep(0.0, 40.0f) == 1.0);
  CHECK(tickStep(-3.0, 40.0f) == 1.0);
  CHECK(tickStep(std::numeric_limits<double>::quiet_NaN(), 40.0f) == 1.0);
  CHECK(tickStep(10.0, 0.0f) == 1.0);
  // The axis's own step follows its zoom.
  TimeAxis axis = tenPixelsAFrame();
  CHECK(axis.tickStep(40.0f) == 5.0);
  axis.zoomAbout(700.0f, 4.0);  // 40 px a frame
  CHECK(axis.tickStep(40.0f) == 1.0);
  axis.zoomAbout(700.0f, 1.0 / 400.0);  // 0.1 px a frame
  CHECK(axis.tickStep(40.0f) == 500.0);
}

TEST_CASE("time axis: zero, negative and non-finite spans are clamped, never divided by") {
  TimeAxis axis;
  axis.setPixels(300.0f, 300.0f);
  CHECK(axis.x1() == 301.0f);
  axis.setPixels(300.0f, 100.0f);
  CHECK(axis.x1() == 301.0f);
  axis.setPixels(std::numeric_limits<float>::quiet_NaN(), 100.0f);
  CHECK(axis.x0() == 0.0f);
  CHECK(axis.x1() == 100.0f);
  axis.setFrames(10.0, 10.0);
  CHECK(axis.span() == doctest::Approx(TimeAxis::kMinSpan));
  CHECK(axis.f0() == doctest::Approx(9.0));
  axis.setFrames(30.0, 20.0);  // reversed: swapped
  CHECK(axis.f0() == 20.0);
  CHECK(axis.f1() == 30.0);
  axis.setFrames(0.0, std::numeric_limits<double>::infinity());  // ignored
  CHECK(axis.f0() == 20.0);
  CHECK(axis.f1() == 30.0);
  CHECK(std::isfinite(axis.frameToX(25.0)));
  CHECK(std::isfinite(axis.xToFrame(50.0f)));
  CHECK(std::isfinite(axis.pixelsPerFrame()));
}
