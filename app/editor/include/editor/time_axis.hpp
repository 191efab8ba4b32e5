#pragma once
// The frame axis the timeline's ruler, the dope sheet and the curve view share, with no UI in it:
// the visible frames [f0, f1] laid over the pixels [x0, x1] (window pixels), so a frame sits at
// the same x in all three. Zoom about the cursor, pan, framing the playback range, following the
// playhead during playback and the ruler's label step are all here, testable without a window.

#include <vector>

namespace posekit::editor {

// The smallest of 1, 2, 5, 10, 20, 50, 100, ... frames whose labels are at least
// `minLabelPixels` apart at `pixelsPerFrame`; 1 when every frame has room (or the input is not
// a positive finite number).
double tickStep(double pixelsPerFrame, float minLabelPixels);

class TimeAxis {
 public:
  static constexpr double kMinSpan = 2.0;    // frames across, at the closest zoom
  static constexpr double kMaxSpan = 1e7;    // at the widest
  static constexpr double kFollowLead = 0.05;  // where follow() puts the playhead: this part of the span from the left

  TimeAxis() = default;

  double f0() const { return f0_; }
  double f1() const { return f1_; }
  float x0() const { return x0_; }
  float x1() const { return x1_; }
  double span() const { return f1_ - f0_; }
  double pixelsPerFrame() const { return (x1_ - x0_) / (f1_ - f0_); }

  // The pixels the axis covers; a span under one pixel (or a non-finite one) becomes one pixel.
  // The visible frames stay: a wider panel shows them wider.
  void setPixels(float x0, float x1);
  // The visible frames; a span under kMinSpan grows to it about its middle, one over kMaxSpan
  // shrinks to it; non-finite frames are ignored.
  void setFrames(double f0, double f1);

  float frameToX(double frame) const;
  double xToFrame(float x) const;

  // Zooms by `factor` (above 1 closer, below 1 wider) keeping the frame under `x` where it is,
  // within kMinSpan..kMaxSpan. A non-finite or non-positive factor does nothing.
  void zoomAbout(float x, double factor);
  // Drags the frames by `dx` pixels (the frame under the cursor follows it).
  void pan(float dx);
  // Shows [start, end] with a small margin either side (half a frame, or 2% of the span).
  void frameRange(double start, double end);
  // During playback: when `playhead` is outside the visible frames, pages so it sits at
  // kFollowLead of the span from the left, keeping the zoom. True when the view moved.
  bool follow(double playhead);

  // Frames per ruler label at this zoom: see tickStep() below.
  double tickStep(float minLabelPixels) const { return editor::tickStep(pixelsPerFrame(), minLabelPixels); }

 private:
  double f0_ = 0.0, f1_ = 48.0;
  float x0_ = 0.0f, x1_ = 480.0f;
};

// Where the timeline drew the axis in its last frame (window pixels), for the probe: each part's
// span and rectangle, and the frame and x of each key mark it drew (the ruler's ticks, the dope
// sheet's summary row, the curve view's keys); the playhead's x and how far down its line ran.
struct KeyMark {
  double frame = 0.0;
  float x = 0, y = 0;     // the mark's centre
  bool selected = false;  // drawn as selected (the curve view's selection)
};

struct TimeAxisPart {
  bool shown = false;
  float x0 = 0, x1 = 0, top = 0, bottom = 0;
  std::vector<KeyMark> keys;
};

struct TimelineDrawn {
  TimeAxisPart ruler, dopeSheet, curves;
  bool playheadShown = false;
  float playheadX = 0, playheadTop = 0, playheadBottom = 0;
  double tickStep = 1.0;
};

}  // namespace posekit::editor
