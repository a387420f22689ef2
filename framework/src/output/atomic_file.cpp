#include "pdsim/output/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "pdsim/core/errors.hpp"

namespace pdsim {

std::filesystem::path partial_path(const std::filesystem::path& final_path) {
  return final_path.parent_path() / (final_path.filename().string() + "." + std::to_string(::getpid()) + ".partial");
}

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw OutputError("cannot create output directory " + dir.string() + ": " +
                      (ec ? ec.message() : std::string("a file of that name exists")));
  }
  // Probe that it is writable, so a read-only directory fails before the run.
  const auto probe = dir / (".pdsim-write-test." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw OutputError("cannot write in output directory " + dir.string() + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void write_atomic_with(const std::filesystem::path& final_path,
                       const std::function<void(const std::filesystem::path& tmp)>& writer) {
  const auto tmp = partial_path(final_path);
  try {
    writer(tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  // Flush to disk before the rename, so a crash never exposes an empty file
  // under the final name.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw OutputError("cannot write " + final_path.string() + ": " + why);
  }
}

void write_file_atomic(const std::filesystem::path& final_path, const std::string& content) {
  write_atomic_with(final_path, [&](const std::filesystem::path& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw OutputError("cannot write " + final_path.string() + ": " + std::strerror(errno));
    const std::size_t n = std::fwrite(content.data(), 1, content.size(), f);
    const int flush = std::fflush(f);
    const int err = errno;
    std::fclose(f);
    if (n != content.size() || flush != 0) {
      throw OutputError("cannot write " + final_path.string() + ": " + std::strerror(err ? err : EIO));
    }
  });
}

}  // namespace pdsim
