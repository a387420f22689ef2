#include "pdsim/output/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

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

std::size_t remove_stale_partials(const std::filesystem::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    constexpr std::string_view suffix = ".partial";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    // <final>.<pid>.partial
    const std::string rest = name.substr(0, name.size() - suffix.size());
    const auto dot = rest.rfind('.');
    if (dot == std::string::npos) continue;
    const std::string digits = rest.substr(dot + 1);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    stale.push_back(it->path());
  }
  for (const auto& p : stale) {
    if (std::filesystem::remove(p, ec)) ++removed;
  }
  return removed;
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
  // under the final name.  Some file systems report a full disk only here.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    const int synced = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (synced != 0 && err != EINVAL && err != EROFS) {  // EINVAL: no fsync for this kind of file
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw OutputError("cannot write " + final_path.string() + ": " + std::strerror(err));
    }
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
    errno = 0;
    const std::size_t n = std::fwrite(content.data(), 1, content.size(), f);
    int flush = std::fflush(f);
    int err = errno;
    if (std::fclose(f) != 0 && flush == 0) {
      flush = -1;
      err = errno;
    }
    if (n != content.size() || flush != 0) {
      throw OutputError("cannot write " + final_path.string() + ": " + std::strerror(err ? err : EIO));
    }
  });
}

}  // namespace pdsim
