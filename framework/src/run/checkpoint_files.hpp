#pragma once
// The files of a run's checkpoints (output.checkpoint_every, docs/scenes.md
// "Checkpoints"): checkpoints/step_<step>.chk for one process; on several
// ranks (docs/mpi.md "Checkpoints over ranks") one piece per rank,
// step_<step>.rank_<r>.piece, and the manifest rank 0 writes once every
// piece is written, step_<step>.manifest.  Zero-padded steps, so that names
// sort by step.
#include <filesystem>
#include <string>
#include <vector>

namespace pdsim {

std::filesystem::path checkpoint_dir(const std::filesystem::path& out);
std::string checkpoint_name(long step, const std::string& suffix);  // step_<step><suffix>
std::string piece_suffix(int rank);                                 // .rank_<r>.piece
// The files of dir whose names end with suffix, oldest step first; none
// when dir does not exist.
std::vector<std::filesystem::path> checkpoint_files(const std::filesystem::path& dir, const std::string& suffix);
// Removes all but the newest `keep` of them.
void keep_newest(const std::filesystem::path& dir, const std::string& suffix, std::size_t keep);

}  // namespace pdsim
