#pragma once
// Command-line options of pdsim (docs/scenes.md "Program").
#include <string>
#include <vector>

namespace pdsim::cli {

struct Options {
  std::string command;                 // run | check | plugins | ...
  std::vector<std::string> args;       // positional arguments after the command
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string out;
  int threads = 0;
  std::vector<std::string> plugin_paths;
  bool resume = false;
  bool overwrite = false;  // run, compare: replace an earlier run's outputs in --out
  bool quiet = false;
  bool linear = false;   // compare: the linearised PD solution (cg_static)
  bool verbose = false;  // study: each run's progress line and warnings
  bool help = false;
  bool version = false;
};

// Parses argv; throws InputError with a usage hint on bad options.
Options parse(int argc, char** argv);
std::string usage();

}  // namespace pdsim::cli
