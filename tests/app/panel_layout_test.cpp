// The window's panel layout (editor/panel_layout.hpp): defaults, dragging, minimums, the 3D
// view's minimum in any window, reset, and the sizes' round trip through settings.ini.

#include <filesystem>
#include <fstream>

#include <doctest/doctest.h>

#include "editor/app_files.hpp"
#include "editor/panel_layout.hpp"
#include "support/temp_dir.hpp"

using namespace posekit::editor;
using doctest::Approx;

namespace {

// A menu bar of 20, a status bar of 24, a timeline of 70 at its natural height, scale 1.
PanelMetrics metrics(bool showKeys = false, float scale = 1.0f) {
  PanelMetrics m;
  m.scale = scale;
  m.menuHeight = 20.0f;
  m.statusHeight = 24.0f;
  m.timelineMinHeight = 70.0f;
  m.showKeys = showKeys;
  return m;
}

void checkRect(const PanelRect& r, float x, float y, float w, float h) {
  CHECK(r.x == Approx(x));
  CHECK(r.y == Approx(y));
  CHECK(r.width == Approx(w));
  CHECK(r.height == Approx(h));
}

}  // namespace

TEST_CASE("panel layout: the defaults in a 1600 x 900 window, keys hidden") {
  const PanelRects r = PanelLayout().resolve(1600, 900, metrics());
  // Hierarchy 270 wide, a 5 px bar, the view, a 5 px bar, the joint panel 380 wide; between the
  // menu (20) and the status bar (24): 856 tall. The timeline (70) under a 5 px bar.
  checkRect(r.hierarchy, 0, 20, 270, 856);
  checkRect(r.splitter(Splitter::Hierarchy), 270, 20, 5, 856);
  checkRect(r.viewport, 275, 20, 940, 781);
  checkRect(r.splitter(Splitter::JointPanel), 1215, 20, 5, 856);
  checkRect(r.joint, 1220, 20, 380, 856);
  checkRect(r.splitter(Splitter::Timeline), 275, 801, 940, 5);
  checkRect(r.timeline, 275, 806, 940, 70);
  CHECK(r.keys.height == 0.0f);
  CHECK(r.splitter(Splitter::Keys).height == 0.0f);
}

TEST_CASE("panel layout: the keys area sits under the timeline, with its own splitter") {
  const PanelRects r = PanelLayout().resolve(1600, 900, metrics(true));
  checkRect(r.keys, 275, 656, 940, 220);  // min(220, 0.3 * 900) tall, down to the status bar
  checkRect(r.splitter(Splitter::Keys), 275, 651, 940, 5);
  checkRect(r.timeline, 275, 581, 940, 70);
  checkRect(r.splitter(Splitter::Timeline), 275, 576, 940, 5);
  checkRect(r.viewport, 275, 20, 940, 556);
}

TEST_CASE("panel layout: a drag sets a panel's size, within its minimum and the view's") {
  PanelLayout layout;
  const PanelMetrics m = metrics(true);
  layout.setSize(Splitter::Hierarchy, 400, 1600, 900, m);
  PanelRects r = layout.resolve(1600, 900, m);
  CHECK(r.hierarchy.width == Approx(400));
  CHECK(r.viewport.x == Approx(405));
  CHECK(r.viewport.width == Approx(810));

  layout.setSize(Splitter::Hierarchy, 5000, 1600, 900, m);  // as far as the view allows: 160 left
  r = layout.resolve(1600, 900, m);
  CHECK(r.hierarchy.width == Approx(1600 - 2 * 5 - 160 - 380));
  CHECK(r.viewport.width == Approx(160));

  layout.setSize(Splitter::Hierarchy, 10, 1600, 900, m);  // no narrower than 120
  CHECK(layout.resolve(1600, 900, m).hierarchy.width == Approx(120));

  layout.setSize(Splitter::JointPanel, 500, 1600, 900, m);
  r = layout.resolve(1600, 900, m);
  CHECK(r.joint.x == Approx(1100));
  CHECK(r.viewport.right() == Approx(1095));

  layout.setSize(Splitter::Keys, 400, 1600, 900, m);
  r = layout.resolve(1600, 900, m);
  CHECK(r.keys.height == Approx(400));
  CHECK(r.viewport.height == Approx(856 - 400 - 5 - 70 - 5));
  layout.setSize(Splitter::Keys, 2000, 1600, 900, m);
  CHECK(layout.resolve(1600, 900, m).viewport.height == Approx(160));

  layout.setSize(Splitter::Timeline, 10, 1600, 900, m);  // never under its controls' height
  CHECK(layout.resolve(1600, 900, m).timeline.height == Approx(70));
}

TEST_CASE("panel layout: reset gives the default back") {
  PanelLayout layout;
  const PanelMetrics m = metrics(true);
  for (Splitter s : kAllSplitters) layout.setSize(s, 300, 1600, 900, m);
  CHECK(layout.stored(Splitter::Hierarchy) == Approx(300));
  layout.reset(Splitter::Hierarchy);
  CHECK_FALSE(layout.stored(Splitter::Hierarchy));
  const PanelRects r = layout.resolve(1600, 900, m);
  CHECK(r.hierarchy.width == Approx(270));
  CHECK(r.joint.width == Approx(300));  // the others keep theirs
  CHECK(r.keys.height == Approx(300));
}

TEST_CASE("panel layout: a smaller window clamps the sizes without losing them") {
  PanelLayout layout;
  const PanelMetrics m = metrics();
  layout.setSize(Splitter::Hierarchy, 600, 1600, 900, m);
  // 1000 wide leaves 830 for both sidebars; the joint panel's default there is 0.34 * 1000 = 340,
  // so 600 + 340 is 110 too many, taken from what each has above its minimum (480 and 140) in proportion.
  const PanelRects small = layout.resolve(1000, 900, m);
  CHECK(small.hierarchy.width == Approx(600 - 110.0 * 480 / 620));
  CHECK(small.joint.width == Approx(340 - 110.0 * 140 / 620));
  CHECK(small.viewport.width == Approx(160));
  CHECK(layout.stored(Splitter::Hierarchy) == Approx(600));
  CHECK(layout.resolve(1600, 900, m).hierarchy.width == Approx(600));  // back when the window grows
}

TEST_CASE("panel layout: the 3D view keeps 160 px each way in any window") {
  const PanelMetrics m = metrics(true);
  for (float width : {300.0f, 400.0f, 640.0f, 800.0f, 1600.0f, 4000.0f}) {
    for (float height : {250.0f, 300.0f, 480.0f, 900.0f, 2000.0f}) {
      CAPTURE(width);
      CAPTURE(height);
      PanelLayout layout;
      for (Splitter s : kAllSplitters) layout.setStored(s, 5000.0f);  // every panel asks for too much
      const PanelRects r = layout.resolve(width, height, m);
      CHECK(r.viewport.width == Approx(160));
      CHECK(r.viewport.height == Approx(160));
      CHECK(r.hierarchy.width >= 0.0f);
      CHECK(r.joint.right() == Approx(width));
      CHECK(r.keys.bottom() == Approx(height - 24));
    }
  }
  // Too small for the panels' minimums (120 + 200 wide): they shrink in proportion, the view does not.
  const PanelRects tiny = PanelLayout().resolve(300, 250, m);
  CHECK(tiny.hierarchy.width == Approx(120.0 * 130 / 320));
  CHECK(tiny.joint.width == Approx(200.0 * 130 / 320));
  CHECK(tiny.viewport.width == Approx(160));
}

TEST_CASE("panel layout: sizes are stored unscaled") {
  PanelLayout layout;
  layout.setSize(Splitter::Hierarchy, 600, 3200, 1800, metrics(false, 2.0f));
  CHECK(layout.stored(Splitter::Hierarchy) == Approx(300));
  CHECK(layout.resolve(1600, 900, metrics()).hierarchy.width == Approx(300));
  CHECK(layout.resolve(3200, 1800, metrics(false, 2.0f)).hierarchy.width == Approx(600));
}

TEST_CASE("panel layout: sizes survive settings.ini; missing or bad entries keep the defaults") {
  test::TempDir dir;
  const std::filesystem::path file = dir.path() / "settings.ini";
  Settings settings;
  settings.panels.setStored(Splitter::Hierarchy, 333.5f);
  settings.panels.setStored(Splitter::Keys, 150.0f);
  REQUIRE_FALSE(saveSettings(file, settings));
  const Settings loaded = loadSettings(file);
  CHECK(loaded.panels.stored(Splitter::Hierarchy) == Approx(333.5));
  CHECK(loaded.panels.stored(Splitter::Keys) == Approx(150));
  CHECK_FALSE(loaded.panels.stored(Splitter::JointPanel));
  CHECK_FALSE(loaded.panels.stored(Splitter::Timeline));

  {
    std::ofstream out(file);
    out << "[panels]\npanel_hierarchy=wide\npanel_keys=-5\npanel_timeline=1e9\npanel_joint_panel=250\n"
           "panel_sideways=40\npanel_hierarchy\n";
  }
  const Settings bad = loadSettings(file);
  CHECK_FALSE(bad.panels.stored(Splitter::Hierarchy));
  CHECK_FALSE(bad.panels.stored(Splitter::Keys));
  CHECK_FALSE(bad.panels.stored(Splitter::Timeline));
  CHECK(bad.panels.stored(Splitter::JointPanel) == Approx(250));
}
