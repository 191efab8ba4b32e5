#include "posekit/io/file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace posekit::io {

LoadResult<std::string> readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return LoadError{path.string(), 0, 0, "", "cannot read: is a directory"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return LoadError{path.string(), 0, 0, "", std::string("cannot open: ") + std::strerror(errno)};
  // Room for the file's size reserved up front and filled by blocks read into a small buffer (a
  // string resized to the size first would be zero-filled, every page written twice; a
  // stringstream copies a large file twice). A file that is not a regular one, or grows meanwhile,
  // is read on to its end the same way.
  std::string bytes;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) bytes.reserve(static_cast<std::size_t>(size));
  constexpr std::size_t kBlock = std::size_t{256} << 10;
  const auto block = std::make_unique_for_overwrite<char[]>(kBlock);
  while (in.read(block.get(), kBlock) || in.gcount() > 0) bytes.append(block.get(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return LoadError{path.string(), 0, 0, "", std::string("cannot read: ") + std::strerror(errno)};
  return bytes;
}

std::optional<std::string> writeTextFileAtomic(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return path.string() + ": cannot write: " + std::strerror(errno);
  // mkstemp makes the file private (0600); give it the mode a plain create would: the replaced
  // file's, or 0666 less the umask.
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0) {
    ::fchmod(fd, existing.st_mode & 07777);
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
  }
  const char* data = text.data();
  std::size_t left = text.size();
  bool ok = true;
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  ok = ok && ::fsync(fd) == 0;
  const int savedErrno = errno;
  ::close(fd);
  if (!ok) {
    std::remove(temp.c_str());
    return path.string() + ": cannot write: " + std::strerror(savedErrno);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    return path.string() + ": cannot write: " + ec.message();
  }
  return std::nullopt;
}

}  // namespace posekit::io
