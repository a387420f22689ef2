#include "cli.hpp"

#include <sstream>

#include <boost/program_options.hpp>

#include "pdsim/core/errors.hpp"
#include "pdsim/scene/overrides.hpp"

namespace pdsim::cli {

namespace po = boost::program_options;

namespace {

po::options_description visible_options() {
  po::options_description d("Options");
  d.add_options()                                                                                                  //
      ("set", po::value<std::vector<std::string>>()->composing(), "KEY=VALUE: override a scene key (repeatable)")  //
      ("unset", po::value<std::vector<std::string>>()->composing(),
       "KEY: remove a scene key, table or named entry (repeatable; applied before every --set)")              //
      ("out", po::value<std::string>(), "DIR: output directory (overrides output.directory)")                 //
      ("threads", po::value<int>(), "N: OpenMP threads (default: all cores)")                                 //
      ("plugin-path", po::value<std::vector<std::string>>()->composing(), "DIR: also load plugins from DIR")  //
      ("resume",
       "run: continue from the newest complete checkpoint in the output directory; study: keep the "
       "cases that completed")  //
      ("overwrite",
       "run, compare: remove the outputs of an earlier run in the output directory first (without it, "
       "such a directory is refused)")  //
      ("quiet", "no progress line")     //
      ("linear",
       "compare: solve the linearised PD problem (solver.type = cg_static) whatever the scene's "
       "static solver, so that PD and the linear reference differ by discretisation only")  //
      ("verbose", "study: show each run's progress line and warnings")                      //
      ("help,h", "this help")                                                               //
      ("version", "print the version");
  return d;
}

}  // namespace

std::string usage() {
  std::ostringstream os;
  os << "pdsim: peridynamics for fracture in cubic crystals\n\n"
        "Usage:\n"
        "  pdsim run SCENE.toml [--set KEY=VALUE]... [--unset KEY]... [--out DIR] [--threads N] [--resume | "
        "--overwrite]\n"
        "  pdsim check SCENE.toml [--set KEY=VALUE]...   validate, print the resolved scene\n"
        "  pdsim compare SCENE.toml [--set KEY=VALUE]... [--out DIR] [--threads N] [--linear]\n"
        "                                                run a static scene and its [reference] solver (default\n"
        "                                                fem); writes compare.json, error.png, fem/ too\n"
        "  pdsim study STUDY.toml [--set KEY=VALUE]... [--out DIR] [--threads N] [--resume] [--verbose]\n"
        "                                                run every case of a study (docs/studies.md); writes\n"
        "                                                results.csv, report.md, plots/ and cases/<n>_<name>/\n"
        "  pdsim plugins [NAME]                          list plugins, or one plugin's parameters\n"
        "  pdsim keys                                    the framework's own scene keys\n\n"
     << visible_options()
     << "\nExit codes: 0 success, 2 invalid input (scene, override, plugin, a used output directory,\n"
        "a corrupted checkpoint), 3 numerical failure, 4 a static solver did not converge,\n"
        "130/143 interrupted (SIGINT/SIGTERM), 1 anything else.\n";
  return os.str();
}

Options parse(int argc, char** argv) {
  po::options_description all = visible_options();
  all.add_options()("command", po::value<std::string>(), "")("args", po::value<std::vector<std::string>>(), "");
  po::positional_options_description pos;
  pos.add("command", 1).add("args", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string("command line: ") + e.what() + " (see pdsim --help)");
  }
  Options o;
  if (vm.count("command")) o.command = vm["command"].as<std::string>();
  if (vm.count("args")) o.args = vm["args"].as<std::vector<std::string>>();
  if (vm.count("set")) o.overrides = vm["set"].as<std::vector<std::string>>();
  if (vm.count("unset")) {
    for (const auto& key : vm["unset"].as<std::vector<std::string>>()) o.overrides.push_back(unset_override(key));
  }
  if (vm.count("out")) o.out = vm["out"].as<std::string>();
  if (vm.count("threads")) {
    o.threads = vm["threads"].as<int>();
    if (o.threads < 1) throw InputError("command line: --threads must be at least 1");
  }
  if (vm.count("plugin-path")) o.plugin_paths = vm["plugin-path"].as<std::vector<std::string>>();
  o.resume = vm.count("resume") > 0;
  o.overwrite = vm.count("overwrite") > 0;
  if (o.resume && o.overwrite) throw InputError("command line: --resume and --overwrite exclude each other");
  o.quiet = vm.count("quiet") > 0;
  o.linear = vm.count("linear") > 0;
  o.verbose = vm.count("verbose") > 0;
  o.help = vm.count("help") > 0;
  o.version = vm.count("version") > 0;
  return o;
}

}  // namespace pdsim::cli
