#include "checkpoint_files.hpp"

#include <algorithm>
#include <cstdio>

namespace pdsim {

std::filesystem::path checkpoint_dir(const std::filesystem::path& out) {
  return out / "checkpoints";
}

std::string checkpoint_name(long step, const std::string& suffix) {
  char name[32];
  std::snprintf(name, sizeof(name), "step_%09ld", step);
  return name + suffix;
}

std::string piece_suffix(int rank) {
  char name[32];
  std::snprintf(name, sizeof(name), ".rank_%04d.piece", rank);
  return name;
}

std::vector<std::filesystem::path> checkpoint_files(const std::filesystem::path& dir, const std::string& suffix) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().filename().string().ends_with(suffix)) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void keep_newest(const std::filesystem::path& dir, const std::string& suffix, std::size_t keep) {
  const auto all = checkpoint_files(dir, suffix);
  std::error_code ec;
  for (std::size_t i = 0; i + keep < all.size(); ++i) std::filesystem::remove(all[i], ec);
}

}  // namespace pdsim
