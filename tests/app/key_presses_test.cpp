// The shortcuts' key presses (ui/key_presses.hpp) without a window: presses as the window's key
// callback hands them over, read back by key, by the modifiers held when each went down, and
// with or without the system's auto-repeats. GLFW's codes are written out (this binary has no GLFW).

#include <doctest/doctest.h>

#include "ui/key_presses.hpp"

using posekit::ui::KeyPress;
using posekit::ui::KeyPresses;
using posekit::ui::kModAlt;
using posekit::ui::kModCtrl;
using posekit::ui::kModShift;

namespace {

// GLFW_KEY_* and GLFW_MOD_* lock bits, from GLFW 3's glfw3.h.
constexpr int kKeyK = 75, kKeyS = 83, kKeyZ = 90, kKeyLeft = 263;
constexpr int kModCapsLock = 0x10, kModNumLock = 0x20;

}  // namespace

TEST_CASE("key presses: GLFW's modifier bits") {
  CHECK(kModShift == 0x1);
  CHECK(kModCtrl == 0x2);
  CHECK(kModAlt == 0x4);
}

TEST_CASE("key presses: a tap counts once for its key and for no other") {
  KeyPresses keys;
  CHECK_FALSE(keys.pressed(kKeyK));
  keys.presses.push_back({kKeyK, 0, false});
  CHECK(keys.pressed(kKeyK));
  CHECK(keys.count(kKeyK) == 1);
  CHECK_FALSE(keys.pressed(kKeyZ));
  keys.presses.clear();  // the next frame starts empty
  CHECK_FALSE(keys.pressed(kKeyK));
}

TEST_CASE("key presses: two taps between two frames are two presses") {
  KeyPresses keys;
  keys.presses = {{kKeyZ, kModCtrl, false}, {kKeyK, 0, false}, {kKeyZ, kModCtrl, false}};
  CHECK(keys.count(kKeyZ, kModCtrl) == 2);
  CHECK(keys.count(kKeyK) == 1);
}

TEST_CASE("key presses: the modifiers are those held as the key went down") {
  // ctrl+z recorded with ctrl: it stays ctrl+z whatever is held when the frame reads it.
  KeyPresses keys;
  keys.presses = {{kKeyZ, kModCtrl, false}};
  CHECK(keys.pressed(kKeyZ, kModCtrl));
  CHECK(keys.pressed(kKeyZ, kModCtrl, kModShift));  // undo, not redo
  CHECK_FALSE(keys.pressed(kKeyZ, kModCtrl | kModShift));
  CHECK_FALSE(keys.pressed(kKeyZ, 0, kModCtrl));  // not a plain z (the modal's axis key)
  CHECK(keys.pressed(kKeyZ));  // no modifier asked for or refused: any press of z

  keys.presses = {{kKeyZ, kModCtrl | kModShift, false}};
  CHECK(keys.pressed(kKeyZ, kModCtrl | kModShift));  // redo
  CHECK_FALSE(keys.pressed(kKeyZ, kModCtrl, kModShift));

  keys.presses = {{kKeyS, kModCtrl | kModAlt, false}};
  CHECK(keys.pressed(kKeyS, kModCtrl | kModAlt));
  CHECK_FALSE(keys.pressed(kKeyS, kModCtrl, kModShift | kModAlt));

  keys.presses = {{kKeyK, 0, false}};
  CHECK_FALSE(keys.pressed(kKeyK, kModShift));
  CHECK(keys.pressed(kKeyK, 0, kModCtrl | kModShift));
}

TEST_CASE("key presses: caps lock and num lock do not change a shortcut") {
  KeyPresses keys;
  keys.presses = {{kKeyK, kModCapsLock | kModNumLock, false}, {kKeyZ, kModCtrl | kModNumLock, false}};
  CHECK(keys.pressed(kKeyK, 0, kModCtrl | kModShift | kModAlt));
  CHECK(keys.pressed(kKeyZ, kModCtrl, kModShift | kModAlt));
}

TEST_CASE("key presses: auto-repeats count only when asked for") {
  KeyPresses keys;
  keys.presses = {{kKeyLeft, 0, false}, {kKeyLeft, 0, true}, {kKeyLeft, 0, true}, {kKeyLeft, kModShift, true}};
  CHECK(keys.count(kKeyLeft) == 1);  // the press itself; held keys do not repeat shortcuts
  CHECK(keys.count(kKeyLeft, 0, kModShift, true) == 3);
  CHECK(keys.count(kKeyLeft, kModShift, 0, true) == 1);
  keys.presses = {{kKeyLeft, 0, true}};
  CHECK_FALSE(keys.pressed(kKeyLeft));  // a repeat alone is no fresh press
  CHECK(keys.count(kKeyLeft, 0, 0, true) == 1);
}
