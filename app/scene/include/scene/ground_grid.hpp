#pragma once
// The ground grid, sized to the figure on it: lines by powers of ten of the figure's height, and
// faded by distance from the figure, so a 2 cm figure and a 200 m one each stand on a grid they
// can be measured against.

#include <vector>

#include "scene/box_instances.hpp"
#include "scene/scene_style.hpp"

namespace posekit::scene {

inline constexpr float kGridFadeStart = 4.0f;  // major spacings from the figure: full strength inside
inline constexpr float kGridFadeEnd = 6.0f;    // and gone here (the lines end here too)

// Major spacing: the power of ten nearest height / 1.7, so a person (0.54 to 5.4 m) keeps 1 m
// majors and 0.5 m minors; a 2 cm figure gets 1 cm, a 200 m one 100 m. The grid is centred on the
// figure's ground point (x, z). A height that is not above 0 or not finite counts as 1.7.
GridLayout gridForFigure(float height, float centerX, float centerZ);

// How strongly a grid line shows at ground distance `distance` from the figure: 1 within
// kGridFadeStart major spacings, 0 from kGridFadeEnd, smoothly between.
float gridFade(const GridLayout& layout, float distance);

// The grid's lines (GL_LINES pairs) into `out` (cleared first; its storage is reused): lines on
// multiples of the minor spacing out to kGridFadeEnd majors around the figure, cut into minor-long
// segments whose alpha fades with distance from it; the world x (red) and z (blue) axes where
// they pass through.
void buildGridLines(const GridLayout& layout, const Palette& palette, std::vector<LineVertex>& out);

}  // namespace posekit::scene
