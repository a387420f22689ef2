// pdsim study: the runs, results.csv after every case, then the report.
#include "pdsim/study/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <functional>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "case_slots.hpp"
#include "pdsim/compare/compare_run.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/parallel/ranks.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/study/plots.hpp"
#include "pdsim/study/report.hpp"
#include "pdsim/study/timing.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The node at a dotted scene key (arrays of tables by their entries' name).
const toml::node* find_dotted(const toml::table& root, const std::string& key) {
  const toml::node* cur = &root;
  std::size_t start = 0;
  while (cur) {
    const std::size_t dot = key.find('.', start);
    const std::string seg = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (const auto* t = cur->as_table()) {
      cur = t->get(seg);
    } else if (const auto* a = cur->as_array()) {
      const toml::node* found = nullptr;
      for (const auto& e : *a) {
        const auto* et = e.as_table();
        if (!et) continue;
        if (const auto* n = et->get("name"); n && n->value<std::string>() == seg) found = &e;
      }
      cur = found;
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return cur;
}

// The resolved scene without its first line (which names the file as given).
std::string resolved_body(const std::string& text) {
  const auto nl = text.find('\n');
  return nl == std::string::npos ? std::string() : text.substr(nl + 1);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string case_json(const Study& study, const StudyCase& c, const CaseResult& r) {
  nlohmann::ordered_json j;
  j["index"] = c.index;
  j["name"] = c.name;
  j["folder"] = c.folder;
  j["mode"] = study_mode_name(study.mode);
  j["scene"] = study.scene;
  j["overrides"] = c.overrides();
  j["status"] = r.status;
  if (!r.failure.empty()) j["failure"] = r.failure;
  if (!r.message.empty()) j["message"] = r.message;
  j["case_seconds"] = r.case_seconds;
  j["resumed"] = r.resumed;
  return j.dump(2) + "\n";
}

std::string settings_text(const StudyCase& c) {
  std::vector<std::string> parts;
  for (const auto& [k, v] : c.values) parts.push_back(k + "=" + value_cell(v));
  return parts.empty() ? std::string("the base scene") : join(parts, ", ");
}

}  // namespace

std::string duration_text(double seconds) {
  if (seconds < 60.0) return format_sig(seconds, 3) + " s";
  return format_duration(seconds);
}

std::string shell_word(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789@%_+=:,./-") ==
                        std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

std::vector<std::size_t> pareto_front(const std::vector<double>& seconds, const std::vector<double>& error) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < seconds.size() && i < error.size(); ++i) {
    if (std::isfinite(seconds[i]) && std::isfinite(error[i])) idx.push_back(i);
  }
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return seconds[a] != seconds[b] ? seconds[a] < seconds[b] : error[a] < error[b];
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (auto i : idx) {
    if (error[i] < best) {
      front.push_back(i);
      best = error[i];
    }
  }
  return front;
}

namespace {

StudyOutcome run_study_in_slots(const Study& study, const Registry& registry, const StudyOptions& options,
                                std::ostream& log, CaseSlots* slots) {
  const auto t0 = std::chrono::steady_clock::now();
  StudyOutcome out;
  out.dir = options.out.empty() ? fs::path(study.directory) : fs::path(options.out);
  const std::string prefix = "pdsim: study: ";

  // The base scene with the fixed settings must be valid.
  std::vector<std::string> fixed;
  for (const auto& f : study.fixed) fixed.push_back(f.override_text());
  std::map<std::string, std::string> base_values;
  try {
    const Scene base = load_case_scene(study, registry, fixed);
    for (const auto& w : base.warnings()) log << "pdsim: warning: " << study.scene << ": " << w << "\n";
    for (const auto& k : study.keys) {
      if (const toml::node* n = find_dotted(base.resolved(), k)) base_values[k] = toml_literal(*n);
    }
  } catch (const InputError& e) {
    std::vector<std::string> msgs = relocate(e.messages(), study.fixed);
    msgs.insert(msgs.begin(), study.file + ": the base scene " + study.scene +
                                  (study.fixed.empty() ? std::string() : " with the fixed settings") + " is invalid:");
    throw InputError(msgs);
  }

  // Every case's scene, loaded before anything runs: a study whose every
  // case is invalid stops here; otherwise invalid cases are recorded in turn.
  const std::size_t n = study.cases.size();
  std::vector<std::vector<std::string>> invalid(n);
  std::vector<std::string> resolved(n);
  std::size_t invalid_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const StudyCase& c = study.cases[i];
    try {
      const Scene scene = load_case_scene(study, registry, c.overrides());
      resolved[i] = resolved_body(scene.resolved_text());
    } catch (const InputError& e) {
      invalid[i] = relocate(e.messages(), c.settings);
      if (invalid[i].empty()) invalid[i].push_back("invalid input");
      ++invalid_count;
    }
  }
  if (n > 0 && invalid_count == n) {
    std::vector<std::string> msgs = {study.file + ": every case of the study is invalid; case 1 (" +
                                     study.cases.front().name + "):"};
    msgs.insert(msgs.end(), invalid.front().begin(), invalid.front().end());
    throw InputError(msgs);
  }

  ensure_directory(out.dir);
  write_file_atomic(out.dir / "study.toml", study.text);
  log << prefix << study.name << ": " << n << (n == 1 ? " case" : " cases") << " (" << study_mode_name(study.mode)
      << " " << study.scene << "); outputs in " << out.dir.string() << "\n";

  auto write_results = [&]() {
    write_file_atomic(out.dir / "results.csv", results_csv(results_table(study, out.results, base_values)));
  };

  int ran = 0;
  double run_seconds = 0.0;
  // Cases finish in any order on several ranks; results.csv lists them in
  // case order, as one process writes it.
  auto record = [&](const CaseResult& r) {
    const auto at =
        std::find_if(out.results.begin(), out.results.end(), [&](const CaseResult& e) { return e.index > r.index; });
    out.results.insert(at, r);
    write_results();
  };

  // A case's outputs, case.json, its row and its line in the log, once its
  // runs are over.
  auto finish_case = [&](std::size_t i, const CaseAttempt& a) {
    const StudyCase& c = study.cases[i];
    const fs::path dir = out.dir / c.folder;
    CaseResult r;
    r.index = c.index;
    r.name = c.name;
    r.folder = c.folder;
    r.status = a.status;
    r.failure = a.failure;
    r.message = a.message;
    if (options.verbose) {
      for (const auto& w : a.warnings) log << "pdsim: warning: " << w << "\n";
    }
    r.case_seconds = a.seconds;
    read_case_outputs(dir, r);
    if (!a.walls.empty() && r.status == "completed") {
      r.metrics["wall_seconds"] = format_real(median(a.walls));
      r.metrics["wall_seconds_min"] = format_real(*std::min_element(a.walls.begin(), a.walls.end()));
      r.metrics["wall_seconds_max"] = format_real(*std::max_element(a.walls.begin(), a.walls.end()));
      r.metrics["repeats"] = std::to_string(a.walls.size());
    }
    ++ran;
    run_seconds += r.case_seconds;
    if (r.status == "completed") ++out.completed;
    if (r.status == "failed") ++out.failed;
    try {
      ensure_directory(dir);
      write_file_atomic(dir / "case.json", case_json(study, c, r));
    } catch (const OutputError& e) {
      if (r.status != "failed") {
        r.status = "failed";
        r.failure = "output";
        r.message = e.what();
        --out.completed;
        ++out.failed;
      }
    }
    record(r);

    std::string line = prefix + "case " + std::to_string(c.index) + "/" + std::to_string(n) + ": " + r.status;
    if (r.status == "failed") {
      line.append(" (").append(r.failure).append("): ").append(r.message);
    } else {
      line.append(" in ").append(duration_text(r.case_seconds));
      if (const auto m = r.metrics.find("field_rel_l2"); m != r.metrics.end()) {
        line.append(", field_rel_l2 ")
            .append(format_sig(100.0 * std::strtod(m->second.c_str(), nullptr), 3))
            .append(" %");
      }
      if (const auto m = r.metrics.find("crack.length"); m != r.metrics.end()) {
        line.append(", crack length ").append(format_sig(std::strtod(m->second.c_str(), nullptr), 3)).append(" m");
      }
    }
    log << line << "\n";
    log.flush();
    if (a.code != kExitOk || interrupt_signal() != 0) out.interrupted = true;
  };

  // Hands case i to a slot, unless it is kept (--resume) or invalid, which
  // are recorded at once.
  auto start_case = [&](std::size_t i) {
    const StudyCase& c = study.cases[i];
    const fs::path dir = out.dir / c.folder;
    const std::string counter = "case " + std::to_string(c.index) + "/" + std::to_string(n) + " " + c.name;

    // --resume: a completed run of the same resolved scene stays.
    const bool same_scene =
        invalid[i].empty() && !resolved[i].empty() && resolved_body(read_file(dir / "resolved.toml")) == resolved[i];
    if (options.resume && same_scene && summary_status(dir) == "completed" &&
        (study.mode == StudyMode::Run || fs::exists(dir / "compare.json"))) {
      CaseResult r;
      r.index = c.index;
      r.name = c.name;
      r.folder = c.folder;
      read_case_outputs(dir, r);
      r.status = "completed";
      r.resumed = true;
      ++out.resumed;
      ++out.completed;
      record(r);
      log << prefix << counter << ": completed before, kept (--resume)\n";
      return;
    }

    std::string eta;
    if (ran > 0) {
      eta = ", ETA " +
            duration_text(run_seconds / ran * static_cast<double>(n - i) / static_cast<double>(slots->slots()));
    }
    log << prefix << counter << " (" << settings_text(c) << "), elapsed " << duration_text(seconds_since(t0)) << eta
        << "\n";
    log.flush();

    // Nothing of an earlier attempt may look like this one's result.
    std::error_code ec;
    for (const char* f : {"summary.json", "compare.json", "case.json"}) fs::remove(dir / f, ec);

    if (!invalid[i].empty()) {
      CaseAttempt a;
      a.status = "failed";
      a.failure = "input";
      a.message = join(invalid[i], "; ");
      finish_case(i, a);
      return;
    }
    slots->start(CaseJob{i, dir, options.resume && same_scene});
  };

  std::size_t next = 0;
  for (;;) {
    while (!out.interrupted && next < n && slots->has_free_slot()) {
      if (interrupt_signal() != 0) {
        out.interrupted = true;
        break;
      }
      start_case(next++);
    }
    if (slots->running() == 0) break;
    const FinishedCase f = slots->next_finished();
    finish_case(f.index, f.attempt);
  }
  if (out.results.empty()) write_results();

  // The report: plots, contact sheet, report.md.
  const ResultTable table = results_table(study, out.results, base_values);
  const std::string gnuplot = options.find_gnuplot ? find_gnuplot() : std::string();
  ReportInputs in{study, table, options, gnuplot, seconds_since(t0)};
  write_report(in, out);

  const int sig = interrupt_signal();
  if (out.interrupted) {
    out.exit_code = sig == SIGTERM ? kExitSigterm : kExitSigint;
  } else {
    out.exit_code = out.failed > 0 ? kExitFailure : kExitOk;
  }
  slots->finish(out.exit_code);
  std::string summary = prefix + std::to_string(out.completed) + " of " + std::to_string(n) + " cases completed";
  if (out.resumed > 0) summary.append(" (").append(std::to_string(out.resumed)).append(" kept from before)");
  if (out.failed > 0) summary.append(", ").append(std::to_string(out.failed)).append(" failed");
  if (out.interrupted) summary.append(", interrupted");
  summary.append(" in ").append(duration_text(seconds_since(t0)));
  summary.append("; ").append((out.dir / "results.csv").string()).append(", ").append((out.dir / "report.md").string());
  log << summary << "\n";
  for (const auto& note : out.notes) log << prefix << "note: " << note << "\n";
  return out;
}

}  // namespace

StudyOutcome run_study(const Study& study, const Registry& registry, const StudyOptions& options, std::ostream& log) {
  // The cases run in slots (case_slots.hpp): here one at a time, or on the
  // other ranks of an MPI job while this one (rank 0) records them.
  const std::unique_ptr<CaseSlots> slots = ranks::count() > 1 ? rank_slots() : local_slots(study, registry, options);
  try {
    return run_study_in_slots(study, registry, options, log, slots.get());
  } catch (const InputError&) {
    // Found before any case ran: the other ranks end with the same code.
    slots->finish(kExitInvalidInput);
    throw;
  }
}

}  // namespace pdsim
