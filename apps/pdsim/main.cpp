// pdsim: the command-line program (docs/scenes.md "Program").
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <streambuf>

#include <boost/dll/runtime_symbol_info.hpp>

#include "cli.hpp"
#include "commands.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/parallel/ranks.hpp"
#include "pdsim/plugin/plugin_abi.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/run/interrupt.hpp"
#include "pdsim/run/rank_links.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/format.hpp"

namespace {

using namespace pdsim;

// A scene split over the ranks (pdsim run or compare on several ranks):
// they all wait on each other at every step.
bool g_split_run = false;

void load_plugins(Registry& registry, const cli::Options& o) {
  for (const auto& dir : o.plugin_paths) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) throw PluginError("--plugin-path " + dir + ": no such directory");
  }
  std::filesystem::path exe;
  try {
    exe = boost::dll::program_location().string();
  } catch (const std::exception&) {
  }
  load_plugin_search_path(registry, plugin_search_path(exe, o.plugin_paths));
}

std::string scene_argument(const cli::Options& o) {
  if (o.args.size() != 1) throw InputError("pdsim " + o.command + ": expected one scene file (see pdsim --help)");
  return o.args.front();
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "pdsim: warning: " << w << "\n";
}

int command_check(const Registry& registry, const cli::Options& o) {
  const Scene scene = load_scene(scene_argument(o), o.overrides, registry);
  print_warnings(scene.warnings());
  std::cout << scene.resolved_text();
  std::cerr << "pdsim: " << scene.file() << " is valid\n";
  return kExitOk;
}

int command_run(const Registry& registry, const cli::Options& o) {
  install_interrupt_handlers();
  g_split_run = ranks::count() > 1;
  const Scene scene = load_scene(scene_argument(o), o.overrides, registry);
  print_warnings(scene.warnings());
  RunOptions ro;
  ro.out_dir = o.out;
  ro.threads = o.threads;
  ro.quiet = o.quiet;
  ro.overwrite = o.overwrite;
  ro.resume = o.resume;
  ro.split_over_ranks = g_split_run;
  Simulation sim(scene, registry, ro);
  const int code = sim.run();
  const RunSummary& s = sim.summary();
  for (std::size_t i = scene.warnings().size(); i < s.warnings.size(); ++i) {
    std::cerr << "pdsim: warning: " << s.warnings[i] << "\n";
  }
  std::cerr << "pdsim: " << s.status << ": " << s.points << " points, " << s.bonds << " bonds, "
            << format_sig(s.wall_seconds, 3) << " s wall, " << format_sig(s.bond_visits_per_second, 3)
            << " bond visits/s; outputs in " << (o.out.empty() ? scene.section("output").string("directory") : o.out)
            << "\n";
  return code;
}

// The registry is owned by main() so that it, and the plugin libraries,
// outlive the exception handlers: a message thrown from a plugin is read
// while its library is still loaded.
int dispatch(const cli::Options& o, Registry& registry, const std::vector<std::string>& argv) {
  if (o.version) {
    std::cout << "pdsim 0.1.0 (plugin ABI " << kPluginAbiVersion << ")\n";
    return kExitOk;
  }
  if (o.help || o.command.empty()) {
    std::cout << cli::usage();
    return o.help ? kExitOk : kExitInvalidInput;
  }
  if (o.command != "run" && o.command != "check" && o.command != "plugins" && o.command != "compare" &&
      o.command != "study" && o.command != "keys") {
    throw InputError("unknown command '" + o.command +
                     "' (commands: run, check, compare, study, plugins, keys; see pdsim --help)");
  }
  if (o.command == "keys") return cli::command_keys();
  load_plugins(registry, o);
  if (o.command == "plugins") return cli::command_plugins(registry, o);
  if (o.command == "check") return command_check(registry, o);
  if (o.command == "compare") {
    g_split_run = ranks::count() > 1;
    return cli::command_compare(registry, o);
  }
  if (o.command == "study") return cli::command_study(registry, o, argv);
  return command_run(registry, o);
}

// A failure of this rank, named by its rank where it is not rank 0 (whose
// output alone the terminal shows otherwise).
void report_on_this_rank(std::ostream& err, const std::string& message) {
  err << "pdsim: " << (ranks::is_root() ? "" : "rank " + std::to_string(ranks::rank()) + ": ") << message << "\n";
  err.flush();
}

// A failure that only this rank knows of ends the whole job (docs/mpi.md):
// the other ranks may be waiting for this one (in a split run, rank 0 too).
// An input error is found the same way on every rank, so each ends by
// itself and rank 0 alone reports it.
int fail(std::ostream& err, const std::string& message, int code) {
  if (ranks::count() > 1 && (!ranks::is_root() || g_split_run)) {
    report_on_this_rank(err, message);
    ranks::abort_all(code);
  }
  err << "pdsim: " << message << "\n";
  return code;
}

// A stream buffer that drops everything: the other ranks' copies of what
// rank 0 prints.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
};

}  // namespace

int main(int argc, char** argv) {
  // What a rank other than 0 would print repeats rank 0's; its own failures
  // still reach the terminal (fail()).
  // Never destroyed: std::cout is flushed after main returns.
  static auto* const null = new NullBuffer;
  std::ostream err(std::cerr.rdbuf());
  Registry registry;
  try {
    const ranks::Session mpi(&argc, &argv);
    if (!ranks::is_root()) {
      std::cout.rdbuf(null);
      std::cerr.rdbuf(null);
    }
    try {
      return dispatch(cli::parse(argc, argv), registry, std::vector<std::string>(argv, argv + argc));
    } catch (const PeerFailure& e) {
      return e.exit_code();  // rank 0 reported it
    } catch (const AgreedNumericalError& e) {
      // Every rank knows of it and ends normally with its exit code.
      report_on_this_rank(err, e.what());
      return kExitNumerical;
    } catch (const InputError& e) {
      for (const auto& m : e.messages()) std::cerr << m << "\n";
      if (e.messages().size() > 1) std::cerr << "pdsim: " << e.messages().size() << " errors\n";
      return kExitInvalidInput;
    } catch (const NumericalError& e) {
      return fail(err, e.what(), kExitNumerical);
    } catch (const OutputError& e) {
      return fail(err, std::string("output error: ") + e.what(), kExitFailure);
    } catch (const std::exception& e) {
      return fail(err, std::string("error: ") + e.what(), kExitFailure);
    }
  } catch (const InputError& e) {
    // Before MPI started (a build without MPI under mpirun).
    for (const auto& m : e.messages()) err << m << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    err << "pdsim: error: " << e.what() << "\n";
    return kExitFailure;
  }
}
