#pragma once
// What the renderer draws besides the boxes, and in which colours.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit::scene {

struct Palette {
  glm::vec3 backgroundTop;
  glm::vec3 backgroundBottom;
  glm::vec4 gridMinor;
  glm::vec4 gridMajor;
  glm::vec4 axisX;
  glm::vec4 axisZ;
  glm::vec3 boxCenter;    // joints on neither side
  glm::vec3 boxLeft;      // joints named _l, .L, Left...
  glm::vec3 boxRight;
  glm::vec3 selected;
  glm::vec3 chain;        // the joints an IK drag moves
  glm::vec4 bones;
  glm::vec3 ghostBefore;  // onion skin: ghosts before the playhead (warm)
  glm::vec3 ghostAfter;   // and after it (cool)

  bool operator==(const Palette&) const = default;
};

Palette darkPalette();
Palette lightPalette();

// Where the ground grid (y = 0) lies and how fine it is (scene/ground_grid.hpp chooses one for a
// figure). The default is a 1.7 m figure's at the origin: minor lines every 0.5 m, major every
// metre, fading out from 4 to 6 m.
struct GridLayout {
  float major = 1.0f;       // metres between major lines; minor lines halve it
  float centerX = 0.0f;     // the figure's place on the ground, where the fade is centred
  float centerZ = 0.0f;
  bool operator==(const GridLayout&) const = default;
};

struct SceneOptions {
  bool grid = true;
  GridLayout gridLayout;
  bool bones = false;        // lines from each joint to its children
  bool jointDots = false;
  std::optional<JointIndex> selected;  // the active joint: palette.selected
  // Per joint, non-zero: selected besides the active one (a multi-selection), drawn half way to
  // palette.selected. Empty: none. Assigned each frame, like `highlighted`.
  std::vector<std::uint8_t> alsoSelected;
  std::optional<JointIndex> hovered;
  std::optional<JointIndex> axesJoint;  // draw this joint's local axes (x red, y green, z blue)
  // Per joint, non-zero: tinted with palette.chain (an IK drag's chain). Empty: none. Assigned,
  // not rebuilt, each frame, so its storage is reused.
  std::vector<std::uint8_t> highlighted;
  Palette palette = darkPalette();
};

}  // namespace posekit::scene
