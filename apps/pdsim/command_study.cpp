// `pdsim study STUDY.toml`: every case of a study file through the same
// machinery as pdsim run / pdsim compare, in-process, then results.csv and
// report.md (docs/studies.md); under mpirun, spread over the ranks.
#include <iostream>

#include "commands.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/study/runner.hpp"
#include "pdsim/study/study.hpp"

namespace pdsim::cli {

int command_study(const Registry& registry, const Options& o, const std::vector<std::string>& argv) {
  install_interrupt_handlers();
  if (o.args.size() != 1) throw InputError("pdsim study: expected one study file (see pdsim --help)");
  const Study study = load_study(o.args.front(), o.overrides);
  StudyOptions so;
  so.out = o.out;
  so.threads = o.threads;
  so.resume = o.resume;
  so.verbose = o.verbose;
  so.command_line = argv;
  if (!argv.empty()) so.program = argv.front();
  // Under mpirun the other ranks run the cases rank 0 hands them (docs/mpi.md).
  if (!ranks::is_root()) return serve_study_cases(study, registry, so);
  return run_study(study, registry, so, std::cerr).exit_code;
}

}  // namespace pdsim::cli
