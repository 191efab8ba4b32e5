#pragma once
// The keys that went down since the last frame, as the window's key callback saw them. ImGui
// 1.86's GLFW backend keeps only each key's state at the frame, so a key pressed and released
// between two frames (a quick tap, xdotool's `key`) never reads as pressed there; the app's
// shortcuts read this list instead. Plain data (no ImGui, no GLFW): the top layer fills it from
// the window each frame, the no-GL tests build it by hand.
//
// A shortcut reads the modifiers held when its key went down, never those held at the frame:
// ctrl+z tapped and ctrl released before the frame runs is still ctrl+z.

#include <vector>

namespace posekit::ui {

// GLFW's modifier bits (GLFW_MOD_*; checked against GLFW's header in ui.cpp).
inline constexpr int kModShift = 0x1;
inline constexpr int kModCtrl = 0x2;
inline constexpr int kModAlt = 0x4;
inline constexpr int kModSuper = 0x8;

struct KeyPress {
  int key = 0;          // GLFW_KEY_*
  int mods = 0;         // kMod* bits held as it went down (lock bits may be set too: ignored)
  bool repeat = false;  // the system's auto-repeat of a key held down
};

struct KeyPresses {
  std::vector<KeyPress> presses;  // in the order they came

  // How many times `key` went down with every modifier in `with` held and none in `without`
  // (the others may be held or not); auto-repeats count too when `repeats`.
  int count(int key, int with = 0, int without = 0, bool repeats = false) const {
    int n = 0;
    for (const KeyPress& press : presses) {
      if (press.key == key && (press.mods & with) == with && (press.mods & without) == 0 && (repeats || !press.repeat)) ++n;
    }
    return n;
  }
  // A fresh press (not an auto-repeat) of `key`, modifiers as for count.
  bool pressed(int key, int with = 0, int without = 0) const { return count(key, with, without) > 0; }
};

}  // namespace posekit::ui
