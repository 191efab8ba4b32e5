#include "scene/image.hpp"

#include <cerrno>
#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>

#include "posekit/io/file.hpp"

namespace posekit::scene {

std::optional<std::string> writePng(const std::filesystem::path& path, const Image& image) {
  std::string bytes;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0) {
    return path.string() + ": cannot encode PNG";
  }
  return io::writeTextFileAtomic(path, bytes);
}

std::optional<Image> readPng(const std::filesystem::path& path, std::string* error) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &width, &height, &channels, 4);
  if (data == nullptr) {
    if (error) *error = path.string() + ": cannot read PNG: " + stbi_failure_reason();
    return std::nullopt;
  }
  Image image{width, height, std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(width) * height * 4)};
  stbi_image_free(data);
  return image;
}

}  // namespace posekit::scene
