#include "scene/box_instances.hpp"

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "posekit/geometry/bounds.hpp"
#include "posekit/math/transform.hpp"

namespace posekit::scene {

Palette darkPalette() {
  return {
      .backgroundTop = {0.30f, 0.32f, 0.36f},
      .backgroundBottom = {0.12f, 0.13f, 0.15f},
      .gridMinor = {0.42f, 0.44f, 0.48f, 0.35f},
      .gridMajor = {0.55f, 0.57f, 0.62f, 0.6f},
      .axisX = {0.85f, 0.30f, 0.30f, 0.9f},
      .axisZ = {0.30f, 0.45f, 0.90f, 0.9f},
      .boxCenter = {0.78f, 0.77f, 0.74f},
      .boxLeft = {0.52f, 0.68f, 0.90f},
      .boxRight = {0.92f, 0.62f, 0.54f},
      .selected = {1.00f, 0.62f, 0.12f},
      .chain = {0.35f, 0.90f, 0.80f},
      .bones = {0.95f, 0.95f, 0.95f, 0.9f},
      .ghostBefore = {1.00f, 0.50f, 0.20f},
      .ghostAfter = {0.25f, 0.70f, 1.00f},
  };
}

Palette lightPalette() {
  return {
      .backgroundTop = {0.96f, 0.97f, 0.98f},
      .backgroundBottom = {0.74f, 0.77f, 0.82f},
      .gridMinor = {0.45f, 0.47f, 0.52f, 0.25f},
      .gridMajor = {0.35f, 0.37f, 0.42f, 0.5f},
      .axisX = {0.80f, 0.20f, 0.20f, 0.9f},
      .axisZ = {0.20f, 0.35f, 0.85f, 0.9f},
      .boxCenter = {0.70f, 0.69f, 0.66f},
      .boxLeft = {0.42f, 0.58f, 0.85f},
      .boxRight = {0.88f, 0.52f, 0.44f},
      .selected = {1.00f, 0.55f, 0.05f},
      .chain = {0.05f, 0.65f, 0.55f},
      .bones = {0.10f, 0.10f, 0.12f, 0.9f},
      .ghostBefore = {0.90f, 0.35f, 0.05f},
      .ghostAfter = {0.05f, 0.40f, 0.90f},
  };
}

void BoxInstances::addFigure(const Skeleton& skeleton, std::span<const glm::mat4> world,
                             const SceneOptions& options, const glm::mat4& worldFromFigure) {
  const Palette& palette = options.palette;
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const JointDesc& joint = skeleton.joint(i);
    const ProxyBox& box = joint.proxy;
    if (box.size.x <= 0.0f || box.size.y <= 0.0f || box.size.z <= 0.0f) continue;
    glm::vec3 color = palette.boxCenter;
    switch (skeleton.side(i)) {
      case Side::Center: break;
      case Side::Left: color = palette.boxLeft; break;
      case Side::Right: color = palette.boxRight; break;
    }
    const bool highlighted = static_cast<std::size_t>(i) < options.highlighted.size() && options.highlighted[i] != 0;
    const bool alsoSelected = static_cast<std::size_t>(i) < options.alsoSelected.size() && options.alsoSelected[i] != 0;
    if (options.selected == i) {
      color = palette.selected;
    } else if (alsoSelected) {
      color = glm::mix(color, palette.selected, 0.6f);
      if (options.hovered == i) color = glm::mix(color, glm::vec3(1.0f), 0.25f);
    } else if (highlighted) {
      color = glm::mix(color, palette.chain, 0.7f);
    } else if (options.hovered == i) {
      color = glm::mix(color, glm::vec3(1.0f), 0.45f);
    }
    boxes_.push_back({worldFromFigure * world[i] * toMat4(box.jointFromBox()),
                      glm::vec4(box.size, static_cast<float>(i + 1)), glm::vec4(color, 1.0f)});
  }
}

void BoxInstances::addAxes(const glm::mat4& worldFromJoint, float length) {
  const float thickness = 0.06f * length;
  const glm::vec4 colors[3] = {{0.95f, 0.20f, 0.20f, 1.0f}, {0.25f, 0.85f, 0.25f, 1.0f}, {0.25f, 0.45f, 1.0f, 1.0f}};
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 size(thickness);
    size[axis] = length;
    glm::vec3 center(0.0f);
    center[axis] = 0.5f * length;
    boxes_.push_back({glm::translate(worldFromJoint, center), glm::vec4(size, 0.0f), colors[axis]});
  }
}

}  // namespace posekit::scene

namespace posekit::scene {

void addFigureToDrawList(const Skeleton& skeleton, std::span<const glm::mat4> world, const SceneOptions& options,
                         DrawList& list) {
  list.boxes.addFigure(skeleton, world, options);
  if (options.axesJoint && *options.axesJoint >= 0 && *options.axesJoint < skeleton.jointCount()) {
    // Axes sized to the figure: an eighth of its extent, so they read on a person and a crane alike.
    const float extent = 2.0f * proxyBounds(skeleton, world).radius();
    list.overlay.addAxes(world[*options.axesJoint], glm::clamp(0.125f * extent, 0.03f, 2.0f));
  }
  if (options.bones) {
    for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
      const JointIndex parent = skeleton.parents()[i];
      if (parent == kNoParent) continue;
      list.lines.push_back({glm::vec3(world[parent][3]), options.palette.bones});
      list.lines.push_back({glm::vec3(world[i][3]), options.palette.bones});
    }
  }
  if (options.jointDots) {
    for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
      const bool selected = options.selected == i;
      const bool alsoSelected = static_cast<std::size_t>(i) < options.alsoSelected.size() && options.alsoSelected[i] != 0;
      list.dots.push_back({glm::vec3(world[i][3]), selected       ? glm::vec4(options.palette.selected, 1.0f)
                                                   : alsoSelected ? glm::mix(options.palette.bones, glm::vec4(options.palette.selected, 1.0f), 0.6f)
                                                                  : options.palette.bones});
    }
  }
}

}  // namespace posekit::scene
