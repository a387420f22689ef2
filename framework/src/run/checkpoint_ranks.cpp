// Checkpoints of a run split over ranks (docs/mpi.md "Checkpoints over
// ranks"): each rank writes the piece of its own state (the format of a
// one-process checkpoint, over its rows), then rank 0 writes the manifest
// that names the rank count and every piece, atomically and last, so that
// a checkpoint whose writing was cut short (a rank killed) has no manifest
// and is never resumed from.  --resume needs the rank count of the run it
// resumes.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "checkpoint_files.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/run/crack_tracker.hpp"
#include "pdsim/run/output_writer.hpp"
#include "pdsim/run/simulation.hpp"

namespace pdsim {

namespace {

constexpr const char* kManifestHeader = "pdsim checkpoint manifest 1";

struct Manifest {
  long step = -1;
  int ranks = 0;
  std::vector<std::pair<std::string, std::uintmax_t>> pieces;  // per rank: file name, bytes
};

// nullopt: not a manifest this version wrote (never a partial one: it is
// written atomically).
std::optional<Manifest> read_manifest(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, key;
  if (!std::getline(in, line) || line != kManifestHeader) return std::nullopt;
  Manifest m;
  in >> key >> m.step;
  if (!in || key != "step") return std::nullopt;
  in >> key >> m.ranks;
  if (!in || key != "ranks" || m.ranks < 1 || m.ranks > (1 << 20)) return std::nullopt;
  for (int r = 0; r < m.ranks; ++r) {
    std::string name;
    std::uintmax_t bytes = 0;
    in >> key >> name >> bytes;
    if (!in || key != "piece") return std::nullopt;
    m.pieces.push_back({name, bytes});
  }
  in >> key;
  if (!in || key != "end") return std::nullopt;
  return m;
}

}  // namespace

void Simulation::write_checkpoint_piece(long step, const std::string& bytes) {
  const auto dir = checkpoint_dir(output_->dir());
  ensure_directory(dir);  // on every rank: rank 0 may not have made it yet
  write_file_atomic(dir / checkpoint_name(step, piece_suffix(links_->rank)), bytes);
  // Every piece is written before rank 0 names them (a rank whose write
  // failed has ended the job).
  const std::vector<double> sizes = links_->gather_all({static_cast<double>(bytes.size())});
  on_root([&] {
    std::ostringstream m;
    m << kManifestHeader << "\nstep " << step << "\nranks " << links_->count << "\n";
    for (int r = 0; r < links_->count; ++r) {
      m << "piece " << checkpoint_name(step, piece_suffix(r)) << ' '
        << static_cast<std::uintmax_t>(sizes[static_cast<std::size_t>(r)]) << '\n';
    }
    m << "end\n";
    write_file_atomic(dir / checkpoint_name(step, ".manifest"), m.str());
    keep_newest(dir, ".manifest", 2);
  });
  // The two newest manifests name only the two newest pieces of each rank.
  keep_newest(dir, piece_suffix(links_->rank), 2);
}

bool Simulation::load_checkpoint_pieces() {
  const auto dir = checkpoint_dir(output_->dir());
  auto manifests = checkpoint_files(dir, ".manifest");
  if (manifests.empty() && !checkpoint_files(dir, ".chk").empty()) {
    throw InputError(dir.string() +
                     ": the checkpoints of a run as one process; resume it as one process (pdsim run --resume, "
                     "without mpirun), or start again with --overwrite");
  }
  std::reverse(manifests.begin(), manifests.end());  // newest first
  bool adopted_any = false;
  for (const auto& path : manifests) {
    const auto manifest = read_manifest(path);  // the same on every rank
    if (!manifest) continue;
    if (manifest->ranks != links_->count) {
      throw InputError(path.string() + ": a checkpoint of a run on " + std::to_string(manifest->ranks) +
                       " ranks; resume it on as many (mpirun -np " + std::to_string(manifest->ranks) +
                       "), this run has " + std::to_string(links_->count));
    }
    bool mine = false;
    on_every_rank([&] {
      const auto& [name, bytes] = manifest->pieces[static_cast<std::size_t>(links_->rank)];
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(dir / name, ec);
      mine = !ec && size == bytes && adopt_checkpoint(dir / name);
    });
    adopted_any = adopted_any || mine;
    if (links_->sum_all(mine ? 0 : 1) == 0) {
      if (crack_) crack_->agree_after_load();
      std::cerr << "pdsim: resuming from " << path.string() << " (step " << start_step_ << ")\n";
      return true;
    }
  }
  // Ranks that adopted a piece hold a state the others do not.
  if (links_->sum_all(adopted_any ? 1 : 0) > 0) {
    throw InputError(dir.string() +
                     ": no checkpoint there is complete on every rank; start the run again with --overwrite");
  }
  return false;
}

void Simulation::refuse_checkpoints_of_ranks(const std::filesystem::path& dir) const {
  const auto manifests = checkpoint_files(dir, ".manifest");
  if (manifests.empty()) return;
  const auto manifest = read_manifest(manifests.back());
  const std::string ranks = manifest ? std::to_string(manifest->ranks) : std::string("N");
  throw InputError(manifests.back().string() + ": a checkpoint of a run on " + ranks +
                   " ranks; resume it on as many (mpirun -np " + ranks + " pdsim run --resume)");
}

}  // namespace pdsim
