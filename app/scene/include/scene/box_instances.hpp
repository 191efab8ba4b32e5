#pragma once
// The per-instance data of the proxy boxes, built on the CPU from FK results. One BoxInstances
// holds any number of figures and is reused frame after frame, so steady drawing never allocates.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "posekit/skeleton/skeleton.hpp"
#include "scene/overlay.hpp"
#include "scene/scene_style.hpp"

namespace posekit::scene {

struct BoxInstance {
  glm::mat4 worldFromBox;  // rigid: FK world x the proxy's own transform
  glm::vec4 sizeAndId;     // xyz edge lengths, w the pick id (joint index + 1; 0 is nothing)
  glm::vec4 color;         // linear RGBA
};

class BoxInstances {
 public:
  void clear() { boxes_.clear(); }

  // Appends one figure's boxes (joints with a zero-size proxy are skipped). `worldFromFigure`
  // places the whole figure (identity for a single one). Selection and hover tints come from
  // `options`, side tints from the joint names.
  void addFigure(const Skeleton& skeleton, std::span<const glm::mat4> world, const SceneOptions& options,
                 const glm::mat4& worldFromFigure = glm::mat4(1.0f));

  void add(const BoxInstance& box) { boxes_.push_back(box); }

  // Appends three thin boxes along joint-frame x, y and z (red, green, blue), `length` long.
  void addAxes(const glm::mat4& worldFromJoint, float length);

  std::span<const BoxInstance> boxes() const { return boxes_; }

 private:
  std::vector<BoxInstance> boxes_;
};

}  // namespace posekit::scene

namespace posekit::scene {

struct LineVertex {
  glm::vec3 position;
  glm::vec4 color;
};

// Everything one frame draws, built on the CPU: the figure's boxes, translucent ghost boxes
// (the onion skin, scene/onion_skin.hpp: drawn after the figure, never picked), overlay boxes
// drawn on top (a joint's local axes), bone lines and joint dots, and last of all 2D drawing in
// viewport pixels over everything (the gizmo). Reused frame after frame.
struct DrawList {
  BoxInstances boxes;
  BoxInstances ghosts;
  BoxInstances overlay;
  std::vector<LineVertex> lines;
  std::vector<LineVertex> dots;
  Overlay screen;

  void clear() {
    boxes.clear();
    ghosts.clear();
    overlay.clear();
    lines.clear();
    dots.clear();
    screen.clear();
  }
};

// Appends one posed figure to `list` as `options` asks: boxes with side, selection and hover
// tints; the local axes of options.axesJoint; bone lines and joint dots when enabled.
void addFigureToDrawList(const Skeleton& skeleton, std::span<const glm::mat4> world, const SceneOptions& options,
                         DrawList& list);

}  // namespace posekit::scene
