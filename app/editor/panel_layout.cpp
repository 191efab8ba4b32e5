#include "editor/panel_layout.hpp"

#include <algorithm>
#include <cmath>

namespace posekit::editor {
namespace {

// Two sizes sharing `available`: each at least its minimum while both fit; when they do not,
// each gives up its share of what lies above its minimum, and when even the minimums do not
// fit, both shrink in proportion (the 3D view's minimum wins over the panels').
void fit(float& a, float aMin, float& b, float bMin, float available) {
  a = std::max(a, aMin);
  b = std::max(b, bMin);
  const float over = a + b - available;
  if (over <= 0.0f) return;
  const float slackA = a - aMin, slackB = b - bMin;
  if (slackA + slackB >= over) {
    a -= over * slackA / (slackA + slackB);
    b -= over * slackB / (slackA + slackB);
    return;
  }
  const float shrink = aMin + bMin > 0.0f ? std::max(0.0f, available) / (aMin + bMin) : 0.0f;
  a = aMin * shrink;
  b = bMin * shrink;
}

}  // namespace

std::string_view toString(Splitter splitter) {
  switch (splitter) {
    case Splitter::Hierarchy: return "hierarchy";
    case Splitter::JointPanel: return "joint_panel";
    case Splitter::Timeline: return "timeline";
    case Splitter::Keys: return "keys";
  }
  return "?";
}

float panelMinimum(Splitter splitter, const PanelMetrics& metrics) {
  switch (splitter) {
    case Splitter::Hierarchy: return 120.0f * metrics.scale;
    case Splitter::JointPanel: return 200.0f * metrics.scale;
    case Splitter::Timeline: return metrics.timelineMinHeight;
    case Splitter::Keys: return 60.0f * metrics.scale;
  }
  return 0.0f;
}

float panelDefault(Splitter splitter, float width, float height, const PanelMetrics& metrics) {
  switch (splitter) {
    case Splitter::Hierarchy: return std::min(270.0f * metrics.scale, 0.22f * width);
    case Splitter::JointPanel: return std::min(380.0f * metrics.scale, 0.34f * width);
    case Splitter::Timeline: return metrics.timelineMinHeight;
    case Splitter::Keys: return std::min(220.0f * metrics.scale, 0.3f * height);
  }
  return 0.0f;
}

float PanelLayout::wanted(Splitter splitter, float width, float height, const PanelMetrics& metrics) const {
  const auto& s = stored_[index(splitter)];
  return s ? *s * metrics.scale : panelDefault(splitter, width, height, metrics);
}

PanelRects PanelLayout::resolve(float width, float height, const PanelMetrics& metrics) const {
  const float bar = kSplitterThickness * metrics.scale;
  const float viewportMin = kViewportMin * metrics.scale;
  float left = wanted(Splitter::Hierarchy, width, height, metrics);
  float right = wanted(Splitter::JointPanel, width, height, metrics);
  fit(left, panelMinimum(Splitter::Hierarchy, metrics), right, panelMinimum(Splitter::JointPanel, metrics),
      width - 2.0f * bar - viewportMin);

  const float top = metrics.menuHeight;
  const float bottom = std::max(top, height - metrics.statusHeight);
  const float bars = metrics.showKeys ? 2.0f * bar : bar;
  const float availableHeight = bottom - top - bars - viewportMin;
  float timeline = wanted(Splitter::Timeline, width, height, metrics);
  float keys = 0.0f;
  if (metrics.showKeys) {
    keys = wanted(Splitter::Keys, width, height, metrics);
    fit(timeline, panelMinimum(Splitter::Timeline, metrics), keys, panelMinimum(Splitter::Keys, metrics), availableHeight);
  } else {
    timeline = std::clamp(std::max(timeline, panelMinimum(Splitter::Timeline, metrics)), 0.0f,
                          std::max(0.0f, availableHeight));
  }

  PanelRects r;
  const float bodyHeight = bottom - top;
  r.hierarchy = {0.0f, top, left, bodyHeight};
  r.splitters[index(Splitter::Hierarchy)] = {left, top, bar, bodyHeight};
  const float centreX = left + bar;
  const float centreWidth = std::max(0.0f, width - right - bar - centreX);
  r.splitters[index(Splitter::JointPanel)] = {centreX + centreWidth, top, bar, bodyHeight};
  r.joint = {centreX + centreWidth + bar, top, right, bodyHeight};

  r.keys = {centreX, bottom - keys, centreWidth, keys};
  r.splitters[index(Splitter::Keys)] = {centreX, r.keys.y - (metrics.showKeys ? bar : 0.0f), centreWidth,
                                        metrics.showKeys ? bar : 0.0f};
  r.timeline = {centreX, r.splitter(Splitter::Keys).y - timeline, centreWidth, timeline};
  r.splitters[index(Splitter::Timeline)] = {centreX, r.timeline.y - bar, centreWidth, bar};
  r.viewport = {centreX, top, centreWidth, std::max(0.0f, r.splitter(Splitter::Timeline).y - top)};
  return r;
}

float PanelLayout::size(Splitter splitter, const PanelRects& rects) {
  switch (splitter) {
    case Splitter::Hierarchy: return rects.hierarchy.width;
    case Splitter::JointPanel: return rects.joint.width;
    case Splitter::Timeline: return rects.timeline.height;
    case Splitter::Keys: return rects.keys.height;
  }
  return 0.0f;
}

void PanelLayout::setSize(Splitter splitter, float size, float width, float height, const PanelMetrics& metrics) {
  if (!std::isfinite(size)) return;
  const PanelRects now = resolve(width, height, metrics);
  const float bar = kSplitterThickness * metrics.scale;
  const float viewportMin = kViewportMin * metrics.scale;
  // The most this panel can take with the others as they are now.
  float most = 0.0f;
  switch (splitter) {
    case Splitter::Hierarchy: most = width - 2.0f * bar - viewportMin - now.joint.width; break;
    case Splitter::JointPanel: most = width - 2.0f * bar - viewportMin - now.hierarchy.width; break;
    case Splitter::Timeline:
    case Splitter::Keys: {
      const float body = std::max(0.0f, height - metrics.statusHeight - metrics.menuHeight);
      const float bars = metrics.showKeys ? 2.0f * bar : bar;
      const float other = splitter == Splitter::Timeline ? now.keys.height : now.timeline.height;
      most = body - bars - viewportMin - other;
      break;
    }
  }
  const float least = panelMinimum(splitter, metrics);
  const float clamped = std::max(least, std::min(size, most));
  setStored(splitter, clamped / metrics.scale);
}

void PanelLayout::setStored(Splitter splitter, std::optional<float> size) {
  if (size && (!std::isfinite(*size) || *size < 0.0f || *size > kMaxStored)) return;
  stored_[index(splitter)] = size;
}

}  // namespace posekit::editor
