#pragma once
// Reading and writing whole text files.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "posekit/io/load_error.hpp"

namespace posekit::io {

// The file's bytes, or an error naming the file ("pose.json: cannot open: No such file or directory").
LoadResult<std::string> readTextFile(const std::filesystem::path& path);

// Writes `text` to a temporary file beside `path`, then renames it over `path`, so a crash or a
// full disk never leaves a half-written file. Returns an error message naming the file, or nullopt.
std::optional<std::string> writeTextFileAtomic(const std::filesystem::path& path, std::string_view text);

}  // namespace posekit::io
