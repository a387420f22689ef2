#pragma once
// Where the cases of a study run (runner.cpp): here, one at a time, or on
// ranks 1..N-1 of an MPI job, one case per rank at a time, handed out as
// ranks come free (docs/mpi.md).  Rank 0 records every case either way.
#include <cstddef>
#include <filesystem>
#include <memory>

#include "case_attempt.hpp"

namespace pdsim {

// A case to run: its index in Study::cases, its folder, and whether an
// earlier attempt there may be resumed.
struct CaseJob {
  std::size_t index = 0;
  std::filesystem::path dir;
  bool resume = false;
};

struct FinishedCase {
  std::size_t index = 0;
  CaseAttempt attempt;
};

class CaseSlots {
 public:
  virtual ~CaseSlots() = default;
  // How many cases run at once.
  virtual int slots() const = 0;
  // Cases started and not yet returned by next_finished().
  virtual int running() const = 0;
  bool has_free_slot() const { return running() < slots(); }
  // Starts a case in a free slot.
  virtual void start(const CaseJob& job) = 0;
  // Waits for one of the running cases to finish.
  virtual FinishedCase next_finished() = 0;
  // The study is over (with this exit code): the slots are let go.
  virtual void finish(int exit_code) = 0;
};

// The slots of this process: one; a case runs when next_finished() asks.
std::unique_ptr<CaseSlots> local_slots(const Study& study, const Registry& registry, const StudyOptions& options);
// One slot per rank 1..N-1 of the MPI job; rank 0 only hands out and records.
std::unique_ptr<CaseSlots> rank_slots();

}  // namespace pdsim
