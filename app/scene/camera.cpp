#include "scene/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "posekit/io/parse_number.hpp"
#include "posekit/math/conventions.hpp"

namespace posekit::scene {
namespace {

constexpr float kMaxPitch = static_cast<float>(kPi / 2);
constexpr float kPerson = 1.7f;  // the figure size the fixed numbers below were chosen for

// sceneSize / 1.7: 1 for a person; a size that is not above 0 or not finite counts as a person.
float sizeRatio(float sceneSize) { return sceneSize > 0.0f && std::isfinite(sceneSize) ? sceneSize / kPerson : 1.0f; }

}  // namespace

ClipPlanes clipPlanes(float distance, float sceneSize) {
  const float ratio = sizeRatio(sceneSize);
  const float d = distance > 0.0f && std::isfinite(distance) ? distance : 0.0f;
  const float far = std::max(200.0f * ratio, 2.0f * d + 20.0f * kPerson * ratio);
  const float near = std::min(far * 5e-5f, 0.1f * std::max(d, 1e-6f));
  return {near, far};
}

std::optional<CameraPreset> parseCameraPreset(std::string_view name) {
  if (name == "front") return CameraPreset::Front;
  if (name == "back") return CameraPreset::Back;
  if (name == "left") return CameraPreset::Left;
  if (name == "right" || name == "side") return CameraPreset::Right;
  if (name == "top") return CameraPreset::Top;
  if (name == "three-quarter") return CameraPreset::ThreeQuarter;
  return std::nullopt;
}

std::optional<CameraView> parseCameraView(std::string_view text) {
  if (const auto preset = parseCameraPreset(text)) return CameraView{preset};
  double parts[3];
  if (!io::parseNumbers(text, parts) || !(parts[2] > 0)) return std::nullopt;
  return CameraView{std::nullopt, static_cast<float>(parts[0]), static_cast<float>(parts[1]), static_cast<float>(parts[2])};
}

void OrbitCamera::look(const CameraView& view, const Bounds& bounds, float aspect) {
  if (view.preset) {
    applyPreset(*view.preset);
  } else {
    yaw = degreesToRadians(view.yawDegrees);
    pitch = degreesToRadians(view.pitchDegrees);
  }
  frame(bounds, aspect);
  if (!view.preset) distance = view.distance;
}

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 back(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return target + distance * back;
}

glm::vec3 OrbitCamera::up() const {
  return {-std::sin(pitch) * std::sin(yaw), std::cos(pitch), -std::sin(pitch) * std::cos(yaw)};
}

glm::mat4 OrbitCamera::viewFromWorld() const { return glm::lookAt(eye(), target, up()); }

glm::mat4 OrbitCamera::clipFromView(float aspect) const {
  const ClipPlanes planes = clipPlanes(distance, sceneSize);
  if (orthographic) {
    const float halfHeight = distance * std::tan(0.5f * fovY);
    const float halfWidth = halfHeight * aspect;
    return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, -planes.far, planes.far);
  }
  return glm::perspective(fovY, aspect, planes.near, planes.far);
}

Ray OrbitCamera::rayThroughPixel(float x, float y, float width, float height) const {
  const float ndcX = 2.0f * (x + 0.5f) / width - 1.0f;
  const float ndcY = 1.0f - 2.0f * (y + 0.5f) / height;
  const glm::mat4 worldFromClip = glm::inverse(clipFromWorld(width / height));
  glm::vec4 nearPoint = worldFromClip * glm::vec4(ndcX, ndcY, -1.0f, 1.0f);
  glm::vec4 farPoint = worldFromClip * glm::vec4(ndcX, ndcY, 1.0f, 1.0f);
  nearPoint /= nearPoint.w;
  farPoint /= farPoint.w;
  return {glm::vec3(nearPoint), glm::normalize(glm::vec3(farPoint - nearPoint))};
}

void OrbitCamera::orbit(float deltaYaw, float deltaPitch) {
  yaw = std::remainder(yaw + deltaYaw, static_cast<float>(2 * kPi));
  pitch = std::clamp(pitch + deltaPitch, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dx, float dy, float viewportHeight) {
  const float worldPerPixel = 2.0f * distance * std::tan(0.5f * fovY) / viewportHeight;
  const glm::vec3 forward = glm::normalize(target - eye());
  const glm::vec3 right = glm::normalize(glm::cross(forward, up()));
  target += (-dx * right + dy * up()) * worldPerPixel;
}

void OrbitCamera::zoom(float factor) {
  const float ratio = sizeRatio(sceneSize);
  distance = std::clamp(distance * factor, 0.05f * ratio, 150.0f * ratio);
}

void OrbitCamera::frame(const Bounds& bounds, float aspect) {
  target = bounds.center();
  // Move back along the view direction until every corner of the bounds is inside both
  // fields of view: corner c (relative to the target) at depth d - c.back needs
  // |c.right| <= (d - c.back) tan(fovX / 2), and likewise for up.
  const glm::vec3 back = glm::normalize(eye() - target);
  const glm::vec3 upVector = up();
  const glm::vec3 right = glm::normalize(glm::cross(upVector, back));
  const float tanY = std::tan(0.5f * fovY);
  const float tanX = tanY * aspect;
  const glm::vec3 half = 0.5f * (bounds.max - bounds.min);
  float needed = 0.05f * sizeRatio(sceneSize);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 c((corner & 1 ? 1.0f : -1.0f) * half.x, (corner & 2 ? 1.0f : -1.0f) * half.y,
                      (corner & 4 ? 1.0f : -1.0f) * half.z);
    const float depthOffset = glm::dot(c, back);
    needed = std::max(needed, depthOffset + std::abs(glm::dot(c, right)) / tanX);
    needed = std::max(needed, depthOffset + std::abs(glm::dot(c, upVector)) / tanY);
  }
  distance = 1.1f * needed;  // a margin around the figure
}

void OrbitCamera::applyPreset(CameraPreset preset) {
  const auto deg = [](float d) { return degreesToRadians(d); };
  switch (preset) {
    case CameraPreset::Front: yaw = 0; pitch = 0; break;
    case CameraPreset::Back: yaw = deg(180); pitch = 0; break;
    case CameraPreset::Left: yaw = deg(-90); pitch = 0; break;
    case CameraPreset::Right: yaw = deg(90); pitch = 0; break;
    case CameraPreset::Top: yaw = 0; pitch = kMaxPitch; break;
    case CameraPreset::ThreeQuarter: yaw = deg(35); pitch = deg(15); break;
  }
}

}  // namespace posekit::scene
