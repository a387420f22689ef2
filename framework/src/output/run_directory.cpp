#include "pdsim/output/run_directory.hpp"

#include <algorithm>
#include <cctype>

#include "pdsim/core/errors.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A frame written by OutputWriter: <stem>_<6 or more digits>.vtu.
bool is_frame_name(const std::string& name) {
  if (!ends_with(name, ".vtu")) return false;
  const std::string base = name.substr(0, name.size() - 4);
  const auto us = base.rfind('_');
  if (us == std::string::npos || base.size() - us - 1 < 6) return false;
  return std::all_of(base.begin() + static_cast<std::ptrdiff_t>(us) + 1, base.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

// Files of a run or a comparison at the top of its directory.
bool is_run_file(const std::string& name) {
  static const char* const fixed[] = {"resolved.toml", "summary.json", "energy.csv", "crack.csv",
                                      "damage.png",    "compare.json", "error.png"};
  for (const char* f : fixed) {
    if (name == f) return true;
  }
  return ends_with(name, ".pvd") || is_frame_name(name);
}

// Folders of a run: its checkpoints and probes, and a comparison's
// reference frames (fem/: only .pvd and frames inside).
bool is_run_folder(const fs::path& p) {
  const std::string name = p.filename().string();
  if (name == "checkpoints" || name == "probes") return true;
  std::error_code ec;
  bool any = false;
  for (const auto& e : fs::directory_iterator(p, ec)) {
    const std::string f = e.path().filename().string();
    if (!e.is_regular_file(ec) || !(ends_with(f, ".pvd") || is_frame_name(f))) return false;
    any = true;
  }
  return any && !ec;
}

}  // namespace

std::vector<std::string> previous_run_outputs(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory(ec) && !e.is_symlink(ec)) {
      if (is_run_folder(e.path())) out.push_back(name + "/");
    } else if (is_run_file(name)) {
      out.push_back(name);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void prepare_run_directory(const fs::path& dir, RunDirectoryMode mode) {
  const auto previous = previous_run_outputs(dir);
  if (mode == RunDirectoryMode::Resume) {
    // With no checkpoint the run starts from step 0: the earlier run's
    // outputs would otherwise stay beside the new ones.
    if (std::find(previous.begin(), previous.end(), "checkpoints/") != previous.end()) return;
    mode = RunDirectoryMode::Overwrite;
  }
  // Frames alone (a .pvd of another tool, say) are no earlier run; a
  // resolved.toml or a summary is.
  const bool earlier_run = std::any_of(previous.begin(), previous.end(), [](const std::string& f) {
    return f == "resolved.toml" || f == "summary.json" || f == "checkpoints/";
  });
  if (!earlier_run) return;
  if (mode == RunDirectoryMode::Fresh) {
    std::vector<std::string> shown(
        previous.begin(), previous.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(previous.size(), 6)));
    if (previous.size() > shown.size()) shown.push_back("...");
    throw InputError("output directory " + dir.string() + " holds the outputs of an earlier run (" + join(shown, ", ") +
                     "); continue that run with --resume, replace its outputs with --overwrite, " +
                     "or choose another --out");
  }
  for (const auto& f : previous) {
    std::error_code ec;
    fs::remove_all(dir / (f.back() == '/' ? f.substr(0, f.size() - 1) : f), ec);
    if (ec) throw OutputError("--overwrite: cannot remove " + (dir / f).string() + ": " + ec.message());
  }
}

}  // namespace pdsim
