#pragma once
// The window's panels, with no UI in it: the hierarchy on the left, the joint panel on the right,
// the timeline and (View > keys) the keys area under the 3D view, and the splitters between
// them. The sizes the user dragged to are stored (unscaled, so a DPI change keeps them); each
// frame resolve() turns them into rects for the window as it is now, clamping them so every
// panel keeps its minimum and the 3D view at least kViewportMin each way. Clamping never changes
// what is stored: when the window grows again the panels come back to their sizes.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace posekit::editor {

// In window coordinates (ImGui's), from the window's top-left corner.
struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
  float right() const { return x + width; }
  float bottom() const { return y + height; }
};

// A draggable boundary, named after the panel whose size it sets.
enum class Splitter : std::uint8_t {
  Hierarchy,   // hierarchy | 3D view: the hierarchy's width
  JointPanel,  // 3D view | joint panel: the joint panel's width
  Timeline,    // 3D view / timeline: the timeline's height
  Keys,        // timeline / keys area: the keys area's height (only while it is shown)
};
inline constexpr std::array kAllSplitters = {Splitter::Hierarchy, Splitter::JointPanel, Splitter::Timeline, Splitter::Keys};

// "hierarchy", "joint_panel", "timeline", "keys": the settings file's names.
std::string_view toString(Splitter splitter);

// What the window gives the layout besides its size, in window coordinates.
struct PanelMetrics {
  float scale = 1.0f;              // the display's content scale
  float menuHeight = 0.0f;         // the menu bar along the top
  float statusHeight = 0.0f;       // the status bar along the bottom
  float timelineMinHeight = 0.0f;  // the timeline's controls and scrubber: its natural height
  bool showKeys = false;           // the keys area under the timeline
};

struct PanelRects {
  PanelRect hierarchy, joint, viewport, timeline;
  PanelRect keys;  // zero height while hidden
  std::array<PanelRect, 4> splitters;  // by Splitter; the keys splitter has zero height while hidden
  const PanelRect& splitter(Splitter s) const { return splitters[static_cast<std::size_t>(s)]; }
};

class PanelLayout {
 public:
  static constexpr float kViewportMin = 160.0f;       // the 3D view's least width and height (times scale)
  static constexpr float kSplitterThickness = 5.0f;   // times scale
  static constexpr float kMaxStored = 16384.0f;

  // The rects for a window of `width` x `height`.
  PanelRects resolve(float width, float height, const PanelMetrics& metrics) const;

  // The size the splitter sets, as `rects` (from resolve) shows it: a width or a height.
  static float size(Splitter splitter, const PanelRects& rects);
  // Sets the splitter's size to `size` window units, clamped to the panel's minimum and to what
  // leaves the 3D view its minimum in this window (the other panels as they are).
  void setSize(Splitter splitter, float size, float width, float height, const PanelMetrics& metrics);
  // Back to the default (a double-click on the splitter).
  void reset(Splitter splitter) { stored_[index(splitter)].reset(); }

  // The stored size in unscaled units; nullopt is the default. setStored ignores values that are
  // not finite or lie outside 0..kMaxStored (a bad settings entry keeps the default).
  std::optional<float> stored(Splitter splitter) const { return stored_[index(splitter)]; }
  void setStored(Splitter splitter, std::optional<float> size);

  bool operator==(const PanelLayout&) const = default;

 private:
  static std::size_t index(Splitter s) { return static_cast<std::size_t>(s); }
  float wanted(Splitter splitter, float width, float height, const PanelMetrics& metrics) const;

  std::array<std::optional<float>, 4> stored_{};
};

// The least size of a splitter's panel in window units (before the 3D view's minimum wins).
float panelMinimum(Splitter splitter, const PanelMetrics& metrics);
// The default size in window units for a window of `width` x `height`.
float panelDefault(Splitter splitter, float width, float height, const PanelMetrics& metrics);

}  // namespace posekit::editor
