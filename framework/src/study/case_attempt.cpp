// The runs of one study case (case_attempt.hpp).
#include "case_attempt.hpp"

#include <chrono>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "pdsim/compare/compare_run.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/study/results.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

Scene load_case_scene(const Study& study, const Registry& registry, const std::vector<std::string>& overrides) {
  return study.mode == StudyMode::Compare ? load_compare_scene(study.scene, overrides, registry)
                                          : load_scene(study.scene, overrides, registry);
}

std::vector<std::string> relocate(std::vector<std::string> messages, const std::vector<StudySetting>& settings) {
  for (auto& m : messages) {
    for (const auto& s : settings) {
      if (s.where.from_override()) continue;
      std::string from = "--set '";
      from.append(s.override_text()).append("'");
      for (std::size_t at = m.find(from); at != std::string::npos; at = m.find(from, at)) {
        const std::string to = s.where.str();
        m.replace(at, from.size(), to);
        at += to.size();
      }
    }
  }
  return messages;
}

CaseAttempt run_case_attempt(const Study& study, const Registry& registry, const StudyOptions& options,
                             const StudyCase& c, const fs::path& dir, bool resume) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseAttempt a;
  std::error_code ec;
  // repeat = N: N runs into the same folder; the results are the last
  // one's, the wall time the median of all (timing.hpp).
  for (int k = 0; k < c.repeat; ++k) {
    try {
      const Scene scene = load_case_scene(study, registry, c.overrides());
      a.warnings.insert(a.warnings.end(), scene.warnings().begin(), scene.warnings().end());
      RunOptions ro;
      ro.out_dir = dir.string();
      ro.threads = options.threads;
      ro.quiet = !options.verbose;
      ro.resume = resume && k == 0 && fs::is_directory(dir / "checkpoints", ec);
      // The study owns its case folders: an earlier attempt's (or
      // repeat's) outputs go.
      ro.overwrite = !ro.resume;
      if (study.mode == StudyMode::Compare) {
        const CompareOutcome co = run_comparison(scene, registry, ro);
        a.code = co.exit_code;
        a.warnings.insert(a.warnings.end(), co.warnings.begin(), co.warnings.end());
      } else {
        Simulation sim(scene, registry, ro);
        a.code = sim.run();
        const RunSummary& s = sim.summary();
        for (std::size_t w = scene.warnings().size(); w < s.warnings.size(); ++w) a.warnings.push_back(s.warnings[w]);
      }
      if (a.code == kExitNotConverged) {
        // A failed case, not a stop: the study goes on.
        a.status = "failed";
        a.failure = "not_converged";
        a.message = "the static solver stopped above its tolerance (solver.allow_unconverged = false)";
        a.code = kExitOk;
      } else {
        a.status = a.code == kExitOk ? "completed" : "interrupted";
      }
    } catch (const InputError& e) {
      a.status = "failed";
      a.failure = "input";
      a.message = join(relocate(e.messages(), c.settings), "; ");
    } catch (const NumericalError& e) {
      a.status = "failed";
      a.failure = "numerical";
      a.message = e.what();
    } catch (const OutputError& e) {
      a.status = "failed";
      a.failure = "output";
      a.message = e.what();
    } catch (const std::exception& e) {
      a.status = "failed";
      a.failure = "error";
      a.message = e.what();
    }
    if (a.status != "completed" || c.repeat == 1) break;
    CaseResult once;
    if (read_case_outputs(dir, once)) {
      if (const auto w = once.metrics.find("wall_seconds"); w != once.metrics.end()) {
        a.walls.push_back(std::strtod(w->second.c_str(), nullptr));
      }
    }
  }
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

// Every field, by name.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CaseAttempt, status, failure, message, code, walls, warnings, seconds)

std::string attempt_to_text(const CaseAttempt& a) {
  return nlohmann::json(a).dump();
}

CaseAttempt attempt_from_text(const std::string& text) {
  return nlohmann::json::parse(text).get<CaseAttempt>();
}

}  // namespace pdsim
