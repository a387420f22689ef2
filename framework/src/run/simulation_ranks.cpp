// What a run split over ranks does beyond one process's run
// (docs/mpi.md "Subdomains"): the agreement of the ranks on rank 0's file
// work, on input errors and on stopping, and the counts and halo figures
// of summary.json.
#include <csignal>
#include <exception>

#include "pdsim/core/errors.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/run/rank_links.hpp"
#include "pdsim/run/simulation.hpp"

namespace pdsim {

void Simulation::on_root(const std::function<void()>& fn) {
  run_on_root(links_.get(), fn);
}

void Simulation::on_every_rank(const std::function<void()>& fn) const {
  if (!links_) {
    fn();
    return;
  }
  std::string message;
  bool failed = false;
  try {
    fn();
  } catch (const InputError& e) {
    failed = true;
    message = e.what();
  }
  const FirstFailure first = first_failure(*links_, failed, message);
  if (first.rank < 0) return;
  if (links_->rank == 0) throw InputError(first.message);
  throw PeerFailure(kExitInvalidInput);
}

bool Simulation::any_rank_stopping() {
  const int mine = interrupt_signal() != 0 ? interrupt_signal() : stop_requested_ ? SIGINT : 0;
  if (!links_) return mine != 0;
  const int any = static_cast<int>(links_->max_all(mine));
  // A rank the signal did not reach stops with the others.
  if (any != 0 && mine == 0) stop_requested_ = true;
  return any != 0;
}

void Simulation::check_finite_on_every_rank(long step, double t) const {
  if (!links_) {
    check_finite(step, t);
    return;
  }
  bool failed = false;
  std::string message;
  try {
    check_finite(step, t);
  } catch (const NumericalError& e) {
    failed = true;
    message = e.what();
  }
  // Every rank ends here: rank 0 learns the failing rank's message, so that
  // the summary says what one process's says.
  const FirstFailure first = first_failure(*links_, failed, message);
  if (first.rank < 0) return;
  agreed_failure_ = true;
  agreed_failure_message_ = first.message;
  if (first.rank == links_->rank) throw AgreedNumericalError(message);
  throw PeerFailure(kExitNumerical);
}

// The points and bonds of the whole lattice, and the first global index of
// this rank's points (numerical failures name a point by it).
void Simulation::sum_counts_over_ranks() {
  if (!links_) return;
  const RankLinks& l = *links_;
  const Model& m = *model_;
  std::int64_t material = 0, fictitious = 0;
  for (auto c : m.points) {
    material += m.grid.kind(c) == PointKind::Material;
    fictitious += m.grid.kind(c) == PointKind::Fictitious;
  }
  summary_.points = static_cast<std::size_t>(l.sum_all(material));
  summary_.fictitious_points = static_cast<std::size_t>(l.sum_all(fictitious));
  summary_.bonds = static_cast<std::size_t>(l.sum_all(static_cast<std::int64_t>(m.bonds.bond_count)));
  const std::vector<double> counts = l.gather_all({static_cast<double>(m.points.size())});
  for (int r = 0; r < l.rank; ++r) point_offset_ += static_cast<long long>(counts[static_cast<std::size_t>(r)]);
}

void Simulation::fill_split_summary() {
  summary_.ranks = links_ ? links_->count : 1;
  if (!links_) return;
  const RankLinks& l = *links_;
  const Model& m = *model_;
  // Ghost points: the grid's existing cells beyond the owned ones.
  const auto ghosts = static_cast<std::int64_t>(m.grid.points().size() - m.points.size());
  const double owned = static_cast<double>(l.sum_all(static_cast<std::int64_t>(m.points.size())));
  summary_.ghost_fraction = owned > 0 ? static_cast<double>(l.sum_all(ghosts)) / owned : 0.0;
  const double halo = static_cast<double>(l.sum_all(static_cast<std::int64_t>(m.halo_bytes_sent())));
  const long per = m.dynamic() ? std::max<long>(summary_.steps_completed, 1) : std::max<long>(summary_.iterations, 1);
  summary_.halo_bytes_per_step = halo / static_cast<double>(per);
  // Memory per rank: the largest rank's.
  summary_.point_field_bytes = static_cast<std::size_t>(l.max_all(static_cast<double>(summary_.point_field_bytes)));
  summary_.bond_data_bytes = static_cast<std::size_t>(l.max_all(static_cast<double>(summary_.bond_data_bytes)));
  summary_.bond_state_bytes = static_cast<std::size_t>(l.max_all(static_cast<double>(summary_.bond_state_bytes)));
}

}  // namespace pdsim
