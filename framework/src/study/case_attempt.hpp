#pragma once
// One case of a study, run into its folder: the runs themselves, apart from
// the bookkeeping around them (runner.cpp), so that the rank that runs a case
// need not be the rank that records it (case_slots.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "pdsim/core/errors.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/study/runner.hpp"
#include "pdsim/study/study.hpp"

namespace pdsim {

class Registry;

// How the runs of a case ended.
struct CaseAttempt {
  std::string status;   // completed | failed | interrupted
  std::string failure;  // failed: input | numerical | output | error | not_converged
  std::string message;
  int code = kExitOk;                 // an interrupted run's exit code, else kExitOk
  std::vector<double> walls;          // repeat > 1: each run's wall_seconds
  std::vector<std::string> warnings;  // of the scene and the runs, for --verbose
  double seconds = 0.0;               // the whole attempt
};

// The scene of a case: as `pdsim run` or `pdsim compare` loads it.  A
// prvalue, never a copy (a Scene's context points into its own tables).
Scene load_case_scene(const Study& study, const Registry& registry, const std::vector<std::string>& overrides);

// Messages about a setting name the study file's line, not the --set text
// the loader saw.
std::vector<std::string> relocate(std::vector<std::string> messages, const std::vector<StudySetting>& settings);

// The runs of case `c` (repeat = N of them) into `dir`.  `resume`: the
// folder holds an earlier attempt of the same resolved scene, so a
// checkpoint there is resumed.  Never throws for a failure of the case.
CaseAttempt run_case_attempt(const Study& study, const Registry& registry, const StudyOptions& options,
                             const StudyCase& c, const std::filesystem::path& dir, bool resume);

// The attempt as text and back, to travel between ranks.
std::string attempt_to_text(const CaseAttempt& a);
CaseAttempt attempt_from_text(const std::string& text);

}  // namespace pdsim
