#include "editor/time_axis.hpp"

#include <algorithm>
#include <cmath>

namespace posekit::editor {

double tickStep(double pixelsPerFrame, float minLabelPixels) {
  if (!(pixelsPerFrame > 0.0) || !std::isfinite(pixelsPerFrame) || !(minLabelPixels > 0.0f)) return 1.0;
  const double minFrames = minLabelPixels / pixelsPerFrame;  // frames a label needs
  for (double decade = 1.0; decade < 1e15; decade *= 10.0) {
    for (double mantissa : {1.0, 2.0, 5.0}) {
      if (mantissa * decade >= minFrames) return mantissa * decade;
    }
  }
  return 1e15;
}

void TimeAxis::setPixels(float x0, float x1) {
  if (!std::isfinite(x0)) x0 = 0.0f;
  if (!std::isfinite(x1) || x1 < x0 + 1.0f) x1 = x0 + 1.0f;
  x0_ = x0;
  x1_ = x1;
}

void TimeAxis::setFrames(double f0, double f1) {
  if (!std::isfinite(f0) || !std::isfinite(f1)) return;
  if (f1 < f0) std::swap(f0, f1);
  const double middle = 0.5 * (f0 + f1);
  const double wanted = std::clamp(f1 - f0, kMinSpan, kMaxSpan);
  if (f1 - f0 != wanted) {
    f0 = middle - 0.5 * wanted;
    f1 = middle + 0.5 * wanted;
  }
  f0_ = f0;
  f1_ = f1;
}

float TimeAxis::frameToX(double frame) const {
  return x0_ + static_cast<float>((frame - f0_) / (f1_ - f0_) * static_cast<double>(x1_ - x0_));
}

double TimeAxis::xToFrame(float x) const {
  return f0_ + static_cast<double>(x - x0_) / static_cast<double>(x1_ - x0_) * (f1_ - f0_);
}

void TimeAxis::zoomAbout(float x, double factor) {
  if (!std::isfinite(factor) || !(factor > 0.0) || !std::isfinite(x)) return;
  const double under = xToFrame(x);
  const double along = static_cast<double>(x - x0_) / static_cast<double>(x1_ - x0_);  // 0 at x0, 1 at x1
  const double zoomed = std::clamp(span() / factor, kMinSpan, kMaxSpan);
  f0_ = under - along * zoomed;
  f1_ = f0_ + zoomed;
}

void TimeAxis::pan(float dx) {
  if (!std::isfinite(dx)) return;
  const double frames = static_cast<double>(dx) / pixelsPerFrame();
  f0_ -= frames;
  f1_ -= frames;
}

void TimeAxis::frameRange(double start, double end) {
  if (!std::isfinite(start) || !std::isfinite(end)) return;
  if (end < start) std::swap(start, end);
  const double margin = std::max(0.5, 0.02 * (end - start));
  setFrames(start - margin, end + margin);
}

bool TimeAxis::follow(double playhead) {
  if (!std::isfinite(playhead) || (playhead >= f0_ && playhead <= f1_)) return false;
  const double visible = span();
  f0_ = playhead - kFollowLead * visible;
  f1_ = f0_ + visible;
  return true;
}

}  // namespace posekit::editor
