#include "editor/modal_transform.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "editor/gizmo.hpp"
#include "editor/manipulate.hpp"
#include "posekit/io/parse_number.hpp"
#include "posekit/math/conventions.hpp"

namespace posekit::editor {
namespace {

constexpr float kSnapRadians = degreesToRadians(ModalTransform::kSnapDegrees);
// Closer than this to the pivot on screen, the cursor's angle about it is too jumpy to follow.
constexpr float kMinSweepRadiusPixels = 3.0f;
// Seen nearly end-on, an axis is dragged as if it stood at least this much across the screen
// (a fraction of a world unit's length there), so the motion stays finite.
constexpr float kMinAxisOnScreen = 0.1f;
constexpr std::size_t kMaxTypedChars = 16;

const char* axisName(int axis) { return axis == 0 ? "X" : axis == 1 ? "Y" : "Z"; }

float snapTo(float value, float step) { return std::round(value / step) * step; }

// The parameters the key moves: a revolute or prismatic joint's one, a spherical or free joint's
// Euler triple (R), a free joint's translation (G).
std::vector<int> movedParams(ModalKind kind, const JointDesc& desc) {
  if (desc.type == JointType::Revolute || desc.type == JointType::Prismatic) return {desc.firstParam};
  const int first = kind == ModalKind::Rotate ? desc.eulerParam() : desc.firstParam;
  return {first, first + 1, first + 2};
}

}  // namespace

std::optional<std::string> ModalTransform::begin(ModalKind kind, Editor& editor, std::span<const glm::mat4> world,
                                                 JointIndex joint, const scene::OrbitCamera& camera,
                                                 const ViewportRect& viewport, glm::vec2 cursor) {
  const Skeleton& skeleton = editor.skeleton();
  if (joint < 0 || joint >= skeleton.jointCount()) {
    throw std::invalid_argument("ModalTransform::begin: joint " + std::to_string(joint) + " is out of range (" +
                                std::to_string(skeleton.jointCount()) + " joints)");
  }
  if (static_cast<int>(world.size()) != skeleton.jointCount()) {
    throw std::invalid_argument("ModalTransform::begin: world has " + std::to_string(world.size()) + " entries, skeleton has " +
                                std::to_string(skeleton.jointCount()) + " joints");
  }
  if (active_) cancel(editor);
  const JointDesc& desc = skeleton.joint(joint);
  const std::string type(toString(desc.type));
  const std::string quoted = "'" + desc.name + "'";
  if (kind == ModalKind::Rotate && !canRotate(desc)) {
    return "R turns revolute, spherical and free joints; " + quoted + " is " + type +
           (desc.type == JointType::Prismatic ? " (G moves it)" : "");
  }
  if (kind == ModalKind::Move && !canTranslate(desc)) {
    return "G moves free and prismatic joints; " + quoted + " is " + type +
           (canRotate(desc) ? " (R turns it)" : "") + "; ctrl-drag a box for IK";
  }
  if (desc.mimic) {
    return quoted + " follows '" + skeleton.joint(desc.mimic->leader).name + "' (mimic): " +
           (kind == ModalKind::Rotate ? "turn" : "move") + " that joint instead";
  }
  const std::vector<int> params = movedParams(kind, desc);
  bool anyFree = false;
  for (int p : params) anyFree = anyFree || !editor.locked(p);
  if (!anyFree) {
    return params.size() == 1 ? paramLabel(skeleton, params[0]) + " is locked"
                              : "every " + std::string(kind == ModalKind::Rotate ? "rotation" : "translation") +
                                    " DOF of " + quoted + " is locked";
  }
  if (editor.dragging()) return std::string("another drag is under way");

  active_ = true;
  kind_ = kind;
  joint_ = joint;
  type_ = desc.type;
  startPose_ = editor.pose();
  startWorld_.assign(world.begin(), world.end());
  camera_ = camera;
  viewport_ = viewport;
  rest_ = restFrameRotation(skeleton, world, joint);
  jointRotation_ = glm::mat3(world[joint]);
  jointAxis_ = glm::normalize(rest_ * desc.axis);
  pivot_ = glm::vec3(world[joint][3]);
  pivotScreen_ = projectToViewport(camera, viewport, pivot_);
  toViewer_ = glm::normalize(camera.eye() - camera.target);
  startCursor_ = lastCursor_ = travelCursor_ = cursor;
  const glm::vec2 fromPivot = cursor - pivotScreen_;
  lastAngle_ = std::atan2(-fromPivot.y, fromPivot.x);  // screen y runs down: counter-clockwise is positive
  sweep_ = 0.0f;
  space_ = AxisSpace::None;
  axis_ = 0;
  constraintIgnored_ = false;
  text_.clear();
  amount_ = 0.0f;
  moved_ = glm::vec3(0.0f);
  editor.beginDrag((kind == ModalKind::Rotate ? "Rotate " : "Move ") + desc.name);
  return std::nullopt;
}

void ModalTransform::setConstraint(int axis) {
  if (axis < 0 || axis > 2) {
    throw std::invalid_argument("ModalTransform::setConstraint: axis " + std::to_string(axis) + " is not 0, 1 or 2 (X, Y, Z)");
  }
  if (!active_) return;
  if (type_ == JointType::Revolute || type_ == JointType::Prismatic) {
    constraintIgnored_ = true;
    return;
  }
  if (space_ == AxisSpace::None || axis_ != axis) {
    space_ = AxisSpace::Local;
    axis_ = axis;
  } else {
    space_ = space_ == AxisSpace::Local ? AxisSpace::World : AxisSpace::None;
  }
}

bool ModalTransform::typeChar(char c) {
  if (!active_) return false;
  if (c == '-') {
    if (!text_.empty() && text_[0] == '-') text_.erase(0, 1);
    else text_.insert(0, 1, '-');
    return true;
  }
  if (text_.size() >= kMaxTypedChars) return false;
  if (c == '.' && text_.find('.') == std::string::npos) {
    text_ += c;
    return true;
  }
  if (c >= '0' && c <= '9') {
    text_ += c;
    return true;
  }
  return false;
}

void ModalTransform::backspace() {
  if (!text_.empty()) text_.pop_back();
}

std::optional<double> ModalTransform::typedValue() const {
  if (text_.empty()) return std::nullopt;
  // "-", "." and "-." are on the way to a number: zero until a digit comes.
  return io::parseNumber(text_).value_or(0.0);
}

glm::vec3 ModalTransform::axisVector() const {
  if (space_ == AxisSpace::World) {
    glm::vec3 unit(0.0f);
    unit[axis_] = 1.0f;
    return unit;
  }
  // R turns about the joint's own axes as it stands; G moves along its translation axes.
  return glm::normalize(kind_ == ModalKind::Rotate ? jointRotation_[axis_] : rest_[axis_]);
}

glm::vec3 ModalTransform::onViewPlane(glm::vec2 cursor) const {
  const Ray ray = camera_.rayThroughPixel(cursor.x, cursor.y, static_cast<float>(viewport_.width),
                                          static_cast<float>(viewport_.height));
  const float along = glm::dot(ray.direction, toViewer_);
  if (std::abs(along) < 1e-9f) return pivot_;
  return ray.origin + ray.direction * (glm::dot(pivot_ - ray.origin, toViewer_) / along);
}

std::optional<float> ModalTransform::axisPointUnder(const glm::vec3& direction, glm::vec2 onLine) const {
  // The ray through a point of the axis's line on screen meets the axis itself (a line projects
  // to a line): the closest points of the two lines.
  const Ray ray = camera_.rayThroughPixel(onLine.x, onLine.y, static_cast<float>(viewport_.width),
                                          static_cast<float>(viewport_.height));
  const glm::vec3 w = pivot_ - ray.origin;
  const float b = glm::dot(direction, ray.direction), c = glm::dot(ray.direction, ray.direction);
  const float denominator = c - b * b;  // |direction| = 1
  if (denominator <= 1e-6f * c) return std::nullopt;
  return (b * glm::dot(ray.direction, w) - c * glm::dot(direction, w)) / denominator;
}

float ModalTransform::alongAxis(const glm::vec3& direction) const {
  const float perUnit = pixelsPerUnit(camera_, viewport_, pivot_);
  const float step = 50.0f / perUnit;  // about 50 pixels' worth along the axis
  // Pixels per metre of travel along the axis, as the screen shows it near the pivot.
  glm::vec2 screen = (projectToViewport(camera_, viewport_, pivot_ + step * direction) - pivotScreen_) / step;
  const float length = glm::length(screen);
  if (length >= kMinAxisOnScreen * perUnit) {
    // The point of the axis under the cursor's travel along the axis's line on screen, against
    // the one under where it started: the grabbed point stays under the cursor.
    const glm::vec2 way = screen / length;
    const auto foot = [&](glm::vec2 cursor) { return pivotScreen_ + glm::dot(cursor - pivotScreen_, way) * way; };
    const auto from = axisPointUnder(direction, foot(startCursor_));
    const auto to = axisPointUnder(direction, foot(travelCursor_));
    if (from && to) return *to - *from;
  } else {
    const glm::vec2 way = length > 1e-6f ? screen / length : glm::vec2(0.0f, -1.0f);
    screen = way * (kMinAxisOnScreen * perUnit);
  }
  // Seen nearly end-on: the travel along the axis's screen direction, at a floor of pixels per metre.
  return glm::dot(travelCursor_ - startCursor_, screen) / glm::dot(screen, screen);
}

void ModalTransform::update(Editor& editor, glm::vec2 cursor, bool fine, bool snap) {
  if (!active_) return;
  if (!editor.dragging()) {  // something else ended the editor's drag (undo, a file opened)
    active_ = false;
    return;
  }
  const float factor = fine ? kFineFactor : 1.0f;
  travelCursor_ += (cursor - lastCursor_) * factor;
  lastCursor_ = cursor;
  const glm::vec2 fromPivot = cursor - pivotScreen_;
  if (glm::length(fromPivot) >= kMinSweepRadiusPixels) {
    const float angle = std::atan2(-fromPivot.y, fromPivot.x);
    sweep_ += std::remainder(angle - lastAngle_, 2.0f * kPiF) * factor;  // across the +-pi seam too
    lastAngle_ = angle;
  }
  apply(editor, snap);
}

void ModalTransform::apply(Editor& editor, bool snap) {
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& desc = skeleton.joint(joint_);
  const std::optional<double> typed = typedValue();
  Pose next = startPose_;
  if (kind_ == ModalKind::Rotate) {
    const glm::vec3 axis = type_ == JointType::Revolute ? jointAxis_ : space_ == AxisSpace::None ? toViewer_ : axisVector();
    float angle = 0.0f;
    if (typed) {
      angle = degreesToRadians(static_cast<float>(*typed));
    } else {
      // The sweep is a turn about the axis towards the viewer: about an axis pointing away, the
      // same sense on screen is the opposite angle.
      angle = glm::dot(axis, toViewer_) < 0.0f ? -sweep_ : sweep_;
      if (snap) angle = snapTo(angle, kSnapRadians);
    }
    amount_ = angle;
    if (type_ == JointType::Revolute) {
      next.params[desc.firstParam] += angle;  // directly: turns beyond 180 degrees stay what they are
    } else {
      next = rotateJoint(skeleton, startWorld_, startPose_, joint_,
                         glm::mat3(glm::rotate(glm::mat4(1.0f), angle, axis)), !editor.ignoreLimits());
    }
  } else if (type_ == JointType::Prismatic) {
    float distance = typed ? static_cast<float>(*typed) : alongAxis(jointAxis_);
    if (!typed && snap) distance = snapTo(distance, kSnapMetres);
    amount_ = distance;
    next.params[desc.firstParam] += distance;  // directly: a typed distance is exactly that
  } else if (space_ == AxisSpace::None && !typed) {
    // In the view plane: the cursor's ray hit now against where it was at the start.
    glm::vec3 local = glm::transpose(rest_) * (onViewPlane(travelCursor_) - onViewPlane(startCursor_));
    if (snap) {
      for (int i = 0; i < 3; ++i) local[i] = snapTo(local[i], kSnapMetres);
    }
    moved_ = local;
    next = translateJoint(skeleton, startWorld_, startPose_, joint_, rest_ * local, !editor.ignoreLimits());
  } else {
    // Along one axis; a number typed with no axis goes along local X, as in Blender.
    const bool local = space_ != AxisSpace::World;
    const int axis = space_ == AxisSpace::None ? 0 : axis_;
    const glm::vec3 direction = local ? glm::normalize(rest_[axis]) : axisVector();
    float distance = typed ? static_cast<float>(*typed) : alongAxis(direction);
    if (!typed && snap) distance = snapTo(distance, kSnapMetres);
    amount_ = distance;
    if (local) {
      // Exactly one DOF: not through the rest frame's rounding.
      moved_ = glm::vec3(0.0f);
      moved_[axis] = distance;
      next.params[desc.firstParam + axis] += distance;
    } else {
      moved_ = glm::transpose(rest_) * (direction * distance);
      next = translateJoint(skeleton, startWorld_, startPose_, joint_, direction * distance, !editor.ignoreLimits());
    }
  }
  // Through the editor's drag, which keeps locked DOFs and clamps to limits (unless ignored).
  for (int i = 0; i < paramCount(desc.type); ++i) editor.dragParam(desc.firstParam + i, next.params[desc.firstParam + i]);
}

void ModalTransform::confirm(Editor& editor) {
  if (!active_) return;
  active_ = false;
  editor.endDrag();
}

void ModalTransform::cancel(Editor& editor) {
  if (!active_) return;
  active_ = false;
  editor.cancelDrag();
}

std::string ModalTransform::label(const Editor& editor) const {
  if (!active_) return {};
  const Skeleton& skeleton = editor.skeleton();
  const JointDesc& desc = skeleton.joint(joint_);
  const bool rotate = kind_ == ModalKind::Rotate;
  const char* unit = rotate ? "\u00b0" : " m";
  const auto number = [&](float value) {
    char text[32];
    std::snprintf(text, sizeof text, rotate ? "%.1f" : "%.3f", static_cast<double>(rotate ? radiansToDegrees(value) : value));
    return std::string(text);
  };
  const std::string value = text_.empty() ? number(amount_) : text_ + "|";
  std::string line;
  const bool oneAxis = type_ == JointType::Revolute || type_ == JointType::Prismatic;
  const auto where = [&] {
    const bool typedNoAxis = !rotate && space_ == AxisSpace::None && !text_.empty();
    return std::string(space_ == AxisSpace::World ? "world " : "local ") + axisName(typedNoAxis ? 0 : axis_);
  };
  if (oneAxis) {
    line = std::string(rotate ? "Rotate " : "Move ") + desc.name + (rotate ? " about" : " along") + " its axis: " + value + unit;
    if (constraintIgnored_) {
      line += rotate ? "  (X/Y/Z: a revolute joint turns about its axis only)"
                     : "  (X/Y/Z: a prismatic joint slides along its axis only)";
    }
  } else if (rotate) {
    line = (space_ == AxisSpace::None ? std::string("Rotate about the view axis") : "Rotate about " + where()) + ": " + value + unit;
  } else if (space_ == AxisSpace::None && text_.empty()) {
    line = "Move in the view plane: " + number(moved_.x) + ", " + number(moved_.y) + ", " + number(moved_.z) + unit;
  } else {
    line = "Move along " + where() + ": " + value + unit;
  }
  // The DOFs the key moves, as the joint panel shows them.
  line += "\n";
  line += desc.name;
  for (int p : movedParams(kind_, desc)) {
    const bool angle = desc.paramKind(p - desc.firstParam) == ParamKind::Angle;
    char text[48];
    const float v = editor.pose().params[p];
    std::snprintf(text, sizeof text, angle ? "  %s %.1f\u00b0" : "  %s %.3f m", std::string(desc.paramName(p - desc.firstParam)).c_str(),
                  static_cast<double>(angle ? radiansToDegrees(v) : v));
    line += text;
    if (editor.locked(p)) line += " (locked)";
  }
  return line;
}

}  // namespace posekit::editor
