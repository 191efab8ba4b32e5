#pragma once
// RGBA8 images, top row first, and PNG files through stb.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace posekit::scene {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 at the top

  const std::uint8_t* pixel(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  bool operator==(const Image&) const = default;
};

// Writes `image` as PNG through a temporary file and a rename. Returns an error naming the file.
std::optional<std::string> writePng(const std::filesystem::path& path, const Image& image);

// Reads a PNG (any channel count, converted to RGBA8), or nullopt with `error` set.
std::optional<Image> readPng(const std::filesystem::path& path, std::string* error = nullptr);

}  // namespace posekit::scene
