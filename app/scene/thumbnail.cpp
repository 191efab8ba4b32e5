#include "scene/thumbnail.hpp"

#include <cstdio>
#include <string>
#include <system_error>

#include <stb_image_write.h>

#include "posekit/geometry/bounds.hpp"
#include "posekit/io/import_scale.hpp"

namespace posekit::scene {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
constexpr std::string_view kThumbnailVersion = "posekit-thumbnail 1";

void mix(std::uint64_t& hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  hash ^= 0xff;  // a separator, so moving bytes between the parts changes the hash
  hash *= kFnvPrime;
}

// True when `name` is STEM.<16 hex digits>.png.
bool isThumbnailOf(const std::string& name, const std::string& stem) {
  if (name.size() != stem.size() + 1 + 16 + 4 || !name.starts_with(stem + ".") || !name.ends_with(".png")) return false;
  for (std::size_t i = stem.size() + 1; i < stem.size() + 17; ++i) {
    const char c = name[i];
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

}  // namespace

std::uint64_t thumbnailKey(std::string_view poseFileText, std::string_view rigText, int width, int height) {
  std::uint64_t hash = kFnvOffset;
  mix(hash, kThumbnailVersion);
  mix(hash, poseFileText);
  mix(hash, rigText);
  mix(hash, std::to_string(width) + "x" + std::to_string(height));
  return hash;
}

std::filesystem::path thumbnailPath(const std::filesystem::path& cache, const std::filesystem::path& pose, std::uint64_t key) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(key));
  return cache / (pose.stem().string() + "." + hex + ".png");
}

std::optional<std::string> writeThumbnail(const std::filesystem::path& png, const Image& image) {
  const int previous = stbi_write_png_compression_level;
  stbi_write_png_compression_level = 2;
  auto error = writePng(png, image);
  stbi_write_png_compression_level = previous;
  return error;
}

namespace {

void removeThumbnailsBut(const std::filesystem::path& cache, const std::filesystem::path& pose, const std::string& keep) {
  const std::string stem = pose.stem().string();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(cache, ec)) {
    const std::string name = entry.path().filename().string();
    if (name != keep && isThumbnailOf(name, stem)) std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace

void removeStaleThumbnails(const std::filesystem::path& cache, const std::filesystem::path& pose, std::uint64_t key) {
  removeThumbnailsBut(cache, pose, thumbnailPath(cache, pose, key).filename().string());
}

void removeThumbnails(const std::filesystem::path& cache, const std::filesystem::path& pose) {
  removeThumbnailsBut(cache, pose, std::string());
}

OrbitCamera thumbnailCamera(const Skeleton& skeleton, std::span<const glm::mat4> world, int width, int height) {
  OrbitCamera camera;
  camera.sceneSize = static_cast<float>(io::restHeight(skeleton));
  camera.look(CameraView{CameraPreset::ThreeQuarter}, proxyBounds(skeleton, world),
              static_cast<float>(width) / static_cast<float>(height));
  return camera;
}

SceneOptions thumbnailOptions() {
  SceneOptions options;
  options.grid = false;
  return options;
}

}  // namespace posekit::scene
