#pragma once
// The ranks of this MPI job as the core's RankLinks (pdsim/model/subdomain.hpp),
// for a scene split over them; null on one rank.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "pdsim/core/errors.hpp"
#include "pdsim/model/subdomain.hpp"

namespace pdsim {

std::shared_ptr<const RankLinks> job_rank_links();

// A failure another rank reported (rank 0 prints its message): this rank
// ends with the same exit code, silently.
class PeerFailure : public std::runtime_error {
 public:
  explicit PeerFailure(int exit_code) : std::runtime_error("a failure on another rank"), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// A numerical failure of this rank that every rank has agreed on
// (Simulation::check_finite_on_every_rank, docs/mpi.md "Failure"): the
// others end with its exit code through MPI_Finalize, so this rank reports
// it and ends the same way.  Ending the job instead (MPI_Abort) races the
// others' MPI_Finalize, and mpirun's exit code then depends on which comes
// first.
class AgreedNumericalError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

// Runs fn on rank 0 alone (every process when links is null), then every
// rank learns whether it failed: rank 0 rethrows its exception, the others
// throw PeerFailure with its exit code.  Collective.
void run_on_root(const RankLinks* links, const std::function<void()>& fn);

// The lowest rank that failed (-1: none), and on rank 0 that rank's
// message (empty on the others).  Collective.
struct FirstFailure {
  int rank = -1;
  std::string message;
};
FirstFailure first_failure(const RankLinks& links, bool failed, const std::string& message);

}  // namespace pdsim
