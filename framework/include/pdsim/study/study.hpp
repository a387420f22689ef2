#pragma once
// A study file (docs/studies.md): a base scene, fixed overrides, and the
// cases to run, as a cartesian product of swept keys, linked keys swept
// together ([[zip]]) and explicit cases, each of which may sweep too.
// Loading validates the file strictly (unknown keys, wrong types, keys
// swept twice: file:line:column and the dotted key, all problems at once)
// and expands it into the list of runs.  The scene keys themselves are
// validated by the scene loader when each case is loaded.
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "pdsim/core/diagnostics.hpp"

namespace pdsim {

enum class StudyMode { Run, Compare };
const char* study_mode_name(StudyMode mode);

// One scene key set to one value.
struct StudySetting {
  std::string key;                    // dotted scene key, as for --set
  std::string value;                  // TOML literal
  SourcePos where;                    // in the study file, or the --set it came from
  bool unset = false;                 // `unset = [...]` of a case, or --unset: remove the key (value empty)
  std::string override_text() const;  // "key=value", or "--unset key"
};

// One axis of the product: a key of [sweep] (one key), or a [[zip]] group
// of linked keys whose values go together.
struct StudyAxis {
  std::vector<std::string> keys;
  std::vector<std::vector<StudySetting>> points;  // points[i][k]: value i of key k
  SourcePos where;
};

// A [[case]] entry as written.
struct StudyCaseSpec {
  std::string name;  // may be empty
  SourcePos where;
  std::vector<StudySetting> settings;
  std::vector<StudyAxis> axes;  // its own [case.sweep] and [[case.zip]]
  int repeat = 0;               // its own repeat (0: the study's)
};

struct StudyPlot {
  std::string name;  // file stem under plots/
  std::string x, y, series, title;
  bool log_x = false, log_y = false;
  SourcePos where;
};

struct StudySheet {
  bool requested = false;     // a [sheet] table is present
  std::string rows, columns;  // keys that lay the pictures out ("" = in case order)
  std::string image = "damage.png";
  SourcePos where;
};

// One run of the study.
struct StudyCase {
  int index = 0;       // 1-based
  std::string name;    // label: the case's name and its swept values
  std::string group;   // the [[case]] entry it comes from: its name, or "case N" ("" without [[case]])
  std::string folder;  // "cases/<index>_<name>", relative to the study directory
  int repeat = 1;      // runs of this case: results from the last, wall time the median of all
  // Applied in this order: [set] and --set, the case's keys, swept values.
  std::vector<StudySetting> settings;
  // The varying keys this case sets, with their values (TOML literals).
  std::vector<std::pair<std::string, std::string>> values;
  std::vector<std::string> overrides() const;  // "key=value" of every setting
  // The value this case gives `key` ("" when it does not set it).
  std::string value_of(const std::string& key) const;
};

struct Study {
  std::string file;  // as given
  std::string text;  // the study file as read
  std::string name;  // [study] name, default the file's stem
  std::string description;
  std::string scene;          // base scene, as a path from the working directory
  std::string scene_written;  // as written in the study file
  StudyMode mode = StudyMode::Run;
  std::string directory;  // default output directory
  int repeat = 1;         // [study] repeat: runs of every case (a case may give its own)
  std::string color_by;   // [study] color_by: the key that colours the summary plots (default: the first varied key)
  std::vector<StudySetting> fixed;  // [set], then the command line's --set
  std::vector<StudyAxis> axes;      // [sweep] keys and [[zip]] groups, in file order
  std::vector<StudyCaseSpec> case_specs;
  std::vector<StudyPlot> plots;
  StudySheet sheet;
  std::vector<std::string> keys;  // the keys that vary: the results' key columns, in file order
  std::vector<StudyCase> cases;   // expanded, in run order
};

// The most runs one study may expand to (a guard against a typo like a
// sweep of 10000 values).
inline constexpr std::size_t kMaxStudyCases = 10000;

// Reads, validates and expands a study file; `overrides` are command-line
// --set KEY=VALUE texts applied to every case.  Throws InputError with
// every problem.
Study load_study(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from text; `name` stands in for the file name (the base scene
// is found relative to its folder).
Study load_study_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {});

// The TOML literal of a value node ("1e-07", "4", "\"semicircle\"",
// "[1e8, 0]"); floats keep a decimal point or exponent.
std::string toml_literal(const toml::node& node);

// The words of the metrics a results table may have, beside the swept keys
// (StudyPlot x / y / series may name them).  Probe errors are
// "probe.<name>.ux_rel_l2" and "probe.<name>.uy_rel_l2".
const std::vector<std::string>& study_metric_names();
bool is_compare_metric(const std::string& column);

}  // namespace pdsim
