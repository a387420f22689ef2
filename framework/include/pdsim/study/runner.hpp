#pragma once
// Running a study in-process: every case in its own folder through
// Simulation (mode run) or run_comparison (mode compare), failures recorded
// and the study going on, results.csv rewritten atomically after every case,
// then report.md with its plots and contact sheet (docs/studies.md).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "pdsim/study/results.hpp"
#include "pdsim/study/study.hpp"

namespace pdsim {

class Registry;

struct StudyOptions {
  std::string out;                        // output directory; empty: [study] directory
  int threads = 0;                        // per run; 0: OpenMP default
  bool resume = false;                    // keep cases whose folder holds a completed run of the same scene
  bool verbose = false;                   // each run's own progress line and warnings
  std::string program = "pdsim";          // the program named in report.md's commands
  std::vector<std::string> command_line;  // the study's own command, for report.md (empty: rebuilt)
  bool find_gnuplot = true;               // false: no plots (as if gnuplot were missing)
};

struct StudyOutcome {
  int exit_code = 0;  // 0 all completed, 1 some case failed, 130 / 143 interrupted
  std::filesystem::path dir;
  std::vector<CaseResult> results;  // the cases attempted, in order
  int completed = 0, failed = 0, resumed = 0;
  bool interrupted = false;
  std::vector<std::string> plots;  // PNG files written, relative to dir
  std::string sheet;               // the contact sheet, relative to dir ("" if none)
  std::vector<std::string> notes;  // what the report could not draw, and why
};

// Throws InputError when the base scene (with the fixed settings) is
// invalid, or when every case is; OutputError when the directory cannot be
// written.  Progress goes to `log`.  On rank 0 of an MPI job of several
// ranks the cases run on the other ranks (serve_study_cases), one case per
// rank at a time, as each comes free; this rank hands out and records.
StudyOutcome run_study(const Study& study, const Registry& registry, const StudyOptions& options, std::ostream& log);

// On ranks 1..N-1 of an MPI job (docs/mpi.md): runs the cases that rank 0's
// run_study hands out, one at a time, until it says the study is over;
// returns the study's exit code, which rank 0's run_study also ends with.
int serve_study_cases(const Study& study, const Registry& registry, const StudyOptions& options);

// The runs with the lowest error for their cost: no other run is both as
// fast and as accurate (and better in one).  Indices into the points,
// sorted by time.
std::vector<std::size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& error);

// "0.0965 s" under a minute, else format_duration's "3 min 20 s".
std::string duration_text(double seconds);

// A word for a shell command line: quoted when it needs to be.
std::string shell_word(const std::string& s);

}  // namespace pdsim
